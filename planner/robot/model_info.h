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
std::vector<DisabledCollision> ParseDisabledCollisions(const std::string& text, const std::string& source);

/// True if (a, b) or (b, a) is in `pairs`.
bool IsDisabled(const std::vector<DisabledCollision>& pairs, const std::string& a, const std::string& b);

/// Contents of a robot's metadata YAML (e.g. models/tiago/tiago.yaml).
struct ModelInfo {
  std::filesystem::path urdf;            ///< absolute (resolved against the YAML's folder)
  std::string tool_frame = "tool_tip";
  std::filesystem::path collision;       ///< absolute; empty if the file names none
  std::vector<std::string> base_joints;  ///< e.g. base_x, base_y, base_yaw
  /// name → (joint name → value, m or rad); joints not named are 0.
  std::map<std::string, std::map<std::string, double>> named_poses;
};

/// Reads a metadata YAML. @throws InputError naming the file, line and key when malformed.
ModelInfo LoadModelInfo(const std::filesystem::path& path);

/// The named pose `name` as a configuration of `model` (num_q values), base joints at 0 unless the
/// pose names them. @throws InputError for an unknown pose or a joint the model does not have.
Eigen::VectorXd NamedPose(const RobotModel& model, const ModelInfo& info, const std::string& name);

}  // namespace manitour::robot
