#pragma once
/// @file
/// The planner's immutable description of a robot: the kinematic chain from the world to a named
/// tool frame, loaded from any URDF with urdfdom, with the mobile base as three virtual joints in
/// front
/// (`base_x`, `base_y` slides and the `base_yaw` hinge). For the TIAGo the configuration vector is
/// `q = [x, y, yaw, torso, arm_1 … arm_7]` (11 values, m and rad). Joints of the URDF that are not
/// on the path from the root to the tool (head, fingers) are held at 0. Every link of the URDF is
/// kept with its parent, so the pose of every link can be computed (kinematics.h).
///
/// Model and data are separate (MuJoCo mjModel/mjData, Pinocchio Model/Data): a RobotModel is
/// shared read-only between threads, each thread owns a KinematicsData.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "planner/common/motion_time.h"

namespace manitour::robot {

/// Largest number of chain joints (virtual base joints included) a RobotModel accepts. Fixed-size
/// maximum so that kinematics scratch never allocates.
inline constexpr int kMaxDof = 16;

/// Column vector of joint values with a fixed maximum size (no heap).
using VectorQ = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
/// 6 × n geometric Jacobian with a fixed maximum size (no heap).
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDof>;

enum class JointType {
  kRevolute,   ///< rotation about `axis` (rad); continuous if both limits are infinite
  kPrismatic,  ///< translation along `axis` (m)
};

/// One actuated (or virtual) joint of the chain, in q order.
struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  bool is_virtual_base = false;  ///< base_x, base_y, base_yaw
  bool continuous = false;       ///< revolute without limits (URDF `continuous`, base_yaw)
  double lower = 0.0;            ///< m or rad; -inf when unbounded
  double upper = 0.0;            ///< m or rad; +inf when unbounded
  double velocity = 0.0;         ///< velocity limit, m/s or rad/s (> 0)
  double effort = 0.0;           ///< N or N·m (0 when the URDF gives none)
  /// Fixed transform from the previous chain joint's moving frame (the world for the first joint)
  /// to this joint's frame; fixed URDF joints in between are folded in.
  Eigen::Matrix3d R_prev;
  Eigen::Vector3d p_prev;
  Eigen::Vector3d axis;  ///< unit axis in this joint's frame
};

/// One URDF link (plus nothing virtual); links are stored parents first.
struct Link {
  std::string name;
  int parent = -1;    ///< index in links(), -1 for the URDF root
  std::string joint;  ///< name of the URDF joint from the parent ("" for the root)
  int q_index = -1;   ///< index in q of that joint, -1 if it does not move in the chain
  JointType type = JointType::kRevolute;                   ///< meaningful when q_index >= 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         ///< joint axis in the joint frame
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< URDF joint origin in the parent link
};

struct RobotModelOptions {
  /// URDF link that is the tool frame (its X axis is the approach direction). Default "tool_tip".
  std::string tool_frame = "tool_tip";
  /// No virtual base joints: the URDF root is fixed at the world origin. Default false.
  bool fixed_base = false;
  /// The base whose speeds are the velocity limits of the virtual base joints: base_x and base_y
  /// at v_lin_mps, base_yaw at w_radps (default PMB2's, planner/common/motion_time.h).
  DiffDriveLimits base_limits;
};

class RobotModel {
 public:
  /// Loads a URDF file. @throws InputError naming the file when it cannot be read, is not a URDF
  /// (urdfdom's reason is quoted), names no link `options.tool_frame`, has a revolute or prismatic
  /// joint on the chain without limits, an unsupported joint type (floating, planar) on the chain,
  /// or more than kMaxDof chain joints.
  static RobotModel FromUrdfFile(const std::filesystem::path& path,
                                 const RobotModelOptions& options = {});
  /// Same from URDF text; `source_name` names it in error messages.
  static RobotModel FromUrdfString(const std::string& urdf_xml,
                                   const RobotModelOptions& options = {},
                                   const std::string& source_name = "<urdf string>");

  const std::string& name() const { return name_; }      ///< URDF robot name
  const std::string& source() const { return source_; }  ///< file or source name
  const RobotModelOptions& options() const { return options_; }

  int num_q() const { return static_cast<int>(joints_.size()); }
  /// 3 (base_x, base_y, base_yaw) or 0 with fixed_base. They are q[0..2].
  int num_base_joints() const { return num_base_; }
  const std::vector<Joint>& joints() const { return joints_; }
  /// Joint names in q order, e.g. base_x, base_y, base_yaw, torso_lift_joint, arm_1_joint …
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  /// Index in q of a joint, or -1.
  int JointIndex(const std::string& name) const;

  Eigen::VectorXd lower_limits() const;     ///< n, -inf for unbounded joints
  Eigen::VectorXd upper_limits() const;     ///< n, +inf for unbounded joints
  Eigen::VectorXd velocity_limits() const;  ///< n, m/s or rad/s

  /// All URDF links, parents before children.
  const std::vector<Link>& links() const { return links_; }
  /// Index in links() of a link, or -1.
  int LinkIndex(const std::string& name) const;
  int tool_link() const { return tool_link_; }
  const std::string& tool_frame() const { return options_.tool_frame; }

  /// Transform from the last chain joint's moving frame to the tool frame.
  const Eigen::Matrix3d& R_last_tool() const { return R_tool_; }
  const Eigen::Vector3d& p_last_tool() const { return p_tool_; }

  /// True if every bounded joint is within [lower - tol, upper + tol]. `q` has num_q() values.
  bool WithinLimits(const Eigen::Ref<const Eigen::VectorXd>& q, double tol = 0.0) const;
  /// A configuration of zeros clamped into the limits.
  Eigen::VectorXd Neutral() const;

 private:
  RobotModel() = default;

  std::string name_;
  std::string source_;
  RobotModelOptions options_;
  int num_base_ = 0;
  std::vector<Joint> joints_;
  std::vector<std::string> joint_names_;
  std::vector<Link> links_;
  int tool_link_ = -1;
  Eigen::Matrix3d R_tool_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_tool_ = Eigen::Vector3d::Zero();
};

}  // namespace manitour::robot
