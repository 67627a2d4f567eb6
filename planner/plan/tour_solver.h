#pragma once
/// @file
/// Step 8 (DESIGN.md): the tour over the plan's GTSP instance. The joint methods (clustered, naive)
/// solve the GTSP with the heuristic solver and, on instances small enough, prove or improve the
/// tour with the exact solver; the two-stage baseline (RoboTSP-style) orders the tasks by a TSP in
/// T-space first and then picks the best configurations for that order. The instance is rebuilt
/// when the arc costs change (motion feedback) and re-solved from a warm start.

#include <memory>
#include <optional>
#include <vector>

#include "planner/common/stop_condition.h"
#include "planner/gtsp/exact.h"
#include "planner/gtsp/instance.h"
#include "planner/gtsp/solver.h"
#include "planner/plan/gtsp_model.h"
#include "planner/plan/plan.h"
#include "planner/tasks/tspace_metric.h"

namespace manitour::plan {

struct TourSolverOptions {
  bool joint = true;         ///< false: the two-stage baseline's order, then the configurations
  gtsp::SolverOptions gtsp;  ///< the heuristic; its seed is replaced by one derived from `seed`
  uint64_t seed = 1;
  /// Exact proof when the instance has at most this many clusters (0: never) and at most this much
  /// work, 2^(clusters − 1) · vertices² (see PlannerOptions).
  int exact_max_clusters = 20;
  double exact_max_work = 2e9;
  tasks::TaskMetricOptions task_metric;  ///< the two-stage baseline's T-space metric
  /// Passed to every solve: when it fires, the solvers return their best tour so far.
  StopCondition stop;
  /// Worker threads computing the instance's costs (0 = all cores); the cost must then be
  /// thread-safe. The instance does not depend on it. Default 1.
  int threads = 1;
};

class TourSolver {
 public:
  /// Builds the instance over `configurations` (vertex 0 the start) with `cost`. `tasks` are the
  /// plan's tasks and `start_task` the start's tool pose (the two-stage baseline's TSP nodes).
  /// The references must outlive the solver.
  TourSolver(const std::vector<Configuration>& configurations, VertexMetric cost,
             const std::vector<tasks::Task>& tasks, tasks::Task start_task,
             TourSolverOptions options);

  const gtsp::Instance& instance() const { return *instance_; }
  /// True when the exact solver is tried on this instance (joint method, small enough).
  bool exact_allowed() const { return exact_allowed_; }

  /// The heuristic tour (or the two-stage one), from `warm` when given, with `gtsp` options.
  gtsp::Tour Solve(const gtsp::Tour* warm, const gtsp::SolverOptions& gtsp) const;
  /// The exact solver's optimal tour of the current instance, nullopt when it gave up.
  std::optional<gtsp::ExactResult> SolveExact() const;
  /// Rebuilds the instance after the arc costs changed.
  void Rebuild();
  /// The same when only arcs at `vertices` changed (any order, repeats allowed): on a dense
  /// instance only their rows and columns are computed again (the instance is then the one
  /// Rebuild would give), else the whole instance is rebuilt.
  void Recost(const std::vector<int>& vertices);
  /// True once a heuristic solve stopped on its time cap (the tour then depends on the machine's
  /// speed) rather than on its iteration or stagnation budget.
  bool hit_time_limit() const { return hit_time_limit_; }

 private:
  gtsp::Tour TwoStageTour() const;
  GtspModelOptions ModelOptions() const;

  const std::vector<Configuration>& configurations_;
  VertexMetric cost_;
  const std::vector<tasks::Task>& tasks_;
  tasks::Task start_task_;
  TourSolverOptions options_;
  std::unique_ptr<gtsp::Instance> instance_;
  std::vector<int> cluster_task_;
  bool exact_allowed_ = false;
  mutable bool hit_time_limit_ = false;
};

}  // namespace manitour::plan
