#include "planner/plan/problem.h"

#include "planner/common/error.h"
#include "planner/plan/scene_options.h"
#include "planner/surface/mesh.h"
#include "planner/tasks/task_io.h"

namespace manitour::plan {

namespace {

// A configuration given in the scene (robot.start or robot.fold): a full q, or the joints after the
// base (then the base part comes from `fallback`). Empty: `fallback`.
Eigen::VectorXd ConfigurationFromScene(const std::vector<double>& values,
                                       const robot::RobotModel& model,
                                       const Eigen::VectorXd& fallback, const std::string& field,
                                       const std::string& file) {
  const int n = model.num_q(), nb = model.num_base_joints();
  if (values.empty()) return fallback;
  Eigen::VectorXd q = fallback;
  if (static_cast<int>(values.size()) == n) {
    for (int i = 0; i < n; ++i) q[i] = values[static_cast<size_t>(i)];
  } else if (static_cast<int>(values.size()) == n - nb) {
    for (int i = nb; i < n; ++i) q[i] = values[static_cast<size_t>(i - nb)];
  } else {
    throw InputError(file + ": " + field + " has " + std::to_string(values.size()) +
                     " values; expected " + std::to_string(n) + " (a full configuration) or " +
                     std::to_string(n - nb) + " (the joints after the base)");
  }
  if (!model.WithinLimits(q, 1e-9)) {
    throw InputError(file + ": " + field + " is outside the joint limits of " + model.source());
  }
  return q;
}

}  // namespace

Problem LoadProblem(const std::filesystem::path& scene_file) {
  Problem p;
  p.scene = scene::LoadScene(scene_file);
  const scene::Scene& s = p.scene;
  const std::string file = scene_file.string();

  robot::RobotModelOptions ro;
  ro.tool_frame = s.robot.tool_frame;
  p.model = std::make_unique<robot::RobotModel>(robot::RobotModel::FromUrdfFile(s.robot.urdf, ro));
  const robot::RobotModel& model = *p.model;
  const auto info_path = s.robot.urdf.parent_path() / (s.robot.urdf.stem().string() + ".yaml");
  if (std::filesystem::exists(info_path)) p.model_info = robot::LoadModelInfo(info_path);

  // Start: the origin in the model's home pose; fold: the home pose (thesis: the tuck pose).
  Eigen::VectorXd home = model.Neutral();
  if (p.model_info && p.model_info->named_poses.count("home")) {
    home = robot::NamedPose(model, *p.model_info, "home");
  }
  p.start = ConfigurationFromScene(s.robot.start, model, home, "robot.start", file);
  Eigen::VectorXd fold_default = home;
  fold_default.head(model.num_base_joints()) = p.start.head(model.num_base_joints());
  p.fold = ConfigurationFromScene(s.robot.fold, model, fold_default, "robot.fold", file);

  surface::MeshLoadOptions mo;
  mo.pose = s.part.X_WP;
  mo.scale = s.part.scale;
  p.part = std::make_unique<surface::Bvh>(surface::LoadMesh(s.part.mesh, mo));
  p.tasks = tasks::TransformTasks(s.part.X_WP, tasks::ReadTasks(s.tasks.file, s.tasks.max_count));
  if (p.tasks.empty()) throw InputError(s.tasks.file.string() + ": no tasks");
  p.options = PlannerOptionsFromScene(s, p.model.get(), p.model_info ? &*p.model_info : nullptr);
  return p;
}

PlanInputs PlanInputsFor(const Problem& problem, const CollisionChecker& checker,
                         const PlannerOptions& options) {
  PlanInputs in;
  in.model = problem.model.get();
  in.checker = &checker;
  in.part = problem.part.get();
  in.tasks = problem.tasks;
  in.start = problem.start;
  in.fold = problem.fold;
  in.scene_file = problem.scene.file.string();
  in.options_json = OptionsJson(options, problem.scene.robot.urdf.string());
  return in;
}

Plan PlanProblem(const Problem& problem, const CollisionChecker& checker,
                 const PlannerOptions& options, const PlanControl& control) {
  return MakePlan(PlanInputsFor(problem, checker, options), options, control);
}

}  // namespace manitour::plan
