// The local search of the heuristic solver and its candidate lists: the in-place or-opt move, the
// local optimum it reaches (checked against brute-force scans) and the quadrant candidate lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "planner/gtsp/search_internal.h"
#include "planner/gtsp/solver.h"
#include "tests/planner/gtsp/test_instances.h"

namespace manitour::gtsp {
namespace {

using internal::Deadline;
using testing::RandomTour;

Deadline Far() { return Deadline(Deadline::Clock::now() + std::chrono::hours(1), nullptr); }

// Random planar points for the vertices of `inst`: above 220 clusters, instances with points get
// the geometric search (segment insertion, windowed cluster optimisation, or-opt in place).
void AddPoints(Instance& inst, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::vector<double> xy(2 * static_cast<std::size_t>(inst.num_vertices()));
  for (double& v : xy) v = u(rng);
  inst.SetPoints(xy);
}

// `t` read cyclically from the position of `first`.
std::vector<int> FromEntry(const std::vector<int>& t, int first) {
  const int m = static_cast<int>(t.size());
  const int at = static_cast<int>(std::find(t.begin(), t.end(), first) - t.begin());
  std::vector<int> out;
  for (int i = 0; i < m; ++i) out.push_back(t[(at + i) % m]);
  return out;
}

TEST(GtspLocalSearchTest, MoveSegmentIsTheOrOptMoveAndRewritesOnlyItsRange) {
  // Every segment, every edge outside it, both orientations, on small arrays: the cycle is
  // b…x, segment, y…a (the reference built from b on), and entries outside the returned range are
  // unchanged.
  for (int m = 4; m <= 11; ++m) {
    std::vector<int> start(m);
    for (int i = 0; i < m; ++i) start[i] = 10 * i;
    for (int length = 1; length <= m - 2; ++length) {
      for (int p = 0; p < m; ++p) {
        for (int off = length; off <= m - 2; ++off) {
          for (bool reversed : {false, true}) {
            std::vector<int> want;
            for (int k = length; k < m; ++k) {
              want.push_back(start[(p + k) % m]);
              if (k == off) {
                for (int i = 0; i < length; ++i) {
                  want.push_back(start[(p + (reversed ? length - 1 - i : i)) % m]);
                }
              }
            }
            std::vector<int> dut = start;
            const std::pair<int, int> range =
                internal::MoveSegment(dut, p, length, p + off, reversed);
            const std::string where = "m " + std::to_string(m) + " p " + std::to_string(p) +
                                      " length " + std::to_string(length) + " off " +
                                      std::to_string(off) + (reversed ? " reversed" : "");
            ASSERT_EQ(FromEntry(dut, want[0]), want) << where;
            ASSERT_LE(0, range.first) << where;
            ASSERT_LE(range.second, m - 1) << where;
            for (int i = 0; i < m; ++i) {
              if (i < range.first || i > range.second) {
                EXPECT_EQ(dut[i], start[i]) << where;
              }
            }
            // The rewritten stretch is the shorter side (plus the segment) unless it wraps.
            if (range.second - range.first < m - 1) {
              EXPECT_LE(range.second - range.first + 1, std::min(off + 1, m - off - 1 + length))
                  << where;
            }
          }
        }
      }
    }
  }
}

// The cheapest tour cost over all 2-opt moves of `t` (both asymmetric orientations exact), all
// or-opt moves of 2 or 3 consecutive clusters (both orientations) and all re-insertions of one
// cluster with any of its vertices, by building every neighbour tour.
double BestNeighbourCost(const Instance& inst, const Tour& t) {
  const int m = static_cast<int>(t.size());
  double best = TourCost(inst, t);
  for (int i = 0; i < m; ++i) {
    for (int j = i + 2; j < m; ++j) {
      Tour u = t;
      std::reverse(u.begin() + i + 1, u.begin() + j + 1);
      best = std::min(best, TourCost(inst, u));
    }
  }
  for (int p = 0; p < m; ++p) {
    Tour u = t;
    for (int w : inst.cluster(inst.cluster_of(t[p]))) {
      u[p] = w;
      best = std::min(best, TourCost(inst, u));
    }
  }
  for (int length = 1; length <= 3; ++length) {
    for (int p = 0; p < m; ++p) {
      for (int off = length; off <= m - 2; ++off) {
        for (bool reversed : {false, true}) {
          Tour u = t;
          internal::MoveSegment(u, p, length, p + off, reversed);
          if (length == 1) {
            // Re-insertion: the moved cluster with each of its vertices.
            const int c = inst.cluster_of(t[p]);
            const int at = static_cast<int>(std::find(u.begin(), u.end(), t[p]) - u.begin());
            for (int w : inst.cluster(c)) {
              u[at] = w;
              best = std::min(best, TourCost(inst, u));
            }
          } else {
            best = std::min(best, TourCost(inst, u));
          }
        }
      }
    }
  }
  return best;
}

TEST(GtspLocalSearchTest, ReachesABruteForceLocalOptimumWithCompleteCandidateLists) {
  // With candidate lists of all clusters, a search of the whole tour of a geometric instance
  // (points, above 220 clusters: windowed cluster optimisation, or-opt in place) ends when a pass
  // over every cluster changes nothing:
  // the tour is then a local optimum of 2-opt, or-opt and re-insertion, no neighbour tour is
  // cheaper, although the don't-look bits alone miss moves. Symmetric and asymmetric costs.
  for (int m : {240, 260}) {
    for (bool symmetric : {true, false}) {
      Instance inst = testing::RandomInstance(2 * m, m, symmetric, 11 + m);
      AddPoints(inst, m);
      const internal::ClusterNeighbors nb = internal::ComputeNeighbors(inst, m - 1, Far());
      ASSERT_EQ(nb.k, m - 1);
      internal::LocalSearch ls(inst, nb);
      std::mt19937_64 rng(m);
      {
        const Tour start = RandomTour(inst, rng);
        Tour dut = start;
        ls.Run(dut, {}, Far());
        EXPECT_EQ(TourProblem(inst, dut), "");
        const std::string where = "m " + std::to_string(m) + (symmetric ? " sym" : " asym");
        ASSERT_EQ(TourProblem(inst, dut), "") << where;
        const double cost = TourCost(inst, dut);
        EXPECT_LT(cost, TourCost(inst, start)) << where;
        EXPECT_GE(BestNeighbourCost(inst, dut), cost - 1e-9) << where;
      }
    }
  }
}

// Symmetric Euclidean instance: m clusters of 2 vertices scattered over a square.
Instance Scattered(int m, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int n = 2 * m;
  std::vector<int> cluster(n);
  std::vector<double> xy(2 * n), w(static_cast<std::size_t>(n) * n, 0.0);
  std::uniform_real_distribution<double> u(0.0, 100.0), jitter(-2.0, 2.0);
  for (int c = 0; c < m; ++c) {
    const double x = u(rng), y = u(rng);
    for (int i = 0; i < 2; ++i) {
      cluster[2 * c + i] = c;
      xy[2 * (2 * c + i)] = x + jitter(rng);
      xy[2 * (2 * c + i) + 1] = y + jitter(rng);
    }
  }
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      w[static_cast<std::size_t>(a) * n + b] =
          std::round(std::hypot(xy[2 * a] - xy[2 * b], xy[2 * a + 1] - xy[2 * b + 1]));
    }
  }
  Instance inst = Instance::Dense(n, cluster, w);
  inst.SetPoints(xy);
  return inst;
}

