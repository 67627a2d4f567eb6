#include <gtest/gtest.h>

#include <atomic>

#include "planner/common/error.h"
#include "planner/gtsp/instance.h"
#include "tests/planner/gtsp/test_instances.h"

namespace manitour::gtsp {
namespace {

TEST(GtspInstanceTest, DenseDetectsSymmetryAndGroupsClusters) {
  const Instance sym = testing::RandomInstance(12, 4, true, 1);
  const Instance asym = testing::RandomInstance(12, 4, false, 1);
  EXPECT_TRUE(sym.symmetric());
  EXPECT_FALSE(asym.symmetric());
  ASSERT_EQ(sym.num_clusters(), 4);
  int total = 0;
  for (int c = 0; c < 4; ++c) {
    for (int v : sym.cluster(c)) EXPECT_EQ(sym.cluster_of(v), c);
    total += static_cast<int>(sym.cluster(c).size());
  }
  EXPECT_EQ(total, 12);
}

TEST(GtspInstanceTest, TourValidityAndCost) {
  // Three clusters {0,1}, {2}, {3,4} on a line: cost |u - v|.
  std::vector<double> cost(25);
  for (int u = 0; u < 5; ++u)
    for (int v = 0; v < 5; ++v) cost[u * 5 + v] = std::abs(u - v);
  const Instance dut = Instance::Dense(5, {0, 0, 1, 2, 2}, cost);
  EXPECT_TRUE(IsValidTour(dut, {1, 2, 3}));
  EXPECT_DOUBLE_EQ(TourCost(dut, {1, 2, 3}), 1 + 1 + 2);
  EXPECT_DOUBLE_EQ(TourCost(dut, {0, 2, 4}), 2 + 2 + 4);
  EXPECT_NE(TourProblem(dut, {0, 1, 3}).find("cluster 0 is visited twice"), std::string::npos);
  EXPECT_NE(TourProblem(dut, {0, 2}).find("expected one per cluster (3)"), std::string::npos);
  EXPECT_NE(TourProblem(dut, {0, 2, 7}).find("vertex 7"), std::string::npos);
}

TEST(GtspInstanceTest, BadInputsThrowNamingTheProblem) {
  EXPECT_THROW(Instance::Dense(3, {0, 1}, std::vector<double>(9)), InputError);
  EXPECT_THROW(Instance::Dense(2, {0, 0}, std::vector<double>(3)), InputError);
  try {
    Instance::Dense(3, {0, 2, 2}, std::vector<double>(9));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cluster 1 has no vertex"), std::string::npos);
  }
  std::vector<double> nan_cost(4, 1.0);
  nan_cost[1] = std::nan("");
  EXPECT_THROW(Instance::Dense(2, {0, 1}, nan_cost), InputError);
}

TEST(GtspInstanceTest, CallbackWithCacheMatchesDenseAndCallsOnce) {
  const Instance dense = testing::RandomInstance(20, 5, false, 3);
  std::atomic<int> calls{0};
  const Instance dut = Instance::FromCallback(
      20, dense.cluster_of_vertex(),
      [&](int u, int v) {
        ++calls;
        return dense.Cost(u, v);
      },
      /*symmetric=*/false, /*cache_entries=*/4096);
  for (int rep = 0; rep < 3; ++rep) {
    for (int u = 0; u < 20; ++u) {
      for (int v = 0; v < 20; ++v) EXPECT_EQ(dut.Cost(u, v), dense.Cost(u, v));
    }
  }
  EXPECT_FALSE(dut.dense());
  EXPECT_LE(calls.load(), 20 * 19 + 20);  // the repeats hit the cache (a few collisions allowed)
}

}  // namespace
}  // namespace manitour::gtsp
