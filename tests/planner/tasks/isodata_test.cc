#include "planner/tasks/isodata.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "planner/common/error.h"

namespace manitour::tasks {
namespace {

// `count` tasks around `centre` (Gaussian, σ = `spread` m per coordinate), axis along `axis`, each
// tagged with `group` in `groups`.
void AddGroup(std::vector<Task>& tasks, std::vector<int>& groups, int group,
              const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double spread, int count,
              std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, spread);
  for (int i = 0; i < count; ++i) {
    Task t;
    t.name = "g" + std::to_string(group) + "_" + std::to_string(i);
    t.p = centre + Eigen::Vector3d(n(rng), n(rng), n(rng));
    t.q = FrameFromAxis(axis + Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.2);
    tasks.push_back(t);
    groups.push_back(group);
  }
}

// Every cluster holds tasks of one group only; returns the number of clusters per group.
std::vector<int> ClustersPerGroup(const Clustering& c, const std::vector<int>& groups,
                                  int n_groups) {
  std::vector<std::set<int>> of_group(n_groups);
  for (const Cluster& cl : c.clusters) {
    std::set<int> seen;
    for (int x : cl.members) seen.insert(groups[x]);
    EXPECT_EQ(seen.size(), 1u) << "a cluster mixes groups";
  }
  for (size_t x = 0; x < groups.size(); ++x) of_group[groups[x]].insert(c.assignment[x]);
  std::vector<int> out;
  for (const auto& s : of_group) out.push_back(static_cast<int>(s.size()));
  return out;
}

TEST(IsodataTest, FourSeparatedGroupsGiveFourClusters) {
  std::mt19937_64 rng(42);
  std::vector<Task> tasks;
  std::vector<int> groups;
  AddGroup(tasks, groups, 0, {0, 0, 0}, {1, 0, 0}, 0.05, 20, rng);
  AddGroup(tasks, groups, 1, {3, 0, 0}, {1, 0, 0}, 0.05, 25, rng);
  AddGroup(tasks, groups, 2, {0, 3, 0}, {0, 1, 0}, 0.05, 15, rng);
  AddGroup(tasks, groups, 3, {3, 3, 1}, {0, 0, -1}, 0.05, 30, rng);
  for (int k_init = 2; k_init <= 10; ++k_init) {
    for (uint64_t seed : {1u, 2u, 3u}) {
      IsodataOptions opt;
      opt.k_init = k_init;
      opt.seed = seed;
      const Clustering dut = Isodata(tasks, opt);
      SCOPED_TRACE("k_init " + std::to_string(k_init) + " seed " + std::to_string(seed));
      ASSERT_EQ(dut.clusters.size(), 4u);
      EXPECT_EQ(ClustersPerGroup(dut, groups, 4), std::vector<int>({1, 1, 1, 1}));
    }
  }
}

TEST(IsodataTest, AGroupWithLargeVarianceIsSplit) {
  std::mt19937_64 rng(7);
  std::vector<Task> tasks;
  std::vector<int> groups;
  AddGroup(tasks, groups, 0, {0, 0, 0}, {1, 0, 0}, 0.03, 20, rng);
  AddGroup(tasks, groups, 1, {4, 0, 0}, {1, 0, 0}, 0.03, 20, rng);
  // Group 2: a line 2 m long (σ_x ≈ 0.58 m > σ_max).
  for (int i = 0; i < 40; ++i) {
    Task t;
    t.name = "line_" + std::to_string(i);
    t.p = Eigen::Vector3d(2.0 * i / 39.0, 4.0, 0.0);
    t.q = FrameFromAxis(Eigen::Vector3d(0, 1, 0));
    tasks.push_back(t);
    groups.push_back(2);
  }
  IsodataOptions opt;
  opt.k_init = 3;
  const Clustering dut = Isodata(tasks, opt);
  const std::vector<int> per_group = ClustersPerGroup(dut, groups, 3);
  EXPECT_EQ(per_group[0], 1);
  EXPECT_EQ(per_group[1], 1);
  EXPECT_GE(per_group[2], 2);
  EXPECT_GE(dut.splits, 1);
  // With a σ_max above the line's spread, it stays whole.
  opt.sigma_max = 1.0;
  const Clustering loose = Isodata(tasks, opt);
  EXPECT_EQ(ClustersPerGroup(loose, groups, 3)[2], 1);
}

TEST(IsodataTest, CloseCentroidsAreMerged) {
  std::mt19937_64 rng(9);
  std::vector<Task> tasks;
  std::vector<int> groups;
  AddGroup(tasks, groups, 0, {1, 1, 1}, {0, 0, 1}, 0.04, 30, rng);
  IsodataOptions opt;
  opt.k_init = 4;
  const Clustering dut = Isodata(tasks, opt);
  ASSERT_EQ(dut.clusters.size(), 1u);
  EXPECT_EQ(dut.merges, 3);
  EXPECT_EQ(dut.removals, 0);
  EXPECT_EQ(dut.clusters[0].members.size(), tasks.size());
  // With L_min = 0 nothing is combined and the 4 initial clusters survive.
  opt.l_min = 0.0;
  EXPECT_EQ(Isodata(tasks, opt).clusters.size(), 4u);
}

TEST(IsodataTest, OppositeApproachAxesAtOnePlaceAreTwoClusters) {
  std::mt19937_64 rng(10);
  std::vector<Task> tasks;
  std::vector<int> groups;
  // Two faces of a 2 cm plate: same place, approach axes ±z.
  AddGroup(tasks, groups, 0, {0, 0, 0.01}, {0, 0, -1}, 0.02, 20, rng);
  AddGroup(tasks, groups, 1, {0, 0, -0.01}, {0, 0, 1}, 0.02, 20, rng);
  IsodataOptions opt;
  opt.k_init = 2;
  const Clustering dut = Isodata(tasks, opt);
  ASSERT_EQ(dut.clusters.size(), 2u);
  EXPECT_EQ(ClustersPerGroup(dut, groups, 2), std::vector<int>({1, 1}));
  for (const Cluster& c : dut.clusters) {
    const Eigen::Vector3d expected =
        groups[c.members[0]] == 0 ? Eigen::Vector3d(0, 0, -1) : Eigen::Vector3d(0, 0, 1);
    EXPECT_GT(c.centroid.Axis().dot(expected), 0.95);
  }
}

TEST(IsodataTest, SameSeedSameClustering) {
  std::mt19937_64 rng(12);
  std::vector<Task> tasks;
  std::vector<int> groups;
  for (int g = 0; g < 6; ++g) {
    AddGroup(tasks, groups, g, {0.4 * g, 0.1 * g * g, 0}, {1, 0.1 * g, 0}, 0.15, 20, rng);
  }
  IsodataOptions opt;
  opt.k_init = 5;
  opt.seed = 77;
  opt.metric.kind = TaskKind::kPose;
  const Clustering a = Isodata(tasks, opt);
  const Clustering b = Isodata(tasks, opt);
  EXPECT_EQ(a.assignment, b.assignment);
  ASSERT_EQ(a.clusters.size(), b.clusters.size());
  for (size_t i = 0; i < a.clusters.size(); ++i) {
    EXPECT_EQ(a.clusters[i].centroid.p, b.clusters[i].centroid.p);
    EXPECT_EQ(a.clusters[i].centroid.q.coeffs(), b.clusters[i].centroid.q.coeffs());
  }
}

TEST(IsodataTest, NminRemovesSmallClustersAndEveryTaskIsAssigned) {
  std::mt19937_64 rng(13);
  std::vector<Task> tasks;
  std::vector<int> groups;
  AddGroup(tasks, groups, 0, {0, 0, 0}, {1, 0, 0}, 0.05, 30, rng);
  AddGroup(tasks, groups, 1, {5, 0, 0}, {1, 0, 0}, 0.05, 2, rng);  // smaller than n_min
  IsodataOptions opt;
  opt.k_init = 2;
  opt.n_min = 5;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    opt.seed = seed;
    const Clustering dut = Isodata(tasks, opt);
    for (const Cluster& c : dut.clusters) EXPECT_GE(static_cast<int>(c.members.size()), 1);
    for (int a : dut.assignment) EXPECT_GE(a, 0);
    EXPECT_EQ(dut.assignment.size(), tasks.size());
  }
}

TEST(IsodataTest, OptionsAreValidatedByName) {
  IsodataOptions opt;
  opt.sigma_max = 0.0;
  try {
    Isodata({}, opt);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("isodata.sigma_max"), std::string::npos);
  }
  opt = {};
  opt.alpha = 1.5;
  EXPECT_THROW(Isodata({}, opt), InputError);
  opt = {};
  opt.n_min = 0;
  EXPECT_THROW(Isodata({}, opt), InputError);
  EXPECT_TRUE(Isodata({}, IsodataOptions{}).clusters.empty());
}

TEST(IsodataTest, DefaultKinitScalesWithTheInstance) {
  std::mt19937_64 rng(14);
  std::vector<Task> tasks;
  std::vector<int> groups;
  AddGroup(tasks, groups, 0, {0, 0, 0}, {1, 0, 0}, 0.05, 18, rng);  // a pylon-like face
  const Clustering dut = Isodata(tasks, IsodataOptions{});
  EXPECT_EQ(dut.clusters.size(), 1u);
}

}  // namespace
}  // namespace manitour::tasks
