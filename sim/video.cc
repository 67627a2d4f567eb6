#include "sim/video.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>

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

// True if `program` is an executable file in a folder of PATH.
bool OnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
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

// Frame buffers travel between the render thread (Acquire, fill, Submit) and one writer thread
// (fwrite into ffmpeg's stdin). When a write fails the writer stops and Acquire returns nullptr.
class VideoRecorder::FramePipe {
 public:
  FramePipe(FILE* out, size_t frame_bytes) : out_(out), buffers_(kBuffers) {
    for (auto& b : buffers_) {
      b.resize(frame_bytes);
      free_.push_back(&b);
    }
    writer_ = std::thread([this] { Run(); });
  }
  ~FramePipe() { Close(); }
  FramePipe(const FramePipe&) = delete;
  FramePipe& operator=(const FramePipe&) = delete;

  // A buffer to render the next frame into; nullptr once writing has failed.
  std::vector<uint8_t>* Acquire() {
    const auto t0 = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return failed_ || !free_.empty(); });
    wait_ms_ +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (failed_) return nullptr;
    std::vector<uint8_t>* b = free_.front();
    free_.pop_front();
    return b;
  }

  void Submit(std::vector<uint8_t>* frame) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      full_.push_back(frame);
    }
    changed_.notify_all();
  }

  // Writes what was submitted, stops the writer. Returns false when a write failed.
  bool Close() {
    if (writer_.joinable()) {
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        closing_ = true;
      }
      changed_.notify_all();
      writer_.join();
    }
    return !failed_;
  }

  double wait_ms() const { return wait_ms_; }

 private:
  static constexpr int kBuffers = 3;  // one rendering, one writing, one queued

  void Run() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      changed_.wait(lock, [this] { return closing_ || !full_.empty(); });
      if (full_.empty()) return;  // closing, everything written
      std::vector<uint8_t>* frame = full_.front();
      full_.pop_front();
      lock.unlock();
      const bool ok = std::fwrite(frame->data(), 1, frame->size(), out_) == frame->size();
      lock.lock();
      if (!ok) {
        failed_ = true;
        changed_.notify_all();
        return;
      }
      free_.push_back(frame);
      changed_.notify_all();
    }
  }

  FILE* out_;
  std::vector<std::vector<uint8_t>> buffers_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<uint8_t>*> free_, full_;
  bool closing_ = false;
  bool failed_ = false;
  double wait_ms_ = 0.0;  // render thread only
  std::thread writer_;
};

namespace {
// The key frames' camera: looks at the tool from 1.4 m, from behind the robot and 35° to its side
// (so the arm does not hide the tool), 25° from above. The tool is at the image centre.
CameraView ToolView(const Scene& scene, const mjData& d, const CameraView& fallback) {
  const int s = scene.tool_site(), root = scene.robot_root_body();
  if (s < 0 || root < 0) return fallback;
  const Eigen::Vector3d tool(d.site_xpos[3 * s], d.site_xpos[3 * s + 1], d.site_xpos[3 * s + 2]);
  const Eigen::Vector2d dir(tool.x() - d.xpos[3 * root], tool.y() - d.xpos[3 * root + 1]);
  CameraView v;
  v.lookat = tool;
  v.distance_m = 1.4;
  v.azimuth_deg = std::atan2(dir.y(), dir.x()) * 180.0 / M_PI + 35.0;
  v.elevation_deg = -25.0;
  return v;
}
}  // namespace

