#include "sim/pipeline.h"

#include <algorithm>
#include <filesystem>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/plan/plan_io.h"
#include "planner/report/html_report.h"
#include "planner/report/viewer.h"
#include "sim/replay_export.h"
#include "sim/replay_io.h"

namespace manitour::sim {

nlohmann::json CompareRow(const plan::Plan& p, const nlohmann::json& replay) {
  return {
      {"method", plan::ToString(p.method)},           {"configurations", p.stats.configurations},
      {"base_candidates", p.stats.base_candidates},   {"base_stops", p.stats.base_stops},
      {"unreached_tasks", p.unreached.size()},        {"time_s", p.stats.time_s.at("total")},
      {"tour_cost_s", p.stats.tour_cost_s},           {"motion_time_s", p.stats.motion_time_s},
      {"measured_time_s", replay["measured_time_s"]}, {"collisions", replay["collisions"]}};
}

nlohmann::json ReplayAndReport(const SceneSetup& setup, const plan::Plan& plan,
                               const ReplayOutputs& out, const nlohmann::json& other_rows,
                               nlohmann::json* rows) {
  PlanReplayOptions o;
  o.video_path = out.video;
  o.frames_dir = out.frames_dir;
  o.render.fast = out.fast;
  o.fps = out.fps;
  o.follow_robot = out.follow;
  o.replay.stop = out.stop;
  if (!out.report_dir.empty()) o.pose_sample_hz = 10.0;  // the report's 3D view
  const PlanReplay replay = ReplayPlan(setup, plan, o);
  if (out.stop()) throw Interrupted("the replay");
  nlohmann::json j = ReplayJson(replay, o);
  std::string json_path = out.replay_json;
  if (json_path.empty() && !out.report_dir.empty()) json_path = out.report_dir + "/replay.json";
  if (!json_path.empty()) WriteFileAtomic(json_path, j.dump(1) + "\n");
  nlohmann::json compare = nullptr;
  if (!other_rows.is_null()) {
    compare = nlohmann::json::array({CompareRow(plan, j)});
    for (const auto& r : other_rows) compare.push_back(r);
    if (rows) *rows = compare;
  }
  if (!out.report_dir.empty()) {
    if (out.stop()) throw Interrupted("the report");
    report::ReportInputs in;
    in.title = "manitour: " + plan.scene_file;
    in.plan = plan;
    in.replay = ReplayFactsOf(replay.result);
    for (size_t i = 0; i < compare.size(); ++i) {
      in.compare.push_back(
          report::MethodRowFromJson(compare[i], "compare.json", "[" + std::to_string(i) + "]"));
    }
    in.metric_validation = out.metric_validation;
    in.geometry = replay.geometry;
    in.animation = replay.poses;
    in.three_js = report::ThreeJsText();
    const std::vector<std::string> jpegs =
        KeyFrameJpegs(replay.keyframes, 480, in.max_embedded_frames, out.stop);
    std::vector<std::string> worked;
    for (const auto& leg : replay.result.legs) {
      if (!leg.to_task.empty()) worked.push_back(leg.to_task);
    }
    for (size_t i = 0; i < replay.keyframes.size(); ++i) {
      const std::string task = i < worked.size() ? worked[i] : "";
      const std::string file =
          i < jpegs.size() && !jpegs[i].empty() ? jpegs[i] : replay.keyframes[i];
      in.key_frames.push_back({"task " + std::to_string(i + 1) + ": " + task, task, file});
    }
    if (!out.video.empty() && replay.video_error.empty())
      in.video = std::filesystem::relative(out.video, out.report_dir).string();
    report::WriteReport(out.report_dir + "/report.html", in);
  }
  // Only the video failed: everything else is written, then the command says why (exit 2).
  if (!replay.video_error.empty()) throw InputError(replay.video_error);
  return j;
}

namespace {
bool Clean(const plan::Plan& p, const nlohmann::json& replay) {
  return p.unreached.empty() && p.motion_failures.empty() && replay["collisions"].get<int>() == 0;
}
}  // namespace

Comparison CompareMethods(const SceneSetup& setup, const plan::PlannerOptions& options,
                          const plan::Plan& main, const ReplayOutputs& main_outputs,
                          const std::string& baselines_dir, const std::string& compare_json) {
  Comparison c;
  nlohmann::json baselines = nlohmann::json::array();
  for (plan::Method m : {plan::Method::kNaive, plan::Method::kTwoStage}) {
    plan::PlannerOptions o = options;
    o.configs.method = m;
    plan::PlanControl control;
    control.stop = main_outputs.stop;
    const plan::Plan p = PlanScene(setup, o, control);
    if (p.stats.interrupted) {
      throw Interrupted("the " + std::string(plan::ToString(m)) + " baseline's plan");
    }
    const std::string dir = baselines_dir + "/" + plan::ToString(m);
    plan::WritePlan(dir + "/plan.json", p);
    ReplayOutputs ro;
    ro.replay_json = dir + "/replay.json";
    ro.stop = main_outputs.stop;
    const nlohmann::json replay = ReplayAndReport(setup, p, ro);
    c.all_clean = c.all_clean && Clean(p, replay);
    baselines.push_back(CompareRow(p, replay));
  }
  // The main plan's replay goes last: its report carries the whole table.
  c.replay = ReplayAndReport(setup, main, main_outputs, baselines, &c.rows);
  c.all_clean = c.all_clean && Clean(main, c.replay);
  nlohmann::json result = {{"compare", c.rows}};
  if (!main_outputs.report_dir.empty()) result["report"] = main_outputs.report_dir + "/report.html";
  WriteFileAtomic(compare_json, result.dump(1) + "\n");
  return c;
}

}  // namespace manitour::sim
