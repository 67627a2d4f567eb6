// Floor paths on a world of exact geometry: a base (configuration [x, y, yaw, j]) that must keep
// its centre out of the square |x − 2.5| < 0.5, |y| < 0.5 (grown by the margin); the joint j does
// not matter. The straight drive from (0, 0) to (5, 0) crosses the square.
#include "planner/motion/floor_paths.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/motion/tour_motion.h"
#include "tests/support/planar_world.h"

namespace manitour::motion {
namespace {

class Square : public testing::MarginWorld {
 public:
  bool IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin,
                        CollisionPair* pair) const override {
    const double h = 0.5 + margin;
    const bool free = !(std::abs(q[0] - 2.5) < h && std::abs(q[1]) < h);
    if (!free && pair) *pair = {"base", "square"};
    return free;
  }
};

Eigen::VectorXd Fold() { return Eigen::Vector4d(0, 0, 0, 0.3); }

TEST(FloorPathsTest, FreeStraightDriveIsTheRotateDriveRotateMove) {
  Square world;
  DiffDriveLimits limits;
  const FloorPaths dut(world, Fold(), {-1, -3}, {6, 3}, limits);
  const Eigen::Vector3d a(0, 1.5, 0), b(5, 1.5, M_PI / 2);
  const FloorPath p = dut.Path(a, b);
  EXPECT_TRUE(p.found);
  EXPECT_TRUE(p.straight);
  EXPECT_NEAR(p.time_s, PlanRotateDriveRotate(0, 5, 0, M_PI / 2, limits, 1e-4).time_s, 1e-12);
}

TEST(FloorPathsTest, BlockedDriveGoesAroundAndEverySegmentIsFree) {
  Square world;
  DiffDriveLimits limits;
  FloorPathOptions o;
  o.margin_m = 0.05;
  const FloorPaths dut(world, Fold(), {-1, -3}, {6, 3}, limits, o);
  const Eigen::Vector3d a(0, 0, 0), b(5, 0, 0);
  ASSERT_FALSE(dut.MoveIsFree(a, b));
  const FloorPath p = dut.Path(a, b);
  ASSERT_TRUE(p.found);
  EXPECT_FALSE(p.straight);
  ASSERT_GE(p.waypoints.size(), 4u);
  EXPECT_TRUE(p.waypoints.front().isApprox(a));
  EXPECT_TRUE(p.waypoints.back().head<2>().isApprox(b.head<2>()));
  EXPECT_NEAR(std::remainder(p.waypoints.back().z() - b.z(), 2 * M_PI), 0, 1e-9);
  // The detour is longer than the straight line, and no longer than around the square's corners
  // at the margin plus a grid cell.
  double length = 0;
  for (size_t i = 1; i < p.waypoints.size(); ++i) {
    const Eigen::Vector2d d = p.waypoints[i].head<2>() - p.waypoints[i - 1].head<2>();
    length += d.norm();
    // Each segment is a pure drive or a pure turn, and the drives stay clear of the square.
    const bool turn = d.norm() < 1e-12;
    EXPECT_TRUE(turn || std::abs(p.waypoints[i].z() - p.waypoints[i - 1].z()) < 1e-12);
    for (int k = 0; k <= 50; ++k) {
      const Eigen::Vector3d x =
          p.waypoints[i - 1] + (p.waypoints[i] - p.waypoints[i - 1]) * (k / 50.0);
      EXPECT_TRUE(world.IsFree(Eigen::Vector4d(x.x(), x.y(), x.z(), 0.3), nullptr));
    }
  }
  const double around = 2.0 + 2 * std::hypot(1.0, 0.55 + 0.1) + 1.0;
  EXPECT_GT(length, 5.0);
  EXPECT_LT(length, around + 0.3);
  EXPECT_GT(p.time_s, PlanRotateDriveRotate(0, 5, 0, 0, limits, 1e-4).time_s);
  EXPECT_NEAR(p.time_s, dut.Duration(p.waypoints), 1e-12);
}

TEST(FloorPathsTest, TourMotionDrivesTheFloorPath) {
  Square world;
  FloorPathOptions o;
  o.margin_m = 0.05;
  MotionOptions mo;
  const FloorPaths floor(world, Fold(), {-1, -3}, {6, 3}, mo.base, o);
  mo.floor = &floor;
  RobotLimits l;
  l.lower = Eigen::Vector4d(-1, -3, -4 * M_PI, -1);
  l.upper = Eigen::Vector4d(6, 3, 4 * M_PI, 1);
  l.v_max = Eigen::Vector4d::Constant(1.0);
  l.a_max = Eigen::Vector4d::Constant(2.0);
  const TourMotion tm = PlanTourMotion(
      world, l, Fold(),
      {{Eigen::Vector4d(0, 0, 0, 0.3), -1, ""}, {Eigen::Vector4d(5, 0, 0, 0.3), 1, "t"}}, mo);
  EXPECT_TRUE(tm.failures.empty());
  ASSERT_EQ(tm.legs.size(), 3u);
  const Leg& base = tm.legs[1];
  EXPECT_EQ(base.kind, LegKind::kBase);
  EXPECT_NEAR(base.predicted_s, floor.Path({0, 0, 0}, {5, 0, 0}).time_s, 1e-6);
}

}  // namespace
}  // namespace manitour::motion
