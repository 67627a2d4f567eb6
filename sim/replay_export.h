#pragma once
/// @file
/// What the report's 3D view needs from the simulation (issue 14): the scene's drawn geoms (part,
/// obstacles, the robot's links as MuJoCo primitives on their bodies), the robot's body poses
/// sampled from a replay at a fixed rate of simulated time, and the replay's facts as the report's
/// typed input.

#include "planner/common/stop_condition.h"
#include "planner/report/report_inputs.h"
#include "sim/replay.h"
#include "sim/scene.h"

namespace manitour::sim {

/// The geoms the renderer draws (groups 0–2) but the floor: static ones (part, obstacles) with
/// their world poses at qpos0, the robot's with their poses in their bodies. Meshes over
/// `max_mesh_triangles` are simplified (report::SimplifyMesh).
report::SceneGeometry ExportSceneGeometry(const Scene& scene, size_t max_mesh_triangles = 20000);

/// Records the poses of `geometry.robot_bodies` every 1/rate_hz simulated seconds (and at the
/// first step); plug OnStep into Replayer::Run's StepCallback.
class PoseSampler {
 public:
  /// @throws InputError when rate_hz is not in (0, 1000] or a body is not in the scene.
  PoseSampler(const Scene& scene, const report::SceneGeometry& geometry, double rate_hz);
  void OnStep(const mjData& d, int leg, double t_s);
  const report::PoseSamples& samples() const { return samples_; }

 private:
  std::vector<int> bodies_;
  double period_s_;
  double next_t_s_ = 0.0;
  report::PoseSamples samples_;
};

/// JPEG copies (`ffmpeg`, quality 5 of 31, `width` pixels wide) of the first `max` key frames,
/// each beside its PNG with the extension .jpg, for the report. Returns one path per frame, ""
/// where ffmpeg failed. Each JPEG is written under a temporary name and renamed when complete.
/// @throws Interrupted when `stop` fires (checked before each frame and while ffmpeg runs).
std::vector<std::string> KeyFrameJpegs(const std::vector<std::string>& pngs, int width, size_t max,
                                       const StopCondition& stop = {});

/// The report's facts of a replay.
report::ReplayFacts ReplayFactsOf(const ReplayResult& result);

}  // namespace manitour::sim
