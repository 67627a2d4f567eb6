#include "tools/run_helpers.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "planner/common/atomic_file.h"
#include "planner/plan/plan_io.h"

namespace manitour::tools {

std::string DefaultOutDir(const std::string& scene_file) {
  const auto dir = std::filesystem::absolute(scene_file).parent_path();
  return "renders/" + dir.filename().string();
}

plan::Plan PlanScene(const sim::SceneSetup& setup, const std::string& scene_file,
                     const plan::PlannerOptions& options) {
  plan::PlanInputs in;
  in.model = setup.model.get();
  in.checker = setup.checker.get();
  in.part = setup.part.get();
  in.tasks = setup.tasks;
  in.start = setup.start;
  in.fold = setup.fold;
  in.scene_file = scene_file;
  in.options_json = sim::OptionsJson(setup, options);
  return plan::MakePlan(in, options);
}

nlohmann::json CompareRow(const plan::Plan& p, const nlohmann::json& replay) {
  return {{"method", plan::ToString(p.method)},
          {"configurations", p.stats.configurations},
          {"base_candidates", p.stats.base_candidates},
          {"base_stops", p.stats.base_stops},
          {"unreached_tasks", p.unreached.size()},
          {"time_s", p.stats.time_s.at("total")},
          {"tour_cost_s", p.stats.tour_cost_s},
          {"motion_time_s", p.stats.motion_time_s},
          {"measured_time_s", replay["measured_time_s"]},
          {"collisions", replay["collisions"]}};
}

namespace {
// Plans the scene with `method` (seed and threads: 0 and −1 keep the scene's) into
// out_dir/<method>/plan.json; unreached tasks or failed motions set *status to 1.
plan::Plan PlanMethod(const sim::SceneSetup& setup, const std::string& scene_file,
                      const std::string& out_dir, plan::Method method, uint64_t seed, int threads,
                      int* status) {
  plan::PlannerOptions options = sim::PlannerOptionsFor(setup);
  options.configs.method = method;
  if (seed != 0) options.configs.seed = seed;
  if (threads >= 0) options.configs.threads = threads;
  plan::Plan p = PlanScene(setup, scene_file, options);
  plan::WritePlan(out_dir + "/" + plan::ToString(method) + "/plan.json", p);
  if (!p.unreached.empty() || !p.motion_failures.empty()) *status = 1;
  return p;
}
}  // namespace

nlohmann::json PlanAndReplayMethod(const sim::SceneSetup& setup, const std::string& scene_file,
                                   const std::string& out_dir, plan::Method method, uint64_t seed,
                                   int threads, int* status) {
  const plan::Plan p = PlanMethod(setup, scene_file, out_dir, method, seed, threads, status);
  ReplayRun run;
  run.replay_json = out_dir + "/" + plan::ToString(method) + "/replay.json";
  const nlohmann::json replay = ReplayAndReport(setup, p, plan::PlanToJson(p), run);
  if (replay["collisions"].get<int>() != 0) *status = 1;
  return CompareRow(p, replay);
}

void PrintCompareTable(const nlohmann::json& rows) {
  std::printf("%-10s %8s %6s %6s %9s %9s %12s %12s %12s\n", "method", "configs", "bases", "stops",
              "unreached", "time_s", "tour_cost_s", "motion_s", "measured_s");
  for (const auto& r : rows) {
    std::printf("%-10s %8d %6d %6d %9d %9.2f %12.2f %12.2f %12.2f\n",
                r["method"].get<std::string>().c_str(), r["configurations"].get<int>(),
                r["base_candidates"].get<int>(), r["base_stops"].get<int>(),
                r["unreached_tasks"].get<int>(), r["time_s"].get<double>(),
                r["tour_cost_s"].get<double>(), r["motion_time_s"].get<double>(),
                r["measured_time_s"].get<double>());
  }
}

int RunCompare(const sim::SceneSetup& setup, const std::string& scene_file, const std::string& out_dir,
               uint64_t seed, int threads, bool json) {
  int status = 0;
  // The baselines first; the clustered plan last, replayed into the report with the whole table.
  nlohmann::json others = nlohmann::json::array();
  for (plan::Method m : {plan::Method::kNaive, plan::Method::kTwoStage}) {
    others.push_back(PlanAndReplayMethod(setup, scene_file, out_dir, m, seed, threads, &status));
  }
  const plan::Plan p =
      PlanMethod(setup, scene_file, out_dir, plan::Method::kClustered, seed, threads, &status);
  ReplayRun run;
  run.replay_json = out_dir + "/" + plan::ToString(p.method) + "/replay.json";
  run.report_dir = out_dir;
  nlohmann::json rows;
  const nlohmann::json replay = ReplayAndReport(setup, p, plan::PlanToJson(p), run, others, &rows);
  if (replay["collisions"].get<int>() != 0) status = 1;
  nlohmann::json result = {{"compare", rows}, {"report", out_dir + "/report.html"}};
  WriteFileAtomic(out_dir + "/compare.json", result.dump(1) + "\n");
  if (json) {
    std::cout << result.dump() << "\n";
  } else {
    PrintCompareTable(rows);
    std::printf("  wrote %s/compare.json and %s/report.html\n", out_dir.c_str(), out_dir.c_str());
  }
  return status;
}

}  // namespace manitour::tools

