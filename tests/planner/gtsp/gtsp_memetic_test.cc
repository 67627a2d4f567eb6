#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "planner/common/error.h"
#include "planner/gtsp/gtsplib.h"
#include "planner/gtsp/search_internal.h"
#include "planner/gtsp/solver.h"
#include "tests/planner/gtsp/test_instances.h"
#include "tests/support/regex.h"

namespace manitour::gtsp {
namespace {

using internal::Deadline;
using testing::RandomTour;

Deadline Far() { return Deadline(Deadline::Clock::now() + std::chrono::hours(1), nullptr); }

TEST(GtspMemeticTest, CrossoverVisitsEveryClusterOnceWithAParentsVertex) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const Instance inst = testing::RandomInstance(60, 17, seed % 2 == 0, seed);
    std::mt19937_64 rng(seed);
    const Tour a = RandomTour(inst, rng), b = RandomTour(inst, rng);
    const Tour dut = internal::OrderedCrossover(inst, a, b, rng);
    ASSERT_EQ(TourProblem(inst, dut), "") << "seed " << seed;
    const std::set<int> from_parents(a.begin(), a.end());
    std::set<int> both(b.begin(), b.end());
    both.insert(from_parents.begin(), from_parents.end());
    for (int v : dut) EXPECT_TRUE(both.count(v)) << "vertex " << v << " is in neither parent";
  }
}

TEST(GtspMemeticTest, CrossoverKeepsASegmentOfTheFirstParent) {
  // With identical parents, or the second one reversed on a symmetric instance, the child is the
  // first parent's cycle, hence of the same cost.
  for (bool symmetric : {true, false}) {
    const Instance inst = testing::RandomInstance(30, 10, symmetric, 5);
    std::mt19937_64 rng(3);
    const Tour a = RandomTour(inst, rng);
    const Tour reversed(a.rbegin(), a.rend());
    for (int i = 0; i < 10; ++i) {
      EXPECT_DOUBLE_EQ(TourCost(inst, internal::OrderedCrossover(inst, a, a, rng)),
                       TourCost(inst, a));
      if (symmetric) {
        EXPECT_DOUBLE_EQ(TourCost(inst, internal::OrderedCrossover(inst, a, reversed, rng)),
                         TourCost(inst, a));
      }
    }
  }
}

TEST(GtspMemeticTest, PopulationRejectsDuplicatesAndReplacesTheWorst) {
  internal::Population dut(1e-9);
  const Tour t1{1}, t2{2}, t3{3};
  EXPECT_TRUE(dut.Offer(t1, 10.0, 2));
  EXPECT_FALSE(dut.Offer(t2, 10.0, 2));  // same cost: a duplicate
  EXPECT_TRUE(dut.Offer(t2, 20.0, 2));
  EXPECT_FALSE(dut.Offer(t3, 30.0, 2));  // full, and worse than the worst
  EXPECT_TRUE(dut.Offer(t3, 15.0, 2));   // replaces t2 (20)
  EXPECT_EQ(dut.size(), 2u);
  std::mt19937_64 rng(1);
  std::set<int> seen;
  for (int i = 0; i < 50; ++i) seen.insert(dut.Tournament(rng)[0]);
  EXPECT_EQ(seen, (std::set<int>{1, 3}));
  dut.KeepBest();
  EXPECT_EQ(dut.size(), 1u);
  EXPECT_EQ(dut.Tournament(rng), t1);
}

TEST(GtspMemeticTest, WindowOptimisationIsExactForItsPositions) {
  const Instance inst = testing::RandomInstance(40, 8, false, 12);
  std::mt19937_64 rng(4);
  const Tour start = RandomTour(inst, rng);
  // Brute force over the vertices of positions 2, 3, 4 with the others fixed.
  double best = TourCost(inst, start);
  for (int a : inst.cluster(inst.cluster_of(start[2]))) {
    for (int b : inst.cluster(inst.cluster_of(start[3]))) {
      for (int c : inst.cluster(inst.cluster_of(start[4]))) {
        Tour u = start;
        u[2] = a, u[3] = b, u[4] = c;
        best = std::min(best, TourCost(inst, u));
      }
    }
  }
  Tour dut = start;
  const double gain = internal::OptimizeWindow(inst, dut, 2, 3);
  ASSERT_EQ(TourProblem(inst, dut), "");
  EXPECT_DOUBLE_EQ(TourCost(inst, dut), best);
  EXPECT_DOUBLE_EQ(gain, TourCost(inst, start) - best);
  for (int i : {0, 1, 5, 6, 7}) EXPECT_EQ(dut[i], start[i]);
  // A window that wraps around the end of the tour.
  dut = start;
  internal::OptimizeWindow(inst, dut, 6, 4);
  EXPECT_EQ(TourProblem(inst, dut), "");
  EXPECT_LE(TourCost(inst, dut), TourCost(inst, start));
  for (int i : {2, 3, 4, 5}) EXPECT_EQ(dut[i], start[i]);
}

// Points on a line: vertex v at x = v, clusters of two consecutive vertices.
Instance LineInstance(int m) {
  const int n = 2 * m;
  std::vector<int> cluster(n);
  std::vector<double> xy(2 * n, 0.0);
  for (int v = 0; v < n; ++v) cluster[v] = v / 2, xy[2 * v] = v;
  Instance inst = Instance::FromCallback(
      n, cluster, [](int u, int v) { return std::abs(u - v) * 1.0; }, true);
  inst.SetPoints(xy);
  return inst;
}

