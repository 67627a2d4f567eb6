#pragma once
/// @file
/// The T-space metric d_tasks (thesis §5.2, eq. 3–7) with DESIGN.md's corrections:
///
///   d_tasks(u, v) = sqrt( ‖O_v − O_u‖² + k_tasks · d_direction(u, v)² )      (eq. 3, 4)
///
/// d_direction is, for full (pose) tasks, the rotation angle between q_u and q_v,
/// θ = 2·atan2(‖v‖, |s|) with (s, v) = q_u ⊗ q̄_v (eq. 7 with |s|, so that q ≡ −q and θ ∈ [0, π]);
/// for roll-free (axis) tasks, the angle between the approach axes x_u, x_v,
/// atan2(‖x_u × x_v‖, x_u · x_v) ∈ [0, π]. Both are well conditioned at small angles.
/// The metric is positive, symmetric and zero on (u, u); it does not satisfy the triangle
/// inequality in general (it is a heuristic, §5.2).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "planner/tasks/task.h"

namespace manitour::tasks {

struct TaskMetricOptions {
  /// Weight of the direction term (m²/rad²), ≥ 0. Default 0.1: a 1 rad change of direction counts
  /// like √0.1 ≈ 0.32 m of travel of the tool, a 90° change like 0.5 m, which is the scale of the
  /// TIAGo arm's workspace (reach ~0.6–0.9 m): tasks on faces at right angles are rarely served
  /// well from one base pose.
  double k_tasks = 0.1;
  /// Which direction distance: kAxis (approach-axis angle) or kPose (rotation angle).
  TaskKind kind = TaskKind::kAxis;

  /// @throws InputError naming the field when k_tasks is negative or not finite.
  void Validate() const;
};

/// Rotation angle (rad, [0, π]) between two unit quaternions: 2·atan2(‖v‖, |s|), (s, v) = a ⊗ b̄.
double RotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

/// Angle (rad, [0, π]) between two nonzero vectors: atan2(‖a × b‖, a · b).
double AxisAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// d_direction(u, v) (rad) for the given kind.
double DirectionDistance(const Task& u, const Task& v, TaskKind kind);

/// d_tasks(u, v) (m, eq. 3).
double TaskDistance(const Task& u, const Task& v, const TaskMetricOptions& options = {});

}  // namespace manitour::tasks
