#pragma once
/// @file
/// The scene zoo (issue 11, part 5): parametric families of parts that the planner was never tuned
/// for, each drawn from a seed. A family fixes the kind of part and the kind of surroundings; the
/// seed picks dimensions, hole counts and layout, and the pose within ranges that suit a
/// TIAGo-sized mobile manipulator (holes between 0.45 m and 1.2 m high, the part 0.9–1.6 m in front
/// of the robot, which starts at the origin facing +x). Every scene has 20–150 tasks.
///
/// The scene files are written as a new user would write them: robot, part, tasks, obstacles and
/// a seed — no `tool:`, `metric:` or `isodata:` key, so the library's defaults are what is
/// measured. Same family and seed → the same bytes in every file; the randomness is a
/// SplitMix64-seeded std::mt19937_64 turned into doubles by hand (no std::uniform_*_distribution,
/// whose output is not specified by the standard).
///
/// Families (ZooFamilies()):
/// - `cylinder`      closed vertical tank on the floor, holes around its front (outside)
/// - `barrel-out`    vertical barrel section, convex side toward the robot, holes outside
/// - `barrel-in`     vertical barrel section, open toward the robot, holes on the inner surface
/// - `box-faces`     box on the floor, holes on the front, one side and the top face
/// - `box-top`       low wide box (a table-like part), holes mostly on the top face
/// - `panel-convex`  panel curved about a horizontal axis, convex side toward the robot, on a post
/// - `panel-concave` the same, concave side toward the robot, holes on the inner face
/// - `stand`         horizontal tube on a stand (two legs and a foot plate), holes on its upper
/// front
/// - `obstacles`     box with holes on its front, pillars and crates around it
/// - `wall`          box with holes on front and side, standing close to a side wall (and a back
/// wall)

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "planner/scene/generate.h"

namespace manitour::scene {

/// The family names, in the order of the zoo's default set.
const std::vector<std::string>& ZooFamilies();

/// True when `name` is one of ZooFamilies().
bool IsZooFamily(const std::string& name);

/// The scene of `family` drawn with `seed` (any 64-bit value). GeneratedScene::kind is
/// "<family>-s<seed>". @throws InputError naming the family when it is unknown.
GeneratedScene GenerateZooScene(const std::string& family, uint64_t seed);

/// scene.yaml of a zoo scene: robot (urdf as given, tool_frame tool_tip), part, tasks, obstacles,
/// seed 1 — the keys a new user writes, nothing else.
std::string FormatZooSceneYaml(const GeneratedScene& scene, const std::string& urdf);

/// Writes `out_dir/part.stl` (binary), `out_dir/tasks.csv` and `out_dir/scene.yaml` (atomically,
/// creating the folder); the URDF is referenced as RelativePath(urdf, out_dir).
void WriteZooScene(const GeneratedScene& scene, const std::filesystem::path& out_dir,
                   const std::filesystem::path& urdf);

}  // namespace manitour::scene