TEST(GtspMemeticTest, LargeConstructionFollowsTheSpaceFillingCurve) {
  const Instance inst = LineInstance(300);
  const Tour dut = internal::ConstructLarge(inst, internal::ClusterNeighbors{}, Far());
  ASSERT_EQ(TourProblem(inst, dut), "");
  // Along a line the curve visits the clusters in order, and the vertex choice makes the tour
  // optimal: from x = 1 (first cluster) to x = n − 2 (last cluster) and back.
  EXPECT_DOUBLE_EQ(TourCost(inst, dut), 2.0 * (inst.num_vertices() - 3));
}

TEST(GtspMemeticTest, GridNeighboursAreTheNearestClusters) {
  // n² above the exact limit, so the neighbours come from the grid of cluster centroids.
  const Instance inst = LineInstance(3000);
  const internal::ClusterNeighbors dut = internal::ComputeNeighbors(inst, 4, Far());
  ASSERT_EQ(dut.k, 4);
  for (int c : {0, 1, 1500, 2999}) {
    std::vector<int> got(dut.of(c), dut.of(c) + 4), want;
    for (int d = 0; d < 3000; ++d) {
      if (d != c) want.push_back(d);
    }
    std::partial_sort(want.begin(), want.begin() + 4, want.end(), [&](int x, int y) {
      return std::abs(x - c) < std::abs(y - c) || (std::abs(x - c) == std::abs(y - c) && x < y);
    });
    want.resize(4);
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    EXPECT_EQ(got, want) << "cluster " << c;
  }
}

TEST(GtspMemeticTest, PointsOfTheWrongSizeAreRejected) {
  Instance inst = testing::RandomInstance(10, 3, true, 1);
  EXPECT_THROW(inst.SetPoints(std::vector<double>(7, 0.0)), InputError);
  std::vector<double> xy(20, 0.0);
  xy[5] = std::nan("");
  EXPECT_THROW(inst.SetPoints(xy), InputError);
  EXPECT_NO_THROW(inst.SetPoints(std::vector<double>(20, 1.0)));
}

SolverOptions Limited(int64_t iterations, uint64_t seed) {
  SolverOptions o;
  o.max_iterations = iterations;
  o.time_limit_s = 120.0;
  o.seed = seed;
  return o;
}

TEST(GtspMemeticTest, MemeticSearchIsDeterministicForASeed) {
  const Instance inst = ReadGtspLib(testing::GtspLibPath("40d198"));
  SolverOptions o = Limited(400, 5);
  o.population_size = 6;
  o.child_iterations = 20;  // 120 iterations build the population, the rest are children
  const SolveResult a = Solve(inst, o);
  const SolveResult b = Solve(inst, o);
  ASSERT_EQ(TourProblem(inst, a.tour), "");
  EXPECT_EQ(a.tour, b.tour);
  EXPECT_EQ(a.iterations, 400);
  o.seed = 6;
  EXPECT_EQ(TourProblem(inst, Solve(inst, o).tour), "");
}

TEST(GtspMemeticTest, SingleWalkAndPopulationBothKeepTheWarmStart) {
  const Instance inst = ReadGtspLib(testing::GtspLibPath("30ch150"));
  const SolveResult first = Solve(inst, Limited(50, 2));
  for (int population : {1, 4}) {
    SolverOptions o = Limited(10, 9);
    o.population_size = population;
    const SolveResult dut = Solve(inst, o, &first.tour);
    EXPECT_LE(dut.cost, first.cost) << "population " << population;
  }
}

TEST(GtspMemeticTest, LargeInstanceGetsAValidTourInItsBudget) {
  // 2000 clusters on the plane (above the large-instance limits), coordinates as points.
  std::mt19937_64 rng(8);
  const int m = 2000, n = 3 * m;
  std::vector<int> cluster(n);
  std::vector<double> xy(2 * n);
  std::uniform_real_distribution<double> u(0.0, 1000.0), jitter(-5.0, 5.0);
  for (int c = 0; c < m; ++c) {
    const double x = u(rng), y = u(rng);
    for (int i = 0; i < 3; ++i) {
      cluster[3 * c + i] = c;
      xy[2 * (3 * c + i)] = x + jitter(rng);
      xy[2 * (3 * c + i) + 1] = y + jitter(rng);
    }
  }
  Instance inst = Instance::FromCallback(
      n, cluster,
      [&xy](int a, int b) {
        return std::hypot(xy[2 * a] - xy[2 * b], xy[2 * a + 1] - xy[2 * b + 1]);
      },
      true);
  inst.SetPoints(xy);
  SolverOptions o = Limited(30, 1);
  const SolveResult dut = Solve(inst, o);
  ASSERT_EQ(TourProblem(inst, dut.tour), "");
  EXPECT_LT(dut.cost, dut.initial_cost);
  EXPECT_EQ(dut.stop, StopReason::kIterationLimit);
}

TEST(GtspMemeticTest, InvalidMemeticOptionsNameTheField) {
  SolverOptions o;
  o.population_size = -1;
  ::manitour::testing::ExpectInputError([&] { o.Validate(); }, "population_size");
  o = SolverOptions{};
  o.child_iterations = -3;
  ::manitour::testing::ExpectInputError([&] { o.Validate(); }, "child_iterations");
}

}  // namespace
}  // namespace manitour::gtsp
