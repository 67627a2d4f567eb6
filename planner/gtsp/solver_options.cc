#include <cmath>

#include "planner/common/error.h"
#include "planner/gtsp/solver.h"

namespace manitour::gtsp {

SolverOptions SolverOptions::Fast() {
  SolverOptions o;
  o.time_per_cluster_s = 0.004;
  o.initial_threshold = 0.001;
  return o;
}

SolverOptions SolverOptions::Default() { return SolverOptions{}; }

SolverOptions SolverOptions::Slow() {
  SolverOptions o;
  o.time_per_cluster_s = 0.1;
  o.initial_threshold = 0.003;
  return o;
}

SolverOptions SolverOptions::Reproducible() {
  SolverOptions o;
  o.time_per_cluster_s = 0.1;
  o.iterations_per_cluster = 25.0;
  o.stagnation_per_cluster = 5.0;
  return o;
}

SolverOptions SolverOptions::Preset(const std::string& name, const std::string& field) {
  if (name == "fast") return Fast();
  if (name == "default") return Default();
  if (name == "slow") return Slow();
  if (name == "reproducible") return Reproducible();
  throw InputError(field + ": expected fast, default, slow or reproducible, found '" + name + "'");
}

void SolverOptions::Validate() const {
  auto fail = [](const std::string& field, const std::string& expected, double found) {
    throw InputError("SolverOptions." + field + ": expected " + expected + ", found " +
                     std::to_string(found));
  };
  if (!(time_limit_s >= 0.0) || !std::isfinite(time_limit_s))
    fail("time_limit_s", "a finite value >= 0", time_limit_s);
  if (!(time_per_cluster_s > 0.0) || !std::isfinite(time_per_cluster_s)) {
    fail("time_per_cluster_s", "a finite value > 0", time_per_cluster_s);
  }
  if (!(min_time_per_cluster_s >= 0.0) || !std::isfinite(min_time_per_cluster_s)) {
    fail("min_time_per_cluster_s", "a finite value >= 0", min_time_per_cluster_s);
  }
  if (max_iterations < 0) fail("max_iterations", ">= 0", static_cast<double>(max_iterations));
  if (!(iterations_per_cluster >= 0.0) || !std::isfinite(iterations_per_cluster)) {
    fail("iterations_per_cluster", "a finite value >= 0", iterations_per_cluster);
  }
  if (min_iterations < 1) fail("min_iterations", ">= 1", static_cast<double>(min_iterations));
  if (stagnation_iterations < 0) {
    fail("stagnation_iterations", ">= 0", static_cast<double>(stagnation_iterations));
  }
  if (!(stagnation_per_cluster >= 0.0))
    fail("stagnation_per_cluster", ">= 0", stagnation_per_cluster);
  if (std::isnan(target_cost)) fail("target_cost", "a number", target_cost);
  if (num_threads < 1 || num_threads > 256) fail("num_threads", "in [1, 256]", num_threads);
  if (!(max_removal_fraction > 0.0 && max_removal_fraction <= 1.0)) {
    fail("max_removal_fraction", "in (0, 1]", max_removal_fraction);
  }
  if (!(initial_threshold >= 0.0 && initial_threshold < 1.0)) {
    fail("initial_threshold", "in [0, 1)", initial_threshold);
  }
  if (neighbors < 0) fail("neighbors", ">= 0", neighbors);
  if (population_size < 0 || population_size > 1000) {
    fail("population_size", "in [0, 1000]", population_size);
  }
  if (child_iterations < 0) {
    fail("child_iterations", ">= 0", static_cast<double>(child_iterations));
  }
  if (restart_iterations < 0)
    fail("restart_iterations", ">= 0", static_cast<double>(restart_iterations));
}

const char* ToString(StopReason reason) {
  switch (reason) {
    case StopReason::kTimeLimit:
      return "time_limit";
    case StopReason::kIterationLimit:
      return "iteration_limit";
    case StopReason::kTargetReached:
      return "target_reached";
    case StopReason::kStagnation:
      return "stagnation";
    case StopReason::kTrivial:
      return "trivial";
    case StopReason::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

}  // namespace manitour::gtsp
