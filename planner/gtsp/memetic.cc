// The memetic layer (Gutin & Karapetyan 2010): ordered crossover on cluster sequences and a
// population of distinct local optima.
#include <algorithm>
#include <cmath>

#include "planner/common/demand.h"
#include "planner/gtsp/search_internal.h"

namespace manitour::gtsp::internal {

Tour OrderedCrossover(const Instance& inst, const Tour& a, const Tour& b, std::mt19937_64& rng) {
  const int m = static_cast<int>(a.size());
  MANITOUR_DEMAND(static_cast<int>(b.size()) == m);
  if (m < 3) return a;
  // Segment a[i .. i + len - 1] (cyclic), 1 ≤ len ≤ m - 1.
  const int i = std::uniform_int_distribution<int>(0, m - 1)(rng);
  const int len = std::uniform_int_distribution<int>(1, m - 1)(rng);
  std::vector<char> taken(inst.num_clusters(), 0);
  Tour child;
  child.reserve(m);
  for (int k = 0; k < len; ++k) {
    const int v = a[(i + k) % m];
    child.push_back(v);
    taken[inst.cluster_of(v)] = 1;
  }
  // b from the cluster that follows the segment's last cluster there; on a symmetric instance b
  // is read in the direction in which more of its successions agree with a's.
  int dir = 1;
  if (inst.symmetric()) {
    std::vector<int> pos_a(inst.num_clusters());
    for (int k = 0; k < m; ++k) pos_a[inst.cluster_of(a[k])] = k;
    int forward = 0, backward = 0;
    for (int k = 0; k < m; ++k) {
      const int d = pos_a[inst.cluster_of(b[(k + 1) % m])] - pos_a[inst.cluster_of(b[k])];
      if (d == 1 || d == 1 - m) ++forward;
      if (d == -1 || d == m - 1) ++backward;
    }
    if (backward > forward) dir = -1;
  }
  const int last = inst.cluster_of(child.back());
  int j = 0;
  while (inst.cluster_of(b[j]) != last) ++j;
  for (int k = 1; k < m; ++k) {
    const int v = b[((j + dir * k) % m + m) % m];
    if (!taken[inst.cluster_of(v)]) {
      child.push_back(v);
      taken[inst.cluster_of(v)] = 1;
    }
  }
  MANITOUR_DEMAND(static_cast<int>(child.size()) == m);
  return child;
}

bool Population::Offer(const Tour& tour, double cost, std::size_t capacity) {
  for (const Member& x : members_) {
    if (std::fabs(x.cost - cost) <= eps_) return false;
  }
  if (members_.size() < capacity) {
    members_.push_back({tour, cost});
    return true;
  }
  auto worst = std::max_element(members_.begin(), members_.end(),
                                [](const Member& x, const Member& y) { return x.cost < y.cost; });
  if (cost >= worst->cost) return false;
  worst->tour = tour;
  worst->cost = cost;
  return true;
}

const Tour& Population::Tournament(std::mt19937_64& rng) const {
  MANITOUR_DEMAND(!members_.empty());
  std::uniform_int_distribution<std::size_t> pick(0, members_.size() - 1);
  const Member& x = members_[pick(rng)];
  const Member& y = members_[pick(rng)];
  return x.cost <= y.cost ? x.tour : y.tour;
}

void Population::KeepBest() {
  if (members_.empty()) return;
  auto best = std::min_element(members_.begin(), members_.end(),
                               [](const Member& x, const Member& y) { return x.cost < y.cost; });
  Member keep = *best;
  members_.clear();
  members_.push_back(std::move(keep));
}

}  // namespace manitour::gtsp::internal
