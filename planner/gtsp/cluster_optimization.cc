// The exact cluster optimisation: a shortest path through the layered graph of a fixed cluster
// order.
#include <limits>

#include "planner/common/demand.h"
#include "planner/gtsp/search_internal.h"
#include "planner/gtsp/solver.h"

namespace manitour::gtsp {

namespace {

// Shortest path `source` → one vertex of each of layer(0), …, layer(count − 1), in that order →
// `sink`, by dynamic programming over the layers. `offset[k]` is where layer k starts in the
// scratch arrays `dist` and `parent` (sized Σ |layer|). Returns the cost, and the chosen vertices
// in `pick`.
template <class Layer>
double LayeredPath(const Instance& instance, int source, int count, const Layer& layer, int sink,
                   const std::vector<int>& offset, std::vector<double>& dist,
                   std::vector<int>& parent, std::vector<int>& pick) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::vector<int>& l0 = layer(0);
  for (std::size_t j = 0; j < l0.size(); ++j) dist[offset[0] + j] = instance.Cost(source, l0[j]);
  for (int k = 1; k < count; ++k) {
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
  const std::vector<int>& last = layer(count - 1);
  double b = kInf;
  int j = -1;
  for (std::size_t i = 0; i < last.size(); ++i) {
    const double c = dist[offset[count - 1] + i] + instance.Cost(last[i], sink);
    if (c < b) b = c, j = static_cast<int>(i);
  }
  MANITOUR_DEMAND(j >= 0);
  pick.resize(count);
  for (int k = count - 1; k >= 0; --k) {
    pick[k] = layer(k)[j];
    j = parent[offset[k] + j];
  }
  return b;
}

}  // namespace

double OptimizeVertices(const Instance& instance, Tour& tour) {
  const int m = static_cast<int>(tour.size());
  if (m < 2) return 0.0;
  // Start the layers at the smallest cluster: one shortest path per vertex s of it, through the
  // other clusters in tour order and back to s.
  int start = 0;
  for (int i = 1; i < m; ++i) {
    if (instance.cluster(instance.cluster_of(tour[i])).size() <
        instance.cluster(instance.cluster_of(tour[start])).size()) {
      start = i;
    }
  }
  auto layer = [&](int k) -> const std::vector<int>& {  // the k-th cluster after the start
    return instance.cluster(instance.cluster_of(tour[(start + 1 + k) % m]));
  };
  std::vector<int> offset(m, 0);
  for (int k = 0; k + 1 < m; ++k) offset[k + 1] = offset[k] + static_cast<int>(layer(k).size());
  std::vector<double> dist(offset[m - 1]);
  std::vector<int> parent(offset[m - 1], -1), pick, best_pick;
  double best = std::numeric_limits<double>::infinity();
  int best_s = -1;
  for (int s : instance.cluster(instance.cluster_of(tour[start]))) {
    const double c = LayeredPath(instance, s, m - 1, layer, s, offset, dist, parent, pick);
    if (c < best) {
      best = c;
      best_s = s;
      best_pick.swap(pick);
    }
  }
  MANITOUR_DEMAND(best_s >= 0);
  tour[start] = best_s;
  for (int k = 0; k + 1 < m; ++k) tour[(start + 1 + k) % m] = best_pick[k];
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
  std::vector<int> offset(len, 0);
  for (int k = 0; k + 1 < len; ++k) offset[k + 1] = offset[k] + static_cast<int>(layer(k).size());
  std::vector<double> dist(offset[len - 1] + layer(len - 1).size());
  std::vector<int> parent(dist.size(), -1), pick;
  const double b = LayeredPath(instance, before, len, layer, after, offset, dist, parent, pick);
  if (!(b < old_cost)) return 0.0;
  for (int k = 0; k < len; ++k) at(k) = pick[k];
  return old_cost - b;
}

}  // namespace internal
}  // namespace manitour::gtsp
