#include <gtest/gtest.h>

#include "planner/common/error.h"
#include "planner/gtsp/exact.h"
#include "planner/gtsp/gtsplib.h"
#include "planner/gtsp/solver.h"
#include "tests/planner/gtsp/test_instances.h"

namespace manitour::gtsp {
namespace {

SolverOptions Limited(int64_t iterations, uint64_t seed = 1) {
  SolverOptions o = SolverOptions::Default();
  o.max_iterations = iterations;
  o.time_limit_s = 120.0;  // far above what the iterations need: the run stops on iterations
  o.seed = seed;
  return o;
}

TEST(GtspSolverTest, ReachesOptimumOf11berlin52And20kroA100) {
  for (const std::string name : {"11berlin52", "20kroA100"}) {
    const Instance inst = ReadGtspLib(testing::GtspLibPath(name));
    const SolveResult dut = Solve(inst, Limited(300));
    ASSERT_TRUE(IsValidTour(inst, dut.tour));
    EXPECT_EQ(dut.cost, testing::TableOptimum(name)) << name;
    EXPECT_EQ(dut.stop, StopReason::kIterationLimit);
  }
}

TEST(GtspSolverTest, VisitsEveryClusterExactlyOnceAndReportsItsCost) {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const Instance inst = testing::RandomInstance(40, 12, seed % 2 == 0, seed);
    const SolveResult dut = Solve(inst, Limited(200, seed));
    ASSERT_EQ(TourProblem(inst, dut.tour), "");
    EXPECT_DOUBLE_EQ(dut.cost, TourCost(inst, dut.tour));
    EXPECT_LE(dut.cost, dut.initial_cost);
  }
}

TEST(GtspSolverTest, MatchesExactOptimumOnSmallInstances) {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const Instance inst = testing::RandomInstance(24, 8, seed % 2 == 1, 100 + seed);
    const ExactResult exact = SolveExact(inst);
    ASSERT_TRUE(exact.optimal());
    EXPECT_DOUBLE_EQ(Solve(inst, Limited(500, seed)).cost, exact.cost) << "seed " << seed;
  }
}

TEST(GtspSolverTest, AsymmetricInstanceIsSolvedAsAsymmetric) {
  // Clusters {2c, 2c+1} on a cycle 0 → 1 → … → 9 → 0: an arc to the next cluster costs 1 + a + b
  // (a, b the vertex indices in their clusters), the reverse arc 50, any other arc 20. The optimum
  // (10, every first vertex) exists only in the forward direction.
  const int m = 10;
  std::vector<int> cluster(2 * m);
  std::vector<double> cost(4 * m * m, 20.0);
  for (int v = 0; v < 2 * m; ++v) cluster[v] = v / 2;
  for (int c = 0; c < m; ++c) {
    const int d = (c + 1) % m;
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) {
        cost[(2 * c + a) * 2 * m + 2 * d + b] = 1.0 + a + b;
        cost[(2 * d + b) * 2 * m + 2 * c + a] = 50.0;
      }
    }
  }
  const Instance inst = Instance::Dense(2 * m, cluster, cost);
  ASSERT_FALSE(inst.symmetric());
  const SolveResult dut = Solve(inst, Limited(200));
  EXPECT_DOUBLE_EQ(dut.cost, 10.0);
  Tour reversed(dut.tour.rbegin(), dut.tour.rend());
  EXPECT_DOUBLE_EQ(TourCost(inst, reversed), 500.0);
}

TEST(GtspSolverTest, SameSeedSameTourUnderIterationLimit) {
  const Instance inst = ReadGtspLib(testing::GtspLibPath("30ch150"));
  const SolveResult a = Solve(inst, Limited(150, 7));
  const SolveResult b = Solve(inst, Limited(150, 7));
  EXPECT_EQ(a.tour, b.tour);
  EXPECT_EQ(a.cost, b.cost);
  SolverOptions two = Limited(100, 7);
  two.num_threads = 2;
  EXPECT_EQ(Solve(inst, two).tour, Solve(inst, two).tour);
}

