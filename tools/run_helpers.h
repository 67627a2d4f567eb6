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
/// writes DIR/<method>/plan.json and DIR/compare.json, prints the table (or JSON). Returns the exit
/// status.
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
nlohmann::json ReplayAndReport(const sim::SceneSetup& setup, const plan::Plan& plan,
                               const nlohmann::json& plan_json, const ReplayRun& run,
                               const nlohmann::json& compare = nullptr);

}  // namespace manitour::tools
