// The scene zoo: family registry, scene files, and the shared mesh and task builders.

#include "planner/scene/generate_zoo.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "planner/common/atomic_file.h"
#include "planner/common/demand.h"
#include "planner/common/error.h"
#include "planner/scene/generate_zoo_internal.h"
#include "planner/scene/scene_text.h"
#include "planner/surface/stl_io.h"
#include "planner/tasks/task_io.h"

namespace manitour::scene {

namespace {

namespace fs = std::filesystem;

using Family = GeneratedScene (*)(zoo::Draw&);

const std::vector<std::pair<std::string, Family>>& Registry() {
  static const std::vector<std::pair<std::string, Family>> kRegistry = {
      {"cylinder", zoo::Cylinder},
      {"barrel-out", zoo::BarrelOut},
      {"barrel-in", zoo::BarrelIn},
      {"box-faces", zoo::BoxFaces},
      {"box-top", zoo::BoxTop},
      {"panel-convex", zoo::PanelConvex},
      {"panel-concave", zoo::PanelConcave},
      {"stand", zoo::Stand},
      {"obstacles", zoo::Obstacles},
      {"wall", zoo::Wall}};
  return kRegistry;
}

using internal::List;
using internal::Num;
using internal::ObstaclesYaml;
using internal::RpyOf;

}  // namespace

const std::vector<std::string>& ZooFamilies() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> n;
    for (const auto& [name, fn] : Registry()) n.push_back(name);
    return n;
  }();
  return kNames;
}

bool IsZooFamily(const std::string& name) {
  const auto& f = ZooFamilies();
  return std::find(f.begin(), f.end(), name) != f.end();
}

GeneratedScene GenerateZooScene(const std::string& family, uint64_t seed) {
  for (const auto& [name, fn] : Registry()) {
    if (name != family) continue;
    zoo::Draw draw(family, seed);
    GeneratedScene scene = fn(draw);
    scene.kind = family + "-s" + std::to_string(seed);
    MANITOUR_DEMAND_MSG(scene.tasks_P.size() >= 20 && scene.tasks_P.size() <= 150,
                        "a zoo scene has 20-150 tasks");
    return scene;
  }
  std::string known;
  for (const std::string& n : ZooFamilies()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("zoo family: expected one of " + known + "; found '" + family + "'");
}

std::string FormatZooSceneYaml(const GeneratedScene& scene, const std::string& urdf) {
  std::ostringstream out;
  out << "# manitour zoo scene '" << scene.kind << "' (`manitour scene generate` with a family and "
      << "a seed).\n# " << scene.description << "\n"
      << "# Written as a new user would: no tool, metric or isodata keys (the defaults are "
         "tested).\n"
      << "robot: {urdf: " << urdf << ", tool_frame: tool_tip}\n"
      << "part: {mesh: part.stl, pose: {xyz: " << List(scene.part_xyz)
      << ", rpy: " << List(scene.part_rpy) << "}}\n"
      << "tasks: {file: tasks.csv, kind: axis}\n"
      << ObstaclesYaml(scene.obstacles);
  out << "seed: 1\n";
  return out.str();
}

void WriteZooScene(const GeneratedScene& scene, const fs::path& out_dir, const fs::path& urdf) {
  WriteSceneFolder(scene, out_dir, urdf, "binary STL, manitour zoo " + scene.kind,
                   [&](const std::string& u) { return FormatZooSceneYaml(scene, u); });
}

namespace zoo {

surface::TriangleMesh ThickGrid(int nu, int nv,
                                const std::function<Eigen::Vector3d(int, int, int)>& at) {
  MANITOUR_DEMAND(nu >= 1 && nv >= 1);
  surface::TriangleMesh mesh;
  for (int k = 0; k <= 1; ++k) {
    for (int j = 0; j <= nv; ++j) {
      for (int i = 0; i <= nu; ++i) mesh.AddVertex(at(i, j, k));
    }
  }
  auto id = [nu, nv](int i, int j, int k) { return (k * (nv + 1) + j) * (nu + 1) + i; };
  auto quad = [&mesh](int a, int b, int c, int d) {
    mesh.Add(a, b, c);
    mesh.Add(a, c, d);
  };
  // In parameter space (i, j, k) every face is wound so that its normal points out of the box.
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      quad(id(i, j, 1), id(i + 1, j, 1), id(i + 1, j + 1, 1), id(i, j + 1, 1));
      quad(id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0));
    }
  }
  for (int i = 0; i < nu; ++i) {
    quad(id(i, nv, 0), id(i, nv, 1), id(i + 1, nv, 1), id(i + 1, nv, 0));
    quad(id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 0, 1), id(i, 0, 1));
  }
  for (int j = 0; j < nv; ++j) {
    quad(id(nu, j, 0), id(nu, j + 1, 0), id(nu, j + 1, 1), id(nu, j, 1));
    quad(id(0, j, 0), id(0, j, 1), id(0, j + 1, 1), id(0, j + 1, 0));
  }
  surface::OrientOutward(mesh);
  return mesh;
}

