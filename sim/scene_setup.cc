#include "sim/scene_setup.h"

#include <nlohmann/json.hpp>

#include "planner/common/error.h"
#include "planner/surface/mesh.h"
#include "planner/tasks/task_io.h"
#include "sim/metric_validation.h"

namespace manitour::sim {

namespace {

// A configuration given in the scene (robot.start or robot.fold): a full q, or the joints after the
// base (then the base part comes from `base`). Empty: `fallback`.
Eigen::VectorXd ConfigurationFromScene(const std::vector<double>& values, const robot::RobotModel& model,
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
  setup.scene = scene::LoadScene(scene_file);
  const scene::Scene& s = setup.scene;
  const std::string file = scene_file.string();

  robot::RobotModelOptions ro;
  ro.tool_frame = s.robot.tool_frame;
  setup.model = std::make_unique<robot::RobotModel>(robot::RobotModel::FromUrdfFile(s.robot.urdf, ro));
  const robot::RobotModel& model = *setup.model;
  const auto info_path = s.robot.urdf.parent_path() / (s.robot.urdf.stem().string() + ".yaml");
  if (std::filesystem::exists(info_path)) setup.model_info = robot::LoadModelInfo(info_path);

  // Start: the origin in the model's home pose; fold: the home pose (thesis: the tuck pose).
  Eigen::VectorXd home = model.Neutral();
  if (setup.model_info && setup.model_info->named_poses.count("home")) {
    home = robot::NamedPose(model, *setup.model_info, "home");
  }
  setup.start = ConfigurationFromScene(s.robot.start, model, home, "robot.start", file);
  Eigen::VectorXd fold_default = home;
  fold_default.head(model.num_base_joints()) = setup.start.head(model.num_base_joints());
  setup.fold = ConfigurationFromScene(s.robot.fold, model, fold_default, "robot.fold", file);

  setup.sim_scene = Scene::Build(SceneSpecFor(s, setup.model_info));
  setup.checker = std::make_unique<MujocoCollisionChecker>(setup.sim_scene, model.joint_names());
  if (!setup.checker->IsFree(setup.start)) {
    CollisionPair pair;
    setup.checker->IsFree(setup.start, &pair);
    throw InputError(file + ": robot.start is in collision (" + pair.body_a + " with " +
                     pair.body_b + ")");
  }

  surface::MeshLoadOptions mo;
  mo.pose = s.part.X_WP;
  mo.scale = s.part.scale;
  setup.part = std::make_unique<surface::Bvh>(surface::LoadMesh(s.part.mesh, mo));
  setup.tasks = tasks::TransformTasks(s.part.X_WP, tasks::ReadTasks(s.tasks.file));
  if (setup.tasks.empty()) throw InputError(s.tasks.file.string() + ": no tasks");
  return setup;
}

plan::PlannerOptions PlannerOptionsFor(const SceneSetup& setup) {
  const scene::Scene& s = setup.scene;
  plan::PlannerOptions o;
  plan::ConfigGenOptions& c = o.configs;
  c.seed = s.seed;
  c.threads = s.planner.threads;
  c.n_config = s.n_config;
  c.ik_branches = s.planner.ik_branches;
  c.standoff_m = s.tool.standoff_m;
  const bool axis = s.tasks.kind == scene::TaskKind::kAxis;
  c.target_kind = axis ? ik::TargetKind::kAxis : ik::TargetKind::kPose;
  o.task_metric.kind = s.metric.rotation == scene::RotationDistance::kAxis ? tasks::TaskKind::kAxis
                                                                           : tasks::TaskKind::kPose;
  o.task_metric.k_tasks = s.metric.k_tasks;
  c.isodata.metric = o.task_metric;
  c.isodata.k_init = s.isodata.k_init;
  c.isodata.n_min = s.isodata.n_min;
  c.isodata.i_max = s.isodata.i_max;
  c.isodata.sigma_max = s.isodata.sigma_max_m;
  c.isodata.l_min = s.isodata.l_min_m;
  c.isodata.p_max = s.isodata.p_max;
  c.isodata.alpha = s.isodata.alpha;
  c.fixed_base_ik.max_attempts = 8;
  o.metric.k_config = s.metric.k_config;
  o.metric.k_base = s.metric.k_base;
  o.metric.arm = s.metric.arm == scene::ArmMetric::kMax ? plan::ArmMetric::kMax : plan::ArmMetric::kL2;
  o.metric.profile = s.metric.profile == scene::TimeProfile::kVelocity ? plan::TimeProfile::kVelocity
                                                                       : plan::TimeProfile::kTrapezoid;
  if (!s.metric.calibration.empty()) ApplyCalibration(s.metric.calibration.string(), &o.metric);
  o.metric.base_linear_speed_mps = o.motion.base.v_lin_mps;
  // The base moves as a differential drive (rotate, drive, rotate): the metric's base term is that
  // move's time, which counts the turns that eq. 9's Manhattan term leaves out.
  o.metric.base = plan::BaseMetric::kRotateDriveRotate;
  o.metric.base_angular_speed_radps = o.motion.base.w_radps;
  o.metric.base_linear_accel_mps2 = o.motion.base.a_lin_mps2;
  o.metric.base_angular_accel_radps2 = o.motion.base.alpha_radps2;
  o.metric.base_reverse = o.motion.base.reverse;
  o.gtsp = gtsp::SolverOptions::Default();
  // Reproducible: stop on stagnation or iterations; the scene's time limit is only a safety cap.
  o.gtsp.time_limit_s = s.planner.time_limit_s;
  o.gtsp.stagnation_per_cluster = 3;
  o.gtsp.max_iterations = 20000;
  o.motion_feedback_rounds = s.planner.motion_feedback;
  return o;
}

std::string OptionsJson(const SceneSetup& setup, const plan::PlannerOptions& o) {
  const auto& c = o.configs;
  nlohmann::json j = {
      {"method", plan::ToString(c.method)},
      {"seed", c.seed},
      {"threads", c.threads},
      {"n_config", c.n_config},
      {"ik_branches", c.ik_branches},
      {"standoff_m", c.standoff_m},
      {"task_kind", c.target_kind == ik::TargetKind::kAxis ? "axis" : "pose"},
      {"isodata",
       {{"k_init", c.isodata.k_init}, {"n_min", c.isodata.n_min}, {"i_max", c.isodata.i_max},
        {"sigma_max", c.isodata.sigma_max}, {"l_min", c.isodata.l_min}, {"p_max", c.isodata.p_max},
        {"alpha", c.isodata.alpha}, {"k_tasks", c.isodata.metric.k_tasks}}},
      {"metric",
       {{"k_config", o.metric.k_config}, {"k_base", o.metric.k_base},
        {"arm", plan::ToString(o.metric.arm)}, {"base", plan::ToString(o.metric.base)},
        {"profile", plan::ToString(o.metric.profile)}}},
      {"gtsp",
       {{"time_limit_s", o.gtsp.time_limit_s}, {"max_iterations", o.gtsp.max_iterations},
        {"stagnation_iterations", o.gtsp.stagnation_iterations},
        {"motion_feedback", o.motion_feedback_rounds}}},
      {"motion",
       {{"margin_m", o.motion.path.margin_m}, {"arm_accel", o.arm_accel},
        {"prismatic_accel", o.prismatic_accel}}},
      {"robot", setup.scene.robot.urdf.string()}};
  return j.dump();
}

}  // namespace manitour::sim
