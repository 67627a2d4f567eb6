// Termination of the GTSP solvers by a StopCondition, and the reasons they report.
#include <gtest/gtest.h>

#include <atomic>

#include "planner/common/error.h"
#include "planner/common/stop_condition.h"
#include "planner/gtsp/exact.h"
#include "planner/gtsp/gtsplib.h"
#include "planner/gtsp/solver.h"
#include "tests/planner/gtsp/test_instances.h"

namespace manitour::gtsp {
namespace {

// Options whose own limits are far away: only the condition can end the solve soon.
SolverOptions Unbounded(int threads = 1) {
  SolverOptions o;
  o.time_limit_s = 600.0;
  o.max_iterations = 0;
  o.num_threads = threads;
  return o;
}

// Fires on its `n`-th evaluation and every one after; counts the evaluations.
StopCondition AfterCalls(int n, std::atomic<int>* calls) {
  return StopCondition::OnCallback([n, calls] { return ++*calls >= n; });
}

TEST(GtspStopTest, ConditionFiringAfterNCallbacksReturnsTheBestTourAsInterrupted) {
  const Instance inst = ReadGtspLib(testing::GtspLibPath("40d198"));
  for (int n : {1, 50, 2000}) {
    std::atomic<int> calls{0};
    const SolveResult dut = Solve(inst, Unbounded(), nullptr, AfterCalls(n, &calls));
    ASSERT_EQ(TourProblem(inst, dut.tour), "") << n;
    EXPECT_DOUBLE_EQ(dut.cost, TourCost(inst, dut.tour));
    EXPECT_EQ(dut.stop, StopReason::kInterrupted) << n;
    EXPECT_FALSE(dut.hit_time_limit);
    // Promptly: at most a handful of evaluations after the one that fired.
    EXPECT_GE(calls.load(), n);
    EXPECT_LE(calls.load(), n + 4) << n;
    EXPECT_LT(dut.time_s, 600.0);
  }
}

TEST(GtspStopTest, LaterInterruptionGivesAtLeastAsGoodATour) {
  // The same seed runs the same search until the condition fires: stopping later can only find
  // a better (or the same) best tour.
  const Instance inst = ReadGtspLib(testing::GtspLibPath("40d198"));
  std::atomic<int> early_calls{0}, late_calls{0};
  const SolveResult early = Solve(inst, Unbounded(), nullptr, AfterCalls(100, &early_calls));
  const SolveResult late = Solve(inst, Unbounded(), nullptr, AfterCalls(20000, &late_calls));
  EXPECT_LE(late.cost, early.cost);
  EXPECT_GT(late.iterations, early.iterations);
}

TEST(GtspStopTest, ConditionOnTheCallerStopsEveryThread) {
  const Instance inst = testing::RandomInstance(300, 60, true, 3);
  std::atomic<int> calls{0};
  const SolveResult dut = Solve(inst, Unbounded(2), nullptr, AfterCalls(500, &calls));
  ASSERT_EQ(TourProblem(inst, dut.tour), "");
  EXPECT_EQ(dut.stop, StopReason::kInterrupted);
}

TEST(GtspStopTest, FlagSetBeforehandStopsAtOnceWithAValidTour) {
  const Instance inst = testing::RandomInstance(200, 50, false, 5);
  std::atomic<bool> flag{true};
  const SolveResult dut = Solve(inst, Unbounded(), nullptr, StopCondition::OnFlag(&flag));
  ASSERT_EQ(TourProblem(inst, dut.tour), "");
  EXPECT_EQ(dut.stop, StopReason::kInterrupted);
  EXPECT_EQ(dut.iterations, 0);
}

TEST(GtspStopTest, IterationLimitIsNotReportedAsInterruptedOrCapped) {
  const Instance inst = testing::RandomInstance(60, 15, true, 9);
  SolverOptions o = Unbounded();
  o.max_iterations = 50;
  std::atomic<bool> flag{false};
  const SolveResult dut = Solve(inst, o, nullptr, StopCondition::OnFlag(&flag));
  EXPECT_EQ(dut.stop, StopReason::kIterationLimit);
  EXPECT_FALSE(dut.hit_time_limit);
}

TEST(GtspStopTest, TimeCapIsReportedAsHit) {
  const Instance inst = ReadGtspLib(testing::GtspLibPath("40d198"));
  SolverOptions o;
  o.time_limit_s = 0.05;
  const SolveResult dut = Solve(inst, o);
  ASSERT_EQ(TourProblem(inst, dut.tour), "");
  EXPECT_EQ(dut.stop, StopReason::kTimeLimit);
  EXPECT_TRUE(dut.hit_time_limit);
}

// A cap grown with the instance (min_time_per_cluster_s) lets the iteration limit end a solve that
// the nominal cap would cut short.
TEST(GtspStopTest, TheCapGrowsWithTheClusters) {
  const Instance inst = ReadGtspLib(testing::GtspLibPath("40d198"));
  SolverOptions o;
  o.time_limit_s = 0.01;
  o.max_iterations = 5000;
  o.num_threads = 1;
  const SolveResult capped = Solve(inst, o);
  EXPECT_TRUE(capped.hit_time_limit);
  EXPECT_LT(capped.iterations, 5000);
  o.min_time_per_cluster_s = 0.1;  // 40 clusters: 4 s
  const SolveResult grown = Solve(inst, o);
  ASSERT_EQ(TourProblem(inst, grown.tour), "");
  EXPECT_EQ(grown.stop, StopReason::kIterationLimit);
  EXPECT_FALSE(grown.hit_time_limit);
  EXPECT_EQ(grown.iterations, 5000);
  o.min_time_per_cluster_s = -1;
  EXPECT_THROW(o.Validate(), InputError);
}

TEST(GtspStopTest, CpuTimeCapIsReportedAsHit) {
  const Instance inst = ReadGtspLib(testing::GtspLibPath("40d198"));
  SolverOptions o;
  o.time_limit_s = 0.05;
  o.cpu_time = true;
  const SolveResult dut = Solve(inst, o);
  ASSERT_EQ(TourProblem(inst, dut.tour), "");
  EXPECT_EQ(dut.stop, StopReason::kTimeLimit);
  EXPECT_TRUE(dut.hit_time_limit);
  EXPECT_GT(dut.iterations, 0);
}

TEST(GtspStopTest, ExactSolverReturnsInterruptedWithoutATour) {
  const Instance inst = testing::RandomInstance(40, 16, true, 2);
  std::atomic<bool> flag{true};
  const ExactResult dut = SolveExact(inst, {}, StopCondition::OnFlag(&flag));
  EXPECT_EQ(dut.status, ExactResult::Status::kInterrupted);
  EXPECT_FALSE(dut.optimal());
  EXPECT_TRUE(dut.tour.empty());
  flag = false;
  EXPECT_TRUE(SolveExact(testing::RandomInstance(20, 8, true, 2), {}, StopCondition::OnFlag(&flag))
                  .optimal());
}

TEST(GtspStopTest, IterationBudgetScalesWithTheClusters) {
  for (int m : {30, 60}) {
    const Instance inst = testing::RandomInstance(3 * m, m, true, 11);
    SolverOptions o = Unbounded();
    o.population_size = 1;
    o.iterations_per_cluster = 40.0;
    const SolveResult dut = Solve(inst, o);
    EXPECT_EQ(dut.stop, StopReason::kIterationLimit);
    EXPECT_EQ(dut.iterations, std::max<int64_t>(1000, 40 * m));
  }
  // The floor of the per-cluster limit is min_iterations (the planner's: 10,000).
  const Instance inst = testing::RandomInstance(90, 30, true, 11);
  SolverOptions o = Unbounded();
  o.population_size = 1;
  o.iterations_per_cluster = 3.0;
  o.min_iterations = 1500;
  EXPECT_EQ(Solve(inst, o).iterations, 1500);
  o.min_iterations = 0;
  EXPECT_THROW(Solve(inst, o), InputError);
}

TEST(GtspStopTest, ReproduciblePresetGivesTheSameTourOnASlowOracle) {
  // The same instance, once as a matrix and once behind a cost oracle that burns time on every
  // arc (a slow machine): the reproducible budgets give the same tour.
  const Instance dense = testing::RandomInstance(60, 20, false, 21);
  const Instance slow = Instance::FromCallback(
      60, dense.cluster_of_vertex(),
      [&](int u, int v) {
        volatile double x = 0.0;
        for (int i = 0; i < 40; ++i) x = x + 1e-9 * i;
        return dense.Cost(u, v) + 0.0 * x;
      },
      false);
  SolverOptions o = SolverOptions::Reproducible();
  o.population_size = 1;
  o.time_limit_s = 300.0;
  const SolveResult fast = Solve(dense, o);
  const SolveResult slowed = Solve(slow, o);
  EXPECT_FALSE(fast.hit_time_limit);
  EXPECT_FALSE(slowed.hit_time_limit);
  EXPECT_NE(fast.stop, StopReason::kTimeLimit);
  EXPECT_EQ(fast.tour, slowed.tour);
  EXPECT_EQ(fast.iterations, slowed.iterations);
  EXPECT_EQ(fast.stop, slowed.stop);
}

}  // namespace
}  // namespace manitour::gtsp
