#include "planner/plan/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <utility>

#include "planner/common/demand.h"
#include "planner/common/progress.h"
#include "planner/common/random.h"
#include "planner/plan/arc_costs.h"
#include "planner/plan/gtsp_export.h"
#include "planner/plan/gtsp_model.h"
#include "planner/plan/motion_feedback.h"
#include "planner/plan/part_aware_cost.h"
#include "planner/plan/tour_solver.h"
#include "planner/robot/kinematics.h"
#include "planner/robot/tool.h"

namespace manitour::plan {

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The tool pose of the start configuration (the two-stage baseline's start node).
tasks::Task StartTask(const robot::RobotModel& model, const Eigen::VectorXd& start) {
  robot::KinematicsData data(model);
  tasks::Task t;
  t.name = "start";
  const Eigen::Isometry3d X_WT = robot::ToolPose(model, start, &data);
  t.p = X_WT.translation();
  t.q = Eigen::Quaterniond(X_WT.linear());
  return t;
}

// The floor region the base planner samples: every configuration's and task's (x, y), 2 m around.
std::pair<Eigen::Vector2d, Eigen::Vector2d> Workspace(
    const PlanInputs& in, const std::vector<Configuration>& configurations, int num_base_dofs) {
  Eigen::Vector2d lo = in.start.head<2>(), hi = lo;
  if (num_base_dofs != 3) return {lo, hi};
  for (const auto& c : configurations) {
    lo = lo.cwiseMin(c.q.head<2>());
    hi = hi.cwiseMax(c.q.head<2>());
  }
  for (const auto& t : in.tasks) {
    lo = lo.cwiseMin(t.p.head<2>());
    hi = hi.cwiseMax(t.p.head<2>());
  }
  lo.array() -= 2.0;
  hi.array() += 2.0;
  return {lo, hi};
}

// A plan with what is known before planning: the inputs and the options.
Plan NewPlan(const PlanInputs& in, const PlannerOptions& options) {
  Plan plan;
  plan.scene_file = in.scene_file;
  plan.seed = options.configs.seed;
  plan.method = options.configs.method;
  plan.options_json = in.options_json;
  plan.joint_names = in.model->joint_names();
  plan.tasks = in.tasks;
  plan.standoff_m = options.configs.standoff_m;
  plan.fold = in.fold;
  plan.motion = options.motion;
  return plan;
}

TourSolverOptions TourOptionsFor(const PlannerOptions& options) {
  TourSolverOptions t;
  t.joint = options.configs.method != Method::kTwoStage;
  t.gtsp = options.gtsp;
  t.seed = options.configs.seed;
  t.exact_max_clusters = options.exact_max_clusters;
  t.exact_max_work = options.exact_max_work;
  t.task_metric = options.task_metric;
  t.threads = options.configs.threads;
  return t;
}

MotionFeedbackOptions FeedbackOptionsFor(const PlannerOptions& options) {
  MotionFeedbackOptions f;
  f.max_rounds = options.motion_feedback_rounds;
  f.tolerance = options.motion_feedback_tolerance;
  f.threads = options.configs.threads;
  f.resolve = options.gtsp;  // re-solves repair the tour: one LNS walk
  f.resolve.population_size = 1;
  f.resolve.stagnation_per_cluster = std::min(f.resolve.stagnation_per_cluster, 1.0);
  return f;
}

void FillStats(const ConfigGenResult& gen, Plan* plan) {
  PlanStats& s = plan->stats;
  s.tasks = static_cast<int>(plan->tasks.size());
  s.fictitious_tasks = static_cast<int>(plan->fictitious_tasks.size());
  s.base_candidates = static_cast<int>(plan->base_candidates.size());
  s.configurations = static_cast<int>(plan->configurations.size()) - 1;
  s.base_stops = CountBaseStops(plan->tour);
  s.ik_solves = gen.ik_solves;
}

}  // namespace

ConfigGenOptions DefaultConfigGenOptions() {
  ConfigGenOptions c;
  // The scene's default clearance; LoadProblem adds the robot's working-point offset.
  c.standoff_m = robot::kDefaultWorkingStandoff;
  c.isodata.k_init = 4;
  c.isodata.l_min = 0.2;
  c.isodata.alpha = 0.2;
  c.isodata.metric = DefaultTaskMetric();
  c.fixed_base_ik.max_attempts = 8;
  return c;
}

tasks::TaskMetricOptions DefaultTaskMetric() {
  tasks::TaskMetricOptions t;
  t.k_tasks = 0.3;
  t.kind = tasks::TaskKind::kAxis;
  return t;
}

CspaceMetricOptions DefaultPlanMetric() {
  CspaceMetricOptions m;
  m.k_config = 1.0;
  m.k_base = 0.5;
  m.arm = ArmMetric::kMax;
  m.profile = TimeProfile::kTrapezoid;
  // The base moves as a differential drive (rotate, drive, rotate): the metric's base term is that
  // move's time, which counts the turns that eq. 9's Manhattan term leaves out. Its limits are the
  // motions' (ResolveMetricOptions).
  m.base = BaseMetric::kRotateDriveRotate;
  return m;
}

gtsp::SolverOptions DefaultPlanGtsp() {
  gtsp::SolverOptions g = gtsp::SolverOptions::Default();
  // Reproducible at every size: stop on stagnation (3 × clusters without a new best) or on the
  // iteration limit max(10,000, 3 × clusters) — at ~0.5 ms an iteration on 2 cores, a few seconds
  // up to ~3,000 clusters (20,000 fixed iterations stopped on the 10 s cap from ~1,000 clusters).
  // The time limit is only a safety cap, counted in the search thread's CPU time so that a busy
  // machine does not cut the search short; a solve that hits it says so (gtsp_hit_time_limit).
  // It grows to 0.05 s per cluster on large instances (the 10 s cap was hit from ~1,000 clusters,
  // and the plan then depended on the machine's speed).
  g.time_limit_s = 10.0;
  g.min_time_per_cluster_s = 0.05;
  g.cpu_time = true;
  g.stagnation_per_cluster = 3;
  g.max_iterations = 0;
  g.iterations_per_cluster = 3;
  g.min_iterations = 10000;
  return g;
}

CspaceMetricOptions ResolveMetricOptions(const robot::RobotModel& model,
                                         const PlannerOptions& options,
                                         const Eigen::VectorXd& fold) {
  CspaceMetricOptions mo = options.metric;
  const int nb = model.num_base_joints();
  const int joints = model.num_q() - nb;
  mo.base_dofs = nb;
  mo.base_limits = options.motion.base;  // the metric times the base moves the motions execute
  if (mo.joint_velocity_limits.size() == 0)
    mo.joint_velocity_limits = model.velocity_limits().tail(joints);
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

Plan MakePlan(const PlanInputs& in, const PlannerOptions& options, const PlanControl& control) {
  MANITOUR_DEMAND(in.model && in.checker);
  const robot::RobotModel& model = *in.model;
  const auto t_total = Clock::now();
  const auto report = [&control](const char* stage, int done, int total) {
    if (control.progress) control.progress(stage, done, total);
  };
  const auto stopped = [&](const char* stage, Plan* plan) {
    if (!control.stop()) return false;
    plan->stats.interrupted = true;
    plan->stats.interrupted_in = stage;
    return true;
  };
  Plan plan = NewPlan(in, options);
  // Every motion problem seeded by itself: an arc planned twice (motion feedback, then the tour)
  // gets the same path, and a plan does not depend on what the process planned before.
  motion::MotionOptions motion_options = options.motion;
  if (motion_options.path.seed == 0)
    motion_options.path.seed = DeriveSeed(options.configs.seed, "motion");
  if (motion_options.path.lever_arm_m.size() == 0)
    motion_options.path.lever_arm_m = motion::LeverArms(model);

  // Steps 2–6: clustering, fictitious tasks, base candidates, reachability (configurations.h).
  report("configurations", 0, 0);
  ConfigGenOptions config_options = options.configs;
  if (model.num_base_joints() == 3 && in.fold.size() == model.num_q())
    config_options.fold = in.fold;  // every base must let the robot fold (it drives folded)
  const ConfigGenResult gen =
      GenerateConfigurations(model, *in.checker, in.tasks, in.part, config_options);
  plan.fictitious_tasks = gen.fictitious;
  plan.base_candidates = gen.bases;
  plan.unreached = gen.unreached;
  plan.stats.time_s = gen.time_s;
  plan.configurations.push_back({in.start, -1, -1});
  plan.configurations.insert(plan.configurations.end(), gen.configurations.begin(),
                             gen.configurations.end());
  if (stopped("configurations", &plan)) {
    FillStats(gen, &plan);
    return plan;
  }

  // Step 7: the GTSP instance over the C-space metric (arc_costs.h: corrected by motion feedback).
  auto t0 = Clock::now();
  const CspaceMetricOptions mo = ResolveMetricOptions(model, options, in.fold);
  const int nb = mo.base_dofs;
  const CspaceMetric metric(mo);
  std::vector<Eigen::VectorXd> vertex_q;
  for (const Configuration& c : plan.configurations) vertex_q.push_back(c.q);
  ArcCosts costs(metric, &vertex_q);
  // The ways around the part and the obstacles (part_aware_cost.h): the base moves now, each
  // stop's fold and arm moves when a tour first uses the stop.
  PartAwareCostOptions part_aware_options;
  part_aware_options.threads = options.configs.threads;
  // The exported instance is the whole one: every stop costed.
  part_aware_options.lazy_stops = options.export_gtsp_path.empty();
  PartAwareCost part_aware(costs.indexed(), plan.configurations, *in.checker, in.fold,
                           motion_options,
                           MotionLimits(model, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                        options.arm_accel, options.prismatic_accel),
                           part_aware_options);
  motion_options.floor = part_aware.floor();
  motion_options.fold_paths = &part_aware;
  costs.SetPartAware(&part_aware);
  TourSolverOptions tso = TourOptionsFor(options);
  tso.stop = control.stop;
  TourSolver solver(
      plan.configurations, [&costs](int u, int v) { return costs(u, v); }, in.tasks,
      StartTask(model, in.start), tso);
  double model_s = Since(t0);
  if (!options.export_gtsp_path.empty())
    WriteGtspMilliseconds(solver.instance(), options.export_gtsp_path);

  // Step 8: the tour, proved optimal by the exact solver on small instances. The base stops a tour
  // uses are costed as it reaches them (PartAwareCostOptions::lazy_stops: the others cost the
  // metric, a lower bound), and the GTSP re-solved from it, until the tour's stops are all costed.
  report("gtsp", 0, 1);
  t0 = Clock::now();
  const gtsp::SolverOptions resolve = FeedbackOptionsFor(options).resolve;
  int lazy_resolves = 0;
  double expand_s = 0.0;  // costing stops, counted in the model's time
  const auto cost_stops_of = [&](const gtsp::Tour& t) {
    const auto t1 = Clock::now();
    const bool changed = !costs.ExpandStopsOf(t).empty();
    if (changed) solver.Recost(costs.TakeRecosted());
    expand_s += Since(t1);
    return changed;
  };
  gtsp::Tour tour = solver.Solve(nullptr, options.gtsp);
  for (;;) {
    while (!control.stop() && cost_stops_of(tour)) {
      tour = solver.Solve(&tour, resolve);
      ++lazy_resolves;
    }
    if (!solver.exact_allowed()) break;
    const auto exact = solver.SolveExact();
    if (!exact) break;
    if (!control.stop() && cost_stops_of(exact->tour)) continue;  // the proof was for bounds
    plan.stats.tour_optimal = true;
    if (exact->cost < gtsp::TourCost(solver.instance(), tour) - 1e-9) tour = exact->tour;
    break;
  }
  double solve_s = Since(t0) - expand_s;
  model_s += expand_s;
  report("gtsp", 1, 1);

  // Step 9: motions, first fed back into the GTSP (motion_feedback.h), then for the tour kept (also
  // when the caller stopped the plan: the solvers returned their best tour so far).
  const auto [lo, hi] = Workspace(in, plan.configurations, nb);
  plan.limits = MotionLimits(model, lo, hi, options.arm_accel, options.prismatic_accel);
  const auto steps_of = [&](const gtsp::Tour& t) {
    return TourSteps(solver.instance(), t, plan.configurations, mo.base_tolerance_m + 1e-9,
                     mo.base_tolerance_rad + 1e-9, nb);
  };
  const auto stops_of = [&](const gtsp::Tour& t) {
    std::vector<motion::TourStop> stops;
    for (const auto& s : steps_of(t)) {
      stops.push_back({plan.configurations[static_cast<size_t>(s.vertex)].q, s.vertex,
                       s.task >= 0 ? in.tasks[static_cast<size_t>(s.task)].name : ""});
    }
    return stops;
  };
  double motions_s = 0.0;
  std::optional<MotionFeedback> feedback;
  if (options.plan_motions && tso.joint && options.motion_feedback_rounds > 0 &&
      solver.instance().num_clusters() > 1 && !stopped("gtsp", &plan)) {
    feedback.emplace(*in.checker, plan.limits, in.fold, motion_options, stops_of,
                     FeedbackOptionsFor(options));
    Progress progress("motion feedback",
                      static_cast<std::size_t>(options.motion_feedback_rounds) + 1);
    const MotionFeedbackResult fr =
        feedback->Run(tour, plan.stats.tour_optimal, &costs, &solver, control.stop, [&](int round) {
          progress.Update(static_cast<std::size_t>(round));
          report("motion feedback", round, options.motion_feedback_rounds + 1);
        });
    progress.Finish();
    tour = fr.tour;
    plan.stats.tour_optimal = fr.proven;
    plan.stats.motion_feedback_rounds = fr.resolves;
    plan.stats.motion_feedback_arcs = costs.planned_arcs();
    plan.stats.motion_feedback_last_new_arcs = fr.last_new_arcs;
    lazy_resolves += fr.lazy_resolves;
    motions_s += fr.motions_s;
    solve_s += fr.solve_s;
    if (fr.stopped) {
      plan.stats.interrupted = true;
      plan.stats.interrupted_in = "motion feedback";
    }
  }
  // What the part-aware cost found, with the arm moves motion feedback checked later.
  const PartAwareCostStats pa_end = part_aware.stats();
  plan.stats.part_aware = {{"blocked_folds", pa_end.blocked_folds},
                           {"anchored_folds", pa_end.anchored_folds},
                           {"planned_folds", pa_end.planned_folds},
                           {"unfolded_vertices", pa_end.unfolded_vertices},
                           {"checked_arm_moves", pa_end.checked_arm_moves},
                           {"blocked_arm_moves", pa_end.blocked_arm_moves},
                           {"via_arm_moves", pa_end.via_arm_moves},
                           {"detoured_base_pairs", pa_end.detoured_base_pairs},
                           {"expanded_vertices", pa_end.expanded_vertices},
                           {"expanded_arm_moves", pa_end.expanded_arm_moves},
                           {"expanded_blocked", pa_end.expanded_blocked},
                           {"expanded_stops", pa_end.expanded_stops},
                           {"lazy_resolves", lazy_resolves}};
  plan.tour = steps_of(tour);
  if (!plan.stats.interrupted) stopped("gtsp", &plan);
  if (options.plan_motions && (control.motions_after_stop || !plan.stats.interrupted)) {
    report("motions", 0, 1);
    t0 = Clock::now();
    // The arcs planned during feedback are the tour's legs: reused, not planned again.
    motion::TourMotion tm = feedback ? feedback->TourMotionOf(stops_of(tour))
                                     : motion::PlanTourMotion(*in.checker, plan.limits, in.fold,
                                                              stops_of(tour), motion_options);
    if (feedback && solver.exact_allowed() && tour.size() > 2) {
      // The costs are symmetric, the planned paths are not (each problem is seeded by its start
      // and goal): on an instance small enough to prove, the tour is also planned the other way
      // round and the faster direction kept.
      gtsp::Tour reversed(tour.rbegin(), tour.rend());
      motion::TourMotion back = feedback->TourMotionOf(stops_of(reversed));
      if (back.failures.size() <= tm.failures.size() && back.predicted_s < tm.predicted_s - 1e-6) {
        tour = std::move(reversed);
        tm = std::move(back);
        plan.tour = steps_of(tour);
      }
    }
    plan.legs = std::move(tm.legs);
    plan.motion_failures = std::move(tm.failures);
    plan.stats.motion_time_s = tm.predicted_s;
    motions_s += Since(t0);
    report("motions", 1, 1);
  }
  // The tour's cost under the part-aware metric (the costs given to the GTSP before feedback;
  // comparable between methods).
  plan.stats.tour_cost_s = CycleCost(tour, [&costs](int u, int v) { return costs.Metric(u, v); });
  plan.stats.time_s["gtsp_solve"] = solve_s;
  plan.stats.time_s["gtsp_model"] = model_s;
  plan.stats.time_s["gtsp_model_folds"] = pa_end.folds_s;
  plan.stats.time_s["gtsp_model_arm_moves"] = pa_end.arm_moves_s;
  plan.stats.gtsp_hit_time_limit = solver.hit_time_limit();
  if (options.plan_motions) plan.stats.time_s["motions"] = motions_s;
  FillStats(gen, &plan);
  plan.stats.time_s["total"] = Since(t_total);
  return plan;
}

}  // namespace manitour::plan
