#pragma once
/// @file
/// manitour's public API: load a scene, plan it, replay the plan in MuJoCo physics, compare the
/// planning methods; and the GTSP solver on its own. Everything a library user needs is reachable
/// from this header (the command-line tool is these calls plus flags).
///
///   #include <manitour/manitour.h>
///   manitour::Scene scene = manitour::LoadScene("scenes/pylon/scene.yaml");
///   manitour::PlannerOptions options = scene.options;          // what the scene file sets
///   options.configs.seed = 1;
///   manitour::PlanControl control;                              // optional
///   control.stop = manitour::StopCondition::After(60.0);        // a deadline, a flag, Ctrl-C …
///   control.progress = [](const std::string& stage, int done, int total) { … };
///   manitour::Plan plan = manitour::MakePlan(scene, options, control);
///   manitour::WritePlan("out/plan.json", plan);
///   manitour::ReplayOutputs outputs;  outputs.video = "out/video.mp4";
///   nlohmann::json replay = manitour::ReplayAndReport(scene, plan, outputs);
///
///   manitour::gtsp::Instance instance = manitour::gtsp::ReadGtspLib("11berlin52.gtsp");
///   manitour::gtsp::SolveResult result = manitour::gtsp::Solve(instance,
///   manitour::gtsp::SolverOptions::Fast());
///
/// Bad input throws manitour::InputError whose message names the file, line or field.

#include <filesystem>

#include "manitour/planner.h"
#include "sim/pipeline.h"
#include "sim/replay_io.h"
#include "sim/scene_setup.h"

namespace manitour {

/// A scene file loaded with everything it names (robot, part, tasks, obstacles, the planner options
/// it sets) and compiled into the MuJoCo scene the planner's collision checks and the replay share.
using Scene = sim::SceneSetup;
using plan::Plan;
using plan::PlanControl;
using plan::PlannerOptions;
using plan::PlanProgress;
using plan::ReadPlan;
using plan::WritePlan;
using sim::Comparison;
using sim::ReplayOutputs;

/// Loads a scene file. @throws InputError naming the file, line and key at fault.
inline Scene LoadScene(const std::filesystem::path& scene_file) {
  return sim::LoadSceneSetup(scene_file);
}

/// Plans `scene` with `options` (start from `scene.options`). See plan::MakePlan.
inline Plan MakePlan(const Scene& scene, const PlannerOptions& options,
                     const PlanControl& control = {}) {
  return sim::PlanScene(scene, options, control);
}

/// Replays `plan` in MuJoCo and writes the outputs asked for; returns replay.json's object.
using sim::ReplayAndReport;
/// Replays `plan` in MuJoCo: contacts, tool errors, measured time per leg (sim/replay_io.h).
using sim::ReplayPlan;
/// The clustered plan against the naive and two-stage baselines, planned and replayed.
using sim::CompareMethods;

}  // namespace manitour
