#include "planner/gtsp/transform.h"

#include <cmath>
#include <sstream>

#include "planner/common/demand.h"
#include "planner/common/error.h"

namespace manitour::gtsp {

MatrixTsp NoonBean(const Instance& instance) {
  const int n = instance.num_vertices();
  const int m = instance.num_clusters();
  int64_t max_abs = 0;
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      if (u == v || instance.cluster_of(u) == instance.cluster_of(v)) continue;
      const double c = instance.Cost(u, v);
      if (c != std::round(c) || c < 0.0) {
        throw InputError("Noon-Bean transform: cost " + std::to_string(u + 1) + " -> " +
                         std::to_string(v + 1) + " is " + std::to_string(c) +
                         ", expected a non-negative integer");
      }
      max_abs = std::max(max_abs, static_cast<int64_t>(c));
    }
  }
  // next(x): the vertex after x on its cluster's zero-cost cycle.
  std::vector<int> next(n);
  for (int c = 0; c < m; ++c) {
    const std::vector<int>& members = instance.cluster(c);
    for (std::size_t i = 0; i < members.size(); ++i) {
      next[members[i]] = members[(i + 1) % members.size()];
    }
  }
  const int64_t big = static_cast<int64_t>(m) * max_abs + 1;
  const int64_t inf = 2 * (static_cast<int64_t>(m) + 1) * big;
  MatrixTsp out;
  out.n = n;
  out.cost.assign(static_cast<std::size_t>(n) * n, inf);
  out.offset = static_cast<int64_t>(m) * big;
  for (int x = 0; x < n; ++x) {
    out.cost[static_cast<std::size_t>(x) * n + x] = 0;
    for (int w = 0; w < n; ++w) {
      if (x == w) continue;
      if (instance.cluster_of(x) == instance.cluster_of(w)) {
        if (w == next[x]) out.cost[static_cast<std::size_t>(x) * n + w] = 0;
      } else {
        out.cost[static_cast<std::size_t>(x) * n + w] =
            static_cast<int64_t>(instance.Cost(next[x], w)) + big;
      }
    }
  }
  return out;
}

MatrixTsp JonkerVolgenant(const MatrixTsp& atsp) {
  const int n = atsp.n;
  int64_t max_abs = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      if (i != j) max_abs = std::max(max_abs, std::abs(atsp.At(i, j)));
  }
  const int64_t big = static_cast<int64_t>(n) * max_abs + 1;
  const int64_t inf = 2 * (static_cast<int64_t>(n) + 1) * big;
  MatrixTsp out;
  out.n = 2 * n;
  out.cost.assign(static_cast<std::size_t>(out.n) * out.n, inf);
  out.offset = atsp.offset + static_cast<int64_t>(n) * big;
  auto set = [&](int a, int b, int64_t c) {
    out.cost[static_cast<std::size_t>(a) * out.n + b] = c;
    out.cost[static_cast<std::size_t>(b) * out.n + a] = c;
  };
  for (int i = 0; i < 2 * n; ++i) out.cost[static_cast<std::size_t>(i) * out.n + i] = 0;
  for (int i = 0; i < n; ++i) {
    set(i, n + i, 0);
    for (int j = 0; j < n; ++j) {
      if (i != j) set(n + i, j, atsp.At(i, j) + big);
    }
  }
  return out;
}

std::string FormatTsplib(const MatrixTsp& tsp, const std::string& name, bool symmetric) {
  std::ostringstream out;
  out << "NAME : " << name << "\nTYPE : " << (symmetric ? "TSP" : "ATSP")
      << "\nCOMMENT : written by manitour (cost offset " << tsp.offset << ")\nDIMENSION : " << tsp.n
      << "\nEDGE_WEIGHT_TYPE : EXPLICIT\nEDGE_WEIGHT_FORMAT : FULL_MATRIX\nEDGE_WEIGHT_SECTION\n";
  for (int i = 0; i < tsp.n; ++i) {
    for (int j = 0; j < tsp.n; ++j) out << (j ? " " : "") << tsp.At(i, j);
    out << "\n";
  }
  out << "EOF\n";
  return out.str();
}

bool NoonBeanTourToGtsp(const Instance& instance, const std::vector<int>& atsp_tour,
                        Tour& gtsp_tour) {
  const int n = static_cast<int>(atsp_tour.size());
  MANITOUR_DEMAND(n == instance.num_vertices());
  gtsp_tour.clear();
  if (n == 0) return false;
  // Start at the beginning of a run: a vertex whose predecessor is in another cluster.
  int start = 0;
  for (int i = 0; i < n; ++i) {
    if (instance.cluster_of(atsp_tour[(i + n - 1) % n]) != instance.cluster_of(atsp_tour[i])) {
      start = i;
      break;
    }
  }
  std::vector<char> seen(instance.num_clusters(), 0);
  bool feasible = true;
  for (int k = 0; k < n; ++k) {
    const int i = (start + k) % n;
    const int v = atsp_tour[i];
    const int c = instance.cluster_of(v);
    if (k > 0 && instance.cluster_of(atsp_tour[(i + n - 1) % n]) == c) continue;
    if (seen[c]) {
      feasible = false;
      continue;
    }
    seen[c] = 1;
    gtsp_tour.push_back(v);
  }
  return feasible && static_cast<int>(gtsp_tour.size()) == instance.num_clusters();
}

bool JonkerVolgenantTourToAtsp(int atsp_n, const std::vector<int>& stsp_tour,
                               std::vector<int>& atsp_tour) {
  atsp_tour.clear();
  const int len = static_cast<int>(stsp_tour.size());
  if (len != 2 * atsp_n) return false;
  // Find an orientation in which every in-copy i is followed by its out-copy n + i.
  for (int dir : {1, -1}) {
    for (int offset = 0; offset < 2; ++offset) {
      atsp_tour.clear();
      bool ok = true;
      for (int k = 0; k < atsp_n && ok; ++k) {
        const int a = stsp_tour[((offset + dir * 2 * k) % len + len) % len];
        const int b = stsp_tour[((offset + dir * (2 * k + 1)) % len + len) % len];
        ok = a < atsp_n && b == a + atsp_n;
        if (ok) atsp_tour.push_back(a);
      }
      if (ok) return true;
    }
  }
  atsp_tour.clear();
  return false;
}

}  // namespace manitour::gtsp
