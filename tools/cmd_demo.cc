// `manitour demo`: the pylon scene end to end (plan, replay, video, report) into renders/pylon/.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/common/stop_condition.h"
#include "planner/plan/plan_io.h"
#include "sim/pipeline.h"
#include "tools/command.h"
#include "tools/run_helpers.h"

namespace manitour::tools {
namespace {

namespace fs = std::filesystem;

// scenes/pylon/scene.yaml from the working directory, else beside the binary (build/../scenes).
std::string FindDemoScene() {
  if (fs::exists("scenes/pylon/scene.yaml")) return "scenes/pylon/scene.yaml";
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  for (fs::path dir = exe.parent_path(); !ec && !dir.empty() && dir != dir.root_path();
       dir = dir.parent_path()) {
    if (fs::exists(dir / "scenes/pylon/scene.yaml"))
      return (dir / "scenes/pylon/scene.yaml").string();
  }
  throw InputError("scenes/pylon/scene.yaml: not found (run from the repository, or pass --scene)");
}

int RunDemo(int argc, char** argv) {
  CLI::App app(
      "Plans, replays and renders the pylon scene into renders/pylon/: plan.json, "
      "replay.json, video.mp4, frames/, report.html.",
      argv[0]);
  std::string scene_file, out = "renders/pylon";
  bool fast = false, no_compare = false;
  app.add_option("--scene", scene_file, "another scene file (default: scenes/pylon/scene.yaml)");
  app.add_option("--out", out, "output folder");
  app.add_flag("--fast", fast, "render without MSAA, shadows and reflections");
  app.add_flag("--no-compare", no_compare,
               "skip the naive and two-stage baselines (the report's comparison table)");
  ParseArgs(app, argc, argv);
  if (scene_file.empty()) scene_file = FindDemoScene();
  // SIGINT/SIGTERM stop the demo at once: outputs already written stay complete, the others are
  // not written; the exit status is 130/143.
  InstallInterruptHandler();
  plan::PlanControl control;
  control.stop = StopCondition::OnInterrupt();
  control.motions_after_stop = false;  // the plan is not used once interrupted
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  std::fprintf(stderr, "[1/4] loading %s and planning …\n", scene_file.c_str());
  const sim::SceneSetup setup = sim::LoadSceneSetup(scene_file);
  const plan::Plan p = [&] {
    const InterruptWatchdog watchdog("planning");
    return sim::PlanScene(setup, setup.options, control);
  }();
  RequireNotInterrupted(p);
  plan::WritePlan(out + "/plan.json", p);
  std::fprintf(stderr,
               "      %d tasks, %d configurations, %d base stop(s), tour %.1f s (metric)%s, "
               "motions %.1f s; planned in %.1f s\n",
               p.stats.tasks, p.stats.configurations, p.stats.base_stops, p.stats.tour_cost_s,
               p.stats.tour_optimal ? " proved optimal" : "", p.stats.motion_time_s,
               p.stats.time_s.at("total"));
  for (const auto& u : p.unreached) {
    std::fprintf(stderr, "      unreached: %s: %s\n",
                 p.tasks[static_cast<size_t>(u.task)].name.c_str(), u.reason.c_str());
  }
  sim::ReplayOutputs run;
  run.video = out + "/video.mp4";
  run.frames_dir = out + "/frames";
  run.report_dir = out;
  run.fast = fast;
  run.stop = control.stop;
  run.metric_validation = MetricValidationForReport(scene_file, {out});
  nlohmann::json r;
  bool baselines_clean = true;
  if (no_compare) {
    std::fprintf(
        stderr,
        "[2/4] (baselines skipped)\n[3/4] replaying in MuJoCo and filming (%.0f s of motion) …\n",
        p.stats.motion_time_s);
    r = sim::ReplayAndReport(setup, p, run);
  } else {
    std::fprintf(stderr,
                 "[2/4] baselines for the comparison: naive and two-stage, planned and replayed;\n"
                 "[3/4] then replaying in MuJoCo and filming (%.0f s of motion) …\n",
                 p.stats.motion_time_s);
    const sim::Comparison c =
        sim::CompareMethods(setup, setup.options, p, run, out + "/compare", out + "/compare.json");
    r = c.replay;
    baselines_clean = c.all_clean;
    PrintCompareTable(c.rows);
  }
  std::fprintf(stderr, "[4/4] report written\n");
  std::printf(
      "pylon demo: %d/%d tasks reached, %d collision(s), measured %.2f s against %.2f s "
      "predicted, max tool error %.3f mm; %.0f s in all\n",
      r["tasks_reached"].get<int>(), r["tasks"].get<int>(), r["collisions"].get<int>(),
      r["measured_time_s"].get<double>(), r["predicted_time_s"].get<double>(),
      1000 * r["max_pose_error_m"].get<double>(), elapsed());
  std::printf("  %s/report.html\n  %s/video.mp4\n  %s/plan.json, %s/replay.json, %s/frames/\n",
              out.c_str(), out.c_str(), out.c_str(), out.c_str(), out.c_str());
  if (!no_compare)
    std::printf("  %s/compare.json, %s/compare/<method>/\n", out.c_str(), out.c_str());
  if (!baselines_clean) {
    std::fprintf(stderr,
                 "warning: a baseline plan has unreached tasks, failed motions or collisions "
                 "(see %s/compare/)\n",
                 out.c_str());
  }
  const bool ok =
      r["collisions"].get<int>() == 0 && r["tasks_reached"] == r["tasks"] && p.unreached.empty();
  return ok ? 0 : 1;
}

}  // namespace

MANITOUR_COMMAND("demo",
                 "the pylon scene end to end: plan, replay, video and report in renders/pylon/",
                 RunDemo);

}  // namespace manitour::tools
