#include "planner/plan/tour_solver.h"

#include <cmath>
#include <utility>

#include "planner/common/parallel.h"
#include "planner/common/random.h"

namespace manitour::plan {

TourSolver::TourSolver(const std::vector<Configuration>& configurations, VertexMetric cost,
                       const std::vector<tasks::Task>& tasks, tasks::Task start_task,
                       TourSolverOptions options)
    : configurations_(configurations),
      cost_(std::move(cost)),
      tasks_(tasks),
      start_task_(std::move(start_task)),
      options_(std::move(options)) {
  instance_ = std::make_unique<gtsp::Instance>(
      BuildGtspInstance(configurations_, cost_, ModelOptions(), &cluster_task_));
  const double n = instance_->num_vertices();
  const double work = std::ldexp(1.0, std::max(0, instance_->num_clusters() - 1)) * n * n;
  exact_allowed_ = options_.joint && options_.exact_max_clusters > 0 &&
                   instance_->num_clusters() <= options_.exact_max_clusters &&
                   work <= options_.exact_max_work;
}

GtspModelOptions TourSolver::ModelOptions() const {
  GtspModelOptions o;
  o.threads = options_.threads;
  return o;
}

void TourSolver::Rebuild() {
  instance_ = std::make_unique<gtsp::Instance>(
      BuildGtspInstance(configurations_, cost_, ModelOptions(), nullptr));
}

void TourSolver::Recost(const std::vector<int>& vertices) {
  if (vertices.empty()) return;
  if (!instance_->dense()) {
    Rebuild();
    return;
  }
  const int n = instance_->num_vertices();
  std::vector<char> changed(static_cast<size_t>(n), 0);
  for (const int v : vertices) changed[static_cast<size_t>(v)] = 1;
  std::vector<int> rows;
  for (int v = 0; v < n; ++v) {
    if (changed[static_cast<size_t>(v)]) rows.push_back(v);
  }
  // Each changed row u sets its arcs u → v (and v → u) as BuildGtspInstance computes them, the
  // cost of the smaller vertex to the larger; an arc between two changed rows is set by the
  // smaller one only, so that no entry is written twice.
  const bool symmetric = instance_->symmetric();
  ParallelFor(options_.threads, rows.size(), [&](size_t i) {
    const int u = rows[i];
    for (int v = 0; v < n; ++v) {
      if (v == u || (changed[static_cast<size_t>(v)] && v < u)) continue;
      if (symmetric) {
        instance_->SetCost(u, v, u < v ? cost_(u, v) : cost_(v, u));
      } else {
        instance_->SetCost(u, v, cost_(u, v));
        instance_->SetCost(v, u, cost_(v, u));
      }
    }
  });
}

gtsp::Tour TourSolver::Solve(const gtsp::Tour* warm, const gtsp::SolverOptions& gtsp) const {
  if (instance_->num_clusters() == 1) return gtsp::Tour{0};
  if (!options_.joint) return TwoStageTour();
  gtsp::SolverOptions so = gtsp;
  so.seed = DeriveSeed(options_.seed, "gtsp");
  const gtsp::SolveResult r = gtsp::Solve(*instance_, so, warm, options_.stop);
  hit_time_limit_ = hit_time_limit_ || r.hit_time_limit;
  return r.tour;
}

std::optional<gtsp::ExactResult> TourSolver::SolveExact() const {
  gtsp::ExactOptions eo;
  eo.max_clusters = options_.exact_max_clusters;
  gtsp::ExactResult exact = gtsp::SolveExact(*instance_, eo, options_.stop);
  if (!exact.optimal()) return std::nullopt;
  return exact;
}

// A TSP over the tasks in T-space (the start's tool pose stands for the start), then the best
// configurations for that fixed order (layered shortest path).
gtsp::Tour TourSolver::TwoStageTour() const {
  const gtsp::Instance& instance = *instance_;
  const int m = instance.num_clusters();
  std::vector<tasks::Task> nodes;
  nodes.reserve(m);
  for (int c = 0; c < m; ++c) {
    nodes.push_back(cluster_task_[c] < 0 ? start_task_
                                         : tasks_[static_cast<size_t>(cluster_task_[c])]);
  }
  std::vector<double> d(static_cast<size_t>(m) * m, 0.0);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      if (i != j)
        d[static_cast<size_t>(i) * m + j] =
            tasks::TaskDistance(nodes[i], nodes[j], options_.task_metric);
    }
  }
  std::vector<int> singleton(static_cast<size_t>(m));
  for (int c = 0; c < m; ++c) singleton[c] = c;
  const gtsp::Instance tsp = gtsp::Instance::Dense(m, singleton, std::move(d));
  gtsp::SolverOptions o = options_.gtsp;
  o.seed = DeriveSeed(options_.seed, "two-stage");
  const gtsp::SolveResult order = gtsp::Solve(tsp, o, nullptr, options_.stop);
  hit_time_limit_ = hit_time_limit_ || order.hit_time_limit;
  gtsp::Tour tour;
  for (int c : order.tour) tour.push_back(instance.cluster(c).front());
  gtsp::OptimizeVertices(instance, tour);
  return tour;
}

}  // namespace manitour::plan
