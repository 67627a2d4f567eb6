// First tours of the heuristic solver: randomised cheapest insertion, and for large instances a
// space-filling-curve (or nearest-neighbour) order followed by the exact vertex choice.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "planner/common/demand.h"
#include "planner/gtsp/search_internal.h"
#include "planner/gtsp/solver.h"

namespace manitour::gtsp::internal {
namespace {

// Index of cell (x, y) of a 2^order × 2^order grid along the Hilbert curve.
uint64_t HilbertIndex(uint32_t x, uint32_t y, int order) {
  uint64_t d = 0;
  for (uint32_t s = 1u << (order - 1); s > 0; s >>= 1) {
    const uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = s - 1 - (x & (s - 1));
        y = s - 1 - (y & (s - 1));
      }
      std::swap(x, y);
    }
  }
  return d;
}

// Clusters along a Hilbert curve through their centroids.
std::vector<int> HilbertOrder(const Instance& inst) {
  const int m = inst.num_clusters();
  const ClusterCentroids centroids = ComputeClusterCentroids(inst);
  const std::vector<double>&cx = centroids.x, &cy = centroids.y;
  const double lo_x = centroids.lo_x, lo_y = centroids.lo_y, hi_x = centroids.hi_x,
               hi_y = centroids.hi_y;
  constexpr int kOrder = 16;
  const double span = std::max({hi_x - lo_x, hi_y - lo_y, 1e-12});
  const double scale = ((1u << kOrder) - 1) / span;
  std::vector<std::pair<uint64_t, int>> key(m);
  for (int c = 0; c < m; ++c) {
    key[c] = {HilbertIndex(static_cast<uint32_t>((cx[c] - lo_x) * scale),
                           static_cast<uint32_t>((cy[c] - lo_y) * scale), kOrder),
              c};
  }
  std::sort(key.begin(), key.end());
  std::vector<int> order(m);
  for (int i = 0; i < m; ++i) order[i] = key[i].second;
  return order;
}

// Greedy walk: from the current cluster to its nearest unvisited candidate, else to the
// unvisited cluster whose first vertex is nearest (a scan).
std::vector<int> NearestNeighbourOrder(const Instance& inst, const ClusterNeighbors& nb,
                                       const Deadline& deadline) {
  const int m = inst.num_clusters();
  std::vector<char> used(m, 0);
  std::vector<int> order;
  order.reserve(m);
  int c = 0;
  for (;;) {
    used[c] = 1;
    order.push_back(c);
    if (static_cast<int>(order.size()) == m) break;
    int next = -1;
    if (!nb.empty()) {
      const int* near = nb.of(c);
      for (int i = 0; i < nb.k && next < 0; ++i) {
        if (!used[near[i]]) next = near[i];
      }
    }
    if (next < 0) {
      if (deadline.Expired()) {
        for (int d = 0; d < m; ++d) {
          if (!used[d]) order.push_back(d);
        }
        break;
      }
      const int u = inst.cluster(c)[0];
      double best = std::numeric_limits<double>::infinity();
      for (int d = 0; d < m; ++d) {
        if (used[d]) continue;
        const double cost = inst.Cost(u, inst.cluster(d)[0]);
        if (cost < best) best = cost, next = d;
      }
    }
    c = next;
  }
  return order;
}

}  // namespace

Tour Construct(const Instance& inst, const ClusterNeighbors& nb, std::mt19937_64& rng,
               const Deadline& deadline) {
  const int m = inst.num_clusters();
  std::vector<int> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  Tour tour;
  tour.reserve(m);
  std::vector<int> pos(m, -1);
  for (int i = 0; i < m; ++i) {
    if ((i & 15) == 15 && deadline.Expired()) {
      for (int j = i; j < m; ++j) tour.push_back(inst.cluster(order[j])[0]);
      break;
    }
    int w = -1, q = -1;
    BestInsertion(inst, &nb, &pos, tour, order[i], 0.0, rng, w, q);
    tour.insert(tour.begin() + (q + 1), w);
    for (std::size_t j = q + 1; j < tour.size(); ++j) {
      pos[inst.cluster_of(tour[j])] = static_cast<int>(j);
    }
  }
  MANITOUR_DEMAND(static_cast<int>(tour.size()) == m);
  return tour;
}

Tour ConstructLarge(const Instance& inst, const ClusterNeighbors& nb, const Deadline& deadline) {
  const std::vector<int> order =
      inst.points().empty() ? NearestNeighbourOrder(inst, nb, deadline) : HilbertOrder(inst);
  Tour tour;
  tour.reserve(order.size());
  for (int c : order) tour.push_back(inst.cluster(c)[0]);
  MANITOUR_DEMAND(static_cast<int>(tour.size()) == inst.num_clusters());
  if (!deadline.Expired()) OptimizeVertices(inst, tour);
  return tour;
}

}  // namespace manitour::gtsp::internal
