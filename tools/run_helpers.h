#pragma once
// Glue shared by the subcommands that run the pipeline (plan, replay, demo, validate-metric).
#include <string>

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
