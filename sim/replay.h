#pragma once
/// @file
/// Replay of a plan in MuJoCo physics (DESIGN.md step 11, issue 6): the time-parametrised legs
/// (planner/common/trajectory.h) are fed to the position actuators, with feed-forward of gravity
/// and Coriolis (qfrc_bias), of the reference acceleration through the mass matrix and of the
/// servo damping times the reference velocity (MuJoCo 2.2.2's <position> has no kv; the damping
/// is joint damping). Each leg holds its goal until settled. Contacts (robot with part, world or
/// itself) are recorded with the bodies and the simulated time; at each task the tool pose is
/// compared with the expected one.

#include <Eigen/Geometry>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "planner/common/stop_condition.h"
#include "planner/common/trajectory.h"
#include "sim/scene.h"

namespace manitour::sim {

struct ReplayOptions {
  /// Settled when every planner joint is within this of the goal (m or rad). Default 2e-4
  /// (0.2 mm at 1 m of lever per joint, well inside 2 mm at the tool).
  double settle_position_tol = 2e-4;
  double settle_velocity_tol = 5e-3;   ///< and moves slower than this (m/s or rad/s)
  double settle_timeout_s = 3.0;       ///< give up settling after this long past the reference end
  bool feed_forward = true;            ///< gravity, Coriolis, inertia and damping feed-forward
  double task_position_tol_m = 0.002;  ///< a task is reached within 2 mm …
  double task_angle_tol_rad = M_PI / 180.0;  ///< … and 1° between approach axes
  /// Checked at every physics step; when it fires, Run throws Interrupted. Default: never.
  StopCondition stop;
};

struct ReplayContact {
  std::string body_a, body_b;
  BodyKind kind_a = BodyKind::kRobot, kind_b = BodyKind::kRobot;
  double t_s = 0.0;      ///< simulated time from the start of the replay
  double depth_m = 0.0;  ///< deepest penetration seen for this pair in this leg (> 0)
};

struct LegReplay {
  LegKind kind = LegKind::kArm;
  std::string to_task;
  double predicted_s = 0.0;
  double measured_s = 0.0;  ///< until settled (or timeout), from the leg start
  bool settled = false;
  double max_tracking_error = 0.0;      ///< max over time and joints of |q − q_ref| (m or rad)
  std::vector<ReplayContact> contacts;  ///< one entry per colliding body pair
  // At a task (to_task not empty), after settling:
  bool has_target = false;
  double pose_error_m = 0.0;    ///< tool position error
  double pose_error_rad = 0.0;  ///< angle between tool and target X (approach) axes
  bool reached = false;
};

struct ReplayResult {
  std::vector<LegReplay> legs;
  int collisions = 0;  ///< total colliding pairs over all legs
  int tasks = 0;       ///< legs that end at a task
  int tasks_reached = 0;
  double max_pose_error_m = 0.0;
  double max_pose_error_rad = 0.0;
  double predicted_time_s = 0.0;
  double measured_time_s = 0.0;
  double simulated_s = 0.0;  ///< total simulated time
  /// MuJoCo's warnings during the replay by kind (sim/mujoco_warnings.h): an instability of the
  /// simulation (bad qacc, full contact buffer …) makes its measurements suspect. Empty when none.
  std::map<std::string, int> mujoco_warnings;
};

/// Called after every physics step with the leg index, the simulated time and, when the step ends
/// a task (settled at a leg with to_task), the task's name ("" otherwise), e.g. for video frames.
using StepCallback = std::function<void(const mjModel&, const mjData&, int leg, double t_s,
                                        const std::string& task_done)>;

class Replayer {
 public:
  /// `joint_names`: meaning of every q in the legs (the planner's order).
  /// @throws InputError naming a joint the scene does not have.
  Replayer(std::shared_ptr<const Scene> scene, std::vector<std::string> joint_names,
           ReplayOptions options = {});

  /// Replays `legs` from `q_start`. `task_poses` maps a task name to the expected tool pose in
  /// the world (only its X axis and origin are compared); a task without an entry is timed but
  /// not scored. @throws InputError naming the leg for a malformed leg (sizes, times);
  /// Interrupted when ReplayOptions::stop fires.
  ReplayResult Run(const Eigen::VectorXd& q_start, const std::vector<Leg>& legs,
                   const std::map<std::string, Eigen::Isometry3d>& task_poses = {},
                   const StepCallback& on_step = {}) const;

  const Scene& scene() const { return *scene_; }

 private:
  std::shared_ptr<const Scene> scene_;
  std::vector<std::string> joint_names_;
  std::vector<int> qpos_, dof_, actuator_;
  ReplayOptions options_;
};

/// A smooth leg (quintic time scaling, zero velocity and acceleration at both ends) from q0 to q1
/// sampled every `dt_s`, whose duration makes the peak speed of every joint at most `velocity`
/// (per joint, m/s or rad/s) and at least `min_duration_s`. For tests and benchmarks.
Leg SmoothLeg(LegKind kind, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
              const Eigen::VectorXd& velocity, double min_duration_s = 0.5, double dt_s = 0.02);

}  // namespace manitour::sim
