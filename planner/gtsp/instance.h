#pragma once
/// @file
/// A Generalized TSP instance (thesis §6.2): n vertices partitioned into m clusters, with symmetric
/// or asymmetric arc costs given by an oracle — a dense n×n matrix where it fits, or a callback
/// (with an optional cache) where it does not. A tour visits every cluster exactly once, through
/// one vertex.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace manitour::gtsp {

/// A GTSP tour: the visited vertices (0-based ids) in visiting order, exactly one per cluster. The
/// tour is a cycle: the last vertex is followed by the first.
using Tour = std::vector<int>;

/// Costs of the arcs u → v, an immutable description shared (const&) by solvers and threads.
class Instance {
 public:
  /// Arc cost u → v (0 ≤ u, v < n, u ≠ v). Must be finite, deterministic and thread-safe.
  using CostFn = std::function<double(int u, int v)>;

  /// A dense instance. `cluster_of_vertex[v]` ∈ [0, m) is the cluster of vertex v; every cluster id
  /// in [0, m) must be used. `costs` is row-major n×n: costs[u * n + v] is the cost of u → v (the
  /// diagonal is ignored). Symmetry is detected from the matrix.
  /// @throws InputError on sizes that do not match, an unused cluster id, or a non-finite cost.
  static Instance Dense(int n, std::vector<int> cluster_of_vertex, std::vector<double> costs);

  /// An instance whose costs are computed on demand by `cost`. `symmetric` promises
  /// cost(u, v) == cost(v, u). With `cache_entries` > 0, computed costs are kept in a direct-mapped
  /// cache of about that many entries (16 bytes each), shared by threads; use it when `cost` is
  /// expensive (a metric over configurations), not when it is a few flops.
  /// @throws InputError on an unused cluster id or sizes that do not match.
  static Instance FromCallback(int n, std::vector<int> cluster_of_vertex, CostFn cost,
                               bool symmetric, std::size_t cache_entries = 0);

  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;
  Instance(Instance&&) noexcept;
  Instance& operator=(Instance&&) noexcept;
  ~Instance();

  int num_vertices() const { return n_; }
  int num_clusters() const { return static_cast<int>(clusters_.size()); }
  /// Cluster of vertex v, in [0, m).
  int cluster_of(int v) const { return cluster_of_[v]; }
  /// Vertices of cluster c, ascending.
  const std::vector<int>& cluster(int c) const { return clusters_[c]; }
  const std::vector<int>& cluster_of_vertex() const { return cluster_of_; }
  bool symmetric() const { return symmetric_; }
  bool dense() const { return !matrix_.empty(); }

  /// Cost of the arc u → v (0 if u == v).
  double Cost(int u, int v) const {
    if (!matrix_.empty()) return matrix_[static_cast<std::size_t>(u) * n_ + v];
    return u == v ? 0.0 : CallbackCost(u, v);
  }

  /// Changes the cost of the arc u → v of a dense instance (u ≠ v), and of v → u too when the
  /// instance is symmetric (it stays so). For a caller whose costs changed at a few vertices
  /// (motion feedback's lazy checks): cheaper than building the instance again. Not while a
  /// solver reads the instance; calls for distinct arcs may run concurrently.
  /// @throws InputError on a non-finite cost.
  void SetCost(int u, int v, double cost);
  /// Optional name (e.g. the GTSP-LIB NAME), for reports.
  std::string name;

  /// Optional planar positions of the vertices (x, y per vertex, e.g. GTSP-LIB coordinates): a
  /// hint for the candidate lists and the construction of large instances; costs still come from
  /// the matrix or the oracle. Empty, or 2·n finite values.
  /// @throws InputError on another size or a non-finite value.
  void SetPoints(std::vector<double> xy);
  /// The positions given by SetPoints(): xy[2v], xy[2v + 1]; empty if none.
  const std::vector<double>& points() const { return points_; }

 private:
  Instance() = default;
  void SetClusters(int n, std::vector<int> cluster_of_vertex);
  double CallbackCost(int u, int v) const;

  struct Cache;
  int n_ = 0;
  bool symmetric_ = true;
  std::vector<int> cluster_of_;
  std::vector<std::vector<int>> clusters_;
  std::vector<double> matrix_;
  std::vector<double> points_;
  CostFn fn_;
  std::unique_ptr<Cache> cache_;
};

/// Why a tour is not a valid GTSP tour of `instance`, or "" if it is (m entries, each a vertex id
/// in [0, n), every cluster exactly once).
std::string TourProblem(const Instance& instance, const Tour& tour);
/// True iff TourProblem(instance, tour) is empty.
bool IsValidTour(const Instance& instance, const Tour& tour);
/// Length of the closed tour: Σ cost(t[i] → t[i+1 mod m]); 0 for a tour of one vertex.
/// The tour must be valid (checked with MANITOUR_DEMAND).
double TourCost(const Instance& instance, const Tour& tour);

}  // namespace manitour::gtsp
