#pragma once
/// @file
/// `manitour plan` (DESIGN.md steps 1–9): tasks → configurations (configurations.h) → GTSP over the
/// C-space metric → tour → motions. The caller supplies the robot model, the collision checker
/// (sim/ implements it on the MuJoCo scene) and the part's surface; the planner never links MuJoCo.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "planner/common/collision_checker.h"
#include "planner/common/stop_condition.h"
#include "planner/gtsp/solver.h"
#include "planner/motion/tour_motion.h"
#include "planner/plan/configurations.h"
#include "planner/plan/cspace_metric.h"
#include "planner/plan/plan.h"
#include "planner/robot/robot_model.h"
#include "planner/surface/bvh.h"

namespace manitour::plan {

/// The defaults of `manitour plan` for a scene file that sets nothing (planner/scene/README.md):
/// PlannerOptions{} is what the command runs.
ConfigGenOptions DefaultConfigGenOptions();  ///< standoff 0.02 m; ISODATA k_init 4, alpha 0.2,
                                             ///< l_min 0.2 m, k_tasks 0.3; 8 fixed-base IK attempts
tasks::TaskMetricOptions DefaultTaskMetric();  ///< k_tasks 0.3, axis distance
CspaceMetricOptions
DefaultPlanMetric();  ///< trapezoid, rotate-drive-rotate at the motions' base limits, k_base 0.5
gtsp::SolverOptions DefaultPlanGtsp();  ///< Default() preset, stagnation 3 × clusters, max(10,000,
                                        ///< 3 × clusters) iterations, 10 s cap of CPU time

struct PlannerOptions {
  ConfigGenOptions configs =
      DefaultConfigGenOptions();  ///< method, seed, threads, n_config, IK, ISODATA, projection
  /// The C-space metric; joint_velocity_limits, joint_acceleration_limits and fold are filled from
  /// the model and `fold` when empty, base_limits are always motion.base (ResolveMetricOptions).
  CspaceMetricOptions metric = DefaultPlanMetric();
  /// T-space metric of the two-stage baseline's task order.
  tasks::TaskMetricOptions task_metric = DefaultTaskMetric();
  /// GTSP solver; its seed is derived from configs.seed. Reproducible: it stops on iterations
  /// (max_iterations) or stagnation; time_limit_s is only a safety cap.
  gtsp::SolverOptions gtsp = DefaultPlanGtsp();
  /// Prove the tour optimal with the exact solver when the instance has at most this many clusters
  /// (0 disables). Default 20.
  int exact_max_clusters = 20;
  /// ... and at most this much work, estimated as 2^(clusters − 1) · vertices² (the dynamic
  /// programme's transitions): a few seconds at the default 2·10⁹; the naive method's hundreds of
  /// vertices per cluster would take minutes.
  double exact_max_work = 2e9;
  bool plan_motions = true;
  /// Motion feedback (clustered and naive methods; motion_feedback.h): at most this many GTSP
  /// re-solves with the planned durations of the tour's arcs (0: the metric's tour as is); an arc
  /// is re-costed when its planned duration exceeds tolerance × metric + 10 ms. Default 8 (airfoil:
  /// 258 s of motion without, 235 s with; ~10 s of planning).
  int motion_feedback_rounds = 8;
  double motion_feedback_tolerance = 1.01;
  /// When not empty, the GTSP instance is also written there in GTSP-LIB format (costs in ms).
  std::string export_gtsp_path;
  motion::MotionOptions motion;
  /// Arm acceleration limits (rad/s², m/s² for prismatic joints), see motion/tour_motion.h.
  double arm_accel = motion::kDefaultArmAccel;
  double prismatic_accel = motion::kDefaultPrismaticAccel;
};

/// Progress of a plan: `stage` ("configurations", "gtsp", "motion feedback", "motions"), `done` of
/// `total` steps (total 0 when unknown). Called on the planning thread.
using PlanProgress = std::function<void(const std::string& stage, int done, int total)>;

/// How a caller steers a running plan.
struct PlanControl {
  /// Checked between stages and feedback rounds (and inside the GTSP solve): when it fires, the
  /// plan stops early with what it has (Plan::stats.interrupted). Default: never.
  StopCondition stop;
  PlanProgress progress;  ///< may be empty
  /// When `stop` has fired before the motions (step 9) of the tour kept: true plans them anyway
  /// (a time limit that should still give a replayable plan); false returns the tour without
  /// motions at once (Ctrl-C on the command: it must stop within a second).
  bool motions_after_stop = true;
};

struct PlanInputs {
  const robot::RobotModel* model = nullptr;
  const CollisionChecker* checker = nullptr;
  const surface::Bvh* part = nullptr;  ///< may be null
  std::vector<tasks::Task> tasks;      ///< world frame
  Eigen::VectorXd start;               ///< start (and end) configuration
  Eigen::VectorXd fold;                ///< full configuration whose joint part is the tuck pose
  std::string scene_file;
  std::string options_json;  ///< resolved options to record in plan.json
};

/// Plans (DESIGN.md steps 2–9). Unreachable tasks are listed in Plan::unreached (the tour covers
/// the rest); motions that found no path in Plan::motion_failures. When `control.stop` fires the
/// plan is returned early with stats.interrupted set: with its best tour and its motions if it had
/// a tour by then (stats.interrupted_in names the stage; without its motions when
/// control.motions_after_stop is false), else without a tour (Plan::complete()
/// false). @throws InputError for invalid options.
Plan MakePlan(const PlanInputs& inputs, const PlannerOptions& options,
              const PlanControl& control = {});

/// The C-space metric options of a plan: `options.metric` with what it leaves empty filled from
/// the model (velocity limits, the acceleration limits of the motions) and from `fold` (a full
/// configuration whose joint part is the tuck pose), and the base limits of the motions
/// (`options.motion.base`).
CspaceMetricOptions ResolveMetricOptions(const robot::RobotModel& model,
                                         const PlannerOptions& options,
                                         const Eigen::VectorXd& fold);

/// Limits for motion planning from the model: joint limits, speeds, accelerations; the base's
/// position bounds from `workspace_lo/hi` (x, y), yaw within ±4π.
motion::RobotLimits MotionLimits(const robot::RobotModel& model,
                                 const Eigen::Vector2d& workspace_lo,
                                 const Eigen::Vector2d& workspace_hi, double arm_accel,
                                 double prismatic_accel);

}  // namespace manitour::plan
