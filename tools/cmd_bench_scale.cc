// manitour bench scale: plans the scale part (a long tank with N holes) at several sizes and prints
// time and peak memory per size and stage, and the growth exponent (issue 16).
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/common/progress.h"
#include "sim/render_robot.h"
#include "sim/scale_bench.h"
#include "tools/command.h"

namespace manitour::tools {
namespace {

int RunBenchScale(int argc, char** argv) {
  CLI::App app(
      "Generates the scale part (a horizontal tank with N holes 6 cm apart on its front; "
      "`manitour scene generate scale --tasks N`) for every N, plans it with the library's "
      "defaults, each size in a child process, and prints per size: tasks reached, "
      "configurations, base stops, the stage times, wall and CPU time, peak RSS, whether a GTSP "
      "solve hit its time cap, the tour's cost and a hash of the tour; then the growth exponent "
      "of plan time in the number of tasks (least squares on log-log, over 300..3000 tasks when "
      "two sizes lie there). Writes DIR/n<N>/{scene.yaml, part.stl, tasks.csv, plan.json}, "
      "DIR/scale.json and DIR/scale.svg (the curve, log-log).",
      argv[0]);
  sim::ScaleBenchOptions options;
  std::string tasks = "100,300,1000,3000", out = "renders/scale", urdf;
  bool json = false, no_motions = false, in_process = false;
  app.add_option("--tasks", tasks, "comma-separated sizes (holes)")->capture_default_str();
  app.add_option("--seed", options.seed, "the scenes' top-level seed")->capture_default_str();
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_option("--urdf", urdf, "robot URDF (default models/tiago/tiago.urdf of the project)");
  app.add_option("--threads", options.threads, "planner threads (0 = all cores)")
      ->capture_default_str();
  app.add_flag("--no-motions", no_motions, "skip motion planning (step 9)");
  app.add_flag("--in-process", in_process,
               "plan every size in this process (peak RSS is then the process's so far)");
  app.add_flag("--json", json, "print one JSON object");
  ParseArgs(app, argc, argv);
  if (json) Progress::SetEnabled(false);

  options.tasks.clear();
  std::stringstream list(tasks);
  for (std::string t; std::getline(list, t, ',');) {
    if (t.empty()) continue;
    size_t used = 0;
    int n = 0;
    try {
      n = std::stoi(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t.size()) throw InputError("--tasks: expected integers, found '" + t + "'");
    options.tasks.push_back(n);
  }
  options.out_dir = out;
  options.urdf = urdf.empty() ? sim::FindProjectFile("models/tiago/tiago.urdf") : urdf;
  options.motions = !no_motions;
  options.fork = !in_process;

  if (!json) {
    std::printf("scale: %zu size(s) into %s%s, seed %llu\n", options.tasks.size(), out.c_str(),
                options.motions ? "" : " (no motions)",
                static_cast<unsigned long long>(options.seed));
    std::fflush(stdout);
  }
  const std::vector<sim::ScaleRow> rows = sim::RunScaleBench(options, [&](const sim::ScaleRow& r) {
    if (json) return;
    if (!r.error.empty()) {
      std::fprintf(stderr, "  %d tasks: failed: %s\n", r.tasks, r.error.c_str());
    } else {
      std::fprintf(stderr, "  %d tasks: %d configurations, %d stops, plan %.1f s, %.0f MB%s\n",
                   r.tasks, r.configurations, r.base_stops, r.plan_s, r.peak_rss_mb,
                   r.gtsp_hit_time_limit ? ", GTSP hit its time cap" : "");
    }
  });
  const sim::GrowthFit fit = sim::FitPlanTime(rows), cpu_fit = sim::FitCpuTime(rows);
  nlohmann::json result = {{"rows", nlohmann::json::array()},
                           {"growth", sim::GrowthFitJson(fit)},
                           {"growth_cpu", sim::GrowthFitJson(cpu_fit)},
                           {"seed", options.seed},
                           {"motions", options.motions}};
  for (const sim::ScaleRow& r : rows) result["rows"].push_back(sim::ScaleRowJson(r));
  WriteFileAtomic(options.out_dir / "scale.json", result.dump(1) + "\n");
  WriteFileAtomic(options.out_dir / "scale.svg",
                  sim::ScaleSvg(rows, fit,
                                std::string("manitour plan time vs tasks (scale part") +
                                    (options.motions ? ", with motions)" : ", no motions)")));
  if (json) {
    std::cout << result.dump() << "\n";
  } else {
    std::cout << sim::FormatScaleTable(rows) << sim::FormatGrowth(fit);
    if (cpu_fit.points >= 2)
      std::printf("growth exponent of the sizes' CPU time: %.2f\n", cpu_fit.exponent);
  }
  int failed = 0;
  for (const sim::ScaleRow& r : rows) failed += !r.error.empty();
  return failed ? 1 : 0;
}

}  // namespace

MANITOUR_COMMAND("bench scale", "plan the scale part at growing sizes (issue 16)", RunBenchScale);

}  // namespace manitour::tools
