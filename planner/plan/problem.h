#pragma once
/// @file
/// A scene file loaded for planning (everything but the simulator): the scene, the robot model and
/// its metadata (named poses, disabled pairs), the part's surface, the tasks in the world frame,
/// the start and fold configurations and the planner options the scene sets. sim::LoadSceneSetup
/// adds the MuJoCo scene and its collision checker.

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/common/collision_checker.h"
#include "planner/plan/planner.h"
#include "planner/robot/model_info.h"
#include "planner/robot/robot_model.h"
#include "planner/scene/scene.h"
#include "planner/surface/bvh.h"
#include "planner/tasks/task.h"

namespace manitour::plan {

struct Problem {
  scene::Scene scene;
  std::unique_ptr<robot::RobotModel> model;
  std::optional<robot::ModelInfo> model_info;  ///< `<urdf stem>.yaml` beside the URDF, if present
  std::unique_ptr<surface::Bvh> part;
  std::vector<tasks::Task> tasks;  ///< world frame
  Eigen::VectorXd start;           ///< full configuration
  Eigen::VectorXd fold;            ///< full configuration (base part = start's)
  PlannerOptions options;          ///< what the scene sets (PlannerOptionsFromScene)
};

/// Loads `scene_file` and everything it names. @throws InputError naming the file and field at
/// fault.
Problem LoadProblem(const std::filesystem::path& scene_file);

/// MakePlan's inputs for `problem` planned with `options` against `checker` (which must outlive
/// the plan): the model, the part, the tasks, start and fold, the scene file and the options' JSON.
PlanInputs PlanInputsFor(const Problem& problem, const CollisionChecker& checker,
                         const PlannerOptions& options);

/// MakePlan on a loaded problem.
Plan PlanProblem(const Problem& problem, const CollisionChecker& checker,
                 const PlannerOptions& options, const PlanControl& control = {});

}  // namespace manitour::plan
