#pragma once
/// @file
/// Exact GTSP solver for small instances: Held–Karp dynamic programming over subsets of clusters,
/// from every vertex of the smallest cluster. Time O(s₀ · 2^(m-1) · n²), memory O(2^(m-1) · n).
/// Used to prove optimality in tests and on small plans.
#include <cstdint>

#include "planner/common/stop_condition.h"
#include "planner/gtsp/instance.h"

namespace manitour::gtsp {

struct ExactOptions {
  /// Refuse (status kTooLarge) above this many clusters, in [1, 30]. Default 20.
  int max_clusters = 20;
  /// Refuse (kTooLarge) if the DP table would exceed this many bytes. Default 1 GiB.
  std::size_t max_table_bytes = std::size_t{1} << 30;
};

struct ExactResult {
  /// kInterrupted: the StopCondition fired before the proof (no tour).
  enum class Status { kOptimal, kTooLarge, kInterrupted };
  Status status = Status::kTooLarge;
  Tour tour;          ///< an optimal tour when status == kOptimal
  double cost = 0.0;  ///< its cost
  bool optimal() const { return status == Status::kOptimal; }
};

/// Solves `instance` to optimality, or returns kTooLarge without work if it exceeds the limits, or
/// kInterrupted (without a tour) soon after `stop` fires (checked every few thousand subsets).
ExactResult SolveExact(const Instance& instance, const ExactOptions& options = {},
                       const StopCondition& stop = {});

}  // namespace manitour::gtsp