VideoRecorder::VideoRecorder(const Scene& scene, const VideoOptions& options)
    : scene_(scene), options_(Validated(options)), overview_(OverviewCamera(scene)) {
  try {
    RequireOffscreenRendering();
  } catch (const InputError& e) {
    // No OSMesa: a replay that asked for a video goes on without it, as without ffmpeg.
    if (options.mp4_path.empty()) throw;
    Fail(e.what());
    return;
  }
  renderer_ = std::make_unique<OffscreenRenderer>(scene.model(), options.render);
  if (!options.keyframe_dir.empty()) fs::create_directories(options.keyframe_dir);
  if (!options.mp4_path.empty()) {
    if (!OnPath("ffmpeg")) {
      Fail("ffmpeg is not on PATH (Debian package ffmpeg)");
      return;
    }
    const fs::path out(options.mp4_path);
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    tmp_path_ = options.mp4_path + ".tmp." + std::to_string(::getpid()) + ".mp4";
    log_path_ = tmp_path_ + ".log";
    const std::string cmd =
        "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " +
        std::to_string(options.render.width) + "x" + std::to_string(options.render.height) +
        " -r " + std::to_string(options.fps) +
        " -i - -vf vflip -c:v libx264 -preset veryfast -pix_fmt yuv420p -f mp4 " +
        Quote(tmp_path_) + " 2> " + Quote(log_path_);
    std::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg must not kill the replay
    ffmpeg_ = ::popen(cmd.c_str(), "w");
    if (!ffmpeg_) throw InputError("cannot start ffmpeg for " + options.mp4_path);
    pipe_ = std::make_unique<FramePipe>(
        ffmpeg_, static_cast<size_t>(options.render.width) * options.render.height * 3);
  }
}

VideoRecorder::~VideoRecorder() {
  if (ffmpeg_) {
    ClosePipe();
    std::error_code ec;
    fs::remove(tmp_path_, ec);
  }
  std::error_code ec;
  if (!log_path_.empty()) fs::remove(log_path_, ec);
}

void VideoRecorder::Fail(const std::string& why) {
  if (ffmpeg_) ClosePipe();  // waits for ffmpeg, so that its log is complete
  std::string message = why;
  if (!log_path_.empty()) {
    // ffmpeg's last message says what went wrong (e.g. "… File too large").
    std::ifstream log(log_path_);
    std::string line, last;
    while (std::getline(log, line)) {
      if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
    }
    if (!last.empty()) message += ": ffmpeg: " + last;
  }
  std::error_code ec;
  if (!tmp_path_.empty()) fs::remove(tmp_path_, ec);
  if (!log_path_.empty()) fs::remove(log_path_, ec);
  video_error_ = options_.mp4_path + ": cannot write the video: " + message;
  if (!options_.keep_going_without_video) throw InputError(video_error_);
}

double VideoRecorder::encoder_wait_ms_total() const { return pipe_ ? pipe_->wait_ms() : 0.0; }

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
  while (ffmpeg_ && frames_ <= std::floor(t_s * options_.fps + 1e-9)) {
    std::vector<uint8_t>* frame = pipe_->Acquire();
    if (!frame) {
      Fail("ffmpeg stopped accepting frames");
      break;
    }
    const auto t0 = std::chrono::steady_clock::now();
    renderer_->Render(data, ViewFor(d), frame);
    render_ms_ +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    pipe_->Submit(frame);
    ++frames_;
  }
  if (!task_done.empty()) {
    if (!options_.keyframe_dir.empty() && renderer_) {
      char index[16];
      std::snprintf(index, sizeof(index), "%03d", tasks_);
      const std::string name = "task_" + std::string(index) + "_" + SafeName(task_done) + ".png";
      const std::string path = (fs::path(options_.keyframe_dir) / name).string();
      renderer_->RenderPng(data, ToolView(scene_, d, overview_), path);
      keyframes_.push_back(path);
    }
    ++tasks_;
  }
}

// Stops the writer thread, then closes ffmpeg's stdin and waits for it. Returns its status
// (non-zero also when a frame could not be written).
int VideoRecorder::ClosePipe() {
  const bool written = pipe_->Close();
  const int status = ::pclose(ffmpeg_);
  ffmpeg_ = nullptr;
  return written ? status : -1;
}

void VideoRecorder::Finish() {
  if (!ffmpeg_) return;
  const int status = ClosePipe();
  if (status != 0) {
    Fail("ffmpeg failed (exit status " + std::to_string(status) + ")");
    return;
  }
  std::error_code ec;
  fs::rename(tmp_path_, options_.mp4_path, ec);
  if (ec) Fail("cannot rename " + tmp_path_ + ": " + ec.message());
  fs::remove(log_path_, ec);
}

}  // namespace manitour::sim
