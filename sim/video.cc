#include "sim/video.h"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "planner/common/error.h"
#include "sim/png.h"

namespace manitour::sim {

namespace fs = std::filesystem;

namespace {

std::string SafeName(const std::string& name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return out.empty() ? "task" : out;
}

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Checked before the renderer (and its GL context) is made.
const VideoOptions& Validated(const VideoOptions& options) {
  if (!(options.fps > 0 && options.fps <= 240)) {
    throw InputError("video fps must be in (0, 240], found " + std::to_string(options.fps));
  }
  if (!options.mp4_path.empty() && (options.render.width % 2 || options.render.height % 2)) {
    throw InputError("video width and height must be even for H.264, found " +
                     std::to_string(options.render.width) + "x" +
                     std::to_string(options.render.height));
  }
  return options;
}

}  // namespace

VideoRecorder::VideoRecorder(const Scene& scene, const VideoOptions& options)
    : scene_(scene),
      options_(Validated(options)),
      renderer_(scene.model(), options.render),
      overview_(OverviewCamera(scene)) {
  if (!options.mp4_path.empty()) {
    const fs::path out(options.mp4_path);
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    tmp_path_ = options.mp4_path + ".tmp." + std::to_string(::getpid()) + ".mp4";
    const std::string cmd =
        "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " +
        std::to_string(options.render.width) + "x" + std::to_string(options.render.height) +
        " -r " + std::to_string(options.fps) +
        " -i - -vf vflip -c:v libx264 -preset veryfast -pix_fmt yuv420p -f mp4 " +
        Quote(tmp_path_);
    std::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg must not kill the replay
    pipe_ = ::popen(cmd.c_str(), "w");
    if (!pipe_) throw InputError("cannot start ffmpeg for " + options.mp4_path);
  }
  if (!options.keyframe_dir.empty()) fs::create_directories(options.keyframe_dir);
}

VideoRecorder::~VideoRecorder() {
  if (pipe_) {
    ::pclose(pipe_);
    std::error_code ec;
    fs::remove(tmp_path_, ec);
  }
}

CameraView VideoRecorder::ViewFor(const mjData& d) const {
  CameraView view = overview_;
  if (options_.follow_robot) {
    const int root = scene_.robot_root_body();
    const Eigen::Vector3d base(d.xpos[3 * root], d.xpos[3 * root + 1], view.lookat.z());
    view.lookat = 0.5 * (base + view.lookat);
  }
  return view;
}

void VideoRecorder::OnStep(const mjModel& m, const mjData& d, int leg, double t_s,
                           const std::string& task_done) {
  (void)m;
  (void)leg;
  // mjv_updateScene takes a mutable mjData but only reads the state it draws.
  mjData* data = const_cast<mjData*>(&d);
  while (pipe_ && frames_ <= std::floor(t_s * options_.fps + 1e-9)) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<uint8_t>& rgb = renderer_.Render(data, ViewFor(d));
    render_ms_ +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size()) {
      throw std::runtime_error("ffmpeg stopped accepting frames for " + options_.mp4_path);
    }
    ++frames_;
  }
  if (!task_done.empty()) {
    if (!options_.keyframe_dir.empty()) {
      char index[16];
      std::snprintf(index, sizeof(index), "%03d", tasks_);
      const std::string name = "task_" + std::string(index) + "_" + SafeName(task_done) + ".png";
      const std::string path = (fs::path(options_.keyframe_dir) / name).string();
      renderer_.RenderPng(data, ViewFor(d), path);
      keyframes_.push_back(path);
    }
    ++tasks_;
  }
}

void VideoRecorder::Finish() {
  if (!pipe_) return;
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0) {
    std::error_code ec;
    fs::remove(tmp_path_, ec);
    throw std::runtime_error("ffmpeg failed writing " + options_.mp4_path);
  }
  fs::rename(tmp_path_, options_.mp4_path);
}

}  // namespace manitour::sim
