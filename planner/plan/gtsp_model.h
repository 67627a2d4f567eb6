#pragma once
/// @file
/// The GTSP model of a plan (thesis §4.2, DESIGN.md step 7): one vertex per configuration, one
/// cluster per reached task plus one for the start configuration, arc costs from the C-space metric
/// (seconds). Dense up to a size limit, computed on demand (with a cache) beyond.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "planner/gtsp/instance.h"
#include "planner/plan/plan.h"

namespace manitour::plan {

/// Cost (s) of moving from configuration a to configuration b.
using ConfigMetric = std::function<double(const Eigen::VectorXd& a, const Eigen::VectorXd& b)>;
/// Cost (s) of moving from configurations[u] to configurations[v], by index.
using VertexMetric = std::function<double(int u, int v)>;

struct GtspModelOptions {
  /// Largest vertex count for a dense matrix (n² doubles); above it costs are computed on demand.
  /// Default 5000 (200 MB): a dense instance is recosted row by row when lazy checks change a
  /// vertex's arcs, an on-demand one is rebuilt with its cache (the 1,000-task scale part, 4,701
  /// vertices: GTSP 60.0 → 13.1 s, the dense fill +19 s, a 2.5 % better tour).
  int dense_limit = 5000;
  /// Cache entries of the on-demand oracle. Default 1 << 22.
  std::size_t cache_entries = std::size_t{1} << 22;
  /// The metric is symmetric (the C-space metric is): half of the dense matrix is evaluated and
  /// the instance is marked symmetric. Default true.
  bool symmetric = true;
  /// Worker threads filling a dense matrix (0 = all cores); the metric must then be thread-safe.
  /// The instance does not depend on it. Default 1.
  int threads = 1;
};

/// Builds the instance over `configurations` (vertex i = configurations[i]; configurations[0] is
/// the start, task −1). Cluster 0 is the start; the other clusters are the reached tasks in
/// increasing task index. `cluster_task`, if not null, receives the task of every cluster (−1 for
/// the start).
gtsp::Instance BuildGtspInstance(const std::vector<Configuration>& configurations,
                                 const VertexMetric& metric, const GtspModelOptions& options = {},
                                 std::vector<int>* cluster_task = nullptr);
/// The same with a metric over configuration vectors.
gtsp::Instance BuildGtspInstance(const std::vector<Configuration>& configurations,
                                 const ConfigMetric& metric, const GtspModelOptions& options = {},
                                 std::vector<int>* cluster_task = nullptr);

/// The tour as plan steps: rotated so that it starts at vertex 0 (the start), followed by the start
/// again; base stops numbered along the tour (a new stop whenever the base changes); predicted
/// costs from the instance.
/// `num_base_dofs` is 3 ([x, y, yaw] lead every configuration) or 0 (a fixed base: one stop).
std::vector<TourStep> TourSteps(const gtsp::Instance& instance, const gtsp::Tour& tour,
                                const std::vector<Configuration>& configurations,
                                double base_tol_m = 1e-4, double base_tol_rad = 1e-4,
                                int num_base_dofs = 3);

/// Number of distinct base stops of the tour, not counting the start's base (unless a task is
/// performed from it).
int CountBaseStops(const std::vector<TourStep>& steps);

}  // namespace manitour::plan
