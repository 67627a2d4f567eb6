// The part-aware arc cost on a world of exact geometry: configuration [x, y, yaw, j], the base
// centre must stay out of the square |x − 2.5| < 0.5, |y| < 0.5 (grown by the margin).
#include "planner/plan/part_aware_cost.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "planner/motion/swept_check.h"
#include "planner/motion/time_parametrization.h"
#include "planner/motion/tour_motion.h"
#include "planner/plan/arc_costs.h"
#include "tests/support/planar_world.h"

namespace manitour::plan {
namespace {

class Square : public testing::MarginWorld {
 public:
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
  // Of the three pairs of stops only (0, 0)–(5, 0) crosses the square (all costed up front).
  EXPECT_EQ(dut.stats().detoured_base_pairs, 1);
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

// Configurations [x, y, yaw, j1, j2], the point (j1, j2) kept out of the square |j| < 0.5
// (testing::PlanarWorld), the fold pose above it at (0, 1.5).
struct ViaWorld {
  ViaWorld() {
    CspaceMetricOptions mo = Options();
    mo.joint_velocity_limits = Eigen::Vector2d::Constant(1.0);
    mo.joint_acceleration_limits = Eigen::Vector2d::Constant(2.0);
    mo.fold = Eigen::Vector2d(0, 1.5);
    metric = std::make_unique<CspaceMetric>(mo);
    fold.resize(5);
    fold << 0, 0, 0, 0, 1.5;
    limits.num_base_dofs = 3;
    limits.lower = Eigen::VectorXd::Constant(5, -5.0);
    limits.upper = Eigen::VectorXd::Constant(5, 5.0);
    limits.v_max = Eigen::VectorXd::Constant(5, 1.0);
    limits.a_max = Eigen::VectorXd::Constant(5, 2.0);
    motion.path.margin_m = 0.01;
    motion.path.seed = 3;
    Eigen::VectorXd u(5), w(5);
    u << 0, 0, 0, -1, 0;
    w << 0, 0, 0, 1, 0;
    across = {u, w};
  }
  double Duration(const std::vector<Eigen::VectorXd>& w) const {
    Eigen::VectorXd v = limits.v_max, a = limits.a_max;
    v.head(3).setOnes();
    a.head(3).setOnes();
    return motion::PathDuration(w, v, a);
  }
  testing::PlanarWorld world;
  std::unique_ptr<CspaceMetric> metric;
  Eigen::VectorXd fold;
  motion::RobotLimits limits;
  motion::MotionOptions motion;
  /// Two configurations on one base, either side of the square: the straight move is blocked.
  std::vector<Eigen::VectorXd> across;
};

// A blocked arm move goes round through a via configuration (ViaWorld).
TEST(PartAwareCostTest, BlockedArmMoveGoesRoundThroughAViaAndTheTourMotionDrivesIt) {
  const ViaWorld f;
  const std::vector<Eigen::VectorXd>& q = f.across;
  const Eigen::VectorXd &u = q[0], &w = q[1];
  const IndexedCspaceMetric indexed(*f.metric, &q);
  const testing::PlanarWorld& world = f.world;
  const Eigen::VectorXd& fold = f.fold;
  const motion::RobotLimits& limits = f.limits;
  const motion::MotionOptions& motion = f.motion;
  const PartAwareCost dut(indexed, Configs(q), world, fold, motion, limits);
  EXPECT_EQ(dut.StraightArmMove(0, 1), 1);
  EXPECT_EQ(dut.stats().via_arm_moves, 1);
  // The midpoint (0, 0) drawn toward the fold pose: 1/4 and 1/2 of the way leave the path through
  // the square, 3/4 clears it.
  const std::vector<Eigen::VectorXd> via = dut.ArmVia(0, 1);
  ASSERT_EQ(via.size(), 1u);
  EXPECT_NEAR(via[0][3], 0.0, 1e-12);
  EXPECT_NEAR(via[0][4], 1.125, 1e-12);
  EXPECT_EQ(dut.ArmVia(1, 0), via);  // one via: the same either way round
  EXPECT_TRUE(dut.ArmVia(0, 0).empty());
  const double via_s = f.Duration({u, via[0], w});
  EXPECT_NEAR(dut(0, 1), via_s, 1e-9);
  EXPECT_GT(dut(0, 1), indexed(0, 1) + 0.1);
  // The tour motion drives it where it beats the planned detour, and never takes longer.
  motion::MotionOptions with = motion;
  with.fold_paths = &dut;
  const motion::TourMotion tm =
      motion::PlanTourMotion(world, limits, fold, {{u, 0, ""}, {w, 1, "b"}}, with);
  ASSERT_TRUE(tm.failures.empty());
  ASSERT_EQ(tm.legs.size(), 1u);
  EXPECT_LE(tm.predicted_s, via_s + 1e-6);
  const motion::TourMotion planned =
      motion::PlanTourMotion(world, limits, fold, {{u, 0, ""}, {w, 1, "b"}}, motion);
  EXPECT_LE(tm.predicted_s, planned.predicted_s + 1e-6);
}

// Costed lazily (the default): a stop's moves cost the metric until a tour uses it, then what they
// cost when every stop is costed up front.
TEST(PartAwareCostTest, AStopIsCostedWhenATourUsesItAsItWouldBeUpFront) {
  const ViaWorld f;
  std::vector<Eigen::VectorXd> q = f.across;  // one stop: a move across the square
  Eigen::VectorXd far(5);
  far << 0, 4, 0, 0.1, 1.5;  // another stop
  q.push_back(far);
  const IndexedCspaceMetric indexed(*f.metric, &q);
  ASSERT_EQ(indexed.num_stops(), 2);
  PartAwareCost dut(indexed, Configs(q), f.world, f.fold, f.motion, f.limits);
  PartAwareCostOptions eager;
  eager.lazy_stops = false;
  const PartAwareCost reference(indexed, Configs(q), f.world, f.fold, f.motion, f.limits, eager);
  ASSERT_EQ(reference.StraightArmMove(0, 1), 1);
  const int stop = indexed.stop(0);
  EXPECT_EQ(dut.StraightArmMove(0, 1), -1);
  EXPECT_EQ(dut(0, 1), indexed(0, 1));
  EXPECT_FALSE(dut.StopExpanded(stop));
  EXPECT_TRUE(dut.TakeRecosted().empty());
  EXPECT_EQ(dut.ExpandStopsOf({1, 0}), (std::vector<int>{stop}));
  EXPECT_TRUE(dut.StopExpanded(stop));
  EXPECT_FALSE(dut.StopExpanded(indexed.stop(2)));
  EXPECT_EQ(dut.TakeRecosted(), (std::vector<int>{0, 1}));  // the stop's vertices
  EXPECT_TRUE(dut.ExpandStopsOf({0, 1}).empty());           // once
  EXPECT_EQ(dut.stats().expanded_stops, 1);
  EXPECT_EQ(dut.StraightArmMove(0, 1), 1);
  EXPECT_EQ(dut(0, 1), reference(0, 1));
  EXPECT_GT(dut(0, 1), indexed(0, 1) + 0.1);
  EXPECT_EQ(dut.ArmVia(0, 1), reference.ArmVia(0, 1));
  EXPECT_EQ(dut.fold_s(0), reference.fold_s(0));
  EXPECT_EQ(reference.stats().expanded_stops, 2);
}

TEST(PartAwareCostTest, WithoutAViaABlockedArmMoveGoesRoundThroughTheFoldPoseAndSaysSo) {
  const ViaWorld f;
  const std::vector<Eigen::VectorXd>& q = f.across;
  const Eigen::VectorXd &u = q[0], &w = q[1];
  const IndexedCspaceMetric indexed(*f.metric, &q);
  PartAwareCostOptions o;
  o.arm_via_steps = 0;   // no via: only the roadmap, whose one way round is the fold pose
  o.lazy_stops = false;  // every stop costed up front
  const PartAwareCost dut(indexed, Configs(q), f.world, f.fold, f.motion, f.limits, o);
  EXPECT_EQ(dut.StraightArmMove(0, 1), 1);
  EXPECT_EQ(dut.stats().via_arm_moves, 0);
  const std::vector<Eigen::VectorXd> route = dut.ArmVia(0, 1);
  ASSERT_EQ(route.size(), 1u);
  EXPECT_NEAR(route[0][3], 0.0, 1e-12);
  EXPECT_NEAR(route[0][4], 1.5, 1e-12);
  EXPECT_NEAR(dut(0, 1), f.Duration({u, route[0], w}), 1e-9);
  EXPECT_NEAR(dut(0, 1), dut.fold_s(0) + dut.fold_s(1), 1e-9);
}

TEST(PartAwareCostTest, ABlockedFoldIsDrivenAsCostedBothWays) {
  const ViaWorld f;
  // Two stops, each configuration's straight fold move through the square.
  Eigen::VectorXd a(5), b(5);
  a << 0, 0, 0, 0.1, -1;
  b << 0, 4, 0, -0.1, -1;
  const std::vector<Eigen::VectorXd> q = {a, b};
  const IndexedCspaceMetric indexed(*f.metric, &q);
  PartAwareCostOptions o;
  o.lazy_stops = false;  // every stop costed up front
  const PartAwareCost dut(indexed, Configs(q), f.world, f.fold, f.motion, f.limits, o);
  EXPECT_EQ(dut.stats().blocked_folds, 2);
  ASSERT_NE(dut.FoldPath(0), nullptr);
  ASSERT_NE(dut.FoldPath(1), nullptr);
  EXPECT_GT(dut.fold_s(0), indexed.fold_s(0) + 0.1);
  EXPECT_NEAR(dut.fold_s(0), f.Duration(*dut.FoldPath(0)), 1e-9);
  EXPECT_NEAR(dut(0, 1), dut.fold_s(0) + dut.BaseTime(0, 1) + dut.fold_s(1), 1e-9);
  // The tour motion folds along vertex 0's path and unfolds along vertex 1's, reversed: each leg
  // takes what the cost says.
  motion::MotionOptions with = f.motion;
  with.fold_paths = &dut;
  const motion::TourMotion tm =
      motion::PlanTourMotion(f.world, f.limits, f.fold, {{a, 0, ""}, {b, 1, "b"}}, with);
  ASSERT_TRUE(tm.failures.empty());
  ASSERT_EQ(tm.legs.size(), 3u);
  EXPECT_EQ(tm.legs[0].kind, LegKind::kFold);
  EXPECT_EQ(tm.legs[2].kind, LegKind::kUnfold);
  EXPECT_NEAR(tm.legs[0].predicted_s, dut.fold_s(0), 1e-6);
  EXPECT_NEAR(tm.legs[2].predicted_s, dut.fold_s(1), 1e-6);
  std::vector<Eigen::VectorXd> unfold = *dut.FoldPath(1);
  std::reverse(unfold.begin(), unfold.end());
  ASSERT_EQ(tm.legs[2].waypoints.size(), unfold.size());
  for (size_t k = 0; k < unfold.size(); ++k)
    EXPECT_LT((tm.legs[2].waypoints[k].tail(2) - unfold[k].tail(2)).norm(), 1e-9);
}

TEST(PartAwareCostTest, OptimisticCostsKeepTheEstimateOfAnArcPlannedAtIt) {
  const ViaWorld f;
  const std::vector<Eigen::VectorXd>& q = f.across;
  ArcCosts costs(*f.metric, &q);
  PartAwareCost aware(costs.indexed(), Configs(q), f.world, f.fold, f.motion, f.limits);
  costs.SetPartAware(&aware);
  costs.ExpandStopsOf({0, 1});
  const double straight = costs.indexed()(0, 1), estimate = costs.Metric(0, 1);
  ASSERT_GT(estimate, straight + 0.1);  // the way round
  costs.SetOptimistic(true);
  EXPECT_DOUBLE_EQ(costs(0, 1), straight);  // not planned: its lower bound
  costs.SetEvaluated(1, 0);
  EXPECT_DOUBLE_EQ(costs(0, 1), estimate);  // planned at its estimate: what it takes
  costs.SetOptimistic(false);
  EXPECT_DOUBLE_EQ(costs(0, 1), estimate);
}

// Motion feedback's lazy checks (CheckArmMove, CheckArmMovesOf): the moves beyond a vertex's
// checked neighbours are checked on request, and a blocked one then goes round like the others.
TEST(PartAwareCostTest, MovesBeyondTheCheckedNeighboursAreCheckedOnRequestAndGoRound) {
  const ViaWorld f;
  const auto at = [](double j1, double j2) {
    Eigen::VectorXd x(5);
    x << 0, 0, 0, j1, j2;
    return x;
  };
  // a and w either side of the square (each other's nearest: checked, blocked, a via over it); c
  // and d above them (each other's nearest: checked, free). a–c and w–d are free, a–d and w–c
  // cross the square's corner.
  const int a = 0, w = 1, c = 2, d = 3;
  const std::vector<Eigen::VectorXd> q = {at(-0.6, 0), at(0.6, 0), at(-0.6, 1.6), at(0.6, 1.6)};
  const IndexedCspaceMetric indexed(*f.metric, &q);
  PartAwareCostOptions o;
  o.arm_neighbours = 1;
  o.lazy_stops = false;
  PartAwareCost dut(indexed, Configs(q), f.world, f.fold, f.motion, f.limits, o);
  ASSERT_EQ(dut.StraightArmMove(a, w), 1);
  ASSERT_EQ(dut.StraightArmMove(c, d), 0);
  EXPECT_EQ(dut.StraightArmMove(a, c), -1);
  EXPECT_EQ(dut.StraightArmMove(a, d), -1);
  EXPECT_EQ(dut(a, d), indexed(a, d));  // not checked: the straight move's time
  EXPECT_TRUE(dut.TakeRecosted().empty());
  const auto costs_now = [&] {
    std::vector<double> m;
    for (int u = 0; u < 4; ++u)
      for (int v = 0; v < 4; ++v) m.push_back(dut(u, v));
    return m;
  };
  const std::vector<double> before = costs_now();
  EXPECT_EQ(dut.CheckArmMovesOf(a), 1);  // a–d found blocked, and its way round takes longer
  // Every arc whose cost changed has an end among the recosted vertices (here: the whole stop,
  // whose roadmap changed).
  const std::vector<int> recosted = dut.TakeRecosted();
  EXPECT_EQ(recosted, (std::vector<int>{a, w, c, d}));
  const std::vector<double> after = costs_now();
  for (int u = 0; u < 4; ++u) {
    for (int v = 0; v < 4; ++v) {
      if (after[u * 4 + v] == before[u * 4 + v]) continue;
      EXPECT_TRUE(std::count(recosted.begin(), recosted.end(), u) ||
                  std::count(recosted.begin(), recosted.end(), v))
          << u << "-" << v;
    }
  }
  EXPECT_NE(after[a * 4 + d], before[a * 4 + d]);
  EXPECT_TRUE(dut.TakeRecosted().empty());  // taken
  EXPECT_EQ(dut.StraightArmMove(a, c), 0);
  EXPECT_EQ(dut.StraightArmMove(a, d), 1);
  EXPECT_EQ(dut(a, c), indexed(a, c));
  EXPECT_GT(dut(a, d), indexed(a, d) + 0.1);
  const std::vector<Eigen::VectorXd> via = dut.ArmVia(a, d);
  ASSERT_FALSE(via.empty());
  std::vector<Eigen::VectorXd> path = {q[a]};
  path.insert(path.end(), via.begin(), via.end());
  path.push_back(q[d]);
  EXPECT_TRUE(
      motion::SweptPathIsFree(f.world, path, EstimateResolution(f.motion), f.motion.path.margin_m));
  EXPECT_NEAR(dut(a, d), f.Duration(path), 1e-6);  // the cost is the way the tour motion drives
  EXPECT_EQ(dut.CheckArmMovesOf(a), 0);            // once per vertex
  EXPECT_EQ(dut.CheckArmMove(w, c), 1);            // one move, checked and recorded
  EXPECT_EQ(dut.TakeRecosted(), (std::vector<int>{w, c}));
  EXPECT_EQ(dut.StraightArmMove(c, w), 1);
  EXPECT_EQ(dut.CheckArmMove(w, d), 0);
  EXPECT_TRUE(dut.TakeRecosted().empty());  // free: its cost stays the metric's
  const PartAwareCostStats st = dut.stats();
  EXPECT_EQ(st.expanded_vertices, 1);
  EXPECT_EQ(st.expanded_arm_moves, 4);
  EXPECT_EQ(st.expanded_blocked, 2);
}

}  // namespace
}  // namespace manitour::plan