TEST(GtspLocalSearchTest, NoSegmentInsertionOfAnyLengthImprovesTheResult) {
  // Geometric instances above 220 clusters with symmetric costs: or-opt of any length through the
  // candidate lists
  // (the sequential 3-opt move): with complete lists, no segment of 1 … m − 3 clusters (vertices
  // kept) moved between two other clusters, in either orientation, makes the tour cheaper. The
  // gains by formula, checked against the built tours on a sample.
  const int m = 240;
  const Instance inst = Scattered(m, 4);
  ASSERT_TRUE(inst.symmetric());
  const internal::ClusterNeighbors nb = internal::ComputeNeighbors(inst, m - 1, Far());
  internal::LocalSearch ls(inst, nb);
  std::mt19937_64 rng(2);
  Tour dut = RandomTour(inst, rng);
  ls.Run(dut, {}, Far());
  ASSERT_EQ(TourProblem(inst, dut), "");
  const double cost = TourCost(inst, dut);
  auto d = [&](int i, int j) { return inst.Cost(dut[(i + m) % m], dut[(j + m) % m]); };
  double best_gain = 0.0;
  int checked = 0;
  for (int p = 0; p < m; ++p) {
    for (int length = 1; length <= m - 3; ++length) {
      const int e = p + length - 1;
      for (int off = length; off <= m - 2; ++off) {
        const int x = p + off, y = p + off + 1;
        const double out = d(p - 1, p) + d(e, e + 1) + d(x, y) - d(p - 1, e + 1);
        for (bool reversed : {false, true}) {
          const double gain = out - (reversed ? d(x, e) + d(p, y) : d(x, p) + d(e, y));
          best_gain = std::max(best_gain, gain);
          if ((p * 7 + length * 13 + off) % 997 == 0) {
            Tour moved = dut;
            internal::MoveSegment(moved, p, length, x, reversed);
            EXPECT_NEAR(TourCost(inst, moved), cost - gain, 1e-9);
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_LE(best_gain, 1e-9);
}

TEST(GtspLocalSearchTest, AMovedClusterIsPutBackByTheReinsertion) {
  // From a local optimum, one cluster moved to a random far place with another vertex: the local
  // search started from that cluster (examined first) and its old and new neighbours, as after an
  // LNS step, re-inserts it at least as well as it was, so the tour is not worse than the local
  // optimum. Complete candidate lists (random costs are not metric: the old neighbours need not
  // be among the nearest); the tour rebuilt (60 clusters) or rotated in place (300, with points).
  for (int m : {60, 300}) {
    Instance inst = testing::RandomInstance(3 * m, m, true, 5 + m);
    if (m > 220) AddPoints(inst, m);
    const internal::ClusterNeighbors nb = internal::ComputeNeighbors(inst, m - 1, Far());
    internal::LocalSearch ls(inst, nb);
    std::mt19937_64 rng(m);
    Tour opt = RandomTour(inst, rng);
    ls.Run(opt, {}, Far());
    const double opt_cost = TourCost(inst, opt);
    for (int trial = 0; trial < 20; ++trial) {
      const int p = std::uniform_int_distribution<int>(0, m - 1)(rng);
      const int off = std::uniform_int_distribution<int>(m / 3, 2 * m / 3)(rng);
      Tour dut = opt;
      internal::MoveSegment(dut, p, 1, p + off, false);
      const int c = inst.cluster_of(opt[p]);
      const std::vector<int>& members = inst.cluster(c);
      const int at = static_cast<int>(std::find(dut.begin(), dut.end(), opt[p]) - dut.begin());
      dut[at] = members[std::uniform_int_distribution<std::size_t>(0, members.size() - 1)(rng)];
      std::vector<int> dirty;
      for (int d : {-1, 1}) {
        dirty.push_back(inst.cluster_of(opt[(p + d + m) % m]));
        dirty.push_back(inst.cluster_of(dut[(at + d + m) % m]));
      }
      dirty.push_back(c);  // the queue is last in, first out
      ls.Run(dut, dirty, Far());
      ASSERT_EQ(TourProblem(inst, dut), "");
      EXPECT_LE(TourCost(inst, dut), opt_cost + 1e-9) << "m " << m << " trial " << trial;
    }
  }
}

// Two far apart clumps of clusters on the plane (the 759fl3795 pattern), Euclidean costs; dense
// or on demand.
Instance Clumps(int m, bool dense) {
  std::mt19937_64 rng(3);
  const int n = 2 * m;
  std::vector<int> cluster(n);
  std::vector<double> xy(2 * n);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int c = 0; c < m; ++c) {
    const double ox = c % 2 == 0 ? 0.0 : 1000.0, oy = c % 2 == 0 ? 0.0 : 300.0;
    const double x = ox + u(rng), y = oy + u(rng);
    for (int i = 0; i < 2; ++i) {
      cluster[2 * c + i] = c;
      xy[2 * (2 * c + i)] = x + 0.1 * u(rng);
      xy[2 * (2 * c + i) + 1] = y + 0.1 * u(rng);
    }
  }
  auto cost = [xy](int a, int b) {
    return std::hypot(xy[2 * a] - xy[2 * b], xy[2 * a + 1] - xy[2 * b + 1]);
  };
  if (dense) {
    std::vector<double> w(static_cast<std::size_t>(n) * n, 0.0);
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) w[static_cast<std::size_t>(a) * n + b] = a == b ? 0 : cost(a, b);
    }
    Instance inst = Instance::Dense(n, cluster, w);
    inst.SetPoints(xy);
    return inst;
  }
  Instance inst = Instance::FromCallback(n, cluster, cost, true);
  inst.SetPoints(xy);
  return inst;
}

TEST(GtspLocalSearchTest, LargeCandidateListsReachIntoEveryQuadrant) {
  // Above 220 clusters: half of each list are the nearest clusters, the rest come from the four
  // quadrants around the centroid, so that the clusters of a clump see the other clump. The
  // exact lists (a stored matrix) and the grid lists (costs on demand, n² above the exact limit).
  for (bool dense : {true, false}) {
    const int m = dense ? 400 : 1100;
    const Instance inst = Clumps(m, dense);
    const int k = 12;
    const internal::ClusterNeighbors nb = internal::ComputeNeighbors(inst, k, Far());
    ASSERT_EQ(nb.k, k) << (dense ? "dense" : "on demand");
    const internal::ClusterCentroids cen = internal::ComputeClusterCentroids(inst);
    auto quadrant = [&](int a, int b) {
      return (cen.x[b] >= cen.x[a] ? 1 : 0) + (cen.y[b] >= cen.y[a] ? 2 : 0);
    };
    int other_clump = 0;
    for (int a = 0; a < m; ++a) {
      std::vector<int> list(nb.of(a), nb.of(a) + k);
      // k distinct clusters, a not among them.
      std::vector<int> sorted = list;
      std::sort(sorted.begin(), sorted.end());
      ASSERT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end()) << "cluster " << a;
      ASSERT_EQ(std::count(list.begin(), list.end(), a), 0) << "cluster " << a;
      // The first k/2 are the k/2 nearest by centroid distance (up to ties).
      std::vector<double> d(m);
      for (int b = 0; b < m; ++b) d[b] = std::hypot(cen.x[b] - cen.x[a], cen.y[b] - cen.y[a]);
      if (!dense) {
        std::vector<double> all;
        for (int b = 0; b < m; ++b) {
          if (b != a) all.push_back(d[b]);
        }
        std::nth_element(all.begin(), all.begin() + (k / 2 - 1), all.end());
        for (int i = 0; i < k / 2; ++i) EXPECT_LE(d[list[i]], all[k / 2 - 1] + 1e-9);
      }
      // Every quadrant that holds a cluster has one in the list.
      bool present[4] = {false, false, false, false}, listed[4] = {false, false, false, false};
      for (int b = 0; b < m; ++b) {
        if (b != a) present[quadrant(a, b)] = true;
      }
      for (int b : list) listed[quadrant(a, b)] = true;
      for (int q = 0; q < 4; ++q) {
        if (present[q]) {
          EXPECT_TRUE(listed[q]) << "cluster " << a << " quadrant " << q;
        }
      }
      for (int b : list) other_clump += (b % 2) != (a % 2);
    }
    // The clumps see each other (the nearest-only lists would stay within a clump).
    EXPECT_GT(other_clump, 0);
  }
}

TEST(GtspLocalSearchTest, SmallInstancesKeepTheNearestClusters) {
  // Up to 220 clusters the lists are the k nearest by the cheapest arc, as before.
  const Instance inst = Clumps(200, true);
  const internal::ClusterNeighbors nb = internal::ComputeNeighbors(inst, 12, Far());
  for (int a = 0; a < inst.num_clusters(); ++a) {
    for (int i = 0; i < 12; ++i) EXPECT_EQ(nb.of(a)[i] % 2, a % 2) << "cluster " << a;
  }
}

}  // namespace
}  // namespace manitour::gtsp
