// Nearest clusters of every cluster, the candidate lists of the local search and the insertion.
#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/common/demand.h"
#include "planner/gtsp/search_internal.h"

namespace manitour::gtsp::internal {

ClusterCentroids ComputeClusterCentroids(const Instance& inst) {
  const int m = inst.num_clusters();
  const std::vector<double>& xy = inst.points();
  MANITOUR_DEMAND(xy.size() == 2 * static_cast<std::size_t>(inst.num_vertices()));
  ClusterCentroids out;
  out.x.assign(m, 0.0);
  out.y.assign(m, 0.0);
  out.lo_x = out.lo_y = std::numeric_limits<double>::infinity();
  out.hi_x = out.hi_y = -out.lo_x;
  for (int c = 0; c < m; ++c) {
    for (int v : inst.cluster(c)) out.x[c] += xy[2 * v], out.y[c] += xy[2 * v + 1];
    out.x[c] /= static_cast<double>(inst.cluster(c).size());
    out.y[c] /= static_cast<double>(inst.cluster(c).size());
    out.lo_x = std::min(out.lo_x, out.x[c]), out.hi_x = std::max(out.hi_x, out.x[c]);
    out.lo_y = std::min(out.lo_y, out.y[c]), out.hi_y = std::max(out.hi_y, out.y[c]);
  }
  return out;
}

namespace {

// The quadrant (0–3) of a point at (dx, dy) from a cluster's centroid: +1 east (dx ≥ 0), +2 north.
int Quadrant(double dx, double dy) { return (dx >= 0.0 ? 1 : 0) + (dy >= 0.0 ? 2 : 0); }

// The k clusters of `order` (all clusters but `a`, nearest first) kept for `a`: the k/2 nearest,
// then, round robin over the four quadrants around a's centroid, the nearest of each quadrant not
// yet kept (LKH's quadrant candidates). On clumped points (759fl3795) the nearest clusters all lie
// in the clump, and the moves between clumps would never be tried.
void QuadrantSelection(int a, const std::vector<int>& order, const ClusterCentroids& centroids,
                       int k, std::vector<char>& taken, int* out) {
  const int size = static_cast<int>(order.size());
  int count = 0;
  for (; count < k / 2; ++count) out[count] = order[count], taken[order[count]] = 1;
  auto quadrant = [&](int b) {
    return Quadrant(centroids.x[b] - centroids.x[a], centroids.y[b] - centroids.y[a]);
  };
  int cursor[4] = {k / 2, k / 2, k / 2, k / 2};
  while (count < k) {
    bool any = false;
    for (int q = 0; q < 4 && count < k; ++q) {
      int& i = cursor[q];
      while (i < size && (taken[order[i]] || quadrant(order[i]) != q)) ++i;
      if (i == size) continue;
      any = true;
      out[count++] = order[i];
      taken[order[i]] = 1;
    }
    if (!any) break;
  }
  for (int i = 0; i < count; ++i) taken[out[i]] = 0;
  MANITOUR_DEMAND(count == k);
}

// The k nearest clusters of every cluster by the planar distance between cluster centroids, from
// a uniform grid of about two centroids per cell searched in growing rings: O(m·k) for spread
// points.
ClusterNeighbors GridNeighbors(const Instance& inst, int k, const Deadline& deadline) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  ClusterNeighbors out;
  const int m = inst.num_clusters();
  const ClusterCentroids centroids = ComputeClusterCentroids(inst);
  const std::vector<double>&cx = centroids.x, &cy = centroids.y;
  const double lo_x = centroids.lo_x, lo_y = centroids.lo_y, hi_x = centroids.hi_x,
               hi_y = centroids.hi_y;
  const int side = std::max(1, static_cast<int>(std::sqrt(m / 2.0)));
  const double span = std::max({hi_x - lo_x, hi_y - lo_y, 1e-12});
  const double cell = span / side * (1.0 + 1e-9);
  auto cell_of = [&](double v, double lo) {
    return std::min(side - 1, static_cast<int>((v - lo) / cell));
  };
  // Counting sort of the clusters into cells.
  std::vector<int> start(static_cast<std::size_t>(side) * side + 1, 0), items(m);
  std::vector<int> home(m);
  for (int c = 0; c < m; ++c) {
    home[c] = cell_of(cy[c], lo_y) * side + cell_of(cx[c], lo_x);
    ++start[home[c] + 1];
  }
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int c = 0; c < m; ++c) items[fill[home[c]]++] = c;

