#pragma once
/// @file
/// Inputs and outputs of the inverse kinematics (issue 4; thesis §5.4 and §7.2.3): targets (5-DOF
/// axis tasks and 6-DOF poses), the base region of whole-body IK, options and results.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "planner/common/collision_checker.h"

namespace manitour::ik {

enum class TargetKind {
  kAxis,  ///< 5-DOF: tool point and tool X axis (approach) prescribed, roll about X free
  kPose,  ///< 6-DOF: the full tool frame prescribed
};

/// What the tool must reach. The task frame's X axis is the approach direction, pointing INTO the
/// surface. The tool point must sit `standoff_m` in front of the task point, outside the surface:
/// p_goal = p_task − standoff_m · x_task; the tool X axis must equal x_task (and, for kPose, the
/// tool frame must equal the task frame's rotation).
struct Target {
  Eigen::Isometry3d X_WTask = Eigen::Isometry3d::Identity();  ///< task frame in the world
  TargetKind kind = TargetKind::kAxis;
  double standoff_m = 0.0;  ///< >= 0

  /// Tool pose the solver aims at (the rotation's roll is irrelevant for kAxis).
  Eigen::Isometry3d Goal() const;

  static Target Axis(const Eigen::Isometry3d& X_WTask, double standoff_m = 0.0);
  static Target Pose(const Eigen::Isometry3d& X_WTask, double standoff_m = 0.0);
};

/// The floor region where whole-body IK may put the base (thesis §7.2.3: a base far from the task
/// is useless). The base origin (base_footprint) lies in an annulus around `center_xy`, within a
/// sector of polar angles around `sector_center_rad` (the angle of base − center), and the base yaw
/// lies within `yaw_tolerance_rad` of `yaw_nominal_rad`.
struct BaseRegion {
  Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();  ///< m, world floor
  double r_min_m = 0.35;                                ///< m, >= 0
  double r_max_m = 1.05;                                ///< m, > r_min_m
  double sector_center_rad = 0.0;                       ///< polar angle of (base − center)
  double sector_half_angle_rad = M_PI / 3;              ///< (0, π]; π = the whole annulus
  double yaw_nominal_rad = 0.0;                         ///< preferred base heading
  double yaw_tolerance_rad = M_PI / 2;                  ///< (0, π]; π = any heading

  /// The region "in front of" a target: centred on the floor projection of the goal tool point, the
  /// base behind the goal along the horizontal approach direction a_xy (sector around −a_xy),
  /// facing a_xy. When the approach is (nearly) vertical, |a_xy| < 0.2, the sector is the whole
  /// annulus and the heading is free (tolerance π). Radii default to the TIAGo's reach (m).
  static BaseRegion InFrontOf(const Target& target, double r_min_m = 0.35, double r_max_m = 1.05,
                              double sector_half_angle_rad = M_PI / 3,
                              double yaw_tolerance_rad = M_PI / 2);

  /// True if base (x, y, yaw) lies in the region, with tolerance `tol` (m and rad).
  bool Contains(double x, double y, double yaw, double tol = 1e-9) const;
};

/// Options of the IK solver. Defaults reach 1e-6 m / 1e-5 rad round trips.
struct IkOptions {
  int max_iterations = 60;   ///< per attempt, >= 1
  int max_attempts = 30;     ///< initial guess + random restarts, >= 1
  double time_budget_s = 0;  ///< wall-clock budget per solve; 0 = none (reproducible runs use 0)
  double position_tolerance_m = 1e-7;    ///< > 0
  double rotation_tolerance_rad = 1e-6;  ///< > 0
  /// Damping of the Levenberg–Marquardt step: λ = damping_error · ‖e‖² + damping_min.
  double damping_error = 1.0;
  double damping_min = 1e-6;
  double max_step_rad = 0.5;  ///< largest joint change per iteration (rad or m scaled), > 0
  /// Preferred posture of the non-base joints as a secondary objective (null-space of the task),
  /// num_q values (base entries ignored); empty = the middle of every bounded joint's range.
  Eigen::VectorXd preferred;
  double posture_gain = 0.1;  ///< in [0, 1): fraction of the way to `preferred` per iteration
  /// Distinct solutions (SolveMany) differ by more than this in some non-base joint (rad or m).
  double distinct_threshold = 0.25;
  /// When not null, a converged solution that is not free is rejected and the next attempt tried.
  const CollisionChecker* collision_checker = nullptr;

  /// @throws InputError naming the field when a value is out of range.
  void Validate() const;
};

enum class IkStatus {
  kConverged,     ///< within tolerance, within limits (and collision-free when checking is on)
  kNotConverged,  ///< the budget ran out with the residual above tolerance
  kAtLimits,      ///< not converged; the best attempt is near (< 1 cm, < 0.05 rad) with joints
                  ///< pinned at their limits: the limits, not the reach, block the target
  kInCollision,   ///< attempts converged but every converged solution was in collision
};
const char* ToString(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::kNotConverged;
  Eigen::VectorXd q;  ///< num_q values; the best attempt when not converged
  double position_error_m = std::numeric_limits<double>::infinity();
  double rotation_error_rad = std::numeric_limits<double>::infinity();  ///< axis angle for kAxis
  int iterations = 0;                                                   ///< total over attempts
  int attempts = 0;
  CollisionPair collision;  ///< last rejected pair (kInCollision)
  /// Diagnostics (issue 11): every converged attempt the collision checker rejected, counted by
  /// pair in the order first seen, and the last configuration so rejected (empty if none).
  std::vector<std::pair<CollisionPair, int>> rejected;
  Eigen::VectorXd q_rejected;
  /// kAtLimits and kNotConverged: q index of a chain joint (not the base) at a limit in the best
  /// attempt, -1 if none.
  int pinned_joint = -1;

  bool ok() const { return status == IkStatus::kConverged; }
};

}  // namespace manitour::ik
