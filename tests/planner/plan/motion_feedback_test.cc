#include "planner/plan/motion_feedback.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "planner/plan/gtsp_model.h"
#include "planner/plan/part_aware_cost.h"
#include "tests/support/planar_world.h"

namespace manitour::plan {
namespace {

// The point (j1, j2) must stay out of the square |j1|, |j2| < 0.5: an arm move whose straight line
// crosses it takes a detour the metric does not see.
using SquareWorld = testing::PlanarWorld;

Eigen::VectorXd Q(double j1, double j2) {
  Eigen::VectorXd q(5);
  q << 0, 0, 0, j1, j2;
  return q;
}

struct Problem {
  Problem() {
    limits.num_base_dofs = 3;
    limits.lower = Eigen::VectorXd::Constant(5, -5.0);
    limits.upper = Eigen::VectorXd::Constant(5, 5.0);
    limits.v_max = Eigen::VectorXd::Constant(5, 1.0);
    limits.a_max = Eigen::VectorXd::Constant(5, 2.0);
    fold = Q(-1, -1);
    motion.path.seed = 7;
    CspaceMetricOptions mo;
    mo.joint_velocity_limits = Eigen::Vector2d(1, 1);
    mo.joint_acceleration_limits = Eigen::Vector2d(2, 2);
    mo.profile = TimeProfile::kTrapezoid;
    mo.fold = Eigen::Vector2d(-1, -1);
    metric = std::make_unique<CspaceMetric>(mo);
    // Start at (−1, 1); task 0 at (1, 1); task 1 at (1, −1) or (−1, −1); task 2 at (0, 1.2) or (0,
    // −1.2).
    configurations = {{Q(-1, 1), -1, -1}, {Q(1, 1), 0, 0},   {Q(1, -1), 1, 0},
                      {Q(-1, -1), 1, 0},  {Q(0, 1.2), 2, 0}, {Q(0, -1.2), 2, 0}};
    for (const auto& c : configurations) q.push_back(c.q);
    tasks.resize(3);
    for (int i = 0; i < 3; ++i) tasks[i].name = "t" + std::to_string(i);
  }
  SquareWorld world;
  motion::RobotLimits limits;
  Eigen::VectorXd fold;
  motion::MotionOptions motion;
  std::unique_ptr<CspaceMetric> metric;
  std::vector<Configuration> configurations;
  std::vector<Eigen::VectorXd> q;
  std::vector<tasks::Task> tasks;
};

// The motion stops of a tour of `solver`'s instance over p's configurations.
std::vector<motion::TourStop> StopsOf(const TourSolver& solver, const Problem& p,
                                      const gtsp::Tour& t) {
  std::vector<motion::TourStop> stops;
  for (const auto& s : TourSteps(solver.instance(), t, p.configurations, 1e-6, 1e-6, 3)) {
    stops.push_back({p.configurations[static_cast<size_t>(s.vertex)].q, s.vertex, ""});
  }
  return stops;
}

// A tour solver over `costs` and motion feedback in `world` with `max_rounds` rounds, every solve
// (first and re-solves) of 200 LNS iterations.
struct SolverAndFeedback {
  SolverAndFeedback(const Problem& p, ArcCosts* costs, const CollisionChecker& world,
                    int max_rounds)
      : solver(
            p.configurations, [costs](int u, int v) { return (*costs)(u, v); }, p.tasks,
            tasks::Task{}, SolverOptions()),
        stops_of([this, &p](const gtsp::Tour& t) { return StopsOf(solver, p, t); }),
        feedback(world, p.limits, p.fold, p.motion, stops_of, FeedbackOptions(max_rounds)) {}
  static TourSolverOptions SolverOptions() {
    TourSolverOptions so;
    so.gtsp.max_iterations = 200;
    return so;
  }
  static MotionFeedbackOptions FeedbackOptions(int max_rounds) {
    MotionFeedbackOptions fo;
    fo.max_rounds = max_rounds;
    fo.resolve.max_iterations = 200;
    return fo;
  }
  TourSolver solver;
  std::function<std::vector<motion::TourStop>(const gtsp::Tour&)> stops_of;
  MotionFeedback feedback;
};

// Motion feedback's lazy checks change the arcs at a few vertices: recosting those gives the
// instance a rebuild gives, entry for entry, on any number of threads; the other arcs are left.
TEST(MotionFeedbackTest, RecostingTheChangedVerticesGivesTheRebuiltInstance) {
  Problem p;
  ArcCosts costs(*p.metric, &p.q);
  std::vector<double> extra(p.q.size(), 0.0);
  const auto cost = [&](int u, int v) { return costs(u, v) + extra[u] + extra[v]; };
  const int n = static_cast<int>(p.q.size());
  for (const int threads : {1, 2}) {
    TourSolverOptions so;
    so.threads = threads;
    std::fill(extra.begin(), extra.end(), 0.0);
    TourSolver dut(p.configurations, cost, p.tasks, tasks::Task{}, so);
    extra[2] = 0.7;
    extra[5] = 1.3;
    dut.Recost({5, 2, 5});
    TourSolver rebuilt(p.configurations, cost, p.tasks, tasks::Task{}, so);
    for (int u = 0; u < n; ++u) {
      for (int v = 0; v < n; ++v)
        EXPECT_EQ(dut.instance().Cost(u, v), rebuilt.instance().Cost(u, v)) << u << "->" << v;
    }
    EXPECT_TRUE(dut.instance().symmetric());
    extra[3] = 0.5;  // not recosted: its arcs keep their old costs
    dut.Recost({2});
    EXPECT_EQ(dut.instance().Cost(3, 4), rebuilt.instance().Cost(3, 4));
    dut.Rebuild();
    EXPECT_EQ(dut.instance().Cost(3, 4), rebuilt.instance().Cost(3, 4) + 0.5);
  }
}

TEST(MotionFeedbackTest, KeepsATourWhoseArcsArePlannedAndProvesItOptimalForTheUpdatedCosts) {
  Problem p;
  ArcCosts costs(*p.metric, &p.q);
  SolverAndFeedback f(p, &costs, p.world, 6);
  ASSERT_TRUE(f.solver.exact_allowed());
  const auto exact = f.solver.SolveExact();
  ASSERT_TRUE(exact.has_value());
  int rounds_seen = 0;
  const MotionFeedbackResult r = f.feedback.Run(exact->tour, true, &costs, &f.solver,
                                                StopCondition{}, [&](int) { ++rounds_seen; });
  EXPECT_FALSE(r.stopped);
  EXPECT_GE(rounds_seen, 1);
  // Some straight line of the first tour or of a later one crosses the square: at least one arc
  // now costs its (longer) planned duration.
  ASSERT_GE(costs.planned_arcs(), 1);
  // The kept tour costs no more, with the planned durations, than the exact optimum of the final
  // costs (it is that optimum when proven).
  f.solver.Rebuild();
  const auto final_exact = f.solver.SolveExact();
  ASSERT_TRUE(final_exact.has_value());
  const double kept = CycleCost(r.tour, [&costs](int u, int v) { return costs(u, v); });
  if (r.proven) {
    EXPECT_NEAR(kept, final_exact->cost, 1e-9);
  }
  EXPECT_GE(kept, final_exact->cost - 1e-9);
  // Every arc of the kept tour was planned: planning it again changes no cost.
  for (size_t i = 0; i < r.tour.size(); ++i) {
    const int u = r.tour[i], v = r.tour[(i + 1) % r.tour.size()];
    const motion::TourMotion arc = motion::PlanTourMotion(
        p.world, p.limits, p.fold,
        {{p.q[static_cast<size_t>(u)], u, ""}, {p.q[static_cast<size_t>(v)], v, ""}}, p.motion);
    EXPECT_LE(arc.predicted_s, std::max(costs(u, v), 1.01 * costs.Metric(u, v) + 0.01) + 1e-9)
        << "arc " << u << "-" << v;
  }
}

TEST(MotionFeedbackTest, TheTourMotionReusesThePlannedArcsAndEqualsPlanningItAgain) {
  Problem p;
  p.motion.path.max_time_s = 60;  // iteration budgets only: the same problem gives the same path
  ArcCosts costs(*p.metric, &p.q);
  SolverAndFeedback f(p, &costs, p.world, 3);
  const MotionFeedbackResult r =
      f.feedback.Run(f.solver.SolveExact()->tour, true, &costs, &f.solver, StopCondition{}, {});
  const std::vector<motion::TourStop> stops = f.stops_of(r.tour);
  const motion::TourMotion reused = f.feedback.TourMotionOf(stops);
  const motion::TourMotion planned =
      motion::PlanTourMotion(p.world, p.limits, p.fold, stops, p.motion);
  ASSERT_EQ(reused.legs.size(), planned.legs.size());
  ASSERT_GE(reused.legs.size(), 3u);
  EXPECT_DOUBLE_EQ(reused.predicted_s, planned.predicted_s);
  for (size_t i = 0; i < planned.legs.size(); ++i) {
    const Leg &a = reused.legs[i], &b = planned.legs[i];
    EXPECT_EQ(a.kind, b.kind) << "leg " << i;
    ASSERT_EQ(a.waypoints.size(), b.waypoints.size()) << "leg " << i;
    for (size_t w = 0; w < a.waypoints.size(); ++w)
      EXPECT_EQ(a.waypoints[w], b.waypoints[w]) << "leg " << i << " waypoint " << w;
    ASSERT_EQ(a.points.size(), b.points.size()) << "leg " << i;
    EXPECT_EQ(a.points.back().q, b.points.back().q) << "leg " << i;
  }
  EXPECT_EQ(reused.failures.size(), planned.failures.size());
}

TEST(MotionFeedbackTest, AFiredStopConditionEndsBeforeAnyArcIsPlanned) {
  Problem p;
  ArcCosts costs(*p.metric, &p.q);
  TourSolver solver(
      p.configurations, [&costs](int u, int v) { return costs(u, v); }, p.tasks, tasks::Task{},
      TourSolverOptions{});
  const gtsp::Tour tour = solver.SolveExact()->tour;
  MotionFeedback dut(p.world, p.limits, p.fold, p.motion,
                     [](const gtsp::Tour&) { return std::vector<motion::TourStop>{}; }, {});
  const MotionFeedbackResult r = dut.Run(tour, false, &costs, &solver, StopCondition::After(0), {});
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.tour, tour);
  EXPECT_EQ(costs.planned_arcs(), 0);
}

// Lazy checks: a tour arm move the part-aware cost did not check (beyond each end's one checked
// neighbour) is found blocked before the tour's arcs are planned; its ends' moves are checked and
// the GTSP re-solved until the tour holds no unchecked blocked move.
TEST(MotionFeedbackTest, ATourMoveNobodyCheckedIsCheckedAndRepricedBeforeItIsPlanned) {
  Problem p;
  ArcCosts costs(*p.metric, &p.q);
  PartAwareCostOptions po;
  po.arm_neighbours = 1;
  po.lazy_stops = false;
  PartAwareCost aware(costs.indexed(), p.configurations, p.world, p.fold, p.motion, p.limits, po);
  costs.SetPartAware(&aware);
  // (1, 1) → (−1, −1) crosses the square and neither end checked it: each end's nearest vertex of
  // another task is at (0, ±1.2).
  ASSERT_EQ(aware.StraightArmMove(1, 3), -1);
  ASSERT_EQ(aware.stats().blocked_arm_moves, 0);  // every move checked up front is free
  SolverAndFeedback f(p, &costs, p.world, 0);     // the lazy checks, then one round of planning
  const double before = costs(1, 3);
  const MotionFeedbackResult r =
      f.feedback.Run({0, 1, 3, 4}, false, &costs, &f.solver, StopCondition{}, {});
  EXPECT_GE(r.lazy_resolves, 1);
  EXPECT_EQ(aware.StraightArmMove(1, 3), 1);
  EXPECT_GT(costs(1, 3), before + 0.1);  // its way round
  EXPECT_GE(aware.stats().expanded_vertices, 2);
  // The tour kept holds no arm move left unchecked that is blocked.
  for (size_t i = 0; i < r.tour.size(); ++i) {
    const int u = r.tour[i], v = r.tour[(i + 1) % r.tour.size()];
    EXPECT_NE(aware.StraightArmMove(u, v), -1) << "arc " << u << "-" << v;
  }
}

// The fold pose (−1, −1) walled in: the point (j1, j2) must stay out of the ring 0.3 < |j − fold|
// < 0.6, so no fold move reaches it; the base moves freely.
class WalledFoldWorld : public testing::MarginWorld {
 public:
  bool IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin,
                        CollisionPair* pair) const override {
    const double r = std::hypot(q[3] + 1, q[4] + 1);
    const bool free = r <= 0.3 - margin || r >= 0.6 + margin;
    if (!free && pair) *pair = {"point", "ring"};
    return free;
  }
};