#include "planner/report/html_report.h"
#include "planner/report/viewer.h"
#include "sim/replay_io.h"

namespace manitour::tools {

nlohmann::json ReplayAndReport(const sim::SceneSetup& setup, const plan::Plan& plan,
                               const nlohmann::json& plan_json, const ReplayRun& run,
                               const nlohmann::json& other_methods, nlohmann::json* compare_rows) {
  (void)plan_json;  // the report reads the typed plan
  sim::PlanReplayOptions o;
  o.video_path = run.video;
  o.frames_dir = run.frames_dir;
  o.render.fast = run.fast;
  o.fps = run.fps;
  o.follow_robot = run.follow;
  if (!run.report_dir.empty()) o.pose_sample_hz = 10.0;  // the report's 3D view
  const sim::PlanReplay replay = sim::ReplayPlan(setup, plan, o);
  nlohmann::json j = sim::ReplayJson(replay, o);
  std::string json_path = run.replay_json;
  if (json_path.empty() && !run.report_dir.empty()) json_path = run.report_dir + "/replay.json";
  if (!json_path.empty()) WriteFileAtomic(json_path, j.dump(1) + "\n");
  nlohmann::json rows = nullptr;
  if (!other_methods.is_null()) {
    rows = nlohmann::json::array({CompareRow(plan, j)});
    for (const auto& r : other_methods) rows.push_back(r);
    if (compare_rows) *compare_rows = rows;
  }
  if (!run.report_dir.empty()) {
    report::ReportInputs in;
    in.title = "manitour: " + plan.scene_file;
    in.plan = plan;
    in.replay = sim::ReplayFactsOf(replay.result);
    if (!rows.is_null()) {
      for (const auto& r : rows) in.compare.push_back(report::MethodRowFromJson(r));
    }
    in.geometry = replay.geometry;
    in.animation = replay.poses;
    in.three_js = report::ThreeJsText();
    const std::vector<std::string> jpegs = sim::KeyFrameJpegs(replay.keyframes, 480, in.max_embedded_frames);
    std::vector<std::string> worked;
    for (const auto& leg : replay.result.legs) {
      if (!leg.to_task.empty()) worked.push_back(leg.to_task);
    }
    for (size_t i = 0; i < replay.keyframes.size(); ++i) {
      const std::string task = i < worked.size() ? worked[i] : "";
      const std::string file = i < jpegs.size() && !jpegs[i].empty() ? jpegs[i] : replay.keyframes[i];
      in.key_frames.push_back({"task " + std::to_string(i + 1) + ": " + task, task, file});
    }
    if (!run.video.empty()) {
      in.video = std::filesystem::relative(run.video, run.report_dir).string();
    }
    report::WriteReport(run.report_dir + "/report.html", in);
  }
  return j;
}

}  // namespace manitour::tools
