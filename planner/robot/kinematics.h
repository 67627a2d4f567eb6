#pragma once
/// @file
/// Forward kinematics and the geometric Jacobian of a RobotModel, with Eigen. Every function writes
/// into a per-thread KinematicsData sized once at construction: no heap allocation per call.
///
/// Frames: W is the world (the floor, z up); for a mobile robot the URDF root (base_footprint) is
/// at X_WB = Trans(q[0], q[1], 0) · Rz(q[2]). T is the tool frame named in the model options.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "planner/robot/robot_model.h"

namespace manitour::robot {

/// Scratch and results of the kinematics functions, for one thread and one model.
class KinematicsData {
 public:
  explicit KinematicsData(const RobotModel& model);

  /// Pose of every link in the world (index as in RobotModel::links()), after ForwardKinematics.
  std::vector<Eigen::Isometry3d> X_WL;
  /// Tool pose in the world, after any of the functions below.
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  /// World axis (unit) and world origin of every chain joint (3 × n), after ToolPose/ToolJacobian.
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDof> axis_W;
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDof> origin_W;
};

/// Computes the pose of every link (data->X_WL) and the tool pose (data->X_WT).
/// `q` has model.num_q() values (m, rad); joints not in the chain are at 0.
void ForwardKinematics(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                       KinematicsData* data);

/// Computes only the chain to the tool; returns data->X_WT (valid until the next call).
const Eigen::Isometry3d& ToolPose(const RobotModel& model,
                                  const Eigen::Ref<const Eigen::VectorXd>& q, KinematicsData* data);

/// Computes the tool pose (data->X_WT) and the 6 × n geometric Jacobian of the tool frame in the
/// world frame, with respect to q: rows 0–2 are the LINEAR velocity of the tool origin p_WT, rows
/// 3–5 the ANGULAR velocity ω_WT, i.e. [v; ω] = J · q̇. Column i is [a_i × (p_WT − o_i); a_i] for a
/// revolute joint and [a_i; 0] for a prismatic one (a_i, o_i: world axis and origin of joint i).
void ToolJacobian(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                  KinematicsData* data, Jacobian* J);

/// Pose of the URDF root (base_footprint) in the world for base values (x, y, yaw).
Eigen::Isometry3d BasePose(double x, double y, double yaw);

}  // namespace manitour::robot
