#pragma once
/// @file
/// `manitour robot check URDF`: what a user needs to know before planning with a robot description
/// nobody tuned for manitour (issue 11, vendor robots). The chain from the root to the tool frame
/// with its limits, the tool frame (and where it came from), the base joints, the movable joints
/// off the chain, the links whose inertia the conversion repairs, and the self-collision pairs in
/// contact at the home pose that are not disabled — candidates for the disabled-pairs file, printed
/// in its format (models/tiago/tiago.collision.yaml) — and optionally a rendered still.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/renderer.h"

namespace manitour::sim {

struct RobotCheckOptions {
  std::string urdf_path;  ///< required
  /// Tool frame; "" = the metadata's, else `tool_tip` when the URDF has it, else the last link of
  /// the longest chain (reported as guessed).
  std::string tool_frame;
  /// Robot metadata (model_info.h); "" = `<urdf stem>.yaml` beside the URDF when it exists.
  std::string model_info_path;
  /// Disabled pairs (SRDF or YAML); "" = the metadata's, else `<urdf stem>.collision.yaml` beside
  /// the URDF when it exists.
  std::string pairs_path;
  /// Folders searched first for `package://` packages (then the metadata's, the environment's, the
  /// folders above the URDF).
  std::vector<std::string> package_path;
  /// Named pose checked for contacts and rendered; when the metadata has no pose `home`, "home"
  /// means the neutral pose (zeros clamped into the limits).
  std::string pose = "home";
  std::string render_png;  ///< "" = no render
  RenderOptions render;
};

/// One movable joint of the URDF.
struct CheckedJoint {
  std::string name;
  std::string type;       ///< revolute | continuous | prismatic
  double lower = 0.0;     ///< m or rad (-inf when unbounded)
  double upper = 0.0;     ///< m or rad (+inf when unbounded)
  double velocity = 0.0;  ///< m/s or rad/s (0 when the URDF gives none)
  double effort = 0.0;    ///< N or N·m (0 when the URDF gives none)
};

/// Two links in contact (self-collision) at the checked pose.
struct LinkContact {
  std::string link_a, link_b;  ///< ordered by name
  double depth_m = 0.0;        ///< deepest penetration between their geoms (>= 0)
};

struct RobotCheckResult {
  std::string robot_name;
  std::string urdf_path;
  std::string model_info_path;  ///< "" when none was found
  std::string pairs_path;       ///< "" when none was found
  std::string root_link;
  std::vector<std::string> base_joints;  ///< virtual planar base joints manitour adds at the root
  std::string tool_frame;
  std::string tool_frame_source;        ///< option | metadata | default | guessed
  std::vector<CheckedJoint> chain;      ///< root → tool, in order (base joints excluded)
  std::vector<CheckedJoint> off_chain;  ///< other movable joints (held at 0 by the planner)
  int links = 0;
  int links_with_collision = 0;
  int disabled_pairs = 0;
  std::vector<std::string> repaired_inertia_links;
  std::vector<std::string> warnings;     ///< from the URDF → MJCF conversion
  std::string pose;                      ///< "home", another named pose, or "neutral"
  std::vector<std::string> joint_names;  ///< meaning of q (the planner's order)
  Eigen::VectorXd q;
  std::vector<LinkContact> contacts;  ///< in contact at q and not disabled, deepest first
  double render_ms = 0.0;             ///< 0 without a render
};

/// Loads, converts and checks the robot; renders when options.render_png is set.
/// @throws InputError naming the file or option at fault (missing file, unknown tool frame, unknown
///   pose, mesh not found, invalid inertias under `inertia: error`).
RobotCheckResult CheckRobot(const RobotCheckOptions& options);

/// The contacts as a disabled-pairs file (`disabled_collisions:` entries with reason `default`, as
/// MoveIt's SRDF calls pairs in contact in the default pose), with the depth as a comment.
std::string ContactsAsDisabledPairsYaml(const RobotCheckResult& result);

}  // namespace manitour::sim
