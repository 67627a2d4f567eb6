#include "sim/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "planner/common/demand.h"
#include "planner/common/error.h"
#include "planner/robot/srdf.h"
#include "planner/surface/convex_pieces.h"
#include "planner/surface/mesh.h"
#include "sim/mesh_stl.h"
#include "sim/mujoco_warnings.h"

namespace manitour::sim {

namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string Vec(const Eigen::Vector3d& v) {
  return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z());
}

std::string PoseAttributes(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return "pos=\"" + Vec(X.translation()) + "\" quat=\"" + Num(q.w()) + " " + Num(q.x()) + " " +
         Num(q.y()) + " " + Num(q.z()) + "\"";
}

void CheckPose(const Eigen::Isometry3d& X, const std::string& field) {
  if (!X.matrix().allFinite()) throw InputError(field + ": pose is not finite");
  const Eigen::Matrix3d R = X.linear();
  if (!((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6) || R.determinant() < 0) {
    throw InputError(field + ": pose rotation is not a rotation matrix");
  }
}

struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void Add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
};

// A mesh asset of the scene (world frame corners added to `bounds`).
std::string AddMesh(const std::string& path, double scale, const std::string& name,
                    const Eigen::Isometry3d& X, const std::string& field, MjcfFiles* files,
                    std::string* asset_xml, Bounds* bounds) {
  if (!(scale > 0) || !std::isfinite(scale)) {
    throw InputError(field + ": scale must be a finite number > 0, found " + Num(scale));
  }
  if (!std::filesystem::exists(path)) throw InputError(field + ": mesh file not found: " + path);
  const std::string stl = MeshFileToBinaryStl(path, Eigen::Vector3d::Constant(scale));
  Eigen::Vector3d lo, hi;
  BinaryStlBounds(stl, &lo, &hi);
  for (int c = 0; c < 8; ++c) {
    bounds->Add(X * Eigen::Vector3d(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(),
                                    c & 4 ? hi.z() : lo.z()));
  }
  files->assets[name + ".stl"] = stl;
  *asset_xml += "    <mesh name=\"" + name + "\" file=\"" + name + ".stl\"/>\n";
  return name;
}

