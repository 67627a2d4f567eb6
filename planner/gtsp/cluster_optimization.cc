// The exact cluster optimisation: a shortest path through the layered graph of a fixed cluster
// order.
#include <limits>

#include "planner/common/demand.h"
#include "planner/gtsp/search_internal.h"
#include "planner/gtsp/solver.h"

namespace manitour::gtsp {

double OptimizeVertices(const Instance& instance, Tour& tour) {
  const int m = static_cast<int>(tour.size());
  if (m < 2) return 0.0;
  // Start the layers at the smallest cluster.
  int start = 0;
  for (int i = 1; i < m; ++i) {
    if (instance.cluster(instance.cluster_of(tour[i])).size() <
        instance.cluster(instance.cluster_of(tour[start])).size()) {
      start = i;
    }
  }
  auto layer = [&](int k) -> const std::vector<int>& {
    return instance.cluster(instance.cluster_of(tour[(start + k) % m]));
  };
  std::vector<int> offset(m + 1, 0);
  for (int k = 0; k < m; ++k) offset[k + 1] = offset[k] + static_cast<int>(layer(k).size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(offset[m]);
  std::vector<int> parent(offset[m], -1);
  double best = kInf;
  Tour best_tour = tour;
  const std::vector<int>& first = layer(0);
  for (int s : first) {
    const std::vector<int>& l1 = layer(1);
    for (std::size_t j = 0; j < l1.size(); ++j) dist[offset[1] + j] = instance.Cost(s, l1[j]);
    for (int k = 2; k < m; ++k) {
      const std::vector<int>& prev = layer(k - 1);
      const std::vector<int>& cur = layer(k);
      for (std::size_t j = 0; j < cur.size(); ++j) {
        double b = kInf;
        int arg = -1;
        for (std::size_t i = 0; i < prev.size(); ++i) {
          const double c = dist[offset[k - 1] + i] + instance.Cost(prev[i], cur[j]);
          if (c < b) {
            b = c;
            arg = static_cast<int>(i);
          }
        }
        dist[offset[k] + j] = b;
        parent[offset[k] + j] = arg;
      }
    }
    const std::vector<int>& last = layer(m - 1);
    double b = kInf;
    int arg = -1;
    for (std::size_t i = 0; i < last.size(); ++i) {
      const double c = dist[offset[m - 1] + i] + instance.Cost(last[i], s);
      if (c < b) {
        b = c;
        arg = static_cast<int>(i);
      }
    }
    if (b < best) {
      best = b;
      int j = arg;
      for (int k = m - 1; k >= 1; --k) {
        best_tour[(start + k) % m] = layer(k)[j];
        if (k > 1) j = parent[offset[k] + j];
      }
      best_tour[start] = s;
    }
  }
  MANITOUR_DEMAND(best < kInf);
  tour = best_tour;
  return TourCost(instance, tour);
}

namespace internal {

double OptimizeWindow(const Instance& instance, Tour& tour, int from, int len) {
  const int m = static_cast<int>(tour.size());
  MANITOUR_DEMAND(len >= 1 && len <= m - 2);
  auto at = [&](int k) -> int& { return tour[((from + k) % m + m) % m]; };
  auto layer = [&](int k) -> const std::vector<int>& {
    return instance.cluster(instance.cluster_of(at(k)));
  };
  const int before = at(-1), after = at(len);
  double old_cost = instance.Cost(before, at(0)) + instance.Cost(at(len - 1), after);
  for (int k = 0; k + 1 < len; ++k) old_cost += instance.Cost(at(k), at(k + 1));
  std::vector<int> offset(len + 1, 0);
  for (int k = 0; k < len; ++k) offset[k + 1] = offset[k] + static_cast<int>(layer(k).size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(offset[len]);
  std::vector<int> parent(offset[len], -1);
  const std::vector<int>& l0 = layer(0);
  for (std::size_t j = 0; j < l0.size(); ++j) dist[j] = instance.Cost(before, l0[j]);
  for (int k = 1; k < len; ++k) {
    const std::vector<int>& prev = layer(k - 1);
    const std::vector<int>& cur = layer(k);
    for (std::size_t j = 0; j < cur.size(); ++j) {
      double b = kInf;
      int arg = -1;
      for (std::size_t i = 0; i < prev.size(); ++i) {
        const double c = dist[offset[k - 1] + i] + instance.Cost(prev[i], cur[j]);
        if (c < b) b = c, arg = static_cast<int>(i);
      }
      dist[offset[k] + j] = b;
      parent[offset[k] + j] = arg;
    }
  }
  const std::vector<int>& last = layer(len - 1);
  double b = kInf;
  int j = -1;
  for (std::size_t i = 0; i < last.size(); ++i) {
    const double c = dist[offset[len - 1] + i] + instance.Cost(last[i], after);
    if (c < b) b = c, j = static_cast<int>(i);
  }
  if (!(b < old_cost)) return 0.0;
  for (int k = len - 1; k >= 0; --k) {
    const int w = layer(k)[j];
    at(k) = w;
    j = parent[offset[k] + j];
  }
  return old_cost - b;
}

}  // namespace internal
}  // namespace manitour::gtsp
