#pragma once
/// @file
/// The scale part (issue 16): a long horizontal tank section (a fuselage-like barrel on saddles)
/// with exactly N holes on its front at a constant spacing, so that the part grows with N and the
/// robot needs more base stops: 8 rows around the front (elevation −15° … +45° from the front,
/// radius 0.45 m, ~6.7 cm apart on the arc) × ⌈N / 8⌉ columns 6 cm apart along the axis (the last
/// column may be partial). The axis is along the world y at 0.75 m height, centred on y = 0, its
/// front 1.0 m in front of the robot's start; saddles every 2.5 m hold it (under the axis, behind
/// the front). No randomness: the same N gives the same bytes.
///
/// The scene file is written as a new user writes it (like the zoo's: robot, part, tasks,
/// obstacles and a seed; no tool, metric or isodata key), so the library's defaults are measured.

#include <cstdint>
#include <filesystem>
#include <string>

#include "planner/scene/generate.h"

namespace manitour::scene {

struct ScaleOptions {
  int tasks = 1000;             ///< holes, in [1, 100000]
  double spacing_m = 0.06;      ///< along the axis, in [0.02, 0.5]
  double radius_m = 0.45;       ///< of the tank
  int rows = 8;                 ///< around the front, ≥ 1
  double axis_height_m = 0.75;  ///< of the tank's axis
  double front_x_m = 1.0;       ///< world x of the tank's front line
  double saddle_every_m = 2.5;  ///< distance between the saddles under the tank
};

/// The tank of `options.tasks` holes; GeneratedScene::kind is "scale-n<tasks>".
/// @throws InputError for a task count or spacing out of range.
GeneratedScene GenerateScale(const ScaleOptions& options);

/// The scene.yaml text of a scale scene (the zoo's keys; `seed` as given).
std::string FormatScaleSceneYaml(const GeneratedScene& scene, const std::string& urdf,
                                 uint64_t seed = 1);

/// Writes `out_dir/part.stl` (binary), `out_dir/tasks.csv` and `out_dir/scene.yaml` (atomically,
/// creating the folder); the URDF is referenced as RelativePath(urdf, out_dir).
void WriteScaleScene(const GeneratedScene& scene, const std::filesystem::path& out_dir,
                     const std::filesystem::path& urdf, uint64_t seed = 1);

}  // namespace manitour::scene
