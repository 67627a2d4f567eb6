#include "sim/replay_export.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <thread>

#include "planner/common/error.h"
#include "planner/report/footprint.h"

namespace manitour::sim {

namespace {

report::Shape::Type ShapeType(int mj_type) {
  switch (mj_type) {
    case mjGEOM_SPHERE:
      return report::Shape::Type::kSphere;
    case mjGEOM_CAPSULE:
      return report::Shape::Type::kCapsule;
    case mjGEOM_CYLINDER:
      return report::Shape::Type::kCylinder;
    case mjGEOM_MESH:
      return report::Shape::Type::kMesh;
    default:
      return report::Shape::Type::kBox;  // boxes (ellipsoids drawn as their boxes)
  }
}

report::Mesh MeshOf(const mjModel& m, int id, size_t max_triangles) {
  report::Mesh mesh;
  const int v0 = m.mesh_vertadr[id], nv = m.mesh_vertnum[id];
  const int f0 = m.mesh_faceadr[id], nf = m.mesh_facenum[id];
  for (int i = 0; i < nv; ++i) {
    const float* p = m.mesh_vert + 3 * (v0 + i);
    mesh.vertices.emplace_back(p[0], p[1], p[2]);
  }
  for (int i = 0; i < nf; ++i) {
    const int* f = m.mesh_face + 3 * (f0 + i);
    mesh.triangles.emplace_back(f[0], f[1], f[2]);
  }
  return report::SimplifyMesh(mesh, max_triangles);
}

Eigen::Isometry3d Pose(const mjtNum* pos, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return X;
}

}  // namespace

report::SceneGeometry ExportSceneGeometry(const Scene& scene, size_t max_mesh_triangles) {
  const mjModel& m = scene.model();
  DataPtr data = MakeData(m);
  mj_forward(&m, data.get());
  const mjData& d = *data;
  report::SceneGeometry g;
  std::map<int, int> mesh_index, body_index;
  for (int i = 0; i < m.ngeom; ++i) {
    const int body = m.geom_bodyid[i];
    const BodyKind kind = scene.Kind(body);
    if (m.geom_group[i] > 2 || m.geom_type[i] == mjGEOM_PLANE || kind == BodyKind::kFloor ||
        kind == BodyKind::kWorld) {
      continue;
    }
    report::Shape s;
    s.type = ShapeType(m.geom_type[i]);
    s.size = Eigen::Vector3d(m.geom_size[3 * i], m.geom_size[3 * i + 1], m.geom_size[3 * i + 2]);
    const float* rgba =
        m.geom_matid[i] >= 0 ? m.mat_rgba + 4 * m.geom_matid[i] : m.geom_rgba + 4 * i;
    s.rgba = {rgba[0], rgba[1], rgba[2], rgba[3]};
    s.name = scene.BodyName(body);
    s.is_part = body == scene.part_body();
    if (s.type == report::Shape::Type::kMesh) {
      const int id = m.geom_dataid[i];
      auto it = mesh_index.find(id);
      if (it == mesh_index.end()) {
        it = mesh_index.emplace(id, static_cast<int>(g.meshes.size())).first;
        g.meshes.push_back(MeshOf(m, id, max_mesh_triangles));
      }
      s.mesh = it->second;
    }
    if (kind == BodyKind::kRobot) {
      auto it = body_index.find(body);
      if (it == body_index.end()) {
        it = body_index.emplace(body, static_cast<int>(g.robot_bodies.size())).first;
        g.robot_bodies.push_back(scene.BodyName(body));
      }
      s.body = it->second;
      const mjtNum* q = m.geom_quat + 4 * i;
      s.pose = Pose(m.geom_pos + 3 * i, Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
      g.robot.push_back(s);
    } else {
      Eigen::Matrix3d R;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) R(r, c) = d.geom_xmat[9 * i + 3 * r + c];
      }
      s.pose = Pose(d.geom_xpos + 3 * i, Eigen::Quaterniond(R));
      g.statics.push_back(s);
    }
  }
  return g;
}

