#pragma once
/// @file
/// Means and local coordinates of sets of tasks, for ISODATA's centroids (thesis §5.3) without the
/// raw quaternion average that §7.2 shows to be wrong.
///
/// Local coordinates of a task x around a centroid z (6 numbers, all in metres):
///   [ p_x − z_p (3),  √k_tasks · ω ]
/// with ω (rad, world frame) the rotation vector that takes z's direction to x's:
///   - kAxis: ω = angle(z_axis, x_axis) · unit(z_axis × x_axis) (ω ⟂ z_axis; 0 when parallel),
///   - kPose: ω = log(q_x ⊗ q̄_z), taking the short way (q ≡ −q), |ω| = RotationAngle.
/// So ‖local(x)‖ = d_tasks(x, z) exactly: per-coordinate deviations (ISODATA's σ_il) are in the
/// metric's own units and comparable with σ_max.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "planner/tasks/task.h"
#include "planner/tasks/tspace_metric.h"

namespace manitour::tasks {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Normalised mean of unit vectors; when the mean (nearly) vanishes (e.g. two opposite axes), the
/// member axis with the smallest sum of angles to the others (the medoid) is returned.
/// @pre axes non-empty.
Eigen::Vector3d MeanAxis(const std::vector<Eigen::Vector3d>& axes);

/// Rotation mean of unit quaternions: signs aligned with the first one, the normalised sum as a
/// start, then Karcher (geodesic) iterations on SO(3): q ← exp(mean_i log(q_i ⊗ q̄)) ⊗ q.
/// Independent of the signs of the inputs. @pre qs non-empty.
Eigen::Quaterniond MeanRotation(const std::vector<Eigen::Quaterniond>& qs);

/// Centroid of the tasks indexed by `members`: the mean origin, and for kAxis the frame of the
/// mean axis (FrameFromAxis, roll irrelevant), for kPose the rotation mean. @pre members non-empty.
Task MeanTask(const std::vector<Task>& tasks, const std::vector<int>& members, TaskKind kind);

/// The local coordinates of `x` around `z` (see the file comment).
Vector6d LocalCoordinates(const Task& z, const Task& x, const TaskMetricOptions& metric);

/// The task whose local coordinates around `z` are `delta` (inverse of LocalCoordinates, up to
/// the roll of kAxis tasks): p = z_p + δ_p; direction rotated by exp(δ_ω / √k_tasks) in the world
/// frame. With k_tasks = 0 the direction is kept.
Task Displace(const Task& z, const Vector6d& delta, const TaskMetricOptions& metric);

/// Rotation vector (rad) ↔ unit quaternion.
Eigen::Vector3d LogRotation(const Eigen::Quaterniond& q);
Eigen::Quaterniond ExpRotation(const Eigen::Vector3d& omega);

}  // namespace manitour::tasks
