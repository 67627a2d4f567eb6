#pragma once
/// @file
/// The scene file's planner settings (planner/scene/README.md) as the planner's options structs.
/// A scene that sets nothing gives `PlannerOptions{}`: the library's defaults are the command's.

#include <string>

#include "planner/plan/planner.h"
#include "planner/robot/model_info.h"
#include "planner/robot/robot_model.h"
#include "planner/scene/scene.h"

namespace manitour::plan {

/// The planner options `scene` sets (method clustered; the caller may override method, seed,
/// threads, motion feedback). Reads the calibration file the scene names. The scene's standoff is
/// measured from the tool's working point: with `model` (and its metadata `info`, may be null) it
/// becomes the planner's tool-frame standoff (robot::ToolFrameStandoff); without, the two coincide.
/// @throws InputError naming the calibration file and key when it is malformed, or the metadata's
///         working point when it is invalid.
PlannerOptions PlannerOptionsFromScene(const scene::Scene& scene,
                                       const robot::RobotModel* model = nullptr,
                                       const robot::ModelInfo* info = nullptr);

/// The resolved options as a JSON object text (recorded in plan.json); `robot` names the URDF.
std::string OptionsJson(const PlannerOptions& options, const std::string& robot);

}  // namespace manitour::plan
