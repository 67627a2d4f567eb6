#pragma once
/// @file
/// The heuristic GTSP solver (thesis §6.2, §7.3; in the family of GLNS, Smith & Imeson 2017, and
/// the GK memetic algorithm, Gutin & Karapetyan 2010). Iterated large-neighbourhood search: removal
/// of clusters (random, segment, worst, related) and re-insertion that picks the best vertex of
/// each cluster, a local search over the cluster order with vertex re-selection (2-opt, or-opt,
/// cluster re-insertion), and the exact cluster optimisation (layered shortest path for a fixed
/// order); acceptance by a decreasing threshold and adaptive operator weights. On top, a GK-style
/// memetic layer: a population of LNS-improved tours, children by ordered crossover of the cluster
/// sequences, each improved by the local search and a short LNS walk. Large instances (1500+
/// clusters) start from a space-filling-curve tour. Every intermediate solution is a valid GTSP
/// tour.
#include <cstdint>
#include <string>

#include "planner/common/stop_condition.h"
#include "planner/gtsp/instance.h"

namespace manitour::gtsp {

/// Options of Solve(). Defaults are the `Default()` preset.
struct SolverOptions {
  /// Wall-clock limit in seconds, > 0; 0 means `time_per_cluster_s` × clusters. Default 0.
  double time_limit_s = 0.0;
  /// Used when time_limit_s == 0: seconds per cluster, > 0. Default 0.02 (fast 0.004, slow 0.1).
  double time_per_cluster_s = 0.02;
  /// The time limit is at least this × clusters, ≥ 0: a safety cap that grows with the instance,
  /// so that iteration and stagnation limits, not the clock, stop large solves. Default 0.
  double min_time_per_cluster_s = 0.0;
  /// The time limit (and the clock-driven acceptance schedule) counts the CPU time of each search
  /// thread instead of the wall clock (like LKH's TIME_LIMIT): for benchmarks on a shared
  /// machine. Default false.
  bool cpu_time = false;
  /// Stop after this many LNS iterations (per thread); 0 means `iterations_per_cluster` decides.
  /// With an iteration limit the acceptance threshold decreases with the iterations, not the
  /// clock, and unless the time cap is hit (SolveResult::hit_time_limit) the result depends only
  /// on (instance, options, warm start): the same on a fast or a slow machine. Default 0.
  int64_t max_iterations = 0;
  /// Used when max_iterations == 0: iteration limit = this × clusters (at least min_iterations),
  /// ≥ 0; 0 = no iteration limit (then the acceptance schedule follows the clock). Default 0
  /// (Reproducible(): 25).
  double iterations_per_cluster = 0.0;
  /// The least iteration limit iterations_per_cluster gives, ≥ 1. Default 1000.
  int64_t min_iterations = 1000;
  /// Stop after this many consecutive iterations without a new best, ≥ 0; 0 means
  /// `stagnation_per_cluster` decides. Default 0.
  int64_t stagnation_iterations = 0;
  /// Used when stagnation_iterations == 0: stagnation limit = this × clusters (at least 200);
  /// 0 disables the stagnation stop. Default 0 (run to the time or iteration limit). With a
  /// population (population_size ≠ 1) the stagnation count starts once it is built.
  double stagnation_per_cluster = 0.0;
  /// Stop as soon as a tour of cost ≤ target_cost is found; a negative value disables. Default -1.
  double target_cost = -1.0;
  /// Seed of the random generators (std::mt19937_64, one per thread). Default 1.
  uint64_t seed = 1;
  /// Independent search threads, ≥ 1; the best result is returned (ties: lowest thread). Default 1.
  int num_threads = 1;
  /// Largest fraction of the clusters removed by one LNS step, in (0, 1]; at most 100 clusters
  /// are removed, 30 above 220 clusters (at least min(6, clusters - 1)). Default 0.3.
  double max_removal_fraction = 0.3;
  /// Initial acceptance threshold: a candidate is accepted if cost ≤ best × (1 + threshold), the
  /// threshold decreasing linearly to 0 over the run. ≥ 0. Default 0.002.
  double initial_threshold = 0.002;
  /// Restart from the best tour after this many iterations without accepting an improvement of the
  /// best, ≥ 1. 0 means 20 + clusters / 2. Default 0.
  int64_t restart_iterations = 0;

