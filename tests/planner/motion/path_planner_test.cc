// Path planning and tour motions on a planar world: a point "robot" whose two joint coordinates are
// its position, and a square wall between start and goal. The world is geometry of its own (exact
// distances), not a stand-in for MuJoCo; the MuJoCo-backed tests live in tests/integration/.
#include "planner/motion/path_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "planner/motion/tour_motion.h"
#include "tests/support/planar_world.h"

namespace manitour::motion {
namespace {

using testing::PlanarWorld;

RobotLimits Limits() {
  RobotLimits l;
  l.num_base_dofs = 3;
  l.lower = Eigen::VectorXd::Constant(5, -5.0);
  l.upper = Eigen::VectorXd::Constant(5, 5.0);
  l.v_max = Eigen::VectorXd::Constant(5, 1.0);
  l.a_max = Eigen::VectorXd::Constant(5, 2.0);
  return l;
}

// Seeded planning with a 5 cm margin around the planar world's square.
PathPlannerOptions Seeded(uint64_t seed) {
  PathPlannerOptions o;
  o.margin_m = 0.05;
  o.seed = seed;
  return o;
}

Eigen::VectorXd Q(double x, double y, double yaw, double j1, double j2) {
  Eigen::VectorXd q(5);
  q << x, y, yaw, j1, j2;
  return q;
}

TEST(PathPlannerTest, FreeStraightSegmentIsUsedAsIs) {
  SeedMotionPlanning(7);
  PlanarWorld world;
  const auto l = Limits();
  auto r = PlanPath(world, Q(0, 0, 0, -1, 1), Q(0, 0, 0, 1, 1), {3, 4}, l.lower, l.upper);
  EXPECT_EQ(r.status, PathStatus::kStraight);
  ASSERT_EQ(r.waypoints.size(), 2u);
}

TEST(PathPlannerTest, GoesAroundTheWallAndEverySegmentIsFree) {
  SeedMotionPlanning(7);
  PlanarWorld world;
  const auto l = Limits();
  PathPlannerOptions opt;
  opt.margin_m = 0.05;
  auto r = PlanPath(world, Q(0, 0, 0, -1, 0), Q(0, 0, 0, 1, 0), {3, 4}, l.lower, l.upper, opt);
  ASSERT_EQ(r.status, PathStatus::kPlanned);
  ASSERT_GE(r.waypoints.size(), 3u);
  EXPECT_TRUE(r.waypoints.front().isApprox(Q(0, 0, 0, -1, 0)));
  EXPECT_TRUE(r.waypoints.back().isApprox(Q(0, 0, 0, 1, 0)));
  for (size_t i = 1; i < r.waypoints.size(); ++i) {
    EXPECT_TRUE(SegmentIsFree(world, r.waypoints[i - 1], r.waypoints[i], 0.005, 0.04));
    EXPECT_TRUE(r.waypoints[i].head(3).isZero()) << "base coordinates must not move";
  }
}

// With options.seed set, a problem gets the same path whatever was planned before it, and
// another seed draws another one.
TEST(PathPlannerTest, SeededProblemGivesTheSamePathAfterOtherPlanning) {
  PlanarWorld world;
  const auto l = Limits();
  const PathPlannerOptions opt = Seeded(11);
  const Eigen::VectorXd a = Q(0, 0, 0, -1, 0), b = Q(0, 0, 0, 1, 0);
  const PathResult first = PlanPath(world, a, b, {3, 4}, l.lower, l.upper, opt);
  ASSERT_EQ(first.status, PathStatus::kPlanned);
  for (int k = 0; k < 3; ++k) {  // other problems in between, seeded and not
    PathPlannerOptions other = opt;
    other.seed = k == 0 ? 0 : 100 + k;
    PlanPath(world, Q(0, 0, 0, -1, 0.2 * k), Q(0, 0, 0, 1, -0.1), {3, 4}, l.lower, l.upper, other);
  }
  const PathResult again = PlanPath(world, a, b, {3, 4}, l.lower, l.upper, opt);
  ASSERT_EQ(again.waypoints.size(), first.waypoints.size());
  for (size_t i = 0; i < first.waypoints.size(); ++i) {
    EXPECT_EQ(again.waypoints[i], first.waypoints[i]) << "waypoint " << i;
  }
  bool differs = false;
  for (uint64_t seed = 12; seed < 20 && !differs; ++seed) {
    PathPlannerOptions o2 = opt;
    o2.seed = seed;
    const PathResult r = PlanPath(world, a, b, {3, 4}, l.lower, l.upper, o2);
    differs = r.waypoints.size() != first.waypoints.size() ||
              !std::equal(r.waypoints.begin(), r.waypoints.end(), first.waypoints.begin());
  }
  EXPECT_TRUE(differs) << "the seed has no effect";
}

TEST(PathPlannerTest, SeededProblemsPlannedConcurrentlyGiveTheSamePaths) {
  // Each seeded problem has its own generators: planned from several threads at once, every
  // problem gives the path it gives alone.
  PlanarWorld world;
  const auto l = Limits();
  const PathPlannerOptions opt = Seeded(5);
  std::vector<Eigen::VectorXd> starts, goals;
  for (int k = 0; k < 8; ++k) {
    starts.push_back(Q(0, 0, 0, -1, -0.3 + 0.1 * k));
    goals.push_back(Q(0, 0, 0, 1, 0.2 - 0.05 * k));
  }
  std::vector<PathResult> alone;
  for (size_t k = 0; k < starts.size(); ++k)
    alone.push_back(PlanPath(world, starts[k], goals[k], {3, 4}, l.lower, l.upper, opt));
  for (int round = 0; round < 3; ++round) {
    std::vector<PathResult> together(starts.size());
    std::vector<std::thread> threads;
    for (size_t k = 0; k < starts.size(); ++k) {
      threads.emplace_back([&, k] {
        together[k] = PlanPath(world, starts[k], goals[k], {3, 4}, l.lower, l.upper, opt);
      });
    }
    for (std::thread& t : threads) t.join();
    for (size_t k = 0; k < starts.size(); ++k) {
      ASSERT_EQ(together[k].status, PathStatus::kPlanned) << "problem " << k;
      EXPECT_EQ(together[k].waypoints, alone[k].waypoints)
          << "problem " << k << ", round " << round;
    }
  }
}

TEST(PathPlannerTest, GoalInCollisionIsReportedWithThePair) {
  PlanarWorld world;
  const auto l = Limits();
  auto r = PlanPath(world, Q(0, 0, 0, -1, 0), Q(0, 0, 0, 0, 0), {3, 4}, l.lower, l.upper);
  EXPECT_EQ(r.status, PathStatus::kGoalInCollision);
  EXPECT_EQ(r.blocking.body_b, "wall");
}

TEST(TourMotionTest, BaseChangeIsFoldDriveUnfoldAndArmNeverMovesWithBase) {
  SeedMotionPlanning(7);
  PlanarWorld world;
  const auto l = Limits();
  std::vector<TourStop> stops = {{Q(0, 0, 0, 1, 1), -1, ""},
                                 {Q(0, 0, 0, 1, -1), 0, "t0"},
                                 {Q(1, 1, 1.0, -1, -1), 1, "t1"},
                                 {Q(0, 0, 0, 1, 1), -1, ""}};
  const Eigen::VectorXd fold = Q(0, 0, 0, 0.8, 0.8);
  TourMotion tour = PlanTourMotion(world, l, fold, stops);
  EXPECT_TRUE(tour.failures.empty());
  // arm; fold, base, unfold; fold, base, unfold
  ASSERT_EQ(tour.legs.size(), 7u);
  EXPECT_EQ(tour.legs[0].kind, LegKind::kArm);
  EXPECT_EQ(tour.legs[0].to_task, "t0");
  EXPECT_EQ(tour.legs[1].kind, LegKind::kFold);
  EXPECT_EQ(tour.legs[2].kind, LegKind::kBase);
  EXPECT_EQ(tour.legs[3].kind, LegKind::kUnfold);
  EXPECT_EQ(tour.legs[3].to_task, "t1");
  double total = 0;
  for (const Leg& leg : tour.legs) {
    total += leg.predicted_s;
    const auto& first = leg.points.front().q;
    for (const auto& p : leg.points) {
      if (leg.kind == LegKind::kBase) {
        EXPECT_TRUE(p.q.tail(2).isApprox(first.tail(2))) << "arm moved during a base leg";
      } else {
        EXPECT_TRUE(p.q.head(3).isApprox(first.head(3))) << "base moved during an arm leg";
      }
    }
  }
  EXPECT_NEAR(total, tour.predicted_s, 1e-9);
  // Read back from its waypoints, every leg has the same reference.
  for (const Leg& leg : tour.legs) {
    const auto again = LegReference(leg, l);
    ASSERT_EQ(again.size(), leg.points.size());
    EXPECT_TRUE(again.back().q.isApprox(leg.points.back().q));
    EXPECT_DOUBLE_EQ(again.back().t_s, leg.predicted_s);
  }
  // The tour ends at the start configuration, its yaw unwrapped by a multiple of 2π.
  const Eigen::VectorXd end = tour.legs.back().points.back().q;
  EXPECT_TRUE(end.tail(2).isApprox(stops.back().q.tail(2), 1e-9));
  EXPECT_NEAR(end[0], 0.0, 1e-9);
  EXPECT_NEAR(end[1], 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(end[2] - stops.back().q[2], 2 * M_PI), 0.0, 1e-9);
}

TEST(TourMotionTest, BlockedBaseDriveDetours) {
  SeedMotionPlanning(7);
  PlanarWorld world;
  const auto l = Limits();
  std::vector<TourStop> stops = {{Q(0, 0, 0, 1, 1), -1, ""}, {Q(4, 0, 0, 1, 1), 0, "t0"}};
  MotionOptions opt;
  opt.path.margin_m = 0.05;
  TourMotion tour = PlanTourMotion(world, l, Q(0, 0, 0, 1, 1), stops, opt);
  ASSERT_TRUE(tour.failures.empty());
  const Leg* base = nullptr;
  for (const Leg& leg : tour.legs) {
    if (leg.kind == LegKind::kBase) base = &leg;
  }
  ASSERT_NE(base, nullptr);
  for (const auto& pt : base->points) EXPECT_TRUE(world.IsFree(pt.q, nullptr)) << pt.q.transpose();
  EXPECT_NEAR(base->points.back().q[0], 4.0, 1e-9);
}

// A base that cannot turn in a tight spot (x < 0.5: it must point along x there, forward or
// backward) and is free elsewhere.
class TightSpotWorld : public testing::MarginWorld {
 public:
  bool IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin,
                        CollisionPair* pair) const override {
    const bool free = q[0] >= 0.5 + margin || std::abs(std::sin(q[2])) < 0.05;
    if (!free && pair) *pair = {"base", "tight spot"};
    return free;
  }
};

// A planned segment out of the tight spot that turns while it drives: rotate–drive–rotate cannot
// leave the spot (it would turn there), the diff-drive way drives straight out, then turns.
TEST(TourMotionTest, ADiffDriveWayLeavesATightSpotWhereTurningIsBlocked) {
  TightSpotWorld world;
  const RobotLimits l = Limits();
  MotionOptions opt;
  opt.path.margin_m = 0.01;
  opt.path.seed = 5;
  const Eigen::VectorXd a = Q(0, 0, 0, 1, 1), b = Q(2, 1, M_PI / 2, 1, 1);
  ASSERT_FALSE(StraightBaseMoveIsFree(world, a, b, opt));
  const std::vector<Eigen::VectorXd> w = DiffDriveWaypoints(world, l, a, b, opt);
  ASSERT_GE(w.size(), 3u);
  EXPECT_TRUE(w.front().isApprox(a));
  EXPECT_NEAR(w.back()[0], 2.0, 1e-9);
  EXPECT_NEAR(w.back()[1], 1.0, 1e-9);
  EXPECT_NEAR(std::remainder(w.back()[2] - M_PI / 2, 2 * M_PI), 0.0, 1e-9);
  for (size_t k = 1; k < w.size(); ++k) {
    const double dx = w[k][0] - w[k - 1][0], dy = w[k][1] - w[k - 1][1];
    EXPECT_TRUE(SegmentIsFree(world, w[k - 1], w[k], opt.path)) << "segment " << k;
    if (std::hypot(dx, dy) < 1e-12) continue;  // a turn on the spot
    EXPECT_NEAR(w[k][2], w[k - 1][2], 1e-12) << "segment " << k << " turns while it drives";
    EXPECT_NEAR(std::sin(w[k][2]) * dx - std::cos(w[k][2]) * dy, 0.0, 1e-9)
        << "segment " << k << " drives off its heading";
  }
  // The same draws on every call.
  const std::vector<Eigen::VectorXd> again = DiffDriveWaypoints(world, l, a, b, opt);
  ASSERT_EQ(again.size(), w.size());
  for (size_t k = 0; k < w.size(); ++k) EXPECT_EQ(again[k], w[k]);
}

// A base that can turn nowhere, sent sideways: no diff-drive way exists, so the leg drives the
// planned path and says it is not drivable.
TEST(TourMotionTest, ABaseLegNoDiffDriveBaseCanDriveIsReported) {
  struct NoTurning : testing::MarginWorld {
    bool IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q, double,
                          CollisionPair* pair) const override {
      const bool free = std::abs(std::sin(q[2])) < 0.05;
      if (!free && pair) *pair = {"base", "everywhere"};
      return free;
    }
  } world;
  MotionOptions opt;
  opt.path.seed = 5;
  const Eigen::VectorXd a = Q(0, 0, 0, 1, 1), b = Q(0, 1, 0, 1, 1);
  EXPECT_TRUE(DiffDriveWaypoints(world, Limits(), a, b, opt).empty());
  const TourMotion tour = PlanTourMotion(world, Limits(), a, {{a, -1, ""}, {b, 0, "t0"}}, opt);
  ASSERT_EQ(tour.failures.size(), 1u);
  EXPECT_EQ(tour.failures[0].status, PathStatus::kNotDrivable);
  EXPECT_EQ(tour.failures[0].kind, LegKind::kBase);
  const Leg& base = tour.legs[static_cast<size_t>(tour.failures[0].leg)];
  EXPECT_EQ(base.kind, LegKind::kBase);
  EXPECT_NEAR(base.waypoints.back()[1], 1.0, 1e-9);
  EXPECT_STREQ(ToString(PathStatus::kNotDrivable), "not_drivable");
}

