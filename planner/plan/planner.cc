#include "planner/plan/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "planner/common/demand.h"
#include "planner/common/random.h"
#include "planner/gtsp/exact.h"
#include "planner/gtsp/gtsplib.h"
#include "planner/plan/gtsp_model.h"
#include "planner/robot/kinematics.h"
#include "planner/tasks/tspace_metric.h"

namespace manitour::plan {

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The two-stage baseline (RoboTSP-style): a TSP over the tasks in T-space (the start's tool pose
// stands for the start), then the best configurations for that fixed order (layered shortest path).
gtsp::Tour TwoStageTour(const gtsp::Instance& instance, const std::vector<int>& cluster_task,
                        const std::vector<tasks::Task>& tasks, const tasks::Task& start_task,
                        const PlannerOptions& options) {
  const int m = instance.num_clusters();
  std::vector<tasks::Task> nodes;
  for (int c = 0; c < m; ++c) {
    nodes.push_back(cluster_task[c] < 0 ? start_task : tasks[static_cast<size_t>(cluster_task[c])]);
  }
  std::vector<double> d(static_cast<size_t>(m) * m, 0.0);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      if (i != j) d[static_cast<size_t>(i) * m + j] = tasks::TaskDistance(nodes[i], nodes[j], options.task_metric);
    }
  }
  std::vector<int> singleton(static_cast<size_t>(m));
  for (int c = 0; c < m; ++c) singleton[c] = c;
  gtsp::Instance tsp = gtsp::Instance::Dense(m, singleton, std::move(d));
  gtsp::SolverOptions o = options.gtsp;
  o.seed = DeriveSeed(options.configs.seed, "two-stage");
  const gtsp::SolveResult order = gtsp::Solve(tsp, o);
  // One vertex per cluster in that order, then the exact vertex choice for the order.
  gtsp::Tour tour;
  for (int c : order.tour) tour.push_back(instance.cluster(c).front());
  gtsp::OptimizeVertices(instance, tour);
  return tour;
}

}  // namespace

CspaceMetricOptions ResolveMetricOptions(const robot::RobotModel& model, const PlannerOptions& options,
                                         const Eigen::VectorXd& fold) {
  CspaceMetricOptions mo = options.metric;
  const int nb = model.num_base_joints();
  const int joints = model.num_q() - nb;
  mo.base_dofs = nb;
  if (mo.joint_velocity_limits.size() == 0) mo.joint_velocity_limits = model.velocity_limits().tail(joints);
  if (mo.joint_acceleration_limits.size() == 0) {
    // The accelerations the motions are timed with (only the joint types matter here).
    mo.joint_acceleration_limits =
        MotionLimits(model, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), options.arm_accel,
                     options.prismatic_accel)
            .a_max.tail(joints);
  }
  if (mo.fold.size() == 0) mo.fold = fold.tail(joints);
  return mo;
}

motion::RobotLimits MotionLimits(const robot::RobotModel& model, const Eigen::Vector2d& lo,
                                 const Eigen::Vector2d& hi, double arm_accel,
                                 double prismatic_accel) {
  motion::RobotLimits l;
  l.num_base_dofs = model.num_base_joints();
  l.lower = model.lower_limits();
  l.upper = model.upper_limits();
  l.v_max = model.velocity_limits();
  l.a_max = Eigen::VectorXd::Constant(model.num_q(), arm_accel);
  for (int i = 0; i < model.num_q(); ++i) {
    if (model.joints()[static_cast<size_t>(i)].type == robot::JointType::kPrismatic) {
      l.a_max[i] = prismatic_accel;
    }
    // Continuous joints: bounded for the samplers, ±2 turns.
    if (!std::isfinite(l.lower[i])) l.lower[i] = -4 * M_PI;
    if (!std::isfinite(l.upper[i])) l.upper[i] = 4 * M_PI;
  }
  if (l.num_base_dofs == 3) {
    l.lower.head<2>() = lo;
    l.upper.head<2>() = hi;
  }
  return l;
}