  /// Memetic layer (GK): number of tours kept in the population, ≥ 0. 1 = a single LNS walk (no
  /// crossover); 0 means 12 up to 220 clusters, else 1. Children come from an ordered crossover
  /// of two tournament-chosen members and replace the worst member. Default 0.
  int population_size = 0;
  /// LNS iterations spent on every new population member (initial or child), ≥ 0; 0 means
  /// max(20, clusters / 2). Unused with population_size 1. Default 0.
  int64_t child_iterations = 0;

  /// Candidate lists: moves and insertions of a cluster consider only the edges next to its
  /// `neighbors` nearest clusters, ≥ 0; 0 = scan the whole tour. Default 12.
  int neighbors = 12;

  static SolverOptions Fast();
  static SolverOptions Default();
  static SolverOptions Slow();
  /// Clock-independent budgets for plans: 25 iterations per cluster (about what 0.02 s × clusters
  /// buys on 2 busy cores at 235–1183 clusters), a stagnation stop after 5 × clusters iterations
  /// without a new best, and the time cap (0.1 s × clusters) only as a safety net.
  static SolverOptions Reproducible();
  /// "fast" | "default" | "slow" | "reproducible". @throws InputError naming `field` for another
  /// name.
  static SolverOptions Preset(const std::string& name, const std::string& field = "mode");

  /// @throws InputError naming the first field out of range.
  void Validate() const;
};

/// Why Solve() stopped.
/// kInterrupted: the caller's StopCondition fired (the tour is the best found until then).
enum class StopReason {
  kTimeLimit,
  kIterationLimit,
  kTargetReached,
  kStagnation,
  kTrivial,
  kInterrupted
};
const char* ToString(StopReason reason);

/// Result of Solve(): always a valid tour.
struct SolveResult {
  Tour tour;                  ///< best tour found (0-based vertex ids, one per cluster)
  double cost = 0.0;          ///< TourCost(instance, tour)
  int64_t iterations = 0;     ///< LNS iterations, summed over threads
  double time_s = 0.0;        ///< wall-clock time of the solve
  double best_time_s = 0.0;   ///< when the best tour was first found (s after start)
  double initial_cost = 0.0;  ///< cost of the first complete tour (the warm start if given)
  StopReason stop = StopReason::kTimeLimit;
  /// True when the time cap cut some step short (the search, the local search of a tour, the
  /// candidate lists): the tour may then depend on the machine's speed. False when the solve
  /// stopped only on its iteration, stagnation or target conditions (or on an interruption).
  bool hit_time_limit = false;
};

/// Solves `instance`. `warm_start`, if not null, must be a valid tour of `instance`; the result is
/// never worse than it. `stop` is evaluated on the calling thread, often (every few moves of the
/// local search); once it fires, every thread returns promptly and the result is the best valid
/// tour found so far with stop == kInterrupted. Never throws for a valid instance and valid
/// options.
/// @throws InputError if the options are invalid or the warm start is not a valid tour.
SolveResult Solve(const Instance& instance, const SolverOptions& options = SolverOptions::Default(),
                  const Tour* warm_start = nullptr, const StopCondition& stop = {});

/// The exact cluster optimisation (GK's "CO"): for the cluster order of `tour`, chooses the vertex
/// of every cluster that minimises the tour length, by a shortest path through the layered graph of
/// the clusters (from each vertex of the smallest cluster). O(min |C| · Σ|C_i||C_i+1|). Returns the
/// new cost; `tour` keeps its cluster order.
double OptimizeVertices(const Instance& instance, Tour& tour);

}  // namespace manitour::gtsp
