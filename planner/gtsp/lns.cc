// Removal and insertion operators of the large-neighbourhood search.
#include <algorithm>
#include <limits>
#include <numeric>

#include "planner/common/demand.h"
#include "planner/gtsp/search_internal.h"

namespace manitour::gtsp::internal {

// Cheapest place for cluster c in `tour`: returns the delta, the vertex and the edge index q
// (insert after position q). An empty tour takes any vertex.
double BestInsertion(const Instance& inst, const ClusterNeighbors* nb, const std::vector<int>* pos,
                     const Tour& tour, int c, double noise, std::mt19937_64& rng, int& best_w,
                     int& best_q) {
  const std::vector<int>& members = inst.cluster(c);
  const int len = static_cast<int>(tour.size());
  best_w = members[0];
  best_q = -1;
  if (len == 0) {
    best_w = members[std::uniform_int_distribution<std::size_t>(0, members.size() - 1)(rng)];
    return 0.0;
  }
  double best = std::numeric_limits<double>::infinity();
  std::uniform_real_distribution<double> factor(1.0 - noise, 1.0 + noise);
  auto try_edge = [&](int q) {
    const int x = tour[q], y = tour[q + 1 == len ? 0 : q + 1];
    const double dxy = len == 1 ? 0.0 : inst.Cost(x, y);
    for (int w : members) {
      double d = inst.Cost(x, w) + inst.Cost(w, y) - dxy;
      if (noise > 0.0) d *= factor(rng);
      if (d < best) best = d, best_w = w, best_q = q;
    }
  };
  if (nb && !nb->empty() && len >= 3) {
    const int* near = nb->of(c);
    for (int i = 0; i < nb->k; ++i) {
      const int q = (*pos)[near[i]];
      if (q < 0) continue;
      try_edge(q == 0 ? len - 1 : q - 1);
      try_edge(q);
    }
    if (best_q >= 0) return best;
  }
  for (int q = 0; q < len; ++q) try_edge(q);
  return best;
}

void RemoveClusters(const Instance& inst, Removal how, int k, std::mt19937_64& rng, Tour& tour,
                    std::vector<int>& removed) {
  const int m = static_cast<int>(tour.size());
  k = std::clamp(k, 0, m - 1);
  removed.clear();
  if (k == 0) return;
  std::vector<char> drop(m, 0);
  switch (how) {
    case Removal::kSegment: {
      const int start = std::uniform_int_distribution<int>(0, m - 1)(rng);
      for (int i = 0; i < k; ++i) drop[(start + i) % m] = 1;
      break;
    }
    case Removal::kWorst: {
      // Largest removal gains, each scaled by a random factor in [1, 2).
      std::uniform_real_distribution<double> factor(1.0, 2.0);
      std::vector<std::pair<double, int>> score(m);
      for (int i = 0; i < m; ++i) {
        const int a = tour[(i + m - 1) % m], v = tour[i], b = tour[(i + 1) % m];
        const double gain = inst.Cost(a, v) + inst.Cost(v, b) - inst.Cost(a, b);
        score[i] = {-gain * factor(rng), i};
      }
      std::nth_element(score.begin(), score.begin() + (k - 1), score.end());
      for (int i = 0; i < k; ++i) drop[score[i].second] = 1;
      break;
    }
    case Removal::kRelated: {
      // The k clusters whose vertices are closest to that of a random seed cluster (Shaw).
      const int seed = std::uniform_int_distribution<int>(0, m - 1)(rng);
      const int s = tour[seed];
      std::vector<std::pair<double, int>> score(m);
      for (int i = 0; i < m; ++i) {
        score[i] = {i == seed ? -1.0 : inst.Cost(s, tour[i]) + inst.Cost(tour[i], s), i};
      }
      std::nth_element(score.begin(), score.begin() + (k - 1), score.end());
      for (int i = 0; i < k; ++i) drop[score[i].second] = 1;
      break;
    }
    case Removal::kRandom:
    case Removal::kCount: {
      std::vector<int> idx(m);
      std::iota(idx.begin(), idx.end(), 0);
      for (int i = 0; i < k; ++i) {
        const int j = std::uniform_int_distribution<int>(i, m - 1)(rng);
        std::swap(idx[i], idx[j]);
        drop[idx[i]] = 1;
      }
      break;
    }
  }
  Tour kept;
  kept.reserve(m - k);
  for (int i = 0; i < m; ++i) {
    if (drop[i])
      removed.push_back(inst.cluster_of(tour[i]));
    else
      kept.push_back(tour[i]);
  }
  tour.swap(kept);
}

void InsertClusters(const Instance& inst, const ClusterNeighbors& nb, Insertion how,
                    std::mt19937_64& rng, Tour& tour, std::vector<int> removed) {
  std::shuffle(removed.begin(), removed.end(), rng);
  const double noise = how == Insertion::kNoisy ? 0.15 : 0.0;
  std::vector<int> pos(inst.num_clusters(), -1);
  for (std::size_t i = 0; i < tour.size(); ++i) pos[inst.cluster_of(tour[i])] = static_cast<int>(i);
  for (int c : removed) {
    int w = -1, q = -1;
    BestInsertion(inst, &nb, &pos, tour, c, noise, rng, w, q);
    tour.insert(tour.begin() + (q + 1), w);
    for (std::size_t i = q + 1; i < tour.size(); ++i) {
      pos[inst.cluster_of(tour[i])] = static_cast<int>(i);
    }
  }
}

}  // namespace manitour::gtsp::internal
