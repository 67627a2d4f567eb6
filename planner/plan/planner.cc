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
  // Re-solves repair the tour (a few arcs changed): one LNS walk from it, stopped after 0.3 ×
  // clusters iterations without a better tour. 1 × clusters (until session 12) cost the airfoil
  // 10.2 s of GTSP in 19 lazy re-solves for a worse tour (225.89 s against 225.70 s with 0.3,
  // 5.8 s); the zoo's plans are the same.
  f.resolve = options.gtsp;
  f.resolve.population_size = 1;
  f.resolve.stagnation_per_cluster = std::min(f.resolve.stagnation_per_cluster, 0.3);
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

// Progress reports and the caller's stop condition.
struct Stage {
  const PlanControl& control;
  void Report(const char* stage, int done, int total) const {
    if (control.progress) control.progress(stage, done, total);
  }
  // Whether the caller stopped the plan; if so, records where.
  bool Stopped(const char* stage, Plan* plan) const {
    if (!control.stop()) return false;
    plan->stats.interrupted = true;
    plan->stats.interrupted_in = stage;
    return true;
  }
};

// Every motion problem seeded by itself: an arc planned twice (motion feedback, then the tour)
// gets the same path, and a plan does not depend on what the process planned before.
motion::MotionOptions PlanMotionOptions(const robot::RobotModel& model,
                                        const PlannerOptions& options) {
  motion::MotionOptions m = options.motion;
  if (m.path.seed == 0) m.path.seed = DeriveSeed(options.configs.seed, "motion");
  if (m.path.lever_arm_m.size() == 0) m.path.lever_arm_m = motion::LeverArms(model);
  return m;
}

// Steps 2–6 (configurations.h): the plan's configurations (the start first), fictitious tasks,
// base candidates and unreached tasks.
ConfigGenResult GenerateStage(const PlanInputs& in, const PlannerOptions& options,
                              const Stage& stage, Plan* plan) {
  stage.Report("configurations", 0, 0);
  const robot::RobotModel& model = *in.model;
  ConfigGenOptions config_options = options.configs;
  if (model.num_base_joints() == 3 && in.fold.size() == model.num_q())
    config_options.fold = in.fold;  // every base must let the robot fold (it drives folded)
  ConfigGenResult gen =
      GenerateConfigurations(model, *in.checker, in.tasks, in.part, config_options);
  plan->fictitious_tasks = gen.fictitious;
  plan->base_candidates = gen.bases;
  plan->unreached = gen.unreached;
  plan->stats.time_s = gen.time_s;
  plan->configurations.push_back({in.start, -1, -1});
  plan->configurations.insert(plan->configurations.end(), gen.configurations.begin(),
                              gen.configurations.end());
  return gen;
}

std::vector<Eigen::VectorXd> VertexConfigurations(const std::vector<Configuration>& configs) {
  std::vector<Eigen::VectorXd> q;
  q.reserve(configs.size());
  for (const Configuration& c : configs) q.push_back(c.q);
  return q;
}

PartAwareCostOptions PlanPartAwareOptions(const PlannerOptions& options) {
  PartAwareCostOptions o;
  o.threads = options.configs.threads;
  o.lazy_stops = options.export_gtsp_path.empty();  // the exported instance is the whole one
  return o;
}

