#pragma once
/// @file
/// Replaying a plan read from plan.json (DESIGN.md steps 10–13): the scene it names is loaded, the
/// legs are fed to the MuJoCo actuators, the tool is scored at every task, optionally filmed, and
/// the result written as replay.json:
/// `{collisions, tasks_reached, tasks, max_pose_error_m, max_pose_error_rad, predicted_time_s,
///   measured_time_s, simulated_s, wall_s, contacts: [{leg, kind, time_s, body_a, body_b,
///   depth_m}], legs: [{kind, task, predicted_s, measured_s, settled, max_tracking_error,
///   pose_error_m,
///           pose_error_rad, reached, contacts}], video, frames: [..]}`.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/plan/plan.h"
#include "sim/replay.h"
#include "sim/replay_export.h"
#include "sim/scene_setup.h"
#include "sim/video.h"

namespace manitour::sim {

struct PlanReplayOptions {
  ReplayOptions replay;
  std::string video_path;  ///< MP4 ("" = none)
  std::string frames_dir;  ///< key frames ("" = none)
  RenderOptions render;
  double fps = 30.0;
  bool follow_robot = false;
  /// Robot body poses sampled for the report's 3D view at this rate of simulated time (Hz;
  /// 0 = none); with it, PlanReplay::geometry holds the scene's drawn geoms.
  double pose_sample_hz = 0.0;
};

struct PlanReplay {
  ReplayResult result;
  std::vector<std::string> keyframes;
  int video_frames = 0;
  /// Why the video asked for was not written ("" when it was): the replay's other outputs are
  /// still written, then the caller reports this (VideoRecorder::video_error()).
  std::string video_error;
  double wall_s = 0.0;
  report::SceneGeometry geometry;  ///< with PlanReplayOptions::pose_sample_hz > 0
  report::PoseSamples poses;
};

/// Replays `plan` in the scene of `setup` (the plan's scene).
PlanReplay ReplayPlan(const SceneSetup& setup, const plan::Plan& plan,
                      const PlanReplayOptions& options);

/// replay.json of a replay.
nlohmann::json ReplayJson(const PlanReplay& replay, const PlanReplayOptions& options);

}  // namespace manitour::sim
