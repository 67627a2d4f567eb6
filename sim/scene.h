#pragma once
/// @file
/// Scene composition (DESIGN.md step 10): robot (URDF → MJCF) + part mesh + obstacles + floor +
/// lights + an overview camera, as one MJCF model (`scene.xml` + mesh files, also valid for
/// MuJoCo's own viewer), and the compiled model that the collision checker, the replay and the
/// renderer share.
///
/// Body names: the robot's links keep their URDF names; the part is body `part`, obstacles are
/// `obstacle_0`, `obstacle_1`, … (or their given names), the floor is body `floor`.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "sim/mj_model.h"
#include "sim/urdf_to_mjcf.h"

namespace manitour::sim {

struct PartSpec {
  std::string mesh_path;  ///< any format assimp reads; "" = no part
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();  ///< pose of the part frame in the world
  double scale = 1.0;  ///< uniform scale of the mesh coordinates (> 0), e.g. 0.001 for mm
};

struct ObstacleSpec {
  std::string name;  ///< body name; "" = obstacle_<index>
  /// Full side lengths of a box (m); used when mesh_path is empty. Each > 0.
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();
  std::string mesh_path;  ///< a mesh instead of a box (any format assimp reads)
  double scale = 1.0;     ///< mesh scale (> 0)
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  ///< pose in the world
};

struct SceneSpec {
  std::string urdf_path;                ///< robot URDF (required)
  std::string disabled_pairs_path;      ///< disabled collision pairs file; "" = none
  std::string tool_frame = "tool_tip";  ///< URDF link that becomes a site of the same name
  PartSpec part;
  std::vector<ObstacleSpec> obstacles;
  UrdfConversionOptions robot;  ///< disabled_pairs, sites and urdf_dir are filled from the above
  double timestep_s = 0.002;    ///< physics step (s), in (0, 0.01]
  /// Robot base position used to aim the overview camera (the part is aimed at as well).
  Eigen::Vector3d camera_focus_robot = Eigen::Vector3d(0, 0, 0.6);
  int offscreen_width = 1920;  ///< largest off-screen render size (pixels)
  int offscreen_height = 1080;
};

/// What a body of the scene is, for naming contacts.
enum class BodyKind { kRobot, kPart, kObstacle, kFloor, kWorld };
const char* ToString(BodyKind kind);

/// A composed and compiled scene. Immutable once built; shared between threads.
class Scene {
 public:
  /// Composes and compiles `spec`. @throws InputError naming the file or field at fault.
  static std::shared_ptr<const Scene> Build(const SceneSpec& spec);

  const mjModel& model() const { return *model_; }
  const MjcfFiles& files() const { return files_; }
  const RobotMjcf& robot() const { return robot_; }

  /// Writes `dir/scene.xml` and its mesh files.
  void Write(const std::string& dir) const;

  BodyKind Kind(int body) const { return kinds_[body]; }
  /// The body's name; for the convex pieces of a part or an obstacle (static children of its
  /// body), the name of that part or obstacle.
  std::string BodyName(int body) const { return NameOf(*model_, mjOBJ_BODY, ReportedBody(body)); }
  /// The body contacts are reported for: `body` itself on the robot, else its root body (the part
  /// or obstacle whose convex piece it is).
  int ReportedBody(int body) const {
    return kinds_[body] == BodyKind::kRobot ? body : model_->body_rootid[body];
  }
  int tool_site() const { return tool_site_; }  ///< site id of the tool frame, -1 if none
  int floor_geom() const { return floor_geom_; }
  int part_body() const { return part_body_; }  ///< -1 without a part
  int robot_root_body() const { return root_body_; }

  /// qpos addresses of the named joints (the planner's q order).
  /// @throws InputError naming a joint the scene does not have.
  std::vector<int> QposAddresses(const std::vector<std::string>& joint_names) const;
  /// Actuator ids of the named joints (each joint's actuator has the joint's name).
  std::vector<int> ActuatorIds(const std::vector<std::string>& joint_names) const;

  /// Centre (world) and radius (m) of a sphere holding the part and the robot at the focus point.
  Eigen::Vector3d view_center() const { return view_center_; }
  double view_radius() const { return view_radius_; }

 private:
  Scene() = default;
  MjcfFiles files_;
  RobotMjcf robot_;
  ModelPtr model_;
  std::vector<BodyKind> kinds_;
  int tool_site_ = -1, floor_geom_ = -1, part_body_ = -1, root_body_ = -1;
  Eigen::Vector3d view_center_ = Eigen::Vector3d::Zero();
  double view_radius_ = 1.5;
};

/// The MJCF text and assets of `spec` without compiling (Scene::Build calls it).
MjcfFiles ComposeScene(const SceneSpec& spec, RobotMjcf* robot = nullptr,
                       Eigen::Vector3d* view_center = nullptr, double* view_radius = nullptr);

}  // namespace manitour::sim