TEST(GtspSolverTest, WarmStartIsNeverWorse) {
  const Instance inst = ReadGtspLib(testing::GtspLibPath("40d198"));
  const SolveResult first = Solve(inst, Limited(30, 3));
  for (int64_t iterations : {1, 5, 20}) {
    const SolveResult dut = Solve(inst, Limited(iterations, 11), &first.tour);
    EXPECT_LE(dut.cost, first.cost);
    EXPECT_DOUBLE_EQ(dut.initial_cost, first.cost);
  }
  // A poor warm start (clusters in id order, first vertices) improves.
  Tour poor;
  for (int c = 0; c < inst.num_clusters(); ++c) poor.push_back(inst.cluster(c)[0]);
  EXPECT_LT(Solve(inst, Limited(10), &poor).cost, TourCost(inst, poor));
  Tour broken = poor;
  broken.pop_back();
  EXPECT_THROW(Solve(inst, Limited(10), &broken), InputError);
}

TEST(GtspSolverTest, StopsOnTargetAndOnStagnation) {
  const Instance inst = ReadGtspLib(testing::GtspLibPath("20kroA100"));
  SolverOptions o = Limited(100000);
  o.target_cost = testing::TableOptimum("20kroA100");
  SolveResult dut = Solve(inst, o);
  EXPECT_EQ(dut.stop, StopReason::kTargetReached);
  EXPECT_LE(dut.cost, o.target_cost);
  o.target_cost = -1;
  o.stagnation_iterations = 50;
  dut = Solve(inst, o);
  EXPECT_EQ(dut.stop, StopReason::kStagnation);
  EXPECT_LT(dut.iterations, 100000);
}

TEST(GtspSolverTest, CallbackInstanceGivesTheSameResultAsDense) {
  const Instance dense = testing::RandomInstance(60, 15, true, 9);
  const Instance cb = Instance::FromCallback(
      60, dense.cluster_of_vertex(), [&](int u, int v) { return dense.Cost(u, v); }, true, 1024);
  EXPECT_EQ(Solve(dense, Limited(100)).tour, Solve(cb, Limited(100)).tour);
}

TEST(GtspSolverTest, OneAndTwoClusterInstances) {
  const Instance one = testing::RandomInstance(3, 1, true, 1);
  EXPECT_EQ(Solve(one).cost, 0.0);
  const Instance two = testing::RandomInstance(7, 2, false, 2);
  EXPECT_DOUBLE_EQ(Solve(two).cost, SolveExact(two).cost);
}

TEST(GtspSolverTest, InvalidOptionsNameTheField) {
  SolverOptions o;
  o.num_threads = 0;
  try {
    o.Validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("num_threads"), std::string::npos);
  }
  EXPECT_THROW(SolverOptions::Preset("quick"), InputError);
}

TEST(GtspSolverTest, ClusterOptimisationIsExactForTheOrder) {
  const Instance inst = testing::RandomInstance(30, 6, false, 4);
  Tour t;
  for (int c = 0; c < 6; ++c) t.push_back(inst.cluster(c)[0]);
  Tour co = t;
  const double cost = OptimizeVertices(inst, co);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(inst.cluster_of(co[i]), i);  // order kept
  // Brute force over the vertex choices for this order.
  double best = 1e18;
  std::vector<std::size_t> pick(6, 0);
  for (;;) {
    Tour u(6);
    for (int i = 0; i < 6; ++i) u[i] = inst.cluster(i)[pick[i]];
    best = std::min(best, TourCost(inst, u));
    int i = 0;
    while (i < 6 && ++pick[i] == inst.cluster(i).size()) pick[i++] = 0;
    if (i == 6) break;
  }
  EXPECT_DOUBLE_EQ(cost, best);
}

}  // namespace
}  // namespace manitour::gtsp