// The geoms that collide for a mesh asset `name` (added by AddMesh). MuJoCo collides a mesh as
// its convex hull, so a concave mesh (a barrel seen from inside, a concave panel, an inner corner)
// would fill its own concavity: it collides through its convex pieces instead
// (planner/surface/convex_pieces.h), in group 3 (never drawn), and the mesh itself is only drawn.
// Returns "" for a convex mesh, which collides as it is.
std::string ConvexPieceGeoms(const std::string& path, double scale, const std::string& name,
                             std::string* asset_xml) {
  surface::MeshLoadOptions load;
  load.scale = scale;
  const surface::ConvexPieces pieces = surface::DecomposeConvex(surface::LoadMesh(path, load));
  if (pieces.convex) return "";
  const surface::ConvexPiecesOptions defaults;
  if (pieces.max_concavity_m > defaults.tolerance_m) {
    std::fprintf(stderr,
                 "manitour: warning: %s: split into %zu convex pieces for collisions, the most "
                 "concave still %.1f mm deep (collisions there are conservative)\n",
                 path.c_str(), pieces.pieces.size(), 1e3 * pieces.max_concavity_m);
  }
  // The pieces in bodies of about √n neighbours each (static children of the part's body):
  // MuJoCo's broadphase sorts bodies by their bounding boxes (a cost per body) and then tests
  // every geom pair of two overlapping bodies (a cost per geom), so groups balance the two.
  const size_t n = pieces.pieces.size();
  std::vector<Eigen::Vector3d> centre(n, Eigen::Vector3d::Zero());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (size_t k = 0; k < n; ++k) {
    for (const Eigen::Vector3d& p : pieces.pieces[k]) centre[k] += p;
    centre[k] /= static_cast<double>(std::max<size_t>(pieces.pieces[k].size(), 1));
    lo = lo.cwiseMin(centre[k]);
    hi = hi.cwiseMax(centre[k]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  std::vector<size_t> order(n);
  for (size_t k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return centre[a][axis] < centre[b][axis]; });
  const size_t per_body = static_cast<size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::string geoms;
  char buf[96];
  for (size_t i = 0; i < n; ++i) {
    const size_t k = order[i];
    const std::string piece = name + "_piece" + std::to_string(k);
    std::string vertex;
    for (const Eigen::Vector3d& p : pieces.pieces[k]) {
      std::snprintf(buf, sizeof buf, "%s%.9g %.9g %.9g", vertex.empty() ? "" : " ", p.x(), p.y(),
                    p.z());
      vertex += buf;
    }
    *asset_xml += "    <mesh name=\"" + piece + "\" vertex=\"" + vertex + "\"/>\n";
    if (i % per_body == 0) {
      geoms += "      <body name=\"" + name + "_pieces" + std::to_string(i / per_body) + "\">\n";
    }
    geoms += "        <geom name=\"" + piece + "\" type=\"mesh\" mesh=\"" + piece +
             "\" contype=\"1\" conaffinity=\"1\" group=\"3\" rgba=\"0 0 0 0\"/>\n";
    if (i % per_body == per_body - 1 || i + 1 == n) geoms += "      </body>\n";
  }
  return geoms;
}

std::string CameraXml(const Eigen::Vector3d& center, double radius) {
  // From the front left, above: robot at the origin faces +x, the part usually lies ahead.
  const Eigen::Vector3d dir = Eigen::Vector3d(-0.55, -0.75, 0.45).normalized();
  const double distance = radius / std::tan(22.5 * M_PI / 180.0) * 1.05;
  const Eigen::Vector3d pos = center + distance * dir;
  const Eigen::Vector3d forward = (center - pos).normalized();
  const Eigen::Vector3d x = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = x.cross(forward);
  return "    <camera name=\"overview\" pos=\"" + Vec(pos) + "\" xyaxes=\"" + Vec(x) + " " +
         Vec(y) + "\" fovy=\"45\"/>\n";
}

}  // namespace

const char* ToString(BodyKind kind) {
  switch (kind) {
    case BodyKind::kRobot:
      return "robot";
    case BodyKind::kPart:
      return "part";
    case BodyKind::kObstacle:
      return "obstacle";
    case BodyKind::kFloor:
      return "floor";
    case BodyKind::kWorld:
      return "world";
  }
  return "world";
}

