// manitour bench replay: replay speed (simulated s per wall s) and render cost (ms per frame).
#include <iostream>
#include <nlohmann/json.hpp>

#include "sim/render_robot.h"
#include "sim/replay_bench.h"
#include "tools/command.h"

namespace manitour::tools {
namespace {

int RunBenchReplay(int argc, char** argv) {
  CLI::App app(
      "Times the MuJoCo replay of a synthetic arm/base sequence without rendering, and "
      "off-screen frames in fast and full quality, and a fast video through ffmpeg. Goals: "
      ">= 20x real time, <= 10 ms per fast 640x480 frame.",
      argv[0]);
  sim::ReplayBenchOptions options;
  bool json = false;
  app.add_option("--urdf", options.urdf_path, "robot URDF (default models/tiago/tiago.urdf)");
  app.add_option("--pairs", options.pairs_path, "disabled collision pairs");
  app.add_option("--width", options.width, "frame width (pixels)")->capture_default_str();
  app.add_option("--height", options.height, "frame height (pixels)")->capture_default_str();
  app.add_option("--frames", options.frames, "frames timed per quality mode and in the video")
      ->capture_default_str();
  app.add_option("--repeats", options.repeats, "replays timed (median)")->capture_default_str();
  app.add_option("--fast-visual-triangles", options.fast_visual_min_triangles,
                 "visual meshes above this many triangles are drawn simplified in fast frames "
                 "(0 = never)")
      ->capture_default_str();
  app.add_flag("--json", json, "print one JSON object");
  ParseArgs(app, argc, argv);
  if (options.urdf_path.empty())
    options.urdf_path = sim::FindProjectFile("models/tiago/tiago.urdf");
  const sim::ReplayBenchResult r = sim::BenchReplay(options);
  const auto split = [](const sim::RenderTimings& t) {
    return nlohmann::json{{"scene_ms", t.scene_ms}, {"draw_ms", t.draw_ms}, {"read_ms", t.read_ms}};
  };
  if (json) {
    nlohmann::json out = {{"legs", r.legs},
                          {"collisions", r.collisions},
                          {"tasks", r.tasks},
                          {"tasks_reached", r.tasks_reached},
                          {"max_pose_error_m", r.max_pose_error_m},
                          {"max_pose_error_rad", r.max_pose_error_rad},
                          {"predicted_s", r.predicted_s},
                          {"simulated_s", r.simulated_s},
                          {"wall_s", r.wall_s},
                          {"realtime_factor", r.realtime_factor},
                          {"width", options.width},
                          {"height", options.height},
                          {"ms_per_frame_fast", r.ms_per_frame_fast},
                          {"ms_per_frame_quality", r.ms_per_frame_quality},
                          {"cpu_realtime_factor", r.cpu_realtime_factor},
                          {"cpu_ms_per_frame_fast", r.cpu_ms_per_frame_fast},
                          {"cpu_ms_per_frame_quality", r.cpu_ms_per_frame_quality},
                          {"collision_check_us", r.collision_check_us},
                          {"collision_free_fraction", r.collision_free_fraction},
                          {"gl_renderer", r.gl_renderer},
                          {"split_ms_fast", split(r.split_fast)},
                          {"split_ms_quality", split(r.split_quality)}};
    if (r.video_measured) {
      out["ms_per_video_frame_fast"] = r.ms_per_video_frame_fast;
      out["encoder_wait_ms_per_frame"] = r.encoder_wait_ms_per_frame;
      out["cpu_ms_per_video_frame_fast"] = r.cpu_ms_per_video_frame_fast;
    }
    std::cout << out.dump() << "\n";
  } else {
    std::cout
        << "replay: " << r.legs << " legs, " << r.simulated_s << " s simulated in " << r.wall_s
        << " s wall = " << r.realtime_factor << "x real time (goal >= 20x); " << r.collisions
        << " collisions, " << r.tasks_reached << "/" << r.tasks << " tasks reached, max error "
        << r.max_pose_error_m * 1000 << " mm " << r.max_pose_error_rad * 180 / M_PI << " deg\n"
        << "render " << options.width << "x" << options.height << ": fast " << r.ms_per_frame_fast
        << " ms/frame (goal <= 10), quality " << r.ms_per_frame_quality << " ms/frame\n"
        << "cpu time: " << r.cpu_realtime_factor << "x real time; render fast "
        << r.cpu_ms_per_frame_fast << " ms/frame, quality " << r.cpu_ms_per_frame_quality
        << " ms/frame (all threads)\n"
        << "  fast split: scene " << r.split_fast.scene_ms << ", draw " << r.split_fast.draw_ms
        << ", read " << r.split_fast.read_ms << " ms; quality split: scene "
        << r.split_quality.scene_ms << ", draw " << r.split_quality.draw_ms << ", read "
        << r.split_quality.read_ms << " ms (" << r.gl_renderer << ")\n"
        << (r.video_measured
                ? "fast video (render + ffmpeg): " + std::to_string(r.ms_per_video_frame_fast) +
                      " ms/frame wall, " + std::to_string(r.encoder_wait_ms_per_frame) +
                      " ms of it waiting for ffmpeg, " +
                      std::to_string(r.cpu_ms_per_video_frame_fast) + " ms CPU with ffmpeg's\n"
                : std::string())
        << "collision check: " << r.collision_check_us << " us CPU per call ("
        << r.collision_free_fraction * 100 << "% of random arm configurations free)\n";
  }
  return 0;
}

}  // namespace

MANITOUR_COMMAND("bench replay", "time the MuJoCo replay and off-screen rendering", RunBenchReplay);

}  // namespace manitour::tools
