#pragma once
/// @file
/// `manitour plan` (DESIGN.md steps 1–9): tasks → configurations (configurations.h) → GTSP over the
/// C-space metric → tour → motions. The caller supplies the robot model, the collision checker (sim/
/// implements it on the MuJoCo scene) and the part's surface; the planner never links MuJoCo.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "planner/common/collision_checker.h"
#include "planner/gtsp/solver.h"
#include "planner/motion/tour_motion.h"
#include "planner/plan/configurations.h"
#include "planner/plan/cspace_metric.h"
#include "planner/plan/plan.h"
#include "planner/robot/robot_model.h"
#include "planner/surface/bvh.h"

namespace manitour::plan {

struct PlannerOptions {
  ConfigGenOptions configs;  ///< method, seed, threads, n_config, IK, ISODATA, projection
  /// The C-space metric; joint_velocity_limits and fold are filled from the model and `fold`
  /// when empty.
  CspaceMetricOptions metric;
  /// T-space metric of the two-stage baseline's task order.
  tasks::TaskMetricOptions task_metric;
  /// GTSP solver; its seed is derived from configs.seed. Reproducible: it stops on iterations
  /// (max_iterations) or stagnation; time_limit_s is only a safety cap.
  gtsp::SolverOptions gtsp = gtsp::SolverOptions::Default();
  /// Prove the tour optimal with the exact solver when the instance has at most this many clusters
  /// (0 disables). Default 20.
  int exact_max_clusters = 20;
  /// ... and at most this much work, estimated as 2^(clusters − 1) · vertices² (the dynamic
  /// programme's transitions): a few seconds at the default 2·10⁹; the naive method's hundreds of
  /// vertices per cluster would take minutes.
  double exact_max_work = 2e9;
  bool plan_motions = true;
  /// Motion feedback (clustered and naive methods; lazy arc evaluation): the motion of every arc
  /// of the tour is planned; arcs whose planned duration exceeds tolerance × metric + 10 ms
  /// (detours the straight-line metric cannot see) cost their planned duration from then on, and
  /// the GTSP is re-solved from the best tour (one LNS walk); at most this many re-solves (0: the
  /// metric's tour as is). The tour kept is the one whose planned arcs take the least time.
  /// A planned fold (or unfold) move longer than the metric's fold term raises every base-change
  /// arc of its vertex by the excess (they all make that move). Default 8 (airfoil: 258 s of
  /// motion without, 235 s with; ~10 s of planning).
  int motion_feedback_rounds = 8;
  double motion_feedback_tolerance = 1.01;
  /// When not empty, the GTSP instance is also written there in GTSP-LIB format.
  std::string export_gtsp_path;
  motion::MotionOptions motion;
  /// Arm acceleration limits (rad/s², m/s² for prismatic joints), see motion/tour_motion.h.
  double arm_accel = motion::kDefaultArmAccel;
  double prismatic_accel = motion::kDefaultPrismaticAccel;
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

/// Plans. Unreachable tasks are listed in Plan::unreached (the tour covers the rest); motions that
/// found no path in Plan::motion_failures.
Plan MakePlan(const PlanInputs& inputs, const PlannerOptions& options);

/// The C-space metric options of a plan: `options.metric` with what it leaves empty filled from
/// the model (velocity limits, the acceleration limits of the motions) and from `fold` (a full
/// configuration whose joint part is the tuck pose).
CspaceMetricOptions ResolveMetricOptions(const robot::RobotModel& model, const PlannerOptions& options,
                                         const Eigen::VectorXd& fold);

/// Limits for motion planning from the model: joint limits, speeds, accelerations; the base's
/// position bounds from `workspace_lo/hi` (x, y), yaw within ±4π.
motion::RobotLimits MotionLimits(const robot::RobotModel& model, const Eigen::Vector2d& workspace_lo,
                                 const Eigen::Vector2d& workspace_hi, double arm_accel,
                                 double prismatic_accel);

}  // namespace manitour::plan
