#pragma once
/// @file
/// One still frame of a robot (or of a saved scene.xml) to PNG: what `manitour render` does.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/renderer.h"

namespace manitour::sim {

struct StillRequest {
  /// A scene written by Scene::Write (MJCF on disk). When empty, the robot `urdf_path` is rendered
  /// alone on the floor.
  std::string scene_xml_path;
  std::string urdf_path;  ///< robot URDF (used when scene_xml_path is empty)
  /// Disabled pairs; "" = `<urdf stem>.collision.yaml` beside the URDF when it exists.
  std::string pairs_path;
  /// Configuration. URDF mode: the planner's order (RobotModel::joint_names()); empty = the
  /// named pose `home` of `<urdf stem>.yaml` beside the URDF when it exists, else zeros. Scene
  /// mode: values for `joints` (default: every hinge/slide joint of the model, in model order).
  std::vector<double> q;
  std::vector<std::string> joints;  ///< scene mode only
  /// URDF mode: folders searched first for `package://` packages (then the metadata's, the
  /// environment's and the folders above the URDF).
  std::vector<std::string> package_path;
  std::string out_png;
  RenderOptions render;
};

struct StillResult {
  std::vector<std::string> joint_names;  ///< meaning of q
  Eigen::VectorXd q;
  double render_ms = 0.0;  ///< time of the frame itself (context creation excluded)
};

/// Loads, poses, renders, writes the PNG. @throws InputError naming the file or option at fault
/// (missing file, wrong number of q values, unknown joint).
StillResult RenderStill(const StillRequest& request);

/// Finds `relative` (e.g. "models/tiago/tiago.urdf") in the current folder, else beside the running
/// executable's parent folder (build/manitour → ../models). Returns "" when neither exists.
std::string FindProjectFile(const std::string& relative);

}  // namespace manitour::sim