MjcfFiles ComposeScene(const SceneSpec& spec, RobotMjcf* robot_out, Eigen::Vector3d* view_center,
                       double* view_radius) {
  if (spec.urdf_path.empty()) throw InputError("scene: robot.urdf is required");
  if (!(spec.timestep_s > 0 && spec.timestep_s <= 0.01)) {
    throw InputError("scene: timestep_s must be in (0, 0.01] s, found " + Num(spec.timestep_s));
  }
  UrdfConversionOptions options = spec.robot;
  if (!spec.disabled_pairs_path.empty()) {
    const auto pairs = robot::ReadDisabledCollisions(spec.disabled_pairs_path);
    options.disabled_pairs.insert(options.disabled_pairs.end(), pairs.begin(), pairs.end());
  }
  if (!spec.tool_frame.empty()) options.sites.push_back(spec.tool_frame);
  RobotMjcf robot = ConvertUrdfFile(spec.urdf_path, options);

  MjcfFiles files;
  files.assets = robot.assets;
  std::string asset_xml = robot.asset_xml;
  std::string bodies;
  Bounds bounds;
  bounds.Add(spec.camera_focus_robot + Eigen::Vector3d(0.4, 0.4, 0.6));
  bounds.Add(spec.camera_focus_robot - Eigen::Vector3d(0.4, 0.4, 0.6));

  if (!spec.part.mesh_path.empty()) {
    CheckPose(spec.part.X_WP, "part.pose");
    AddMesh(spec.part.mesh_path, spec.part.scale, "part_mesh", spec.part.X_WP, "part.mesh", &files,
            &asset_xml, &bounds);
    const std::string pieces =
        ConvexPieceGeoms(spec.part.mesh_path, spec.part.scale, "part_mesh", &asset_xml);
    const char* collides = pieces.empty() ? "1" : "0";
    bodies += "    <body name=\"part\" " + PoseAttributes(spec.part.X_WP) +
              ">\n      <geom name=\"part\" type=\"mesh\" mesh=\"part_mesh\" material=\"part\" "
              "contype=\"" +
              collides + "\" conaffinity=\"" + collides + "\" group=\"0\"/>\n" + pieces +
              "    </body>\n";
  }
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    const ObstacleSpec& o = spec.obstacles[i];
    const std::string field = "obstacles[" + std::to_string(i) + "]";
    const std::string name = o.name.empty() ? "obstacle_" + std::to_string(i) : o.name;
    CheckPose(o.X_WO, field + ".pose");
    std::string shape, pieces;
    if (!o.mesh_path.empty()) {
      shape = "type=\"mesh\" mesh=\"" +
              AddMesh(o.mesh_path, o.scale, name + "_mesh", o.X_WO, field + ".mesh", &files,
                      &asset_xml, &bounds) +
              "\"";
      pieces = ConvexPieceGeoms(o.mesh_path, o.scale, name + "_mesh", &asset_xml);
    } else {
      if (!(o.box_size_m.minCoeff() > 0) || !o.box_size_m.allFinite()) {
        throw InputError(field + ".box: expected three side lengths > 0 m, found " +
                         Vec(o.box_size_m));
      }
      shape = "type=\"box\" size=\"" + Vec(o.box_size_m / 2) + "\"";
      bounds.Add(o.X_WO.translation());
    }
    const char* collides = pieces.empty() ? "1" : "0";
    bodies += "    <body name=\"" + name + "\" " + PoseAttributes(o.X_WO) +
              ">\n      <geom name=\"" + name + "\" " + shape +
              " material=\"obstacle\" contype=\"" + collides + "\" conaffinity=\"" + collides +
              "\" group=\"0\"/>\n" + pieces + "    </body>\n";
  }

  const Eigen::Vector3d center = (bounds.lo + bounds.hi) / 2;
  const double radius = std::max(0.5 * (bounds.hi - bounds.lo).norm(), 1.0);
  const double floor_half = std::max(4.0, 3 * radius + center.head<2>().norm());
  const Eigen::Vector3d key_light = center + Eigen::Vector3d(1.5, -2.0, 4.0);
  files.xml =
      "<mujoco model=\"manitour_scene\">\n"
      "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\"/>\n"
      "  <option timestep=\"" +
      Num(spec.timestep_s) +
      "\" integrator=\"Euler\"/>\n"
      "  <visual>\n"
      "    <global offwidth=\"" +
      std::to_string(spec.offscreen_width) + "\" offheight=\"" +
      std::to_string(spec.offscreen_height) +
      "\" azimuth=\"-125\" elevation=\"-25\"/>\n"
      "    <quality shadowsize=\"2048\"/>\n"
      "    <headlight ambient=\"0.25 0.25 0.25\" diffuse=\"0.45 0.45 0.45\" "
      "specular=\"0.1 0.1 0.1\"/>\n"
      "    <map znear=\"0.01\" zfar=\"60\"/>\n"
      "  </visual>\n"
      "  <asset>\n"
      "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.62 0.74 0.88\" "
      "rgb2=\"0.12 0.14 0.18\" width=\"256\" height=\"256\"/>\n"
      "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.30 0.32 0.34\" "
      "rgb2=\"0.40 0.42 0.44\" width=\"512\" height=\"512\" mark=\"edge\" "
      "markrgb=\"0.55 0.55 0.55\"/>\n"
      "    <material name=\"floor\" texture=\"grid\" texrepeat=\"" +
      Num(2 * floor_half) + " " + Num(2 * floor_half) +
      "\" reflectance=\"0.12\"/>\n"
      "    <material name=\"part\" rgba=\"0.86 0.56 0.22 1\" specular=\"0.3\"/>\n"
      "    <material name=\"obstacle\" rgba=\"0.35 0.45 0.6 1\"/>\n" +
      asset_xml +
      "  </asset>\n"
      "  <worldbody>\n"
      "    <light name=\"key\" pos=\"" +
      Vec(key_light) + "\" dir=\"" + Vec((center - key_light).normalized()) +
      "\" directional=\"true\" castshadow=\"true\" diffuse=\"0.55 0.55 0.55\"/>\n"
      "    <light name=\"fill\" pos=\"0 0 5\" dir=\"0.3 0.6 -1\" directional=\"true\" "
      "castshadow=\"false\" diffuse=\"0.25 0.25 0.25\"/>\n" +
      CameraXml(center, radius) +
      "    <body name=\"floor\">\n"
      "      <geom name=\"floor\" type=\"plane\" size=\"" +
      Num(floor_half) + " " + Num(floor_half) + " 0.05\" material=\"floor\" contype=\"" +
      std::to_string(kFloorBit) +
      "\" conaffinity=\"0\" group=\"0\"/>\n"
      "    </body>\n" +
      robot.body_xml + bodies +
      "  </worldbody>\n"
      "  <contact>\n" +
      robot.contact_xml +
      "  </contact>\n"
      "  <actuator>\n" +
      robot.actuator_xml +
      "  </actuator>\n"
      "</mujoco>\n";
  if (view_center) *view_center = center;
  if (view_radius) *view_radius = radius;
  if (robot_out) *robot_out = std::move(robot);
  return files;
}

