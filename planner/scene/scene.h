#pragma once
/// @file
/// The scene file (DESIGN.md "Scene file (YAML)"): which robot, which part and where, which tasks,
/// the fixed obstacles, and every parameter of the planner. `LoadScene` reads and validates it; the
/// result is plain data that the planner and the simulator take as `const&`.
///
/// Every key, its unit, range and default is documented in planner/scene/README.md. Relative paths
/// in the file are resolved against the folder of the scene file, so the fields below hold paths
/// that can be opened from any working directory. Unknown keys, wrong types, out-of-range values
/// and missing required keys throw InputError naming the file, the line and the key path
/// (`scene.yaml:3: unknown key 'part.colour'`).

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "planner/common/metric_kinds.h"
#include "planner/tasks/task.h"
#include "planner/tasks/task_io.h"

namespace manitour::scene {

/// Task kind (DESIGN.md "Task frame"): `kAxis` tasks leave the roll about the approach axis free
/// (5-DOF: drilling, deburring, inspection); `kPose` tasks fix the full orientation (6-DOF).
using TaskKind = tasks::TaskKind;

/// Terms of the C-space metric (thesis §6.1), shared with the planner.
using manitour::ArmMetric;
using manitour::TimeProfile;
using manitour::ToString;

/// Rotation term of the T-space metric (DESIGN.md "Rotation distance"): the full rotation angle
/// 2·atan2(‖v‖, |s|) (`kFull`) or the angle between approach (X) axes (`kAxis`).
enum class RotationDistance { kFull, kAxis };

struct RobotSpec {
  std::filesystem::path urdf;           ///< required; resolved against the scene folder
  std::string tool_frame = "tool_tip";  ///< URDF link whose X axis is the tool's approach direction
  /// Start (and end) configuration of the tour in the planner's q order (TIAGo:
  /// [x, y, yaw, torso, arm_1 … arm_7], m and rad). Empty: the origin with the model's home pose.
  std::vector<double> start;
  /// Arm/torso pose for base moves, the chain joints only (TIAGo: [torso, arm_1 … arm_7]) or a full
  /// q (its base part is ignored). Empty: the model's home/tuck pose.
  std::vector<double> fold;
  /// Folders searched first for the packages of the URDF's `package://` mesh URIs (then the robot
  /// metadata's package_path, ROS_PACKAGE_PATH, AMENT_PREFIX_PATH and the folders above the URDF;
  /// planner/robot/package_path.h). Resolved against the scene folder. Default none.
  std::vector<std::filesystem::path> package_path;
};

struct PartSpec {
  std::filesystem::path
      mesh;  ///< required; any format assimp reads (MuJoCo needs binary STL or OBJ)
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();  ///< pose of the part frame in the world
  double scale =
      1.0;  ///< uniform scale applied to the mesh vertices (not to task coordinates), > 0
};

struct TasksSpec {
  std::filesystem::path file;       ///< required; CSV `name,x,y,z,qw,qx,qy,qz` in the part frame
  TaskKind kind = TaskKind::kAxis;  ///< `axis` or `pose`
  /// `max_count`: the most tasks the file may hold (a larger file is refused at its first task
  /// over the limit); default tasks::kDefaultMaxTasks.
  size_t max_count = tasks::kDefaultMaxTasks;
};

/// A fixed obstacle in the world: a box (full side lengths) or a mesh, with its pose.
struct Obstacle {
  enum class Shape { kBox, kMesh };
  Shape shape = Shape::kBox;
  std::string name;                                  ///< optional; default "obstacle_<index>"
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  ///< box: full side lengths (x, y, z), > 0
  std::filesystem::path mesh;  ///< mesh: file, resolved against the scene folder
  double scale = 1.0;          ///< mesh: uniform scale, > 0
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  ///< pose of the obstacle (box centre)
};

struct ToolSpec {
  /// Clearance (m, ≥ 0) of the tool's working point (the fingertips, a drill tip: the robot's
  /// metadata, planner/robot/tool.h) in front of the task origin, along −X of the task. Without
  /// metadata the working point is the tool frame. Default 0.02 (robot::kDefaultWorkingStandoff).
  double standoff_m = 0.02;
};

/// C-space and T-space metric constants (thesis §5.2, §6.1).
struct MetricSpec {
  double k_tasks = 0.3;   ///< d_tasks = sqrt(‖ΔO‖² + k_tasks·θ²) (eq. 3), m²/rad², ≥ 0
  double k_config = 1.0;  ///< weight of the base term against the arm term, ≥ 0
  double k_base = 0.5;    ///< weight of the base heading change, 1/rad, ≥ 0
  ArmMetric arm = ArmMetric::kMax;
  TimeProfile profile = TimeProfile::kTrapezoid;
  /// Rotation term of d_tasks; when the file does not set it: `kAxis` for axis tasks, `kFull` for
  /// pose tasks.
  RotationDistance rotation = RotationDistance::kAxis;
  std::filesystem::path calibration;  ///< optional calibration file (validate-metric); empty: none
};

/// ISODATA parameters (thesis §5.3, Algorithms 1 and 2).
struct IsodataSpec {
  int k_init = 4;             ///< initial number of clusters, ≥ 1
  int n_min = 1;              ///< minimum cluster size, ≥ 1
  int i_max = 20;             ///< iterations, ≥ 1
  double sigma_max_m = 0.25;  ///< split threshold on the per-coordinate standard deviation, > 0
  double l_min_m = 0.2;       ///< merge threshold on the centroid distance, ≥ 0
  int p_max = 2;              ///< merges per iteration, ≥ 0
  double alpha = 0.2;         ///< relative centroid offset when splitting, in (0, 1)
};

/// Extra planner settings.
struct PlannerSpec {
  int ik_branches = 1;  ///< IK solutions kept per (base candidate, task), ≥ 1
  /// GTSP safety cap (CPU s per solve), > 0; at least 0.05 s per cluster (PlannerOptions::gtsp).
  double time_limit_s = 10.0;
  int threads = 0;  ///< worker threads, ≥ 0; 0 means all cores
  /// GTSP re-solves with the planned durations of the tour's arcs, ≥ 0 (0: none)
  int motion_feedback = 8;
};

/// A loaded scene. Paths are absolute or relative to the working directory (already resolved).
struct Scene {
  std::filesystem::path file;  ///< the scene file as given to LoadScene
  std::filesystem::path dir;   ///< its folder, against which relative paths were resolved
  RobotSpec robot;
  PartSpec part;
  TasksSpec tasks;
  std::vector<Obstacle> obstacles;
  ToolSpec tool;
  MetricSpec metric;
  IsodataSpec isodata;
  int n_config = 2;   ///< whole-body IK solutions per fictitious task (§5.4), ≥ 1
  uint64_t seed = 1;  ///< top-level seed; every stage derives its own with DeriveSeed
  PlannerSpec planner;
};

/// Reads and validates a scene file.
/// @throws InputError naming the file, line and key path on any error (unreadable file, YAML
/// syntax,
///         unknown key, wrong type, out-of-range value, missing required key).
Scene LoadScene(const std::filesystem::path& path);

/// Parses scene YAML text. `path` names the file in messages; relative paths in the text are
/// resolved against its parent folder. @throws InputError as LoadScene.
Scene ParseScene(const std::string& yaml_text, const std::filesystem::path& path);

const char* ToString(RotationDistance rotation);

}  // namespace manitour::scene
