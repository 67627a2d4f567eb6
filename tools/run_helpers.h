#pragma once
// Glue shared by the subcommands that run the pipeline (plan, replay, demo, validate-metric).
#include <string>

#include <nlohmann/json.hpp>

#include "planner/plan/plan.h"
#include "planner/plan/planner.h"
#include "sim/scene_setup.h"

namespace manitour::tools {

/// renders/<name of the scene's folder>.
std::string DefaultOutDir(const std::string& scene_file);

/// MakePlan on a loaded scene.
plan::Plan PlanScene(const sim::SceneSetup& setup, const std::string& scene_file,
                     const plan::PlannerOptions& options);

/// `plan --compare`: clustered, naive and two-stage on the same scene, each planned and replayed;
/// writes DIR/<method>/{plan,replay}.json, DIR/compare.json and DIR/report.html (the clustered plan
/// with the comparison table), prints the table (or JSON). Returns the exit status.
int RunCompare(const sim::SceneSetup& setup, const std::string& scene_file, const std::string& out_dir,
               uint64_t seed, int threads, bool json);

}  // namespace manitour::tools

namespace manitour::tools {

struct ReplayRun {
  std::string video;       ///< MP4 path or ""
  std::string frames_dir;  ///< key frames or ""
  std::string report_dir;  ///< report.html (+ replay.json) folder or ""
  std::string replay_json; ///< where to write replay.json ("" = report_dir/replay.json or none)
  bool fast = false;
  double fps = 30.0;
  bool follow = false;
};

/// Replays a plan, writes replay.json and the report as asked; returns replay.json's object.
/// `other_methods` (rows of CompareRow, or null): the report shows the comparison table, this
/// plan's row first; the whole table is also stored in `compare_rows` if not null.
nlohmann::json ReplayAndReport(const sim::SceneSetup& setup, const plan::Plan& plan,
                               const nlohmann::json& plan_json, const ReplayRun& run,
                               const nlohmann::json& other_methods = nullptr,
                               nlohmann::json* compare_rows = nullptr);

/// One row of the comparison table: method, configurations, base_candidates, base_stops,
/// unreached_tasks, time_s (planning), tour_cost_s (metric), motion_time_s (predicted),
/// measured_time_s and collisions (replay).
nlohmann::json CompareRow(const plan::Plan& plan, const nlohmann::json& replay);

/// Plans `method` on the scene (seed / threads override the scene's when ≥ 0 / ≠ 0), writes
/// DIR/<method>/plan.json and replay.json, and returns its comparison row; sets *status to 1 on a
/// collision, an unreached task or a failed motion.
nlohmann::json PlanAndReplayMethod(const sim::SceneSetup& setup, const std::string& scene_file,
                                   const std::string& out_dir, plan::Method method, uint64_t seed,
                                   int threads, int* status);

/// The comparison table on stdout.
void PrintCompareTable(const nlohmann::json& rows);

}  // namespace manitour::tools
