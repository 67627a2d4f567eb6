// `manitour replay PLAN.json`: DESIGN.md steps 10–13 in MuJoCo.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "planner/common/error.h"
#include "planner/common/progress.h"
#include "planner/common/stop_condition.h"
#include "planner/plan/plan_io.h"
#include "sim/pipeline.h"
#include "tools/command.h"
#include "tools/run_helpers.h"

namespace manitour::tools {
namespace {

namespace fs = std::filesystem;

// Where replay.json goes for `--out OUT`: beside the plan without OUT (JsonOutputPath).
std::string ReplayJsonPath(const std::string& plan_file, const std::string& out) {
  if (out.empty()) return (fs::path(plan_file).parent_path() / "replay.json").string();
  return JsonOutputPath(out, "replay.json");
}

int RunReplay(int argc, char** argv) {
  CLI::App app(
      "Replays a plan in MuJoCo physics: collisions, tool pose at every task, measured "
      "time of every leg; optionally a video, key frames and an HTML report.",
      argv[0]);
  std::string plan_file;
  sim::ReplayOutputs run;
  bool json = false;
  app.add_option("PLAN", plan_file, "plan.json written by `manitour plan`")->required();
  app.add_option("--video", run.video, "write an MP4 (H.264) here");
  app.add_option("--frames", run.frames_dir, "write a PNG key frame per task into this folder");
  app.add_option("--report", run.report_dir,
                 "write report.html into this folder (with the metric validation of a "
                 "metric_validation.json found there or beside the plan)");
  app.add_option("--out", run.replay_json,
                 "write replay.json into this folder (created when missing), or to this file when "
                 "the name ends in .json (default: beside the plan)");
  app.add_option("--fps", run.fps, "video frames per simulated second")
      ->check(CLI::Range(1.0, 240.0));
  app.add_flag("--fast", run.fast, "render without MSAA, shadows and reflections");
  app.add_flag("--follow", run.follow, "camera follows the robot");
  app.add_flag("--json", json, "print one JSON object");
  ParseArgs(app, argc, argv);
  if (json) Progress::SetEnabled(false);
  // SIGINT/SIGTERM stop the replay within a physics step: nothing more is written (each output is
  // written atomically, so it is complete or absent) and the exit status is 130/143.
  InstallInterruptHandler();
  run.stop = StopCondition::OnInterrupt();

  const plan::Plan plan = plan::ReadPlan(plan_file);
  const sim::SceneSetup setup = sim::LoadSceneSetup(plan.scene_file);
  run.replay_json = ReplayJsonPath(plan_file, run.replay_json);
  if (!run.report_dir.empty()) {
    run.metric_validation = MetricValidationForReport(
        plan.scene_file, {run.report_dir, fs::path(plan_file).parent_path().string()});
  }
  const nlohmann::json r = sim::ReplayAndReport(setup, plan, run);
  const bool ok = r["collisions"].get<int>() == 0 && r["tasks_reached"] == r["tasks"];
  if (json) {
    nlohmann::json s = r;
    s.erase("legs");
    s["legs"] = r["legs"].size();
    s["peak_rss_mb"] = PeakRssMb();
    std::cout << s.dump() << "\n";
  } else {
    std::printf(
        "replay of %s\n  collisions       %d\n  tasks reached    %d of %d (max error %.3f mm, "
        "%.3f deg)\n  predicted time   %.2f s\n  measured time    %.2f s\n  simulated %.1f s in "
        "%.1f s wall\n  wrote %s\n",
        plan_file.c_str(), r["collisions"].get<int>(), r["tasks_reached"].get<int>(),
        r["tasks"].get<int>(), 1000 * r["max_pose_error_m"].get<double>(),
        r["max_pose_error_rad"].get<double>() * 180 / M_PI, r["predicted_time_s"].get<double>(),
        r["measured_time_s"].get<double>(), r["simulated_s"].get<double>(),
        r["wall_s"].get<double>(), run.replay_json.c_str());
    for (const auto& c : r["contacts"]) {
      std::printf("  contact: leg %d at %.2f s: %s with %s (%.1f mm deep)\n", c["leg"].get<int>(),
                  c["time_s"].get<double>(), c["body_a"].get<std::string>().c_str(),
                  c["body_b"].get<std::string>().c_str(), 1000 * c["depth_m"].get<double>());
    }
  }
  return ok ? 0 : 1;
}

}  // namespace

MANITOUR_COMMAND("replay",
                 "replay a plan in MuJoCo: collisions, task errors, measured times, video",
                 RunReplay);

}  // namespace manitour::tools