// Step 7: the GTSP instance (arc_costs.h): the C-space metric, the ways around the part and the
// obstacles (part_aware_cost.h: the base moves now, each stop's fold and arm moves when a tour
// first uses the stop; corrected by motion feedback), and the solver over them. The parts refer
// to each other: built in place, never copied.
struct TourModel {
  // `motion`: the plan's motion options (PlanMotionOptions), copied by the part-aware cost.
  TourModel(const PlanInputs& inputs, const PlannerOptions& options, const PlanControl& control,
            const std::vector<Configuration>& configs, const motion::MotionOptions& motion)
      : in(inputs),
        configurations(configs),
        mo(ResolveMetricOptions(*inputs.model, options, inputs.fold)),
        metric(mo),
        vertex_q(VertexConfigurations(configs)),
        costs(metric, &vertex_q),
        part_aware(costs.indexed(), configs, *inputs.checker, inputs.fold, motion,
                   MotionLimits(*inputs.model, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                options.arm_accel, options.prismatic_accel),
                   PlanPartAwareOptions(options)),
        tso(TourOptionsFor(options)) {
    costs.SetPartAware(&part_aware);
    tso.stop = control.stop;
    solver.emplace(
        configurations, [this](int u, int v) { return costs(u, v); }, in.tasks,
        StartTask(*in.model, in.start), tso);
    if (!options.export_gtsp_path.empty())
      WriteGtspMilliseconds(solver->instance(), options.export_gtsp_path);
  }
  TourModel(const TourModel&) = delete;
  TourModel& operator=(const TourModel&) = delete;

  // Costs the base stops of `t` not costed yet and recosts their vertices; whether any was.
  bool CostStopsOf(const gtsp::Tour& t) {
    const bool changed = !costs.ExpandStopsOf(t).empty();
    if (changed) solver->Recost(costs.TakeRecosted());
    return changed;
  }
  std::vector<TourStep> Steps(const gtsp::Tour& t) const {
    return TourSteps(solver->instance(), t, configurations, mo.base_tolerance_m + 1e-9,
                     mo.base_tolerance_rad + 1e-9, mo.base_dofs);
  }
  std::vector<motion::TourStop> Stops(const gtsp::Tour& t) const {
    std::vector<motion::TourStop> stops;
    for (const auto& s : Steps(t)) {
      stops.push_back({configurations[static_cast<size_t>(s.vertex)].q, s.vertex,
                       s.task >= 0 ? in.tasks[static_cast<size_t>(s.task)].name : ""});
    }
    return stops;
  }

  const PlanInputs& in;
  const std::vector<Configuration>& configurations;
  const CspaceMetricOptions mo;
  const CspaceMetric metric;
  const std::vector<Eigen::VectorXd> vertex_q;
  ArcCosts costs;
  PartAwareCost part_aware;
  TourSolverOptions tso;
  std::optional<TourSolver> solver;
};

// The tour and where the time of steps 7–9 went.
struct TourTimes {
  gtsp::Tour tour;
  double model_s = 0.0;  // the model, and the stops costed when tours reached them
  double solve_s = 0.0;
  double motions_s = 0.0;
  int lazy_resolves = 0;
};

// Step 8: the tour, proved optimal by the exact solver on small instances. The base stops a tour
// uses are costed as it reaches them (PartAwareCostOptions::lazy_stops: the others cost the
// metric, a lower bound), and the GTSP re-solved from it, until the tour's stops are all costed.
TourTimes SolveTour(TourModel* m, const PlannerOptions& options, const PlanControl& control,
                    const Stage& stage, Plan* plan) {
  TourTimes times;
  stage.Report("gtsp", 0, 1);
  const auto t0 = Clock::now();
  const gtsp::SolverOptions resolve = FeedbackOptionsFor(options).resolve;
  double expand_s = 0.0;  // costing stops, counted in the model's time
  const auto cost_stops_of = [&](const gtsp::Tour& t) {
    const auto t1 = Clock::now();
    const bool changed = m->CostStopsOf(t);
    expand_s += Since(t1);
    return changed;
  };
  const TourSolver& solver = *m->solver;
  gtsp::Tour tour = solver.Solve(nullptr, options.gtsp);
  for (;;) {
    while (!control.stop() && cost_stops_of(tour)) {
      tour = solver.Solve(&tour, resolve);
      ++times.lazy_resolves;
    }
    if (!solver.exact_allowed()) break;
    const auto exact = solver.SolveExact();
    if (!exact) break;
    if (!control.stop() && cost_stops_of(exact->tour)) continue;  // the proof was for bounds
    plan->stats.tour_optimal = true;
    if (exact->cost < gtsp::TourCost(solver.instance(), tour) - 1e-9) tour = exact->tour;
    break;
  }
  times.solve_s = Since(t0) - expand_s;
  times.model_s = expand_s;
  times.tour = std::move(tour);
  stage.Report("gtsp", 1, 1);
  return times;
}

