#pragma once
/// @file
/// URDF → MJCF conversion of a robot (DESIGN.md data flow step 10). Every URDF link becomes a body
/// of the same name (fixed joints keep their bodies), every moving joint a MuJoCo joint of the same
/// name with its limits, the root link gets the planar base joints `base_x` (slide x), `base_y`
/// (slide y) and `base_yaw` (hinge z), and every joint (base included) gets a position actuator
/// named like the joint. Collision geometry collides; visual geometry is drawn only. Meshes are
/// converted to binary STL assets.
///
/// Servo model: for each joint, kp = M·ω² and damping = 2·ζ·ω·M, where M bounds the joint's
/// diagonal inertia (the largest over qpos0 and 64 seeded configurations within the limits, from a
/// first compilation), ω = 2π·frequency (arm/torso/head and base frequencies below) and ζ the
/// damping ratio. Where the inertia is smaller the servo is overdamped, with its slow pole still at
/// kp/damping = ω/(2ζ). MuJoCo 2.2.2's `<position>` has no `kv`, so
/// the damping is joint damping (integrated implicitly by the Euler integrator). URDF damping and
/// friction are not used (the servo replaces them). Actuator force is limited to the URDF effort.

#include <map>
#include <string>
#include <vector>

#include "planner/robot/inertia.h"
#include "planner/robot/model_info.h"
#include "sim/mj_model.h"

namespace manitour::sim {

/// Names of the planar base joints on the root body.
inline constexpr const char* kBaseX = "base_x";
inline constexpr const char* kBaseY = "base_y";
inline constexpr const char* kBaseYaw = "base_yaw";

struct UrdfConversionOptions {
  /// Folder that relative mesh paths resolve against (usually the URDF's folder). "" = cwd.
  std::string urdf_dir;
  /// Folders searched first for the packages of `package://` mesh URIs
  /// (planner/robot/package_path.h), then ROS_PACKAGE_PATH and AMENT_PREFIX_PATH (when
  /// package_path_from_environment), then the folders above urdf_dir.
  std::vector<std::string> package_path;
  bool package_path_from_environment = true;
  /// Links whose mass or inertia no rigid body has (planner/robot/inertia.h): repaired with one
  /// warning naming them all (RobotMjcf::warnings), or one InputError naming them all.
  robot::InertiaPolicy inertia = robot::InertiaPolicy::kRepair;
  bool print_warnings = true;  ///< also print each warning on stderr ("manitour: warning: …")
  /// Visual meshes with more triangles than this (0 = none) are drawn at full detail only in
  /// quality frames (geom group kQualityVisualGroup); fast frames draw a vertex-clustered copy of
  /// at most fast_visual_max_triangles (>= 4) triangles (group kFastVisualGroup; mesh_simplify.h).
  int fast_visual_min_triangles = 20000;
  int fast_visual_max_triangles = 4000;
  /// Pairs of links that never collide with each other (contact excludes). Unknown links are
  /// errors.
  std::vector<robot::DisabledCollision> disabled_pairs;
  /// Links that get a site of the same name at their origin, in addition to every link without
  /// geometry (a pure frame such as `tool_tip`). Unknown links are errors.
  std::vector<std::string> sites;
  bool planar_base = true;               ///< add base_x, base_y, base_yaw on the root body
  double servo_frequency_hz = 6.0;       ///< ω/2π of torso, arm, head, finger servos, > 0
  double base_servo_frequency_hz = 4.0;  ///< ω/2π of the base joints' servos, > 0
  double damping_ratio = 1.0;            ///< ζ, > 0 (1 = critically damped at qpos0)
  bool limit_force = true;               ///< actuator forcerange = ± URDF effort (when > 0)
  /// Bodies with collision geometry within this distance (m) of the floor z = 0 at qpos0 rest on
  /// the floor (wheels, casters): they never collide with the floor. Default 5 mm.
  double floor_rest_tolerance_m = 0.005;
};

/// The pieces of MJCF for one robot, to be composed into a scene (sim/scene.h).
struct RobotMjcf {
  std::string root_body;                      ///< name of the URDF root link
  std::string body_xml;                       ///< `<body name=root …>…</body>` for <worldbody>
  std::string asset_xml;                      ///< `<mesh …/>` elements for <asset>
  std::string actuator_xml;                   ///< `<position …/>` elements for <actuator>
  std::string contact_xml;                    ///< `<exclude …/>` elements for <contact>
  std::map<std::string, std::string> assets;  ///< mesh file name → binary STL bytes
  std::vector<std::string> joint_names;       ///< every joint, in MJCF order (base joints first)
  std::vector<std::string> link_names;        ///< every body of the robot
  std::vector<std::string> floor_resting_bodies;    ///< bodies exempt from floor contact
  std::vector<std::string> warnings;                ///< e.g. the links whose inertia was repaired
  std::vector<std::string> repaired_inertia_links;  ///< links whose inertia was repaired
};

/// Converts URDF text. `source` names it in errors (usually the file path).
/// @throws InputError when the text is not URDF, a joint type is unsupported (floating, planar),
///   a mesh cannot be read (a `package://` URI: the message names the package and every place
///   looked), links have invalid inertias under InertiaPolicy::kError (all named at once), a
///   disabled pair or site names an unknown link, or an option is invalid.
RobotMjcf ConvertUrdf(const std::string& urdf_xml, const std::string& source,
                      const UrdfConversionOptions& options = {});

/// Reads and converts a URDF file; relative meshes resolve against its folder when
/// options.urdf_dir is empty.
RobotMjcf ConvertUrdfFile(const std::string& path, UrdfConversionOptions options = {});

/// Applies what the robot metadata says about conversion: its package_path (appended) and its
/// inertia policy.
void ApplyModelInfo(const robot::ModelInfo& info, UrdfConversionOptions* options);

/// Contact bits shared by the converter and the scene: the floor collides only with geoms whose
/// conaffinity has kFloorBit; floor-resting bodies lack it.
inline constexpr int kContactBit = 1;
inline constexpr int kFloorBit = 2;

/// Geom groups of heavy visual meshes (UrdfConversionOptions::fast_visual_min_triangles): the full
/// mesh is drawn in quality frames only, its clustered copy in fast frames only (renderer.h).
inline constexpr int kQualityVisualGroup = 4;
inline constexpr int kFastVisualGroup = 5;

/// A model of the robot alone on a floor, with a light (for tests and the viewer).
MjcfFiles StandaloneRobotMjcf(const RobotMjcf& robot);

}  // namespace manitour::sim
