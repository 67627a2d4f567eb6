#include "planner/plan/gtsp_model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "planner/common/demand.h"
#include "planner/common/parallel.h"

namespace manitour::plan {

gtsp::Instance BuildGtspInstance(const std::vector<Configuration>& configurations,
                                 const ConfigMetric& metric, const GtspModelOptions& options,
                                 std::vector<int>* cluster_task) {
  return BuildGtspInstance(
      configurations,
      [&configurations, metric](int u, int v) {
        return metric(configurations[u].q, configurations[v].q);
      },
      options, cluster_task);
}

gtsp::Instance BuildGtspInstance(const std::vector<Configuration>& configurations,
                                 const VertexMetric& metric, const GtspModelOptions& options,
                                 std::vector<int>* cluster_task) {
  MANITOUR_DEMAND(!configurations.empty() && configurations.front().task == -1);
  const int n = static_cast<int>(configurations.size());
  std::map<int, int> cluster_of_task;  // task → cluster, in increasing task order
  cluster_of_task[-1] = 0;
  for (const auto& c : configurations) cluster_of_task.emplace(c.task, 0);
  int next = 0;
  std::vector<int> tasks_of_cluster;
  for (auto& [task, cluster] : cluster_of_task) {
    cluster = next++;
    tasks_of_cluster.push_back(task);
  }
  std::vector<int> cluster_of_vertex(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v) cluster_of_vertex[v] = cluster_of_task.at(configurations[v].task);
  if (cluster_task) *cluster_task = tasks_of_cluster;

  if (n <= options.dense_limit) {
    std::vector<double> costs(static_cast<size_t>(n) * n, 0.0);
    // Row u writes its entries u → v (and, symmetric, v → u for v > u): distinct entries per row.
    ParallelFor(options.threads, static_cast<size_t>(n), [&](size_t row) {
      const int u = static_cast<int>(row);
      for (int v = options.symmetric ? u + 1 : 0; v < n; ++v) {
        if (u == v) continue;
        const double c = metric(u, v);
        costs[static_cast<size_t>(u) * n + v] = c;
        if (options.symmetric) costs[static_cast<size_t>(v) * n + u] = c;
      }
    });
    return gtsp::Instance::Dense(n, std::move(cluster_of_vertex), std::move(costs));
  }
  return gtsp::Instance::FromCallback(n, std::move(cluster_of_vertex), metric, options.symmetric,
                                      options.cache_entries);
}

std::vector<TourStep> TourSteps(const gtsp::Instance& instance, const gtsp::Tour& tour,
                                const std::vector<Configuration>& configurations, double base_tol_m,
                                double base_tol_rad, int num_base_dofs) {
  MANITOUR_DEMAND(!tour.empty());
  const auto start = std::find(tour.begin(), tour.end(), 0);
  MANITOUR_DEMAND_MSG(start != tour.end(), "the tour must visit the start configuration");
  gtsp::Tour rotated(start, tour.end());
  rotated.insert(rotated.end(), tour.begin(), start);
  rotated.push_back(0);
  std::vector<TourStep> steps;
  int stop = 0;
  for (size_t i = 0; i < rotated.size(); ++i) {
    const int v = rotated[i];
    TourStep s;
    s.vertex = v;
    s.task = configurations[static_cast<size_t>(v)].task;
    if (i > 0) {
      const int u = rotated[i - 1];
      s.predicted_cost_s = instance.Cost(u, v);
      const Eigen::VectorXd& a = configurations[static_cast<size_t>(u)].q;
      const Eigen::VectorXd& b = configurations[static_cast<size_t>(v)].q;
      const bool same =
          num_base_dofs == 0 || (std::hypot(a[0] - b[0], a[1] - b[1]) < base_tol_m &&
                                 std::abs(std::remainder(a[2] - b[2], 2 * M_PI)) < base_tol_rad);
      if (!same) ++stop;
    }
    s.base_stop = stop;
    steps.push_back(s);
  }
  return steps;
}

int CountBaseStops(const std::vector<TourStep>& steps) {
  std::set<int> stops;
  for (const auto& s : steps) {
    if (s.task >= 0) stops.insert(s.base_stop);
  }
  return static_cast<int>(stops.size());
}

}  // namespace manitour::plan
