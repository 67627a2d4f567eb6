#pragma once
/// @file
/// The end of the pipeline as library calls (DESIGN.md steps 10–13 after a plan): replay a plan and
/// write its replay.json and report, and compare the planning methods on one scene (the clustered
/// plan against the naive and two-stage baselines, each planned and replayed). `manitour replay`,
/// `plan --compare` and `demo` are these calls plus flags.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "planner/plan/plan.h"
#include "planner/plan/planner.h"
#include "planner/report/report_inputs.h"
#include "sim/scene_setup.h"

namespace manitour::sim {

/// What a replay writes besides its result ("" = not written).
struct ReplayOutputs {
  std::string video;        ///< MP4 path
  std::string frames_dir;   ///< key frames (one PNG per task)
  std::string report_dir;   ///< report.html (and replay.json when replay_json is empty)
  std::string replay_json;  ///< replay.json path ("" = report_dir/replay.json, or none)
  bool fast = false;        ///< render without MSAA, shadows and reflections
  double fps = 30.0;        ///< video frames per simulated second
  bool follow = false;      ///< the camera follows the robot
  /// Checked during the replay (and the baselines' plans of CompareMethods); when it fires, the
  /// call throws Interrupted, leaving the outputs not yet written unwritten. Default: never.
  StopCondition stop;
  /// The metric validation of the plan's scene, shown in the report (report::FindMetricValidation);
  /// nullopt: none.
  std::optional<report::MetricValidationFacts> metric_validation;
};

/// Replays `plan` on `setup`, writes the outputs asked for and returns replay.json's object.
/// @throws InputError naming the MP4 and the reason when only the video could not be written
/// (ffmpeg missing or failing): replay.json and the report are written first, without the video.
/// `other_rows` (CompareRow rows of other methods, or null): the report shows the comparison table,
/// this plan's row first; the whole table is also stored in `*rows` when not null.
nlohmann::json ReplayAndReport(const SceneSetup& setup, const plan::Plan& plan,
                               const ReplayOutputs& outputs,
                               const nlohmann::json& other_rows = nullptr,
                               nlohmann::json* rows = nullptr);

/// One row of the comparison table: method, configurations, base_candidates, base_stops,
/// unreached_tasks, time_s (planning), tour_cost_s (metric), motion_time_s (predicted),
/// measured_time_s and collisions (replay).
nlohmann::json CompareRow(const plan::Plan& plan, const nlohmann::json& replay);

struct Comparison {
  nlohmann::json rows;    ///< the main plan's row first, then naive and two-stage
  nlohmann::json replay;  ///< the main plan's replay.json object
  /// Every plan reached every task with every motion planned and replayed without collision.
  bool all_clean = true;
};

/// Plans the naive and two-stage baselines with `options` (method replaced) into
/// `baselines_dir`/<method>/{plan,replay}.json, replays `main` (already planned with `options`)
/// into `main_outputs` with the comparison table in its report, and writes
/// {"compare": rows, "report": …} to `compare_json`.
Comparison CompareMethods(const SceneSetup& setup, const plan::PlannerOptions& options,
                          const plan::Plan& main, const ReplayOutputs& main_outputs,
                          const std::string& baselines_dir, const std::string& compare_json);

}  // namespace manitour::sim
