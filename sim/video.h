#pragma once
/// @file
/// Video of a replay (DESIGN.md step 12): frames rendered off-screen on simulated time at a fixed
/// rate, piped as raw RGB into ffmpeg (`-f rawvideo -pix_fmt rgb24 … -vf vflip -c:v libx264
/// -pix_fmt yuv420p`) for an MP4, and a PNG key frame at each task. Plug OnStep into
/// Replayer::Run as its StepCallback.
///
/// A writer thread feeds ffmpeg while the next frame renders (three frame buffers in turn), so a
/// frame costs max(render, write) rather than their sum; OnStep waits only when the encoder falls
/// two frames behind.

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "sim/renderer.h"
#include "sim/scene.h"

namespace manitour::sim {

struct VideoOptions {
  std::string mp4_path;      ///< "" = no video (key frames only)
  std::string keyframe_dir;  ///< "" = no key frames; else task_<NNN>_<task>.png there
  double fps = 30.0;         ///< frames per simulated second, in (0, 240]
  RenderOptions render;      ///< size (even numbers for H.264) and fast mode
  /// Camera: the scene's overview (robot and part in view); with follow_robot its aim point
  /// moves with the robot base (half way between the base and the scene centre).
  bool follow_robot = false;
  /// When the video cannot be made (ffmpeg missing from PATH, or failing: a full disk), false
  /// throws; true keeps recording the key frames without the video and states why in
  /// VideoRecorder::video_error() (the replay goes on and writes its other outputs).
  bool keep_going_without_video = false;
};

class VideoRecorder {
 public:
  /// Starts ffmpeg when a video is asked for. @throws InputError for bad options (odd size, fps)
  /// or when ffmpeg cannot be started.
  VideoRecorder(const Scene& scene, const VideoOptions& options);
  ~VideoRecorder();  ///< closes ffmpeg if Finish was not called (the video is discarded)
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// Renders every frame due at `t_s` (simulated time) and a key frame when `task_done` is not
  /// empty (the StepCallback of Replayer::Run).
  void OnStep(const mjModel& m, const mjData& d, int leg, double t_s, const std::string& task_done);

  /// Closes the pipe and moves the finished MP4 into place. @throws InputError naming the MP4 and
  /// ffmpeg's last message when ffmpeg failed (unless keep_going_without_video).
  void Finish();

  /// Why no video was written with keep_going_without_video ("" when it was, or none was asked).
  const std::string& video_error() const { return video_error_; }

  int frames() const { return frames_; }
  const std::vector<std::string>& keyframes() const { return keyframes_; }
  double render_ms_total() const { return render_ms_; }  ///< wall ms spent rendering frames
  /// Wall ms OnStep spent waiting for ffmpeg to take a frame (0 while the encoder keeps up).
  double encoder_wait_ms_total() const;
  /// Null when rendering is unavailable (no OSMesa: video_error() says so).
  const OffscreenRenderer* renderer() const { return renderer_.get(); }

 private:
  class FramePipe;
  CameraView ViewFor(const mjData& d) const;
  int ClosePipe();
  // The video failed: "<mp4>: cannot write the video: <why>" thrown, or kept with keep_going.
  void Fail(const std::string& why);

  const Scene& scene_;
  VideoOptions options_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  CameraView overview_;
  FILE* ffmpeg_ = nullptr;
  std::unique_ptr<FramePipe> pipe_;  // writer thread into ffmpeg_
  std::string tmp_path_;
  std::string log_path_;  // ffmpeg's stderr
  std::string video_error_;
  int frames_ = 0;
  int tasks_ = 0;
  double render_ms_ = 0.0;
  std::vector<std::string> keyframes_;
};

}  // namespace manitour::sim