// Step 9a: motion feedback (motion_feedback.h): the tour's arcs planned and their durations fed
// back into the GTSP, re-solved until the tour's time is its cost. Returns the feedback (its
// planned arcs are reused for the tour's motions) when it ran.
std::optional<MotionFeedback> FeedbackStage(TourModel* m, const PlannerOptions& options,
                                            const PlanControl& control, const Stage& stage,
                                            const motion::MotionOptions& motion_options,
                                            TourTimes* times, Plan* plan) {
  std::optional<MotionFeedback> feedback;
  if (!options.plan_motions || !m->tso.joint || options.motion_feedback_rounds <= 0 ||
      m->solver->instance().num_clusters() <= 1 || stage.Stopped("gtsp", plan)) {
    return feedback;
  }
  feedback.emplace(
      *m->in.checker, plan->limits, m->in.fold, motion_options,
      [m](const gtsp::Tour& t) { return m->Stops(t); }, FeedbackOptionsFor(options));
  Progress progress("motion feedback",
                    static_cast<std::size_t>(options.motion_feedback_rounds) + 1);
  const MotionFeedbackResult fr = feedback->Run(
      times->tour, plan->stats.tour_optimal, &m->costs, &*m->solver, control.stop, [&](int round) {
        progress.Update(static_cast<std::size_t>(round));
        stage.Report("motion feedback", round, options.motion_feedback_rounds + 1);
      });
  progress.Finish();
  times->tour = fr.tour;
  plan->stats.tour_optimal = fr.proven;
  plan->stats.motion_feedback_rounds = fr.resolves;
  plan->stats.motion_feedback_arcs = m->costs.planned_arcs();
  plan->stats.motion_feedback_last_new_arcs = fr.last_new_arcs;
  times->lazy_resolves += fr.lazy_resolves;
  times->motions_s += fr.motions_s;
  times->solve_s += fr.solve_s;
  if (fr.stopped) {
    plan->stats.interrupted = true;
    plan->stats.interrupted_in = "motion feedback";
  }
  return feedback;
}

// Step 9b: the motions of the tour kept (motion/tour_motion.h), the arcs planned during feedback
// reused; on a provable instance also the other way round, the faster direction kept.
void MotionStage(const TourModel& m, const MotionFeedback* feedback,
                 const motion::MotionOptions& motion_options, const Stage& stage, TourTimes* times,
                 Plan* plan) {
  stage.Report("motions", 0, 1);
  const auto t0 = Clock::now();
  gtsp::Tour& tour = times->tour;
  motion::TourMotion tm = feedback ? feedback->TourMotionOf(m.Stops(tour))
                                   : motion::PlanTourMotion(*m.in.checker, plan->limits, m.in.fold,
                                                            m.Stops(tour), motion_options);
  if (feedback && m.solver->exact_allowed() && tour.size() > 2) {
    // The costs are symmetric, the planned paths are not (each problem is seeded by its start
    // and goal).
    gtsp::Tour reversed(tour.rbegin(), tour.rend());
    motion::TourMotion back = feedback->TourMotionOf(m.Stops(reversed));
    if (back.failures.size() <= tm.failures.size() && back.predicted_s < tm.predicted_s - 1e-6) {
      tour = std::move(reversed);
      tm = std::move(back);
      plan->tour = m.Steps(tour);
    }
  }
  plan->legs = std::move(tm.legs);
  plan->motion_failures = std::move(tm.failures);
  plan->stats.motion_time_s = tm.predicted_s;
  times->motions_s += Since(t0);
  stage.Report("motions", 1, 1);
}