  std::vector<int> list(static_cast<std::size_t>(m) * k);
  std::vector<std::pair<double, int>> found;
  // With quadrant lists, the rings grow until each quadrant has two centroids within reach (or all
  // rings are seen): the quadrants' nearest are then among those seen. An empty quadrant (a
  // cluster on the border) costs a scan of the grid: O(m²) in the worst case, as the exact lists.
  const bool quadrants = m > kSingleWalkClusters && k >= 4;
  std::vector<char> taken(quadrants ? m : 0, 0);
  std::vector<int> order;
  for (int a = 0; a < m; ++a) {
    if ((a & 255) == 255 && deadline.Expired()) return out;
    const int gx = home[a] % side, gy = home[a] / side;
    found.clear();
    // The two nearest squared distances seen in each quadrant around a.
    double near1[4], near2[4];
    std::fill(near1, near1 + 4, kInf);
    std::fill(near2, near2 + 4, kInf);
    bool nearest_known = false;
    // Ring r holds the cells at Chebyshev distance r; after ring r every centroid closer than
    // r·cell has been seen.
    for (int r = 0; r < 2 * side; ++r) {
      for (int y = gy - r; y <= gy + r; ++y) {
        if (y < 0 || y >= side) continue;
        const bool edge = y == gy - r || y == gy + r;
        for (int x = gx - r; x <= gx + r; x += edge ? 1 : 2 * r) {
          if (x >= 0 && x < side) {
            const int g = y * side + x;
            for (int i = start[g]; i < start[g + 1]; ++i) {
              const int b = items[i];
              if (b == a) continue;
              const double dx = cx[b] - cx[a], dy = cy[b] - cy[a];
              const double d2 = dx * dx + dy * dy;
              found.emplace_back(d2, b);
              if (quadrants) {
                const int q = Quadrant(dx, dy);
                if (d2 < near1[q]) {
                  near2[q] = near1[q], near1[q] = d2;
                } else if (d2 < near2[q]) {
                  near2[q] = d2;
                }
              }
            }
          }
          if (r == 0) break;
        }
      }
      const double r2 = (r * cell) * (r * cell);
      if (!nearest_known && static_cast<int>(found.size()) >= k) {
        std::nth_element(found.begin(), found.begin() + (k - 1), found.end());
        nearest_known = found[k - 1].first <= r2;  // stays true on the next rings
      }
      if (nearest_known &&
          (!quadrants || (near2[0] <= r2 && near2[1] <= r2 && near2[2] <= r2 && near2[3] <= r2))) {
        break;
      }
    }
    if (quadrants) {
      std::sort(found.begin(), found.end());
      order.clear();
      for (const auto& f : found) order.push_back(f.second);
      QuadrantSelection(a, order, centroids, k, taken, &list[static_cast<std::size_t>(a) * k]);
      continue;
    }
    std::partial_sort(found.begin(), found.begin() + k, found.end());
    for (int i = 0; i < k; ++i) list[static_cast<std::size_t>(a) * k + i] = found[i].second;
  }
  out.k = k;
  out.list = std::move(list);
  return out;
}

}  // namespace

ClusterNeighbors ComputeNeighbors(const Instance& inst, int k, const Deadline& deadline) {
  ClusterNeighbors out;
  const int m = inst.num_clusters();
  const int n = inst.num_vertices();
  k = std::min(k, m - 1);
  if (k <= 0) return out;
  const double nn = static_cast<double>(n) * n, mm = static_cast<double>(m) * m;
  // Exact lists cost n² arc evaluations: a stored matrix up to 3·10⁷, costs computed on demand (a
  // plan above 3,000 configurations) up to 4·10⁶ — beyond, one vertex per cluster (m² evaluations)
  // so that the lists are not cut short by the time cap (the plan would depend on the clock).
  const bool exact = inst.dense() ? nn <= 3e7 : nn <= 4e6;
  if (!exact && !inst.points().empty()) return GridNeighbors(inst, k, deadline);
  if (!exact && mm > 4e8) return out;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<int> list(static_cast<std::size_t>(m) * k);
  std::vector<double> row(m);
  std::vector<int> idx(m);
  // Above kSingleWalkClusters clusters with points, half of the lists come from the quadrants.
  const bool quadrants = m > kSingleWalkClusters && !inst.points().empty() && k >= 4;
  const ClusterCentroids centroids = quadrants ? ComputeClusterCentroids(inst) : ClusterCentroids{};
  std::vector<char> taken(quadrants ? m : 0, 0);
  for (int a = 0; a < m; ++a) {
    if ((a & 63) == 63 && deadline.Expired()) return out;
    std::fill(row.begin(), row.end(), kInf);
    if (exact) {
      for (int u : inst.cluster(a)) {
        for (int v = 0; v < n; ++v) {
          const int b = inst.cluster_of(v);
          const double d =
              inst.symmetric() ? inst.Cost(u, v) : std::min(inst.Cost(u, v), inst.Cost(v, u));
          if (d < row[b]) row[b] = d;
        }
      }
    } else {
      const int u = inst.cluster(a)[0];
      for (int b = 0; b < m; ++b) {
        const int v = inst.cluster(b)[0];
        row[b] = inst.symmetric() ? inst.Cost(u, v) : std::min(inst.Cost(u, v), inst.Cost(v, u));
      }
    }
    row[a] = kInf;
    for (int b = 0; b < m; ++b) idx[b] = b;
    auto nearer = [&](int x, int y) { return row[x] < row[y] || (row[x] == row[y] && x < y); };
    if (quadrants) {
      std::swap(idx[a], idx[m - 1]);  // a itself (row[a] = ∞) is not a candidate
      idx.pop_back();
      std::sort(idx.begin(), idx.end(), nearer);
      QuadrantSelection(a, idx, centroids, k, taken, &list[static_cast<std::size_t>(a) * k]);
      idx.push_back(0);
      continue;
    }
    std::partial_sort(idx.begin(), idx.begin() + k, idx.end(), nearer);
    std::copy(idx.begin(), idx.begin() + k, list.begin() + static_cast<std::size_t>(a) * k);
  }
  out.k = k;
  out.list = std::move(list);
  return out;
}

}  // namespace manitour::gtsp::internal