// A fold with no path prices out every base change at its vertex (an hour more), not only the arc
// planned, while the arm moves on one base keep their cost.
TEST(MotionFeedbackTest, AFoldWithNoPathPricesOutEveryBaseChangeAtItsVertex) {
  Problem p;
  WalledFoldWorld world;
  p.motion.path.max_iterations = 300;  // the fold's search gives up quickly
  // Start and task 0 on the base at the origin, task 1 (two configurations) on a base 1 m away.
  Eigen::VectorXd b1 = Q(1, 1), b2 = Q(1, 0.9);
  b1[0] = b2[0] = 1.0;
  p.configurations = {{Q(-1, 1), -1, -1}, {Q(1, 1), 0, 0}, {b1, 1, 1}, {b2, 1, 1}};
  p.q.clear();
  for (const auto& c : p.configurations) p.q.push_back(c.q);
  p.tasks.resize(2);
  ArcCosts costs(*p.metric, &p.q);
  SolverAndFeedback f(p, &costs, world, 0);  // plan the tour's arcs once
  const double arm = costs(0, 1), change_13 = costs(1, 3);
  ASSERT_LT(change_13, 100.0);
  f.feedback.Run({0, 1, 2}, false, &costs, &f.solver, StopCondition{}, {});
  // 1 → 2 was planned: its fold (at 1) and unfold (into 2) found no path. Every base change at 1
  // or 2 now costs an hour more, planned or not (1 → 3 was not); the arm move 0 → 1 is unchanged.
  EXPECT_GE(costs(1, 2), 3600.0);
  EXPECT_GE(costs(1, 3), change_13 + 3600.0 - 1e-6);
  EXPECT_GE(costs(0, 2), 3600.0);
  EXPECT_DOUBLE_EQ(costs(0, 1), arm);
}

TEST(MotionFeedbackTest, CycleCostClosesTheTour) {
  const auto cost = [](int u, int v) { return 10.0 * u + v; };
  EXPECT_EQ(CycleCost({}, cost), 0.0);
  EXPECT_EQ(CycleCost({3}, cost), 0.0);
  EXPECT_EQ(CycleCost({0, 1, 2}, cost), 1.0 + 12.0 + 20.0);
}

}  // namespace
}  // namespace manitour::plan
