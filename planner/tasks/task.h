#pragma once
/// @file
/// Tasks (thesis §2.1): a task t is an origin O_t and an orientation q_t, 7 coordinates
/// (x y z qw qx qy qz). Frame convention (DESIGN.md): the task's X axis is the tool's approach
/// direction and points INTO the surface of the part. A roll-free task (TaskKind::kAxis, 5 DOF)
/// only constrains that X axis; a full task (TaskKind::kPose, 6 DOF) constrains the whole frame.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace manitour::tasks {

/// What a task constrains. Also selects the direction term of the T-space metric (§5.2).
enum class TaskKind {
  kAxis,  ///< approach axis only; roll about it is free (drilling, deburring, inspection)
  kPose,  ///< full orientation
};

/// "axis" or "pose".
const char* ToString(TaskKind kind);
/// Parses "axis" / "pose". @throws InputError naming the value otherwise.
TaskKind TaskKindFromString(const std::string& name);

struct Task {
  std::string name;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();            ///< origin O_t (m)
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< orientation, unit (w, x, y, z)

  /// Approach direction: the X axis of the task frame, unit, pointing into the surface.
  Eigen::Vector3d Axis() const { return q * Eigen::Vector3d::UnitX(); }
  /// The task frame as a pose X_FT in the frame F the task is expressed in.
  Eigen::Isometry3d Pose() const;
};

/// The rotation whose X axis is `d` (§7.2.2): Gram–Schmidt orthonormalisation of
/// {d, (0,1,0), (0,0,1)} into {e1, e2, e3}, R = [e1, e2, e1 × e2] (det R = +1). When d is (nearly)
/// parallel to (0,1,0), (0,0,1) takes the place of (0,1,0) so that the frame stays well defined.
/// `d` need not be unit. @pre d is finite and nonzero (MANITOUR_DEMAND).
Eigen::Quaterniond FrameFromAxis(const Eigen::Vector3d& d);

/// The smallest rotation that turns `q`'s X axis onto `d` applied to `q` (keeps the roll of `q` as
/// well as possible). @pre d nonzero.
Eigen::Quaterniond AlignAxis(const Eigen::Quaterniond& q, const Eigen::Vector3d& d);

/// Task expressed in frame W, given the task in frame P and the pose X_WP of P in W (part frame →
/// world): p_W = X_WP · p_P, q_W = R_WP · q_P. The name is kept.
Task TransformTask(const Eigen::Isometry3d& X_WP, const Task& task_P);
std::vector<Task> TransformTasks(const Eigen::Isometry3d& X_WP, const std::vector<Task>& tasks_P);

/// Pose from a translation (m) and roll-pitch-yaw angles (rad, fixed axes X then Y then Z, i.e.
/// R = Rz(yaw)·Ry(pitch)·Rx(roll), the URDF convention).
Eigen::Isometry3d PoseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

}  // namespace manitour::tasks
