#pragma once
/// @file
/// The scene file's planner settings (planner/scene/README.md) as the planner's options structs.
/// A scene that sets nothing gives `PlannerOptions{}`: the library's defaults are the command's.

#include <string>

#include "planner/plan/planner.h"
#include "planner/scene/scene.h"

namespace manitour::plan {

/// The planner options `scene` sets (method clustered; the caller may override method, seed,
/// threads, motion feedback). Reads the calibration file the scene names.
/// @throws InputError naming the calibration file and key when it is malformed.
PlannerOptions PlannerOptionsFromScene(const scene::Scene& scene);

/// The resolved options as a JSON object text (recorded in plan.json); `robot` names the URDF.
std::string OptionsJson(const PlannerOptions& options, const std::string& robot);

}  // namespace manitour::plan
