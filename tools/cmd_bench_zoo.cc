// manitour bench zoo: plans and replays every zoo family × seed (sim/zoo_bench.h) and prints the
// table of issue 11's goals.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "planner/common/atomic_file.h"
#include "planner/common/progress.h"
#include "planner/scene/generate.h"
#include "planner/scene/generate_zoo.h"
#include "sim/render_robot.h"
#include "sim/zoo_bench.h"
#include "tools/command.h"

namespace manitour::tools {
namespace {

int RunBenchZoo(int argc, char** argv) {
  CLI::App app(
      "Generates every zoo family x seed (scene files as a new user writes them: no tool "
      "key), plans and replays each, and prints: tasks reached, unreached reasons, "
      "contacts, motion time / tour cost, motion feedback converged, plan and replay "
      "times; then the goals' summary (0 contacts, motion/tour median <= 1.10 and worst "
      "<= 1.25, plan <= 30 s). Writes DIR/<scene>/{scene.yaml, part.stl, tasks.csv, "
      "plan.json, replay.json} and DIR/zoo.json.",
      argv[0]);
  sim::ZooBenchOptions options;
  std::string families, out = "renders/zoo", urdf;
  bool json = false, no_replay = false;
  std::string names;
  for (const std::string& f : scene::ZooFamilies()) names += (names.empty() ? "" : ",") + f;
  app.add_option("--seeds", options.seeds, "seeds per family (1..K)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--first-seed", options.first_seed, "first seed")->capture_default_str();
  app.add_option("--families", families, "comma-separated families (default all: " + names + ")");
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_option("--urdf", urdf, "robot URDF (default models/tiago/tiago.urdf of the project)");
  app.add_option("--threads", options.threads, "planner threads (0 = all cores)")
      ->capture_default_str();
  app.add_flag("--no-replay", no_replay, "plan only");
  app.add_flag("--json", json, "print one JSON object");
  ParseArgs(app, argc, argv);
  if (json) Progress::SetEnabled(false);

  std::stringstream list(families);
  for (std::string f; std::getline(list, f, ',');) {
    if (!f.empty()) options.families.push_back(f);
  }
  options.out_dir = out;
  options.urdf = urdf.empty() ? sim::FindProjectFile("models/tiago/tiago.urdf") : urdf;
  options.replay = !no_replay;

  if (!json) {
    std::printf("zoo: %d seed(s) x %zu families into %s\n", options.seeds,
                options.families.empty() ? scene::ZooFamilies().size() : options.families.size(),
                out.c_str());
    std::fflush(stdout);
  }
  const std::vector<sim::ZooRow> rows = sim::RunZooBench(options, [&](const sim::ZooRow& r) {
    if (!json) {
      std::fprintf(
          stderr,
          "  %s: %d/%d reached, %d contacts, motion/tour %.3f, plan %.1f s, replay %.1f s\n",
          r.scene.c_str(), r.reached, r.tasks, r.contacts, r.motion_over_tour, r.plan_s,
          r.replay_s);
    }
  });
  const sim::ZooSummary summary = sim::Summarize(rows);
  nlohmann::json result = {{"rows", nlohmann::json::array()},
                           {"summary", sim::ZooSummaryJson(summary)}};
  for (const sim::ZooRow& r : rows) result["rows"].push_back(sim::ZooRowJson(r));
  WriteFileAtomic(options.out_dir / "zoo.json", result.dump(1) + "\n");
  if (json) {
    std::cout << result.dump() << "\n";
  } else {
    std::cout << sim::FormatZooTable(rows) << sim::FormatZooSummary(summary);
    for (const sim::ZooRow& r : rows) {
      for (const std::string& c : r.contact_pairs)
        std::printf("  contact %s: %s\n", r.scene.c_str(), c.c_str());
    }
  }
  return 0;
}

}  // namespace

MANITOUR_COMMAND("bench zoo", "plan and replay the scene zoo (issue 11's goals)", RunBenchZoo);

}  // namespace manitour::tools