TEST(TourMotionTest, RotateDriveRotateUnwrapsYaw) {
  auto w = RotateDriveRotate(Q(0, 0, 3.0, 0, 0), Q(0, 0, -3.0, 0, 0), DiffDriveLimits{});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w.back()[2], 3.0 + (2 * M_PI - 6.0), 1e-12);  // the short way round
  EXPECT_GT(BaseMoveTime(Q(0, 0, 0, 0, 0), Q(2, 0, 0, 0, 0), DiffDriveLimits{}), 2.0);
}

TEST(TourMotionTest, RotateDriveRotateDrivesBackwardsWhenFaster) {
  // The goal is 2 m behind: backing up needs no turn; facing it needs two half turns.
  const DiffDriveLimits limits;  // 1 m/s, 0.5 m/s², 1.05 rad/s, 1.05 rad/s²
  auto w = RotateDriveRotate(Q(0, 0, 0, 0, 0), Q(-2, 0, 0, 0, 0), limits);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w.back()[0], -2.0, 1e-12);
  EXPECT_NEAR(w.back()[2], 0.0, 1e-12);
  EXPECT_NEAR(BaseMoveTime(Q(0, 0, 0, 0, 0), Q(-2, 0, 0, 0, 0), limits), 2.0 / 1.0 + 1.0 / 0.5,
              1e-9);
  DiffDriveLimits forward_only = limits;
  forward_only.reverse = false;
  w = RotateDriveRotate(Q(0, 0, 0, 0, 0), Q(-2, 0, 0, 0, 0), forward_only);
  ASSERT_EQ(w.size(), 4u);
  EXPECT_NEAR(std::abs(w[1][2]), M_PI, 1e-12);
  const double half_turn = M_PI / 1.05 + 1.05 / 1.05;  // trapezoid: θ/ω + ω/α
  EXPECT_NEAR(BaseMoveTime(Q(0, 0, 0, 0, 0), Q(-2, 0, 0, 0, 0), forward_only),
              2.0 / 1.0 + 1.0 / 0.5 + 2 * half_turn, 1e-9);
}

}  // namespace
}  // namespace manitour::motion
