#include "planner/gtsp/instance.h"

#include <cmath>
#include <mutex>

#include "planner/common/demand.h"
#include "planner/common/error.h"

namespace manitour::gtsp {

// Direct-mapped cache of callback costs. Entries are guarded by striped mutexes, so threads share
// it.
struct Instance::Cache {
  struct Entry {
    uint64_t key = ~0ull;
    double value = 0.0;
  };
  static constexpr std::size_t kStripes = 64;
  explicit Cache(std::size_t entries) {
    std::size_t size = 2;
    shift = 63;
    while (size < entries) size <<= 1, --shift;
    table.resize(size);
  }
  std::vector<Entry> table;
  int shift = 63;  // slot = the top log2(size) bits of a Fibonacci hash
  std::mutex stripes[kStripes];
};

Instance::Instance(Instance&&) noexcept = default;
Instance& Instance::operator=(Instance&&) noexcept = default;
Instance::~Instance() = default;

void Instance::SetClusters(int n, std::vector<int> cluster_of_vertex) {
  if (n < 1)
    throw InputError("GTSP instance: expected at least 1 vertex, found " + std::to_string(n));
  if (static_cast<int>(cluster_of_vertex.size()) != n) {
    throw InputError("GTSP instance: cluster_of_vertex has " +
                     std::to_string(cluster_of_vertex.size()) +
                     " entries, expected n = " + std::to_string(n));
  }
  int m = 0;
  for (int v = 0; v < n; ++v) {
    const int c = cluster_of_vertex[v];
    if (c < 0 || c >= n) {
      throw InputError("GTSP instance: vertex " + std::to_string(v) + " has cluster " +
                       std::to_string(c) + ", expected an id in [0, n)");
    }
    m = std::max(m, c + 1);
  }
  clusters_.assign(m, {});
  for (int v = 0; v < n; ++v) clusters_[cluster_of_vertex[v]].push_back(v);
  for (int c = 0; c < m; ++c) {
    if (clusters_[c].empty()) {
      throw InputError("GTSP instance: cluster " + std::to_string(c) +
                       " has no vertex (cluster ids must be 0..m-1, each used)");
    }
  }
  n_ = n;
  cluster_of_ = std::move(cluster_of_vertex);
}

Instance Instance::Dense(int n, std::vector<int> cluster_of_vertex, std::vector<double> costs) {
  Instance inst;
  inst.SetClusters(n, std::move(cluster_of_vertex));
  const std::size_t nn = static_cast<std::size_t>(n) * n;
  if (costs.size() != nn) {
    throw InputError("GTSP instance: cost matrix has " + std::to_string(costs.size()) +
                     " entries, expected n*n = " + std::to_string(nn));
  }
  bool symmetric = true;
  for (int u = 0; u < n; ++u) {
    costs[static_cast<std::size_t>(u) * n + u] = 0.0;
    for (int v = 0; v < n; ++v) {
      const double c = costs[static_cast<std::size_t>(u) * n + v];
      if (!std::isfinite(c)) {
        throw InputError("GTSP instance: cost " + std::to_string(u) + " -> " + std::to_string(v) +
                         " is not finite");
      }
      if (v < u && c != costs[static_cast<std::size_t>(v) * n + u]) symmetric = false;
    }
  }
  inst.symmetric_ = symmetric;
  inst.matrix_ = std::move(costs);
  return inst;
}

void Instance::SetCost(int u, int v, double cost) {
  MANITOUR_DEMAND(dense() && u >= 0 && v >= 0 && u < n_ && v < n_ && u != v);
  if (!std::isfinite(cost)) {
    throw InputError("GTSP instance: cost " + std::to_string(u) + " -> " + std::to_string(v) +
                     " is not finite");
  }
  matrix_[static_cast<std::size_t>(u) * n_ + v] = cost;
  if (symmetric_) matrix_[static_cast<std::size_t>(v) * n_ + u] = cost;
}

Instance Instance::FromCallback(int n, std::vector<int> cluster_of_vertex, CostFn cost,
                                bool symmetric, std::size_t cache_entries) {
  if (!cost) throw InputError("GTSP instance: the cost callback is empty");
  Instance inst;
  inst.SetClusters(n, std::move(cluster_of_vertex));
  inst.fn_ = std::move(cost);
  inst.symmetric_ = symmetric;
  if (cache_entries > 0) inst.cache_ = std::make_unique<Cache>(cache_entries);
  return inst;
}

double Instance::CallbackCost(int u, int v) const {
  if (!cache_) return fn_(u, v);
  if (symmetric_ && u > v) std::swap(u, v);
  const uint64_t key = (static_cast<uint64_t>(u) << 32) | static_cast<uint32_t>(v);
  const std::size_t slot = static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> cache_->shift);
  std::mutex& lock = cache_->stripes[slot % Cache::kStripes];
  {
    std::lock_guard<std::mutex> guard(lock);
    const Cache::Entry& e = cache_->table[slot];
    if (e.key == key) return e.value;
  }
  const double value = fn_(u, v);
  std::lock_guard<std::mutex> guard(lock);
  cache_->table[slot] = {key, value};
  return value;
}

void Instance::SetPoints(std::vector<double> xy) {
  if (!xy.empty() && xy.size() != 2 * static_cast<std::size_t>(n_)) {
    throw InputError("GTSP instance: points has " + std::to_string(xy.size()) +
                     " values, expected 2 * n = " + std::to_string(2 * n_));
  }
  for (std::size_t i = 0; i < xy.size(); ++i) {
    if (!std::isfinite(xy[i])) {
      throw InputError("GTSP instance: point of vertex " + std::to_string(i / 2) +
                       " is not finite");
    }
  }
  points_ = std::move(xy);
}

std::string TourProblem(const Instance& instance, const Tour& tour) {
  const int m = instance.num_clusters();
  if (static_cast<int>(tour.size()) != m) {
    return "tour has " + std::to_string(tour.size()) + " vertices, expected one per cluster (" +
           std::to_string(m) + ")";
  }
  std::vector<int> seen(m, -1);
  for (int i = 0; i < m; ++i) {
    const int v = tour[i];
    if (v < 0 || v >= instance.num_vertices()) {
      return "tour entry " + std::to_string(i) + " is vertex " + std::to_string(v) +
             ", expected an id in [0, " + std::to_string(instance.num_vertices()) + ")";
    }
    const int c = instance.cluster_of(v);
    if (seen[c] >= 0) {
      return "cluster " + std::to_string(c) + " is visited twice (vertices " +
             std::to_string(tour[seen[c]]) + " and " + std::to_string(v) + ")";
    }
    seen[c] = i;
  }
  return "";
}

bool IsValidTour(const Instance& instance, const Tour& tour) {
  return TourProblem(instance, tour).empty();
}

double TourCost(const Instance& instance, const Tour& tour) {
  MANITOUR_DEMAND_MSG(IsValidTour(instance, tour), TourProblem(instance, tour).c_str());
  const std::size_t m = tour.size();
  if (m < 2) return 0.0;
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < m; ++i) total += instance.Cost(tour[i], tour[i + 1]);
  return total + instance.Cost(tour[m - 1], tour[0]);
}

}  // namespace manitour::gtsp
