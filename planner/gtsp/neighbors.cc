// Nearest clusters of every cluster, the candidate lists of the local search and the insertion.
#include <algorithm>
#include <limits>

#include "planner/gtsp/search_internal.h"

namespace manitour::gtsp::internal {

ClusterNeighbors ComputeNeighbors(const Instance& inst, int k, const Deadline& deadline) {
  ClusterNeighbors out;
  const int m = inst.num_clusters();
  const int n = inst.num_vertices();
  k = std::min(k, m - 1);
  if (k <= 0) return out;
  const double nn = static_cast<double>(n) * n, mm = static_cast<double>(m) * m;
  const bool exact = nn <= 3e7;
  if (!exact && mm > 4e8) return out;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<int> list(static_cast<std::size_t>(m) * k);
  std::vector<double> row(m);
  std::vector<int> idx(m);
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
    std::partial_sort(idx.begin(), idx.begin() + k, idx.end(),
                      [&](int x, int y) { return row[x] < row[y] || (row[x] == row[y] && x < y); });
    std::copy(idx.begin(), idx.begin() + k, list.begin() + static_cast<std::size_t>(a) * k);
  }
  out.k = k;
  out.list = std::move(list);
  return out;
}

}  // namespace manitour::gtsp::internal