PoseSampler::PoseSampler(const Scene& scene, const report::SceneGeometry& geometry,
                         double rate_hz) {
  if (!(rate_hz > 0 && rate_hz <= 1000)) {
    throw InputError("pose sampling rate: " + std::to_string(rate_hz) + " Hz is not in (0, 1000]");
  }
  period_s_ = 1.0 / rate_hz;
  for (const auto& name : geometry.robot_bodies)
    bodies_.push_back(IdOf(scene.model(), mjOBJ_BODY, name));
  samples_.bodies = bodies_.size();
}

void PoseSampler::OnStep(const mjData& d, int leg, double t_s) {
  if (t_s + 1e-9 < next_t_s_) return;
  next_t_s_ += period_s_ * std::max(1.0, std::floor((t_s - next_t_s_) / period_s_) + 1);
  samples_.t_s.push_back(t_s);
  samples_.leg.push_back(leg);
  for (int b : bodies_) {
    for (int k = 0; k < 3; ++k) samples_.poses.push_back(static_cast<float>(d.xpos[3 * b + k]));
    for (int k = 0; k < 4; ++k) samples_.poses.push_back(static_cast<float>(d.xquat[4 * b + k]));
  }
}

namespace {

// Runs `args` (args[0] looked up on PATH) with stdin from /dev/null; true when it exits 0. Unlike
// std::system, the caller keeps its SIGINT handler (system() ignores SIGINT while the child runs,
// so a Ctrl-C then would be lost); when `stop` fires the child is terminated and Interrupted
// thrown.
bool RunProgram(std::vector<std::string> args, const StopCondition& stop) {
  std::vector<char*> argv;
  argv.reserve(args.size());
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int err = ::posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return false;
  int status = 0;
  while (true) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) return false;
    if (stop()) {
      ::kill(pid, SIGTERM);
      ::waitpid(pid, &status, 0);
      throw Interrupted("the report's key frames");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}
}  // namespace

std::vector<std::string> KeyFrameJpegs(const std::vector<std::string>& pngs, int width, size_t max,
                                       const StopCondition& stop) {
  std::vector<std::string> out;
  for (size_t i = 0; i < pngs.size() && i < max; ++i) {
    if (stop()) throw Interrupted("the report's key frames");
    const std::string jpg = std::filesystem::path(pngs[i]).replace_extension(".jpg").string();
    const std::string tmp = jpg + ".tmp." + std::to_string(::getpid()) + ".jpg";
    bool ok = false;
    try {
      ok = RunProgram({"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-i", pngs[i], "-vf",
                       "scale=" + std::to_string(width) + ":-2", "-q:v", "5", tmp},
                      stop);
    } catch (...) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw;
    }
    std::error_code ec;
    if (ok) std::filesystem::rename(tmp, jpg, ec);
    if (!ok || ec) std::filesystem::remove(tmp, ec);
    out.push_back(ok && !ec ? jpg : "");
  }
  return out;
}

report::ReplayFacts ReplayFactsOf(const ReplayResult& r) {
  report::ReplayFacts f;
  f.collisions = r.collisions;
  f.tasks = r.tasks;
  f.tasks_reached = r.tasks_reached;
  f.max_pose_error_m = r.max_pose_error_m;
  f.max_pose_error_rad = r.max_pose_error_rad;
  f.predicted_time_s = r.predicted_time_s;
  f.measured_time_s = r.measured_time_s;
  f.simulated_s = r.simulated_s;
  f.mujoco_warnings = r.mujoco_warnings;
  for (size_t i = 0; i < r.legs.size(); ++i) {
    const LegReplay& l = r.legs[i];
    report::LegFacts lf;
    lf.kind = ToString(l.kind);
    lf.task = l.to_task;
    lf.predicted_s = l.predicted_s;
    lf.measured_s = l.measured_s;
    lf.settled = l.settled;
    lf.has_target = l.has_target;
    lf.pose_error_m = l.pose_error_m;
    lf.pose_error_rad = l.pose_error_rad;
    lf.reached = l.reached;
    lf.contacts = static_cast<int>(l.contacts.size());
    f.legs.push_back(lf);
    for (const auto& c : l.contacts) {
      f.contacts.push_back({static_cast<int>(i), c.t_s, c.body_a, c.body_b, c.depth_m});
    }
  }
  return f;
}

}  // namespace manitour::sim