Plan MakePlan(const PlanInputs& in, const PlannerOptions& options) {
  MANITOUR_DEMAND(in.model && in.checker);
  const robot::RobotModel& model = *in.model;
  const auto t_total = Clock::now();
  Plan plan;
  plan.scene_file = in.scene_file;
  plan.seed = options.configs.seed;
  plan.method = options.configs.method;
  plan.options_json = in.options_json;
  plan.joint_names = model.joint_names();
  plan.tasks = in.tasks;
  plan.standoff_m = options.configs.standoff_m;
  plan.fold = in.fold;
  plan.motion = options.motion;

  motion::SeedMotionPlanning(DeriveSeed(options.configs.seed, "motion"));  // also silences OMPL
  // Steps 2–6: configurations.
  ConfigGenResult gen =
      GenerateConfigurations(model, *in.checker, in.tasks, in.part, options.configs);
  plan.fictitious_tasks = gen.fictitious;
  plan.base_candidates = gen.bases;
  plan.unreached = gen.unreached;
  plan.stats.time_s = gen.time_s;
  plan.configurations.push_back({in.start, -1, -1});
  plan.configurations.insert(plan.configurations.end(), gen.configurations.begin(),
                             gen.configurations.end());

  // Step 7: the GTSP instance over the C-space metric.
  auto t0 = Clock::now();
  const CspaceMetricOptions mo = ResolveMetricOptions(model, options, in.fold);
  const int nb = mo.base_dofs;
  const CspaceMetric metric(mo);
  std::vector<Eigen::VectorXd> vertex_q;
  for (const Configuration& c : plan.configurations) vertex_q.push_back(c.q);
  const IndexedCspaceMetric indexed(metric, &vertex_q);
  std::vector<int> cluster_task;
  gtsp::Instance instance = BuildGtspInstance(
      plan.configurations, [&indexed](int u, int v) { return indexed(u, v); }, GtspModelOptions{},
      &cluster_task);
  plan.stats.time_s["gtsp_model"] = Since(t0);
  if (!options.export_gtsp_path.empty()) {
    // GTSP-LIB weights are integers: the costs in milliseconds, rounded.
    const int n = instance.num_vertices();
    std::vector<double> ms(static_cast<size_t>(n) * n, 0.0);
    for (int u = 0; u < n; ++u) {
      for (int v = 0; v < n; ++v) {
        if (u != v) ms[static_cast<size_t>(u) * n + v] = std::round(1000.0 * instance.Cost(u, v));
      }
    }
    const gtsp::Instance rounded =
        gtsp::Instance::Dense(n, instance.cluster_of_vertex(), std::move(ms));
    gtsp::WriteGtspLib(rounded, "manitour_plan_ms", options.export_gtsp_path);
  }

  // Step 8: the tour.
  t0 = Clock::now();
  gtsp::Tour tour;
  if (instance.num_clusters() == 1) {
    tour = {0};
  } else if (options.configs.method == Method::kTwoStage) {
    robot::KinematicsData data(model);
    tasks::Task start_task;
    start_task.name = "start";
    const Eigen::Isometry3d X_WT = robot::ToolPose(model, in.start, &data);
    start_task.p = X_WT.translation();
    start_task.q = Eigen::Quaterniond(X_WT.linear());
    tour = TwoStageTour(instance, cluster_task, in.tasks, start_task, options);
  } else {
    gtsp::SolverOptions so = options.gtsp;
    so.seed = DeriveSeed(options.configs.seed, "gtsp");
    tour = gtsp::Solve(instance, so).tour;
    if (options.exact_max_clusters > 0 && instance.num_clusters() <= options.exact_max_clusters) {
      gtsp::ExactOptions eo;
      eo.max_clusters = options.exact_max_clusters;
      const gtsp::ExactResult exact = gtsp::SolveExact(instance, eo);
      if (exact.optimal()) {
        plan.stats.tour_optimal = true;
        if (exact.cost < gtsp::TourCost(instance, tour) - 1e-9) tour = exact.tour;
      }
    }
  }
  plan.tour = TourSteps(instance, tour, plan.configurations, mo.base_tolerance_m + 1e-9,
                        mo.base_tolerance_rad + 1e-9, nb);
  plan.stats.tour_cost_s = gtsp::TourCost(instance, tour);
  plan.stats.time_s["gtsp_solve"] = Since(t0);

  // Step 9: motions.
  Eigen::Vector2d lo = in.start.head<2>(), hi = lo;
  if (nb == 3) {
    for (const auto& c : plan.configurations) {
      lo = lo.cwiseMin(c.q.head<2>());
      hi = hi.cwiseMax(c.q.head<2>());
    }
    for (const auto& t : in.tasks) {
      lo = lo.cwiseMin(t.p.head<2>());
      hi = hi.cwiseMax(t.p.head<2>());
    }
    lo.array() -= 2.0;
    hi.array() += 2.0;
  }
  plan.limits = MotionLimits(model, lo, hi, options.arm_accel, options.prismatic_accel);
  if (options.plan_motions) {
    t0 = Clock::now();
    std::vector<motion::TourStop> stops;
    for (const auto& s : plan.tour) {
      stops.push_back({plan.configurations[static_cast<size_t>(s.vertex)].q, s.vertex,
                       s.task >= 0 ? in.tasks[static_cast<size_t>(s.task)].name : ""});
    }
    motion::TourMotion tm = motion::PlanTourMotion(*in.checker, plan.limits, in.fold, stops,
                                                   options.motion);
    plan.legs = std::move(tm.legs);
    plan.motion_failures = std::move(tm.failures);
    plan.stats.motion_time_s = tm.predicted_s;
    plan.stats.time_s["motions"] = Since(t0);
  }

  plan.stats.tasks = static_cast<int>(in.tasks.size());
  plan.stats.fictitious_tasks = static_cast<int>(plan.fictitious_tasks.size());
  plan.stats.base_candidates = static_cast<int>(plan.base_candidates.size());
  plan.stats.configurations = static_cast<int>(plan.configurations.size()) - 1;
  plan.stats.base_stops = CountBaseStops(plan.tour);
  plan.stats.ik_solves = gen.ik_solves;
  plan.stats.time_s["total"] = Since(t_total);
  return plan;
}

}  // namespace manitour::plan