std::shared_ptr<const Scene> Scene::Build(const SceneSpec& spec) {
  InstallMujocoWarningHook();
  std::shared_ptr<Scene> scene(new Scene());
  scene->files_ = ComposeScene(spec, &scene->robot_, &scene->view_center_, &scene->view_radius_);
  scene->model_ = CompileMjcf(scene->files_, "scene (" + spec.urdf_path + ")");
  const mjModel& m = *scene->model_;
  scene->root_body_ = IdOf(m, mjOBJ_BODY, scene->robot_.root_body);
  scene->part_body_ = IdOf(m, mjOBJ_BODY, "part");
  scene->floor_geom_ = IdOf(m, mjOBJ_GEOM, "floor");
  scene->tool_site_ = spec.tool_frame.empty() ? -1 : IdOf(m, mjOBJ_SITE, spec.tool_frame);
  MANITOUR_DEMAND(scene->root_body_ > 0 && scene->floor_geom_ >= 0);
  const int floor_body = m.geom_bodyid[scene->floor_geom_];
  scene->kinds_.resize(m.nbody, BodyKind::kObstacle);
  for (int b = 0; b < m.nbody; ++b) {
    if (b == 0) {
      scene->kinds_[b] = BodyKind::kWorld;
    } else if (m.body_rootid[b] == scene->root_body_) {
      scene->kinds_[b] = BodyKind::kRobot;
    } else if (scene->part_body_ >= 0 && m.body_rootid[b] == scene->part_body_) {
      scene->kinds_[b] = BodyKind::kPart;  // the part's body and its convex pieces
    } else if (b == floor_body) {
      scene->kinds_[b] = BodyKind::kFloor;
    }
  }
  return scene;
}

void Scene::Write(const std::string& dir) const { WriteMjcfFiles(files_, dir, "scene.xml"); }

std::vector<int> Scene::QposAddresses(const std::vector<std::string>& joint_names) const {
  std::vector<int> addresses;
  for (const auto& name : joint_names) {
    const int j = IdOf(*model_, mjOBJ_JOINT, name);
    if (j < 0) throw InputError("joint '" + name + "' is not in the MuJoCo scene");
    addresses.push_back(model_->jnt_qposadr[j]);
  }
  return addresses;
}

std::vector<int> Scene::ActuatorIds(const std::vector<std::string>& joint_names) const {
  std::vector<int> ids;
  for (const auto& name : joint_names) {
    const int a = IdOf(*model_, mjOBJ_ACTUATOR, name);
    if (a < 0) throw InputError("joint '" + name + "' has no actuator in the MuJoCo scene");
    ids.push_back(a);
  }
  return ids;
}

}  // namespace manitour::sim