surface::TriangleMesh BoxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return ThickGrid(1, 1, [&](int i, int j, int k) {
    return Eigen::Vector3d(i ? hi.x() : lo.x(), j ? hi.y() : lo.y(), k ? hi.z() : lo.z());
  });
}

namespace {
std::vector<Eigen::Vector2d> Circle(double radius, double centre_z, int segments) {
  std::vector<Eigen::Vector2d> poly;
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * M_PI * k / segments;
    poly.emplace_back(radius * std::cos(a), centre_z + radius * std::sin(a));
  }
  return poly;
}
}  // namespace

surface::TriangleMesh HorizontalCylinder(double radius, double centre_z, double y0, double y1,
                                         int segments) {
  const auto poly = Circle(radius, centre_z, segments);
  return LoftAlongY({poly, poly}, {y0, y1});
}

surface::TriangleMesh VerticalCylinder(double radius, double z0, double z1, int segments) {
  // Loft along y, then swap y and z (a reflection: orient outward again).
  const auto poly = Circle(radius, 0.0, segments);
  surface::TriangleMesh mesh = LoftAlongY({poly, poly}, {z0, z1});
  for (Eigen::Vector3d& v : mesh.vertices) v = Eigen::Vector3d(v.x(), v.z(), v.y());
  surface::OrientOutward(mesh);
  return mesh;
}

double FacetRadius(double r, double a0, double step, int n, double a, bool closed) {
  double rel = a - a0;
  if (closed) rel -= 2 * M_PI * std::floor(rel / (2 * M_PI));
  const int k = std::clamp(static_cast<int>(std::floor(rel / step)), 0, n - 1);
  const double mid = (k + 0.5) * step;
  return r * std::cos(step / 2) / std::cos(rel - mid);
}

std::vector<Eigen::Vector2d> HoleGrid(int rows, int cols, bool staggered) {
  std::vector<Eigen::Vector2d> st;
  auto at = [](int i, int n) { return n == 1 ? 0.5 : static_cast<double>(i) / (n - 1); };
  for (int r = 0; r < rows; ++r) {
    const bool shift = staggered && cols > 1 && r % 2 == 1;
    for (int c = 0; c < cols - (shift ? 1 : 0); ++c) {
      st.emplace_back(at(r, rows), shift ? (c + 0.5) / (cols - 1) : at(c, cols));
    }
  }
  return st;
}

tasks::Task MakeTask(const std::string& prefix, int index, const Eigen::Vector3d& p,
                     const Eigen::Vector3d& into) {
  tasks::Task t;
  std::ostringstream name;
  name << prefix << std::setw(3) << std::setfill('0') << index;
  t.name = name.str();
  t.p = p;
  t.q = tasks::FrameFromAxis(into.normalized());
  return t;
}

Obstacle BoxObstacle(const std::string& name, const Eigen::Vector3d& size,
                     const Eigen::Vector3d& centre_P, double yaw) {
  Obstacle o;
  o.shape = Obstacle::Shape::kBox;
  o.name = name;
  o.size_m = size;
  o.X_WO = Eigen::Isometry3d::Identity();
  o.X_WO.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  o.X_WO.translation() = centre_P;
  return o;
}

void ObstaclesToWorld(GeneratedScene* scene) {
  const Eigen::Isometry3d X_WP = scene->X_WP();
  for (Obstacle& o : scene->obstacles) o.X_WO = X_WP * o.X_WO;
}

}  // namespace zoo
}  // namespace manitour::scene
