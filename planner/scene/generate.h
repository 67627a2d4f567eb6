#pragma once
/// @file
/// Scene generators (issue 7): the two parts of the thesis (§5.5), built from their geometry so
/// that the planner has ready, reproducible scenes. A generated scene is a closed part mesh and its
/// tasks in the part frame, the part's pose in the world, fixed obstacles (the stand) and a few
/// scene-file settings. `WriteGeneratedScene` writes `part.stl` (binary), `tasks.csv` and
/// `scene.yaml` into a folder. Everything is deterministic: no randomness at all.
///
/// Placement suits the TIAGo (tiago_facts.md): the robot starts at the origin facing +x; the parts
/// stand 1.1–1.3 m in front of it with their holes at 0.56–0.98 m height, out of reach from the
/// start, so the base must drive to a stop in front of the part (the base centre stays ≥ 0.35 m
/// from it).

#include <Eigen/Geometry>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "planner/scene/scene.h"
#include "planner/surface/mesh.h"
#include "planner/tasks/task.h"

namespace manitour::scene {

struct GeneratedScene {
  std::string kind;                  ///< "pylon", "airfoil", "airfoil-small"
  std::string description;           ///< one line, written as a comment into scene.yaml
  surface::TriangleMesh part_P;      ///< closed, outward normals, in the part frame P (m)
  std::vector<tasks::Task> tasks_P;  ///< on the surface of part_P; X axis points into the part
  Eigen::Vector3d part_xyz = Eigen::Vector3d::Zero();  ///< part pose in the world: translation (m)
  Eigen::Vector3d part_rpy = Eigen::Vector3d::Zero();  ///< and URDF rpy (rad)
  std::vector<Obstacle> obstacles;                     ///< boxes in the world frame (the stand)
  int n_config = 2;
  IsodataSpec isodata;

  /// X_WP from part_xyz and part_rpy.
  Eigen::Isometry3d X_WP() const;
};

/// Engine-pylon-like part: a beam 1.5 m long along the world y axis, 0.25 m tall and 0.2 m deep,
/// tapered over its last 0.45 m (+y end of the part frame), its front face vertical and facing
/// the robot (-x), on two legs at working height (beam from 0.80 m to 1.05 m). 18 holes on the
/// front face, 2 rows (z = 0.88 m and 0.98 m) × 9 columns over 0.6 m, all with the same orientation
/// (X = +x into the part, Z up). Part frame: on the floor under the beam centre, axes as the world;
/// pose xyz (1.2, 0, 0): the front face is at x = 1.1 m.
GeneratedScene GeneratePylon();

/// Options of the airfoil generator.
struct AirfoilOptions {
  std::string naca = "2412";  ///< NACA 4-digit profile (camber %, camber position /10, thickness %)
  double chord_m = 0.5;       ///< chord length, > 0
  double span_m = 2.0;        ///< span (world y extent), > 0
  double pitch_rad = M_PI / 3;  ///< inclination of the chord (leading edge up, away from the robot)
  double cut_at_chord = 0.70;   ///< the vertical cut passes through the camber line here, (0, 1)
  /// World position of the leading edge (the part frame's origin), m.
  Eigen::Vector3d leading_edge_W = Eigen::Vector3d(1.3, 0.0, 0.87);
  bool small = false;  ///< the reduced set of 40 tasks for CI (a subset of the 336)
};

/// Wing section: a NACA 4-digit profile cut by a vertical plane at 70 % chord (the back spar face)
/// and extruded over the span along the world y axis. The chord is inclined by `pitch_rad`, leading
/// edge up and away from the robot, so the upper surface faces the robot and up, and the cut is a
/// vertical face toward the robot (-x) just below it. Holes normal to the surface, X into the part:
/// 288 on the upper surface (12 chordwise rows from 14 % to 58 % chord × 24 spanwise columns, 8 cm
/// apart over 1.84 m) and 48 on the vertical face (2 × 24); `small` keeps 32 + 8 of them. Part
/// frame: the profile's own (x along the chord from the leading edge, z toward the upper surface,
/// y along the span), placed by the pose xyz = leading_edge_W, rpy (0, pitch, π). The defaults
/// (pitch 60°, leading edge at 0.87 m) keep the upper holes below 0.83 m, where the TIAGo can
/// approach them 30° downward; the vertical face's holes sit at 0.56–0.6 m.
/// @throws InputError for a malformed NACA code or non-positive sizes.
GeneratedScene GenerateAirfoil(const AirfoilOptions& options = {});

/// Generates the scene of `kind` ("pylon", "airfoil", "airfoil-small").
/// @throws InputError naming the kind when it is unknown.
GeneratedScene GenerateScene(const std::string& kind);

/// The scene.yaml text; `urdf` is written as given (relative to the scene folder or absolute).
std::string FormatSceneYaml(const GeneratedScene& scene, const std::string& urdf);

/// Writes a scene folder: creates `out_dir`, then writes `part.stl` (binary STL with `stl_header`),
/// `tasks.csv` and `scene.yaml` = format_yaml(RelativePath(urdf, out_dir)), each atomically. What
/// WriteGeneratedScene, WriteZooScene and WriteScaleScene share.
/// @throws InputError when the folder or a file cannot be written.
void WriteSceneFolder(const GeneratedScene& scene, const std::filesystem::path& out_dir,
                      const std::filesystem::path& urdf, const std::string& stl_header,
                      const std::function<std::string(const std::string& urdf)>& format_yaml);

/// Writes `out_dir/part.stl`, `out_dir/tasks.csv` and `out_dir/scene.yaml` (atomically, creating
/// the folder). The robot URDF is referenced relative to `out_dir` when both are on the same
/// filesystem tree (e.g. `../../models/tiago/tiago.urdf` from `scenes/pylon`).
void WriteGeneratedScene(const GeneratedScene& scene, const std::filesystem::path& out_dir,
                         const std::filesystem::path& urdf);

/// `target` relative to `from_dir` (both made absolute first), e.g.
/// "../../models/tiago/tiago.urdf".
std::string RelativePath(const std::filesystem::path& target,
                         const std::filesystem::path& from_dir);

/// A closed prism-like mesh through cross-sections: section k is a polygon in the (x, z) plane at
/// y = ys[k] (all with the same vertex count, ≥ 3, in the same order). Side quads join consecutive
/// sections; the two end caps are fans from vertex 0, so each end polygon must be star-shaped about
/// its vertex 0 (checked: MANITOUR_DEMAND). The result is oriented outward.
surface::TriangleMesh LoftAlongY(const std::vector<std::vector<Eigen::Vector2d>>& sections_xz,
                                 const std::vector<double>& ys);

/// Looks for `models/tiago/tiago.urdf` in `start` and its parents; empty when not found.
std::filesystem::path FindRobotUrdf(const std::filesystem::path& start);

}  // namespace manitour::scene
