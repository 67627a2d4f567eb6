#pragma once
/// @file
/// Internals of the heuristic solver (not a public API): the deadline, the local search over the
/// cluster order with vertex re-selection, and the removal / insertion operators of the LNS.
#include <atomic>
#include <chrono>
#include <random>
#include <vector>

#include "planner/gtsp/instance.h"

namespace manitour::gtsp::internal {

/// A wall-clock deadline plus an optional shared stop flag (set when another thread hit the
/// target).
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  Deadline(Clock::time_point end, const std::atomic<bool>* stop) : end_(end), stop_(stop) {}
  bool Expired() const {
    return (stop_ && stop_->load(std::memory_order_relaxed)) || Clock::now() >= end_;
  }

 private:
  Clock::time_point end_;
  const std::atomic<bool>* stop_;
};

/// The `k` nearest clusters of every cluster, by the cheapest arc between their vertices in either
/// direction (exact when n² is small, else between the first vertices of the clusters). Empty when
/// the instance is too large for it (then the moves scan the whole tour).
struct ClusterNeighbors {
  int k = 0;
  std::vector<int> list;  ///< list[c * k + i]: the i-th nearest cluster of c
  bool empty() const { return k == 0; }
  const int* of(int c) const { return &list[static_cast<std::size_t>(c) * k]; }
};
ClusterNeighbors ComputeNeighbors(const Instance& instance, int k, const Deadline& deadline);

/// Local search over a tour: cluster re-insertion with the best vertex (GLNS "move"), 2-opt (with
/// prefix sums, so asymmetric costs are exact), or-opt of 2–3 clusters in both orientations, and
/// the exact cluster optimisation, driven by a queue of "dirty" clusters (don't-look bits).
class LocalSearch {
 public:
  LocalSearch(const Instance& instance, const ClusterNeighbors& neighbors);
  /// Improves `tour` in place to a local optimum (or until the deadline). Moves start from the
  /// clusters in `dirty` (all clusters if `dirty` is empty). Never makes the tour worse.
  void Run(Tour& tour, const std::vector<int>& dirty, const Deadline& deadline);

 private:
  bool TryReinsert(int p);
  bool TryTwoOpt(int p);
  bool TryOrOpt(int p, int length);
  void Mark(int vertex);
  void Reindex();
  void UpdatePrefix();
  double D(int u, int v) const { return instance_.Cost(u, v); }

  const Instance& instance_;
  const ClusterNeighbors& nb_;
  int m_ = 0;
  double eps_ = 1e-9;
  Tour t_;
  std::vector<int> pos_;     // position of each cluster in t_
  std::vector<char> dirty_;  // per cluster
  std::vector<int> queue_;
  std::vector<double> pf_, pb_;  // prefix sums of forward / backward arc costs
  bool prefix_valid_ = false;
  Tour scratch_;
};

/// Removal heuristics of the LNS.
enum class Removal { kRandom, kSegment, kWorst, kRelated, kCount };
/// Insertion heuristics of the LNS.
enum class Insertion { kCheapest, kNoisy, kCount };

/// Removes `k` clusters from `tour` (which keeps at least one vertex); their ids go to `removed`.
void RemoveClusters(const Instance& instance, Removal how, int k, std::mt19937_64& rng, Tour& tour,
                    std::vector<int>& removed);
/// Inserts every cluster of `removed` (in random order) at its cheapest position with its best
/// vertex; kNoisy perturbs the insertion costs by a factor in [1 - 0.15, 1 + 0.15].
void InsertClusters(const Instance& instance, const ClusterNeighbors& neighbors, Insertion how,
                    std::mt19937_64& rng, Tour& tour, std::vector<int> removed);
/// A first tour: clusters in random order, each inserted at its cheapest position with its best
/// vertex. If the deadline passes, the remaining clusters are appended (still a valid tour).
Tour Construct(const Instance& instance, std::mt19937_64& rng, const Deadline& deadline);

}  // namespace manitour::gtsp::internal
