#pragma once
/// @file
/// Typed inputs of report.html (issues 12, 14): the plan, the replay's facts, the comparison rows,
/// the scene's geometry for the 3D view and the robot's link poses sampled from the simulation.
/// Nothing in here has a default the report would print as a fact: a replay that is absent is
/// `std::nullopt`, and the JSON readers fail closed with the checked readers of plan.json
/// (planner/plan/json_fields.h): one line, InputError "SOURCE: missing field 'PATH'" or
/// "SOURCE: field 'PATH': expected …, found …", PATH the field's path (`legs[3].measured_s`).

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner/plan/plan.h"

namespace manitour::report {

/// One leg of the replay (sim::LegReplay without the physics types).
struct LegFacts {
  std::string kind;  ///< "arm", "fold", "base" or "unfold"
  std::string task;  ///< task reached at the end of the leg, "" for none
  double predicted_s = 0, measured_s = 0;
  bool settled = false;
  bool has_target = false;  ///< the tool was scored at the end of the leg
  double pose_error_m = 0, pose_error_rad = 0;
  bool reached = false;
  int contacts = 0;  ///< colliding body pairs in this leg
};

struct ContactFacts {
  int leg = -1;
  double time_s = 0;
  std::string body_a, body_b;
  double depth_m = 0;
};

/// What the replay in MuJoCo measured (replay.json).
struct ReplayFacts {
  int collisions = 0, tasks = 0, tasks_reached = 0;
  double max_pose_error_m = 0, max_pose_error_rad = 0;
  double predicted_time_s = 0, measured_time_s = 0, simulated_s = 0;
  std::vector<LegFacts> legs;
  std::vector<ContactFacts> contacts;
  /// MuJoCo's warnings during the replay by kind ("bad_qacc", "contact_full" …, see
  /// sim/mujoco_warnings.h), kinds that never occurred left out: any makes the measurements
  /// suspect.
  std::map<std::string, int> mujoco_warnings;
};

/// A plain label of a MuJoCo warning kind ("bad_qacc" → "unstable simulation: bad
/// accelerations"); an unknown kind is returned as it is.
std::string MujocoWarningLabel(const std::string& kind);

/// @throws InputError naming `source` and the field's path when a field is missing, of the wrong
/// type or out of range (a count < 0, a contact's leg that is not one of `legs`).
ReplayFacts ReplayFactsFromJson(const nlohmann::json& replay,
                                const std::string& source = "replay.json");

/// One row of the comparison of methods (a row of compare.json).
struct MethodRow {
  std::string method;
  int configurations = 0, base_candidates = 0, base_stops = 0, unreached_tasks = 0;
  double planning_s = 0;       ///< "time_s"
  double tour_cost_s = 0;      ///< metric
  double motion_time_s = 0;    ///< predicted
  double measured_time_s = 0;  ///< replay
  int collisions = 0;
};

/// `row` at `path` in `source` (e.g. "[1]" of compare.json's list).
/// @throws InputError naming `source` and the field's path when a field is missing or of the wrong
/// type.
MethodRow MethodRowFromJson(const nlohmann::json& row, const std::string& source = "compare.json",
                            const std::string& path = "");

/// One pair of the metric validation: the planner's predicted time against the measured one.
struct MetricPairFacts {
  bool base_change = false;
  double predicted_s = 0, measured_s = 0;
};

/// What `manitour validate-metric --json` found (metric_validation.json beside its SVG).
struct MetricValidationFacts {
  std::string scene;     ///< the scene file validated, as given to validate-metric
  std::string sampling;  ///< "neighbours" or "uniform"
  int skipped = 0;
  /// Spearman of the predicted against the measured times: all pairs, same-base pairs, base-change
  /// pairs (0 with fewer than 3 pairs of a kind).
  double spearman = 0, spearman_same_base = 0, spearman_base_change = 0;
  /// Of the C-space metric alone (without the part-aware costs) with its constants fitted to the
  /// pairs ("fitted.spearman").
  double fitted_spearman = 0;
  std::vector<MetricPairFacts> pairs;
};

/// @throws InputError naming `source` and the field's path when a field is missing or of the wrong
/// type.
MetricValidationFacts MetricValidationFromJson(
    const nlohmann::json& validation, const std::string& source = "metric_validation.json");

/// The metric validation a report of `scene_file` shows: the first `dirs`/metric_validation.json
/// that exists, when it names the same scene file (compared as canonical paths); nullopt when none
/// exists, or when the first names another scene (then `*note`, when not null, says so).
/// @throws InputError naming the file when it cannot be read, is not valid JSON or lacks a field.
std::optional<MetricValidationFacts> FindMetricValidation(const std::string& scene_file,
                                                          const std::vector<std::string>& dirs,
                                                          std::string* note = nullptr);

/// A triangle mesh in its own frame.
struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

/// One drawn geom: a MuJoCo primitive (sizes as mjModel::geom_size: half sides of a box, radius
/// of a sphere, radius and half length of a cylinder or capsule) or a mesh.
struct Shape {
  enum class Type { kBox, kSphere, kCylinder, kCapsule, kMesh };
  Type type = Type::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  int mesh = -1;  ///< index into SceneGeometry::meshes for kMesh
  std::array<float, 4> rgba{0.7f, 0.7f, 0.7f, 1.0f};
  int body = -1;  ///< index into SceneGeometry::robot_bodies; -1 = static (pose in the world)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< in the body's frame, or the world's
  std::string name;                                        ///< e.g. "part", "stand_left"
  bool is_part = false;
};

/// The scene as the 3D view draws it.
struct SceneGeometry {
  std::vector<Mesh> meshes;
  std::vector<Shape> statics;  ///< the part and the obstacles (the floor is drawn by the viewer)
  std::vector<Shape> robot;    ///< the robot's geoms, each on one of robot_bodies
  std::vector<std::string> robot_bodies;
};

/// Poses of SceneGeometry::robot_bodies sampled from the simulation at a fixed rate.
struct PoseSamples {
  std::vector<double> t_s;  ///< simulated time of each sample, increasing
  std::vector<int> leg;     ///< leg being executed at each sample
  /// Sample-major: for sample k and body b, xyz (m) then quaternion w, x, y, z at
  /// 7 · (k · bodies + b).
  std::vector<float> poses;
  size_t bodies = 0;
};

struct KeyFrame {
  std::string caption;
  std::string task;            ///< the task worked in the frame
  std::filesystem::path file;  ///< JPEG or PNG (by extension)
  /// Where the tool is in the image, as fractions of width and height from the top left
  /// (the key-frame camera looks at the tool: the centre).
  double tool_u = 0.5, tool_v = 0.5;
};

struct ReportInputs {
  std::string title = "manitour report";
  plan::Plan plan;
  std::optional<ReplayFacts> replay;  ///< nullopt when the plan was not replayed
  std::vector<MethodRow> compare;     ///< empty: no comparison; else this plan's row among them
  /// The metric validation of the plan's scene; nullopt: none (no scatter).
  std::optional<MetricValidationFacts> metric_validation;
  SceneGeometry geometry;  ///< empty: the top view draws no part outline, no 3D view
  PoseSamples animation;   ///< empty: the 3D view shows the robot at no time
  std::vector<KeyFrame> key_frames;
  std::string video;  ///< video file name relative to the report ("" if none)
  int max_embedded_frames = 24;
  /// The three.js library text inlined into the page ("" = no 3D view, a message instead).
  std::string three_js;
};

/// The tasks' world positions in plan order, and the base stop (index in visiting order) that
/// works each (-1 when unreached).
std::vector<int> TaskStops(const plan::Plan& plan);

/// The base pose (x, y, yaw) of each base stop along the tour, in visiting order.
std::vector<Eigen::Vector3d> StopPoses(const plan::Plan& plan);

}  // namespace manitour::report
