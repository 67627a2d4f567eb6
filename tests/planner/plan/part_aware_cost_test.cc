// The part-aware arc cost on a world of exact geometry: configuration [x, y, yaw, j], the base
// centre must stay out of the square |x − 2.5| < 0.5, |y| < 0.5 (grown by the margin).
#include "planner/plan/part_aware_cost.h"

#include <gtest/gtest.h>

#include <cmath>

namespace manitour::plan {
namespace {

class Square : public CollisionChecker {
 public:
  bool IsFree(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionPair* pair) const override {
    return IsFreeWithMargin(q, 0.0, pair);
  }
  bool IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin,
                        CollisionPair*) const override {
    const double h = 0.5 + margin;
    return !(std::abs(q[0] - 2.5) < h && std::abs(q[1]) < h);
  }
};

CspaceMetricOptions Options() {
  CspaceMetricOptions o;
  o.joint_velocity_limits = Eigen::VectorXd::Constant(1, 1.0);
  o.joint_acceleration_limits = Eigen::VectorXd::Constant(1, 2.0);
  o.profile = TimeProfile::kTrapezoid;
  o.base = BaseMetric::kRotateDriveRotate;
  o.fold = Eigen::VectorXd::Constant(1, 0.3);
  return o;
}

// Every configuration its own task.
std::vector<Configuration> Configs(const std::vector<Eigen::VectorXd>& q) {
  std::vector<Configuration> c;
  for (size_t i = 0; i < q.size(); ++i) c.push_back({q[i], static_cast<int>(i) - 1, -1});
  return c;
}

motion::RobotLimits Limits() {
  motion::RobotLimits l;
  l.lower = Eigen::Vector4d(-3, -3, -4 * M_PI, -2);
  l.upper = Eigen::Vector4d(8, 3, 4 * M_PI, 2);
  l.v_max = Eigen::Vector4d::Constant(1.0);
  l.a_max = Eigen::Vector4d::Constant(2.0);
  return l;
}

TEST(PartAwareCostTest, EqualsTheMetricWhereTheDriveIsFreeAndGoesAroundWhereItIsNot) {
  Square world;
  const CspaceMetric metric(Options());
  const std::vector<Eigen::VectorXd> q = {
      Eigen::Vector4d(0, 0, 0, 0.3), Eigen::Vector4d(0, 0, 0, 1.0), Eigen::Vector4d(0, 1.5, 0, 0.8),
      Eigen::Vector4d(5, 0, 0, -0.4)};
  const IndexedCspaceMetric indexed(metric, &q);
  motion::MotionOptions mo;
  const PartAwareCost dut(indexed, Configs(q), world, Eigen::Vector4d(0, 0, 0, 0.3), mo, Limits());
  ASSERT_NE(dut.floor(), nullptr);
  EXPECT_EQ(dut(0, 1), indexed(0, 1));  // one base: the arm term
  EXPECT_EQ(dut(0, 2), indexed(0, 2));  // free straight drive: the metric, exactly
  EXPECT_EQ(dut.stats().detoured_base_pairs, 0);
  // (0, 0) → (5, 0) crosses the square: fold + the floor path's time + unfold.
  const double around = dut(0, 3);
  EXPECT_GT(around, indexed(0, 3) + 0.5);
  const motion::FloorPath path = dut.floor()->Path({0, 0, 0}, {5, 0, 0});
  ASSERT_TRUE(path.found);
  EXPECT_NEAR(around, indexed.fold_s(0) + path.time_s + indexed.fold_s(3), 1e-9);
  EXPECT_EQ(dut(3, 0), around);
  EXPECT_EQ(dut.stats().detoured_base_pairs, 1);
}

TEST(PartAwareCostTest, DisabledFloorPathsGiveTheMetric) {
  Square world;
  const CspaceMetric metric(Options());
  const std::vector<Eigen::VectorXd> q = {Eigen::Vector4d(0, 0, 0, 0.3),
                                          Eigen::Vector4d(5, 0, 0, -0.4)};
  const IndexedCspaceMetric indexed(metric, &q);
  PartAwareCostOptions o;
  o.floor_paths = false;
  const PartAwareCost dut(indexed, Configs(q), world, Eigen::Vector4d(0, 0, 0, 0.3),
                          motion::MotionOptions{}, Limits(), o);
  EXPECT_EQ(dut.floor(), nullptr);
  EXPECT_EQ(dut(0, 1), indexed(0, 1));
}

}  // namespace
}  // namespace manitour::plan
