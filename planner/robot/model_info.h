#pragma once
/// @file
/// Files kept beside a robot's URDF (models/tiago/): the model metadata (`tiago.yaml`: tool frame,
/// base joint names, named poses such as `home`) and the disabled self-collision pairs
/// (`tiago.collision.yaml`, SRDF-like). Their formats are documented at the top of each file.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "planner/robot/inertia.h"
#include "planner/robot/robot_model.h"

namespace manitour::robot {

/// A pair of URDF links whose collisions are ignored (self-collision checks skip it; the MJCF
/// converter writes a contact exclude).
struct DisabledCollision {
  std::string link_a;
  std::string link_b;
  std::string reason;  ///< rigid | adjacent | never | default
};

/// Reads a `*.collision.yaml`. @throws InputError naming the file and line for a malformed entry or
/// an unknown key.
std::vector<DisabledCollision> LoadDisabledCollisions(const std::filesystem::path& path);
/// The same from text (`source` names it in messages): a map {robot, disabled_collisions} or the
/// list alone; entries [link_a, link_b(, reason)] or {link1, link2(, reason)}, reason one of rigid,
/// adjacent, never, default, menagerie. @throws InputError "FILE:LINE: field '…': …".
std::vector<DisabledCollision> ParseDisabledCollisions(const std::string& text,
                                                       const std::string& source);

/// True if (a, b) or (b, a) is in `pairs`.
bool IsDisabled(const std::vector<DisabledCollision>& pairs, const std::string& a,
                const std::string& b);

// ---- Tool (issue 11: the tool belongs to the robot)
// -------------------------------------------------
/// The tool's working point and length, the `tool:` block of the metadata YAML. A scene's
/// `tool.standoff` is measured from the working point (planner/robot/tool.h), so that a scene needs
/// to know nothing about the gripper or drill the robot carries.
struct ToolInfo {
  /// Working point (fingertip, drill tip) as an offset along the X axis (approach) of the
  /// metadata's `tool_frame`, m, ≥ 0. Used when `working_link` is empty. Default 0: the tool frame
  /// itself.
  double working_offset_m = 0.0;
  /// Alternatively a URDF link whose origin is the working point (rigidly attached to the tool
  /// frame; its offset along the tool frame's X is used). Empty: use `working_offset_m`.
  std::string working_link;
  /// Length of the tool, m, ≥ 0: from the flange it is mounted on to the working point (reported by
  /// the reach diagnostics). 0 = not given.
  double length_m = 0.0;
  bool given = false;  ///< the metadata has a `tool:` block
};
// ---- end of the tool block ----------------------------------------------------------------------

/// Contents of a robot's metadata YAML (e.g. models/tiago/tiago.yaml).
struct ModelInfo {
  std::filesystem::path urdf;  ///< absolute (resolved against the YAML's folder)
  std::string tool_frame = "tool_tip";
  std::filesystem::path collision;       ///< absolute; empty if the file names none
  std::vector<std::string> base_joints;  ///< e.g. base_x, base_y, base_yaw
  /// name → (joint name → value, m or rad); joints not named are 0.
  std::map<std::string, std::map<std::string, double>> named_poses;
  ToolInfo tool;  ///< issue 11: working point and length of the tool (the `tool:` block)

  // ---- Vendor robot descriptions (issue 11, part 6): where meshes are, what to do with bad
  // inertias.
  /// `package_path`: folders searched first for the packages of `package://` URIs
  /// (planner/robot/package_path.h); absolute (resolved against the YAML's folder). Default none.
  std::vector<std::filesystem::path> package_path;
  /// `inertia: repair | error`: what the URDF → MJCF conversion does with links whose mass or
  /// inertia no rigid body has (inertia.h): repair them with one warning naming every such link, or
  /// stop with one error naming all of them. Default repair.
  InertiaPolicy inertia = InertiaPolicy::kRepair;
};

/// Reads a metadata YAML. @throws InputError naming the file, line and key when malformed.
ModelInfo LoadModelInfo(const std::filesystem::path& path);

/// The named pose `name` as a configuration of `model` (num_q values), base joints at 0 unless the
/// pose names them. @throws InputError for an unknown pose or a joint the model does not have.
Eigen::VectorXd NamedPose(const RobotModel& model, const ModelInfo& info, const std::string& name);

}  // namespace manitour::robot
