// `manitour scene generate pylon|airfoil|airfoil-small|<zoo family>|scale [--seed N] [--tasks N]
// --out DIR`: writes a ready scene (binary STL part, CSV tasks, scene.yaml) with planner/scene's
// generators.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "planner/common/error.h"
#include "planner/scene/generate.h"
#include "planner/scene/generate_scale.h"
#include "planner/scene/generate_zoo.h"
#include "tools/command.h"

namespace manitour::tools {
namespace {

namespace fs = std::filesystem;

// The TIAGo URDF: beside the output folder's ancestors, the working directory's, or the binary's.
fs::path LocateUrdf(const fs::path& out_dir) {
  for (const fs::path& start : {out_dir, fs::current_path()}) {
    if (fs::path p = scene::FindRobotUrdf(start); !p.empty()) return p;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    if (fs::path p = scene::FindRobotUrdf(exe.parent_path()); !p.empty()) return p;
  }
  throw InputError(
      "--urdf: models/tiago/tiago.urdf not found above the output folder, the working directory "
      "or the manitour binary; give its path with --urdf");
}

int RunSceneGenerate(int argc, char** argv) {
  CLI::App app{"Writes a ready scene: part.stl (binary), tasks.csv and scene.yaml.", argv[0]};
  std::string kind;
  std::string out;
  std::string urdf;
  uint64_t seed = 1;
  bool json = false;
  int tasks = 1000;
  std::vector<std::string> kinds = {"pylon", "airfoil", "airfoil-small", "scale"};
  std::string zoo_list;
  for (const std::string& f : scene::ZooFamilies()) {
    kinds.push_back(f);
    zoo_list += (zoo_list.empty() ? "" : ", ") + f;
  }
  app.add_option("kind", kind,
                 "pylon (18 tasks), airfoil (336 tasks), airfoil-small (40 tasks), or a zoo family "
                 "drawn with --seed (20-150 tasks, no tool key): " +
                     zoo_list +
                     ", or scale (a long tank with --tasks holes 6 cm apart, no tool key)")
      ->required()
      ->check(CLI::IsMember(kinds));
  app.add_option("--seed", seed,
                 "zoo families: the seed that draws the scene; scale: the scene file's seed")
      ->capture_default_str();
  app.add_option("--tasks", tasks, "scale: the number of holes")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--out", out, "output folder (created)")->required();
  app.add_option("--urdf", urdf,
                 "robot URDF to reference (default: models/tiago/tiago.urdf found above --out, "
                 "the working directory or the binary); written relative to --out");
  app.add_flag("--json", json, "print one JSON object on stdout");
  ParseArgs(app, argc, argv);

  const fs::path out_dir(out);
  const fs::path urdf_path = urdf.empty() ? LocateUrdf(out_dir) : fs::path(urdf);
  const bool scale = kind == "scale";
  const bool zoo = scene::IsZooFamily(kind) || scale;
  scene::ScaleOptions scale_options;
  scale_options.tasks = tasks;
  const scene::GeneratedScene generated =
      scale ? scene::GenerateScale(scale_options)
            : (zoo ? scene::GenerateZooScene(kind, seed) : scene::GenerateScene(kind));
  if (scale) {
    scene::WriteScaleScene(generated, out_dir, urdf_path, seed);
  } else if (zoo) {
    scene::WriteZooScene(generated, out_dir, urdf_path);
  } else {
    scene::WriteGeneratedScene(generated, out_dir, urdf_path);
  }

  int upper = 0;
  for (const auto& t : generated.tasks_P) upper += !zoo && t.name[0] == 'u';
  if (json) {
    nlohmann::json j = {{"kind", generated.kind},
                        {"out", out_dir.string()},
                        {"scene", (out_dir / "scene.yaml").string()},
                        {"tasks", generated.tasks_P.size()},
                        {"triangles", generated.part_P.triangles.size()},
                        {"obstacles", generated.obstacles.size()},
                        {"urdf", scene::RelativePath(urdf_path, out_dir)}};
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "scene " << generated.kind << ": " << generated.tasks_P.size() << " tasks";
    if (upper > 0) {
      std::cout << " (" << upper << " upper face, " << generated.tasks_P.size() - upper
                << " vertical face)";
    }
    std::cout << ", " << generated.part_P.triangles.size() << " triangles, "
              << generated.obstacles.size() << " obstacles -> " << (out_dir / "scene.yaml").string()
              << "\n";
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (const auto& t : generated.tasks_P) {
      lo = lo.cwiseMin(generated.X_WP() * t.p);
      hi = hi.cwiseMax(generated.X_WP() * t.p);
    }
    if (zoo) std::cout << generated.description << "\n";
    std::printf("tasks in the world: x %.3f..%.3f m, y %.3f..%.3f m, z %.3f..%.3f m\n", lo.x(),
                hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
  }
  return 0;
}

MANITOUR_COMMAND("scene generate",
                 "write a ready scene (pylon, airfoil, airfoil-small, zoo families, scale)",
                 RunSceneGenerate);

}  // namespace
}  // namespace manitour::tools
