#include "sim/scene_setup.h"

#include "planner/common/error.h"

namespace manitour::sim {

SceneSpec SceneSpecFor(const scene::Scene& s, const std::optional<robot::ModelInfo>& info) {
  SceneSpec spec;
  spec.urdf_path = s.robot.urdf.string();
  if (info && !info->collision.empty()) spec.disabled_pairs_path = info->collision.string();
  spec.tool_frame = s.robot.tool_frame;
  // package:// search: the scene's folders, then the robot metadata's (issue 11, vendor robots).
  for (const auto& p : s.robot.package_path) spec.robot.package_path.push_back(p.string());
  if (info) ApplyModelInfo(*info, &spec.robot);
  spec.part.mesh_path = s.part.mesh.string();
  spec.part.X_WP = s.part.X_WP;
  spec.part.scale = s.part.scale;
  for (const auto& o : s.obstacles) {
    ObstacleSpec os;
    os.name = o.name;
    if (o.shape == scene::Obstacle::Shape::kBox) {
      os.box_size_m = o.size_m;
    } else {
      os.mesh_path = o.mesh.string();
      os.scale = o.scale;
    }
    os.X_WO = o.X_WO;
    spec.obstacles.push_back(os);
  }
  return spec;
}

SceneSetup LoadSceneSetup(const std::filesystem::path& scene_file) {
  SceneSetup setup;
  static_cast<plan::Problem&>(setup) = plan::LoadProblem(scene_file);
  setup.sim_scene = Scene::Build(SceneSpecFor(setup.scene, setup.model_info));
  setup.checker =
      std::make_unique<MujocoCollisionChecker>(setup.sim_scene, setup.model->joint_names());
  if (!setup.checker->IsFree(setup.start)) {
    CollisionPair pair;
    setup.checker->IsFree(setup.start, &pair);
    throw InputError(scene_file.string() + ": robot.start is in collision (" + pair.body_a +
                     " with " + pair.body_b + ")");
  }
  return setup;
}

plan::Plan PlanScene(const SceneSetup& setup, const plan::PlannerOptions& options,
                     const plan::PlanControl& control) {
  return plan::PlanProblem(setup, *setup.checker, options, control);
}

}  // namespace manitour::sim
