#pragma once
/// @file
/// ISODATA clustering of tasks (thesis §5.3, Algorithms 1 and 2) with the T-space metric.
///
/// Points are tasks; centroids are tasks too (MeanTask: mean origin, proper mean direction, §7.2).
/// The per-coordinate deviations σ_il of Algorithm 1 step 15 are taken in the 6 local coordinates
/// of task_mean.h (3 position coordinates, 3 √k_tasks-scaled rotation-vector coordinates, all in
/// m), so that ‖σ_i‖ is the RMS of d_tasks to the centroid and σ_max is in metres.
///
/// Algorithm 2 displaces the centroid along the coordinate of largest σ. The thesis writes
/// z^pos ± α·z^pos, which depends on where the frame's origin is and does nothing for a coordinate
/// equal to 0 (and a direction has no such coordinate here); the default is the classical ISODATA
/// rule z^pos ± α·σ^pos (Ball & Hall; Tou & Gonzalez). SplitRule::kThesis keeps the thesis's rule
/// for the position coordinates (and falls back to α·σ for the direction ones).
///
/// Control flow follows Algorithm 1 line by line (see isodata.cc), with one reading made explicit:
/// from iteration I_max on, neither splitting nor combining happens (step 11 sets L_min = 0 and
/// skips to combining) and the algorithm returns at step 24, so it always terminates.

#include <cstdint>
#include <vector>

#include "planner/tasks/task.h"
#include "planner/tasks/tspace_metric.h"

namespace manitour::tasks {

enum class SplitRule {
  kSigma,   ///< z^pos ± α·σ^pos (default)
  kThesis,  ///< z^pos ± α·z^pos for position coordinates (Algorithm 2 as printed)
};

struct IsodataOptions {
  /// Initial number of clusters, ≥ 0. 0 means max(1, round(n / 25)) for n tasks (18 tasks → 1,
  /// 336 → 13). Clamped to n.
  int k_init = 0;
  /// Minimum cluster size, ≥ 1. The thesis fixes 1 so that isolated tasks keep their own cluster.
  int n_min = 1;
  /// Iteration limit I_max, ≥ 1.
  int i_max = 20;
  /// Largest per-coordinate standard deviation of a cluster before it is split (m), > 0. 0.25 m:
  /// a cluster spans about ±0.5 m (2σ), what the TIAGo arm covers from one base pose.
  double sigma_max = 0.25;
  /// Centroids closer than this (d_tasks, m) are combined, ≥ 0. 0.3 m: two clusters whose
  /// centroids are closer than the arm's comfortable lateral reach are served from one base pose.
  double l_min = 0.3;
  /// Largest number of combinations per iteration P_max, ≥ 0.
  int p_max = 2;
  /// Split offset factor α of Algorithm 2, in (0, 1].
  double alpha = 0.5;
  SplitRule split_rule = SplitRule::kSigma;
  /// Seed of the initial random selection of centroids (step 3).
  uint64_t seed = 1;
  /// The T-space metric (k_tasks, kind).
  TaskMetricOptions metric;

  /// @throws InputError naming the field (isodata.<field>) for an out-of-range value.
  void Validate() const;
};

struct Cluster {
  Task centroid;             ///< named "cluster_<index>"
  std::vector<int> members;  ///< indices into the input, ascending
  double mean_distance = 0;  ///< Δ_i (m)
  double sigma_max = 0;      ///< ‖σ_i‖_∞ (m)
};

struct Clustering {
  std::vector<Cluster> clusters;
  std::vector<int> assignment;  ///< cluster index of every input task
  int iterations = 0;           ///< value of `iteration` when the algorithm returned
  int splits = 0;               ///< clusters split over the run
  int merges = 0;               ///< pairs combined over the run
  int removals = 0;             ///< clusters removed for having fewer than n_min members
};

/// Runs ISODATA on `tasks`. Deterministic for a given options.seed.
/// @throws InputError for invalid options; an empty input gives an empty clustering.
Clustering Isodata(const std::vector<Task>& tasks, const IsodataOptions& options = {});

}  // namespace manitour::tasks
