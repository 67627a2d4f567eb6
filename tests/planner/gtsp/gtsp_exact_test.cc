#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "planner/gtsp/exact.h"
#include "planner/gtsp/gtsplib.h"
#include "tests/planner/gtsp/test_instances.h"

namespace manitour::gtsp {
namespace {

// Every cluster order starting with cluster 0, every vertex choice.
double BruteForce(const Instance& inst) {
  const int m = inst.num_clusters();
  std::vector<int> order(m);
  std::iota(order.begin(), order.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    std::vector<std::size_t> choice(m, 0);
    for (;;) {
      Tour t(m);
      for (int i = 0; i < m; ++i) t[i] = inst.cluster(order[i])[choice[i]];
      best = std::min(best, TourCost(inst, t));
      int i = 0;
      while (i < m && ++choice[i] == inst.cluster(order[i]).size()) choice[i++] = 0;
      if (i == m) break;
    }
  } while (std::next_permutation(order.begin() + 1, order.end()));
  return best;
}

TEST(GtspExactTest, EqualsBruteForceOnRandomInstances) {
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const bool symmetric = seed % 2 == 0;
    const int m = 2 + static_cast<int>(seed % 5);  // 2..6 clusters
    const Instance inst = testing::RandomInstance(m + 5, m, symmetric, seed);
    const ExactResult dut = SolveExact(inst);
    ASSERT_TRUE(dut.optimal());
    ASSERT_TRUE(IsValidTour(inst, dut.tour));
    EXPECT_DOUBLE_EQ(dut.cost, TourCost(inst, dut.tour));
    EXPECT_DOUBLE_EQ(dut.cost, BruteForce(inst)) << "seed " << seed;
  }
}

TEST(GtspExactTest, RefusesLargeInstances) {
  const Instance inst = testing::RandomInstance(30, 25, true, 1);
  EXPECT_EQ(SolveExact(inst).status, ExactResult::Status::kTooLarge);
  ExactOptions tiny;
  tiny.max_table_bytes = 16;
  EXPECT_EQ(SolveExact(testing::RandomInstance(10, 5, true, 1), tiny).status,
            ExactResult::Status::kTooLarge);
}

// The exact optimum of every small GTSP-LIB file equals the published value: this checks the
// reader's formats and TSPLIB rounding (GEO, ATT, explicit matrices, asymmetric instances).
TEST(GtspExactTest, MatchesOptimumTableOnSmallGtspLib) {
  const std::vector<std::string> names = {
      "3burma14", "4br17",   "4gr17",  "4ulysses16", "5gr21",  "5gr24",  "5ulysses22",
      "6bayg29",  "6bays29", "6fri26", "7ftv33",     "8ftv35", "8ftv38", "9dantzig42",
      "9p43",     "10att48", "10gr48", "10hk48",     "10ry48p"};
  for (const std::string& name : names) {
    const double value = testing::TableOptimum(name);
    ASSERT_GT(value, 0.0) << name << " not in the optimum table";
    const Instance inst = ReadGtspLib(testing::GtspLibPath(name));
    const ExactResult dut = SolveExact(inst);
    ASSERT_TRUE(dut.optimal()) << name;
    EXPECT_EQ(dut.cost, value) << name;
  }
}

}  // namespace
}  // namespace manitour::gtsp