// The tour's cost under the part-aware metric (the costs given to the GTSP before feedback;
// comparable between methods), what the part-aware cost found (with the arm moves motion
// feedback checked later) and the times of steps 7–9.
void FillTourStats(const TourModel& m, const TourTimes& times, bool plan_motions, Plan* plan) {
  const PartAwareCostStats pa = m.part_aware.stats();
  plan->stats.part_aware = {
      {"blocked_folds", pa.blocked_folds},         {"anchored_folds", pa.anchored_folds},
      {"planned_folds", pa.planned_folds},         {"unfolded_vertices", pa.unfolded_vertices},
      {"checked_arm_moves", pa.checked_arm_moves}, {"blocked_arm_moves", pa.blocked_arm_moves},
      {"via_arm_moves", pa.via_arm_moves},         {"detoured_base_pairs", pa.detoured_base_pairs},
      {"expanded_vertices", pa.expanded_vertices}, {"expanded_arm_moves", pa.expanded_arm_moves},
      {"expanded_blocked", pa.expanded_blocked},   {"expanded_stops", pa.expanded_stops},
      {"lazy_resolves", times.lazy_resolves}};
  const ArcCosts& costs = m.costs;
  plan->stats.tour_cost_s =
      CycleCost(times.tour, [&costs](int u, int v) { return costs.Metric(u, v); });
  plan->stats.time_s["gtsp_solve"] = times.solve_s;
  plan->stats.time_s["gtsp_model"] = times.model_s;
  plan->stats.time_s["gtsp_model_folds"] = pa.folds_s;
  plan->stats.time_s["gtsp_model_arm_moves"] = pa.arm_moves_s;
  plan->stats.gtsp_hit_time_limit = m.solver->hit_time_limit();
  if (plan_motions) plan->stats.time_s["motions"] = times.motions_s;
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
  const auto t_total = Clock::now();
  const Stage stage{control};
  Plan plan = NewPlan(in, options);
  motion::MotionOptions motion_options = PlanMotionOptions(*in.model, options);

  // Steps 2–6: clustering, fictitious tasks, base candidates, reachability.
  const ConfigGenResult gen = GenerateStage(in, options, stage, &plan);
  if (stage.Stopped("configurations", &plan)) {
    FillStats(gen, &plan);
    return plan;
  }
  // Step 7: the GTSP instance over the part-aware C-space metric.
  const auto t_model = Clock::now();
  TourModel model(in, options, control, plan.configurations, motion_options);
  const double model_s = Since(t_model);
  motion_options.floor = model.part_aware.floor();
  motion_options.fold_paths = &model.part_aware;
  // Step 8: the tour, its base stops costed as it reaches them, proved on small instances.
  TourTimes times = SolveTour(&model, options, control, stage, &plan);
  times.model_s += model_s;
  // Step 9: motions, first fed back into the GTSP, then for the tour kept (also when the caller
  // stopped the plan: the solvers returned their best tour so far).
  const auto [lo, hi] = Workspace(in, plan.configurations, model.mo.base_dofs);
  plan.limits = MotionLimits(*in.model, lo, hi, options.arm_accel, options.prismatic_accel);
  const std::optional<MotionFeedback> feedback =
      FeedbackStage(&model, options, control, stage, motion_options, &times, &plan);
  plan.tour = model.Steps(times.tour);
  if (!plan.stats.interrupted) stage.Stopped("gtsp", &plan);
  if (options.plan_motions && (control.motions_after_stop || !plan.stats.interrupted)) {
    MotionStage(model, feedback ? &*feedback : nullptr, motion_options, stage, &times, &plan);
  }
  FillTourStats(model, times, options.plan_motions, &plan);
  FillStats(gen, &plan);
  plan.stats.time_s["total"] = Since(t_total);
  return plan;
}

}  // namespace manitour::plan
