#pragma once
/// @file
/// `manitour bench replay`: speed of the replay without rendering (simulated seconds per wall
/// second), of off-screen rendering (ms per frame, fast and full quality, split into scene update,
/// drawing and read-back) and of a fast video (render + ffmpeg), on a synthetic sequence of arm
/// and base legs of a robot (the TIAGo by default). Figures, never pass/fail.

#include <string>
#include <vector>

#include "planner/common/trajectory.h"
#include "planner/robot/robot_model.h"
#include "sim/renderer.h"

namespace manitour::sim {

struct ReplayBenchOptions {
  std::string urdf_path;   ///< required
  std::string pairs_path;  ///< "" = `<stem>.collision.yaml` beside the URDF when it exists
  int width = 640;
  int height = 480;
  int frames = 60;  ///< frames timed per quality mode (after 3 warm-up frames) and of video, >= 1
  int repeats = 2;  ///< replays of the sequence timed, >= 1
  /// Visual meshes above this many triangles get a clustered copy for fast frames (0 = never;
  /// UrdfConversionOptions::fast_visual_min_triangles): lets the bench measure both.
  int fast_visual_min_triangles = 20000;
};

struct ReplayBenchResult {
  int legs = 0;
  int collisions = 0;
  int tasks = 0;
  int tasks_reached = 0;
  double max_pose_error_m = 0.0;
  double max_pose_error_rad = 0.0;
  double predicted_s = 0.0;
  double simulated_s = 0.0;           ///< per replay
  double wall_s = 0.0;                ///< per replay (median)
  double realtime_factor = 0.0;       ///< simulated_s / wall_s
  double ms_per_frame_fast = 0.0;     ///< wall time
  double ms_per_frame_quality = 0.0;  ///< wall time
  /// Process CPU time (all threads, llvmpipe's included): on a loaded machine the wall figures
  /// above include waiting for a core, these do not.
  double cpu_realtime_factor = 0.0;
  double cpu_ms_per_frame_fast = 0.0;
  double cpu_ms_per_frame_quality = 0.0;
  /// Wall ms per frame of each stage (mjv_updateScene, mjr_render + glFinish, mjr_readPixels).
  RenderTimings split_fast, split_quality;  ///< per frame, averaged over `frames` frames
  std::string gl_renderer;  ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  /// Fast video of the robot moving (unfold and fold), through VideoRecorder into an MP4 in the
  /// temporary folder: wall ms per frame from the first timed frame (after 3 warm-up frames) to
  /// the closed file, the part of it the renderer waited for ffmpeg, and CPU ms per frame of this
  /// process plus ffmpeg (all of ffmpeg's run, start-up included). Only for even sizes (H.264),
  /// else video_measured is false.
  bool video_measured = false;
  double ms_per_video_frame_fast = 0.0;
  double encoder_wait_ms_per_frame = 0.0;
  double cpu_ms_per_video_frame_fast = 0.0;
  /// MujocoCollisionChecker::IsFree, CPU µs per call over random torso/arm configurations
  /// (base at the origin), and the fraction of them that was free.
  double collision_check_us = 0.0;
  double collision_free_fraction = 0.0;
};

/// The synthetic tour: from home, unfold (task a), fold, drive (1 m, 0.5 m, 0.8 rad), unfold
/// (task b), fold, drive back. Uses the named poses `home` and `unfold_arm` of `<stem>.yaml`
/// beside the URDF when present, else the neutral pose and a 0.5 rad offset of every arm joint.
std::vector<Leg> SyntheticTour(const robot::RobotModel& model, const std::string& urdf_path,
                               Eigen::VectorXd* q_start);

/// Runs the benchmark. @throws InputError for a missing file or bad option.
ReplayBenchResult BenchReplay(const ReplayBenchOptions& options);

}  // namespace manitour::sim
