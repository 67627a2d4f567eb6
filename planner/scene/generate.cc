#include "planner/scene/generate.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "planner/common/atomic_file.h"
#include "planner/common/demand.h"
#include "planner/common/error.h"
#include "planner/scene/scene_text.h"
#include "planner/surface/stl_io.h"
#include "planner/tasks/task_io.h"

namespace manitour::scene {

namespace {

namespace fs = std::filesystem;

using internal::List;
using internal::Num;
using internal::ObstaclesYaml;
using internal::RpyOf;

}  // namespace

Eigen::Isometry3d GeneratedScene::X_WP() const { return tasks::PoseFromXyzRpy(part_xyz, part_rpy); }

GeneratedScene GenerateScene(const std::string& kind) {
  if (kind == "pylon") return GeneratePylon();
  if (kind == "airfoil") return GenerateAirfoil();
  if (kind == "airfoil-small") {
    AirfoilOptions options;
    options.small = true;
    return GenerateAirfoil(options);
  }
  throw InputError("scene kind: expected 'pylon', 'airfoil' or 'airfoil-small', found '" + kind +
                   "'");
}

std::string FormatSceneYaml(const GeneratedScene& scene, const std::string& urdf) {
  std::ostringstream out;
  out << "# manitour scene '" << scene.kind << "', written by `manitour scene generate "
      << scene.kind << "`.\n# " << scene.description << "\n"
      << "# Keys, units and defaults: planner/scene/README.md. Task coordinates are in the part "
         "frame.\n"
      << "# robot.start and robot.fold are left to the model's defaults (origin, home pose).\n"
      << "robot: {urdf: " << urdf << ", tool_frame: tool_tip}\n"
      << "part: {mesh: part.stl, pose: {xyz: " << List(scene.part_xyz)
      << ", rpy: " << List(scene.part_rpy) << "}, scale: 1}\n"
      << "tasks: {file: tasks.csv, kind: axis"
      << (scene.tasks_P.size() > tasks::kDefaultMaxTasks
              ? ", max_count: " + std::to_string(scene.tasks_P.size())
              : std::string())
      << "}\n"
      << ObstaclesYaml(scene.obstacles);
  const IsodataSpec& iso = scene.isodata;
  // The standoff is the tool's working point's (the TIAGo's closed fingertips, 0.10 m past
  // tool_tip: models/tiago/tiago.yaml): 2 cm from each hole, the tool frame 0.12 m.
  out << "tool: {standoff: 0.02}   # m, of the working point (the fingertips, "
         "models/tiago/tiago.yaml)\n"
      << "metric: {k_tasks: 0.3, k_config: 1.0, k_base: 0.5, arm: max}\n"
      << "isodata: {k_init: " << iso.k_init << ", n_min: " << iso.n_min << ", i_max: " << iso.i_max
      << ", sigma_max: " << Num(iso.sigma_max_m) << ", l_min: " << Num(iso.l_min_m)
      << ", p_max: " << iso.p_max << ", alpha: " << Num(iso.alpha) << "}\n"
      << "n_config: " << scene.n_config << "\n"
      << "seed: 1\n";
  return out.str();
}

std::string RelativePath(const fs::path& target, const fs::path& from_dir) {
  const fs::path t = fs::weakly_canonical(fs::absolute(target));
  const fs::path f = fs::weakly_canonical(fs::absolute(from_dir));
  // Relative only within a common top-level folder (repo/scenes → repo/models);
  // otherwise (/tmp/x → /home/me/…) the absolute path reads better and survives moves of either.
  auto first = [](const fs::path& p) {
    return std::next(p.begin()) == p.end() ? fs::path() : *std::next(p.begin());
  };
  const fs::path rel = t.lexically_relative(f);
  if (rel.empty() || first(t) != first(f)) return t.generic_string();
  return rel.generic_string();
}

fs::path FindRobotUrdf(const fs::path& start) {
  std::error_code ec;
  for (fs::path dir = fs::weakly_canonical(fs::absolute(start), ec); !dir.empty();
       dir = dir.parent_path()) {
    fs::path candidate = dir / "models" / "tiago" / "tiago.urdf";
    if (fs::is_regular_file(candidate, ec)) return candidate;
    if (dir == dir.parent_path()) break;
  }
  return {};
}

surface::TriangleMesh LoftAlongY(const std::vector<std::vector<Eigen::Vector2d>>& sections_xz,
                                 const std::vector<double>& ys) {
  MANITOUR_DEMAND(sections_xz.size() == ys.size() && ys.size() >= 2);
  const int n = static_cast<int>(sections_xz[0].size());
  MANITOUR_DEMAND(n >= 3);
  surface::TriangleMesh mesh;
  for (size_t k = 0; k < ys.size(); ++k) {
    MANITOUR_DEMAND(static_cast<int>(sections_xz[k].size()) == n);
    for (const Eigen::Vector2d& p : sections_xz[k]) mesh.AddVertex({p.x(), ys[k], p.y()});
  }
  auto id = [n](size_t k, int i) { return static_cast<int>(k) * n + (i % n); };
  for (size_t k = 0; k + 1 < ys.size(); ++k) {
    for (int i = 0; i < n; ++i) {
      mesh.Add(id(k, i), id(k, i + 1), id(k + 1, i + 1));
      mesh.Add(id(k, i), id(k + 1, i + 1), id(k + 1, i));
    }
  }
  // End caps: fans from vertex 0, wound opposite to each other. Every fan triangle must turn the
  // same way as the polygon (no fold-over).
  const size_t last = ys.size() - 1;
  for (size_t k : {size_t{0}, last}) {
    const std::vector<Eigen::Vector2d>& poly = sections_xz[k];
    double area2 = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = poly[i];
      const Eigen::Vector2d& b = poly[(i + 1) % n];
      area2 += a.x() * b.y() - b.x() * a.y();
    }
    for (int i = 1; i + 1 < n; ++i) {
      const Eigen::Vector2d e1 = poly[i] - poly[0], e2 = poly[i + 1] - poly[0];
      const double turn = e1.x() * e2.y() - e1.y() * e2.x();
      MANITOUR_DEMAND_MSG(turn * area2 > 0, "end cap is not star-shaped about its vertex 0");
      if (k == 0) {
        mesh.Add(id(k, 0), id(k, i + 1), id(k, i));
      } else {
        mesh.Add(id(k, 0), id(k, i), id(k, i + 1));
      }
    }
  }
  surface::OrientOutward(mesh);
  return mesh;
}

void WriteSceneFolder(const GeneratedScene& scene, const fs::path& out_dir, const fs::path& urdf,
                      const std::string& stl_header,
                      const std::function<std::string(const std::string& urdf)>& format_yaml) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError(out_dir.string() + ": cannot create the folder: " + ec.message());
  surface::WriteStlBinary(out_dir / "part.stl", scene.part_P, stl_header);
  tasks::WriteTasksCsv(out_dir / "tasks.csv", scene.tasks_P);
  WriteFileAtomic(out_dir / "scene.yaml", format_yaml(RelativePath(urdf, out_dir)));
}

void WriteGeneratedScene(const GeneratedScene& scene, const fs::path& out_dir,
                         const fs::path& urdf) {
  WriteSceneFolder(scene, out_dir, urdf, "binary STL, manitour scene " + scene.kind,
                   [&](const std::string& u) { return FormatSceneYaml(scene, u); });
}

}  // namespace manitour::scene
