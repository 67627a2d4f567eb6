#include <gtest/gtest.h>

#include "planner/gtsp/exact.h"
#include "planner/gtsp/gtsplib.h"
#include "planner/gtsp/transform.h"
#include "tests/planner/gtsp/test_instances.h"

namespace manitour::gtsp {
namespace {

// A TSP matrix as a GTSP instance with one vertex per cluster (so the exact solver solves it).
Instance AsSingletons(const MatrixTsp& tsp) {
  std::vector<int> cluster(tsp.n);
  std::vector<double> cost(static_cast<std::size_t>(tsp.n) * tsp.n);
  for (int i = 0; i < tsp.n; ++i) cluster[i] = i;
  for (std::size_t k = 0; k < cost.size(); ++k) cost[k] = static_cast<double>(tsp.cost[k]);
  return Instance::Dense(tsp.n, cluster, cost);
}

TEST(GtspTransformTest, NoonBeanPreservesTheOptimumAndMapsBack) {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const Instance gtsp = testing::RandomInstance(9, 4, seed % 2 == 0, seed);
    const ExactResult g = SolveExact(gtsp);
    const MatrixTsp atsp = NoonBean(gtsp);
    const Instance atsp_inst = AsSingletons(atsp);
    const ExactResult a = SolveExact(atsp_inst);
    ASSERT_TRUE(g.optimal() && a.optimal());
    EXPECT_EQ(a.cost, g.cost + static_cast<double>(atsp.offset)) << "seed " << seed;
    Tour back;
    EXPECT_TRUE(NoonBeanTourToGtsp(gtsp, a.tour, back));
    EXPECT_EQ(TourCost(gtsp, back), g.cost);
  }
}

TEST(GtspTransformTest, NoonBeanReportsInfeasibleTours) {
  const Instance gtsp = testing::RandomInstance(6, 2, true, 3);
  // Alternate clusters vertex by vertex: some cluster is entered twice.
  std::vector<int> atsp_tour;
  const auto& a = gtsp.cluster(0);
  const auto& b = gtsp.cluster(1);
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    if (i < a.size()) atsp_tour.push_back(a[i]);
    if (i < b.size()) atsp_tour.push_back(b[i]);
  }
  Tour back;
  if (a.size() >= 2 && b.size() >= 2) {
    EXPECT_FALSE(NoonBeanTourToGtsp(gtsp, atsp_tour, back));
    EXPECT_TRUE(IsValidTour(gtsp, back));  // repaired: first run of each cluster
  }
}

TEST(GtspTransformTest, JonkerVolgenantPreservesTheOptimumAndMapsBack) {
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const Instance gtsp = testing::RandomInstance(7, 3, false, seed);
    const MatrixTsp atsp = NoonBean(gtsp);
    const MatrixTsp stsp = JonkerVolgenant(atsp);
    ASSERT_EQ(stsp.n, 14);
    for (int i = 0; i < 14; ++i) {
      for (int j = 0; j < 14; ++j) ASSERT_EQ(stsp.At(i, j), stsp.At(j, i));
    }
    const ExactResult s = SolveExact(AsSingletons(stsp));
    const ExactResult g = SolveExact(gtsp);
    ASSERT_TRUE(s.optimal() && g.optimal());
    EXPECT_EQ(s.cost, g.cost + static_cast<double>(stsp.offset));
    std::vector<int> atsp_tour;
    ASSERT_TRUE(JonkerVolgenantTourToAtsp(7, s.tour, atsp_tour));
    Tour back;
    ASSERT_TRUE(NoonBeanTourToGtsp(gtsp, atsp_tour, back));
    EXPECT_EQ(TourCost(gtsp, back), g.cost);
  }
}

TEST(GtspTransformTest, TsplibTextReadsBackAsTheSameMatrix) {
  const Instance gtsp = testing::RandomInstance(8, 3, false, 2);
  const MatrixTsp atsp = NoonBean(gtsp);
  const std::string text = FormatTsplib(atsp, "nb", false);
  const Instance back = ParseGtspLib(text, "nb.atsp");
  ASSERT_EQ(back.num_vertices(), 8);
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      if (i != j) {
        EXPECT_EQ(back.Cost(i, j), atsp.At(i, j));
      }
    }
  }
}

}  // namespace
}  // namespace manitour::gtsp
