#pragma once
/// @file
/// Everything one run of `manitour plan`, `replay`, `validate-metric` or `demo` needs from a scene
/// file: the scene, the robot model and its metadata (named poses, disabled pairs), the compiled
/// MuJoCo scene and its collision checker, the part's surface, the tasks in the world frame, the
/// start and fold configurations, and the planner options the scene sets.

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "planner/plan/planner.h"
#include "planner/plan/problem.h"
#include "planner/robot/model_info.h"
#include "planner/robot/robot_model.h"
#include "planner/scene/scene.h"
#include "planner/surface/bvh.h"
#include "planner/tasks/task.h"
#include "sim/collision_checker.h"
#include "sim/scene.h"

namespace manitour::sim {

/// A scene loaded for planning (plan::Problem) with its MuJoCo scene and collision checker.
struct SceneSetup : plan::Problem {
  std::shared_ptr<const Scene> sim_scene;
  std::unique_ptr<MujocoCollisionChecker> checker;
};

/// Loads `scene_file` and builds everything. @throws InputError naming the file and field at fault.
SceneSetup LoadSceneSetup(const std::filesystem::path& scene_file);

/// The MuJoCo scene description of a loaded scene file.
SceneSpec SceneSpecFor(const scene::Scene& scene, const std::optional<robot::ModelInfo>& info);

/// The planner options the scene sets (method and seed may be overridden by the caller).
inline const plan::PlannerOptions& PlannerOptionsFor(const SceneSetup& setup) {
  return setup.options;
}

/// MakePlan on a loaded scene, against its MuJoCo collision checker.
plan::Plan PlanScene(const SceneSetup& setup, const plan::PlannerOptions& options,
                     const plan::PlanControl& control = {});

}  // namespace manitour::sim
