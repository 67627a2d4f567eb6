#include "planner/plan/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "planner/common/demand.h"
#include "planner/common/progress.h"
#include "planner/common/random.h"
#include "planner/gtsp/exact.h"
#include "planner/gtsp/gtsplib.h"
#include "planner/plan/gtsp_model.h"
#include "planner/plan/part_aware_cost.h"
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

// Σ cost(t[i], t[i+1 mod m]) of the closed tour (0 for one vertex).
double CycleCost(const gtsp::Tour& tour, const VertexMetric& cost) {
  double total = 0.0;
  for (size_t i = 0; tour.size() > 1 && i < tour.size(); ++i) total += cost(tour[i], tour[(i + 1) % tour.size()]);
  return total;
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

  // Every motion problem seeded by itself: an arc planned twice (motion feedback, then the tour)
  // gets the same path, and a plan does not depend on what the process planned before.
  motion::MotionOptions motion_options = options.motion;
  if (motion_options.path.seed == 0) motion_options.path.seed = DeriveSeed(options.configs.seed, "motion");
  if (motion_options.path.lever_arm_m.size() == 0) motion_options.path.lever_arm_m = motion::LeverArms(model);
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

  // Step 7: the GTSP instance over the C-space metric. Arc costs are the metric's, except for
  // the arcs whose motion has been planned (step 9's feedback): those cost the planned duration.
  auto t0 = Clock::now();
  const CspaceMetricOptions mo = ResolveMetricOptions(model, options, in.fold);
  const int nb = mo.base_dofs;
  const CspaceMetric metric(mo);
  std::vector<Eigen::VectorXd> vertex_q;
  for (const Configuration& c : plan.configurations) vertex_q.push_back(c.q);
  const IndexedCspaceMetric indexed(metric, &vertex_q);
  const PartAwareCost part_aware(indexed, plan.configurations, *in.checker, in.fold, motion_options,
                                 MotionLimits(model, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                              options.arm_accel, options.prismatic_accel));
  motion_options.floor = part_aware.floor();
  const int64_t num_vertices = static_cast<int64_t>(plan.configurations.size());
  std::unordered_map<int64_t, double> planned;  // key min(u,v)·n + max(u,v): the metric is symmetric
  auto arc_key = [num_vertices](int u, int v) {
    return static_cast<int64_t>(std::min(u, v)) * num_vertices + std::max(u, v);
  };
  // Planned fold (and, reversed, unfold) moves longer than the metric's fold term: every base
  // change from or to that vertex makes the same move, so all its base-change arcs pay the excess.
  std::vector<double> fold_excess;
  const VertexMetric arc_cost = [&](int u, int v) {
    if (!planned.empty()) {
      const auto it = planned.find(arc_key(u, v));
      if (it != planned.end()) return it->second;
    }
    if (!fold_excess.empty() && !indexed.SameBase(u, v)) {
      return part_aware(u, v) + fold_excess[static_cast<size_t>(u)] + fold_excess[static_cast<size_t>(v)];
    }
    return part_aware(u, v);
  };
  std::vector<int> cluster_task;
  auto instance = std::make_unique<gtsp::Instance>(
      BuildGtspInstance(plan.configurations, arc_cost, GtspModelOptions{}, &cluster_task));
  plan.stats.time_s["gtsp_model"] = Since(t0);
  if (!options.export_gtsp_path.empty()) {
    // GTSP-LIB weights are integers: the costs in milliseconds, rounded.
    const int n = instance->num_vertices();
    std::vector<double> ms(static_cast<size_t>(n) * n, 0.0);
    for (int u = 0; u < n; ++u) {
      for (int v = 0; v < n; ++v) {
        if (u != v) ms[static_cast<size_t>(u) * n + v] = std::round(1000.0 * instance->Cost(u, v));
      }
    }
    const gtsp::Instance rounded =
        gtsp::Instance::Dense(n, instance->cluster_of_vertex(), std::move(ms));
    gtsp::WriteGtspLib(rounded, "manitour_plan_ms", options.export_gtsp_path);
  }

  // Step 8: the tour (re-solved from the previous tour after each round of motion feedback).
  const bool joint_gtsp = options.configs.method != Method::kTwoStage;
  const double exact_work = std::ldexp(1.0, std::max(0, instance->num_clusters() - 1)) *
                            instance->num_vertices() * static_cast<double>(instance->num_vertices());
  const bool exact_ok = joint_gtsp && options.exact_max_clusters > 0 &&
                        instance->num_clusters() <= options.exact_max_clusters &&
                        exact_work <= options.exact_max_work;
  // The exact solver's optimal tour of the current instance (nullopt if it gave up).
  auto solve_exact = [&]() -> std::optional<gtsp::ExactResult> {
    gtsp::ExactOptions eo;
    eo.max_clusters = options.exact_max_clusters;
    gtsp::ExactResult exact = gtsp::SolveExact(*instance, eo);
    if (!exact.optimal()) return std::nullopt;
    return exact;
  };
  auto solve_tour = [&](const gtsp::Tour* warm, const gtsp::SolverOptions& solver_options) {
    if (instance->num_clusters() == 1) return gtsp::Tour{0};
    if (!joint_gtsp) {
      robot::KinematicsData data(model);
      tasks::Task start_task;
      start_task.name = "start";
      const Eigen::Isometry3d X_WT = robot::ToolPose(model, in.start, &data);
      start_task.p = X_WT.translation();
      start_task.q = Eigen::Quaterniond(X_WT.linear());
      return TwoStageTour(*instance, cluster_task, in.tasks, start_task, options);
    }
    gtsp::SolverOptions so = solver_options;
    so.seed = DeriveSeed(options.configs.seed, "gtsp");
    return gtsp::Solve(*instance, so, warm).tour;
  };
  t0 = Clock::now();
  gtsp::Tour tour = solve_tour(nullptr, options.gtsp);
  if (exact_ok) {
    if (const auto exact = solve_exact()) {
      plan.stats.tour_optimal = true;
      if (exact->cost < gtsp::TourCost(*instance, tour) - 1e-9) tour = exact->tour;
    }
  }
  double solve_s = Since(t0);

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
  double motions_s = 0.0;
  auto stops_of = [&](const std::vector<TourStep>& steps) {
    std::vector<motion::TourStop> stops;
    for (const auto& s : steps) {
      stops.push_back({plan.configurations[static_cast<size_t>(s.vertex)].q, s.vertex,
                       s.task >= 0 ? in.tasks[static_cast<size_t>(s.task)].name : ""});
    }
    return stops;
  };
  auto steps_of = [&](const gtsp::Tour& t) {
    return TourSteps(*instance, t, plan.configurations, mo.base_tolerance_m + 1e-9,
                     mo.base_tolerance_rad + 1e-9, nb);
  };
  if (options.plan_motions && joint_gtsp && options.motion_feedback_rounds > 0 &&
      instance->num_clusters() > 1) {
    // Motion feedback (lazy arc evaluation): plan the motion of every arc of the tour not planned
    // before; an arc that takes markedly longer than its metric cost (a detour around the part, a
    // blocked drive) costs its planned duration from then on, and the GTSP is re-solved from the
    // tour. The tour kept is the one whose arcs, all planned, take the least time.
    std::unordered_set<int64_t> evaluated;
    gtsp::SolverOptions light = options.gtsp;  // re-solves repair the tour: one LNS walk
    light.population_size = 1;
    light.stagnation_per_cluster = std::min(light.stagnation_per_cluster, 1.0);
    gtsp::Tour best_tour = tour;
    double best_cost = std::numeric_limits<double>::infinity();
    bool proven = false;  // best_tour is optimal for the metric with the planned durations
    Progress progress("motion feedback", static_cast<std::size_t>(options.motion_feedback_rounds) + 1);
    for (int round = 0;; ++round) {
      progress.Update(static_cast<std::size_t>(round));
      t0 = Clock::now();
      const std::vector<motion::TourStop> stops = stops_of(steps_of(tour));
      int raised = 0;
      for (size_t k = 1; k < stops.size(); ++k) {
        const int u = stops[k - 1].vertex, v = stops[k].vertex;
        if (u == v || !evaluated.insert(arc_key(u, v)).second) continue;
        const motion::TourMotion arc = motion::PlanTourMotion(
            *in.checker, plan.limits, in.fold, {stops[k - 1], stops[k]}, motion_options);
        if (arc.predicted_s > options.motion_feedback_tolerance * part_aware(u, v) + 0.01) {
          planned[arc_key(u, v)] = arc.predicted_s;
          ++raised;
        }
        if (nb > 0 && arc.legs.size() == 3 && arc.legs.front().kind == LegKind::kFold) {
          // A base change: its fold leg is u's fold move, its unfold leg v's (reversed).
          if (fold_excess.empty()) fold_excess.assign(plan.configurations.size(), 0.0);
          const std::pair<int, double> ends[2] = {{u, arc.legs.front().predicted_s},
                                                  {v, arc.legs.back().predicted_s}};
          for (const auto& [w, fold_s] : ends) {
            const double excess = fold_s - part_aware.fold_s(w);
            if (excess > (options.motion_feedback_tolerance - 1.0) * part_aware.fold_s(w) + 0.01 &&
                excess > fold_excess[static_cast<size_t>(w)] + 1e-9) {
              fold_excess[static_cast<size_t>(w)] = excess;
              ++raised;
            }
          }
        }
      }
      motions_s += Since(t0);
      // Every arc of `tour` is planned now: its cost with the planned durations is its time.
      const double cost = CycleCost(tour, arc_cost);
      if (cost < best_cost - 1e-9) {
        best_cost = cost;
        best_tour = tour;
      }
      if (round == 0 && raised == 0 && plan.stats.tour_optimal) {
        proven = true;  // the metric's optimum has no detour
        break;
      }
      if (round >= options.motion_feedback_rounds || (raised == 0 && !exact_ok)) break;
      t0 = Clock::now();
      if (raised > 0) {
        instance = std::make_unique<gtsp::Instance>(
            BuildGtspInstance(plan.configurations, arc_cost, GtspModelOptions{}, nullptr));
      }
      const gtsp::Tour previous = best_tour;
      gtsp::Tour next = solve_tour(&previous, light);
      ++plan.stats.motion_feedback_rounds;
      if (gtsp::TourCost(*instance, next) >= best_cost - 1e-9) {
        // The heuristic finds nothing better than the best tour: the exact solver decides.
        const auto exact = exact_ok ? solve_exact() : std::nullopt;
        if (exact && exact->cost >= best_cost - 1e-9) proven = true;
        if (!exact || proven) {
          solve_s += Since(t0);
          break;
        }
        next = exact->tour;
      }
      solve_s += Since(t0);
      tour = std::move(next);
    }
    progress.Finish();
    tour = best_tour;
    plan.stats.tour_optimal = proven;
    plan.stats.motion_feedback_arcs = static_cast<int>(planned.size());
  }
  plan.tour = steps_of(tour);
  if (options.plan_motions) {
    t0 = Clock::now();
    motion::TourMotion tm =
        motion::PlanTourMotion(*in.checker, plan.limits, in.fold, stops_of(plan.tour), motion_options);
    plan.legs = std::move(tm.legs);
    plan.motion_failures = std::move(tm.failures);
    plan.stats.motion_time_s = tm.predicted_s;
    motions_s += Since(t0);
  }
  // The tour's cost under the part-aware metric (the costs given to the GTSP; comparable between methods).
  plan.stats.tour_cost_s = CycleCost(tour, [&part_aware](int u, int v) { return part_aware(u, v); });
  plan.stats.time_s["gtsp_solve"] = solve_s;
  if (options.plan_motions) plan.stats.time_s["motions"] = motions_s;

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
