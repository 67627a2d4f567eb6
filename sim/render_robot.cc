#include "sim/render_robot.h"

#include <chrono>
#include <filesystem>

#include "planner/common/error.h"
#include "planner/robot/model_info.h"
#include "planner/robot/robot_model.h"

namespace manitour::sim {

namespace fs = std::filesystem;

std::string FindProjectFile(const std::string& relative) {
  if (fs::exists(relative)) return relative;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.parent_path();
         dir = dir.parent_path()) {
      if (fs::exists(dir / relative)) return (dir / relative).string();
    }
  }
  return "";
}

namespace {

std::string Beside(const std::string& urdf, const std::string& suffix) {
  const fs::path p(urdf);
  const fs::path candidate = p.parent_path() / (p.stem().string() + suffix);
  return fs::exists(candidate) ? candidate.string() : "";
}

}  // namespace

StillResult RenderStill(const StillRequest& request) {
  StillResult result;
  ModelPtr owned;
  std::shared_ptr<const Scene> scene;
  std::vector<int> qpos_address;
  CameraView view;
  if (!request.scene_xml_path.empty()) {
    if (!fs::exists(request.scene_xml_path)) {
      throw InputError("--scene: file not found: " + request.scene_xml_path);
    }
    char error[1024] = "";
    owned.reset(mj_loadXML(request.scene_xml_path.c_str(), nullptr, error, sizeof(error)));
    if (!owned) throw InputError(request.scene_xml_path + ": MuJoCo could not load it: " + error);
    result.joint_names = request.joints;
    if (result.joint_names.empty()) {
      for (int j = 0; j < owned->njnt; ++j) {
        if (owned->jnt_type[j] == mjJNT_HINGE || owned->jnt_type[j] == mjJNT_SLIDE) {
          result.joint_names.push_back(NameOf(*owned, mjOBJ_JOINT, j));
        }
      }
    }
    for (const auto& name : result.joint_names) {
      const int j = IdOf(*owned, mjOBJ_JOINT, name);
      if (j < 0)
        throw InputError("--joints: '" + name + "' is no joint of " + request.scene_xml_path);
      qpos_address.push_back(owned->jnt_qposadr[j]);
    }
    result.q = Eigen::VectorXd::Zero(result.joint_names.size());
    view.lookat << owned->stat.center[0], owned->stat.center[1], owned->stat.center[2];
    view.distance_m = 1.6 * owned->stat.extent;
  } else {
    if (request.urdf_path.empty() || !fs::exists(request.urdf_path)) {
      throw InputError("--urdf: file not found: '" + request.urdf_path + "'");
    }
    SceneSpec spec;
    spec.urdf_path = request.urdf_path;
    spec.disabled_pairs_path = request.pairs_path.empty()
                                   ? Beside(request.urdf_path, ".collision.yaml")
                                   : request.pairs_path;
    const std::string info_path = Beside(request.urdf_path, ".yaml");
    robot::RobotModelOptions model_options;
    robot::ModelInfo info;
    spec.robot.package_path = request.package_path;
    if (!info_path.empty()) {
      info = robot::LoadModelInfo(info_path);
      model_options.tool_frame = info.tool_frame;
      ApplyModelInfo(info, &spec.robot);
    }
    spec.tool_frame = model_options.tool_frame;
    const robot::RobotModel model =
        robot::RobotModel::FromUrdfFile(request.urdf_path, model_options);
    scene = Scene::Build(spec);
    result.joint_names = model.joint_names();
    result.q = info_path.empty() || !info.named_poses.count("home")
                   ? Eigen::VectorXd::Zero(model.num_q())
                   : robot::NamedPose(model, info, "home");
    qpos_address = scene->QposAddresses(result.joint_names);
  }
  if (!request.q.empty()) {
    if (request.q.size() != result.joint_names.size()) {
      throw InputError("--q: expected " + std::to_string(result.joint_names.size()) + " values (" +
                       std::to_string(result.joint_names.size()) + " joints), found " +
                       std::to_string(request.q.size()));
    }
    result.q = Eigen::Map<const Eigen::VectorXd>(request.q.data(), request.q.size());
  }
  const mjModel& m = scene ? scene->model() : *owned;
  DataPtr d = MakeData(m);
  for (size_t i = 0; i < qpos_address.size(); ++i) d->qpos[qpos_address[i]] = result.q[i];
  mj_forward(&m, d.get());
  if (scene) {
    // The robot alone: aim at its middle, from the front right where the arm is.
    view.lookat << d->qpos[qpos_address[0]], d->qpos[qpos_address[1]], 0.62;
    view.distance_m = 2.3;
    view.azimuth_deg = 150.0;
    view.elevation_deg = -14.0;
  }
  OffscreenRenderer renderer(m, request.render);
  const auto t0 = std::chrono::steady_clock::now();
  renderer.Render(d.get(), view);
  result.render_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  renderer.RenderPng(d.get(), view, request.out_png);
  return result;
}

}  // namespace manitour::sim
