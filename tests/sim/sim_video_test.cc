// Video of a replay: the MP4 decodes (ffprobe) with the expected number of frames; key frames.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "planner/common/error.h"
#include "sim/replay.h"
#include "sim/video.h"
#include "tests/sim/tiago_fixture.h"

namespace manitour::sim {
namespace {

std::string Capture(const std::string& cmd) {
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return "";
  std::string out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  ::pclose(pipe);
  return out;
}

TEST(VideoTest, ShortReplayVideoDecodesWithTheExpectedFrameCount) {
  const auto dir = std::filesystem::temp_directory_path() / "manitour_video_test";
  std::filesystem::remove_all(dir);
  VideoOptions options;
  options.mp4_path = (dir / "replay.mp4").string();
  options.keyframe_dir = (dir / "frames").string();
  options.fps = 10.0;
  options.render = {160, 120, true};
  options.follow_robot = true;
  const auto& scene = testing::TiagoScene();
  VideoRecorder dut(*scene, options);
  Eigen::VectorXd goal = testing::TiagoHome();
  goal[3] = 0.25;  // lift the torso by 10 cm
  std::vector<Leg> legs = {SmoothLeg(LegKind::kArm, testing::TiagoHome(), goal,
                                     testing::TiagoModel().velocity_limits(), 0.5)};
  legs[0].to_task = "lift";
  const Replayer replayer(scene, testing::TiagoModel().joint_names());
  double last_t = 0.0;
  const ReplayResult r = replayer.Run(
      testing::TiagoHome(), legs, {},
      [&](const mjModel& m, const mjData& d, int leg, double t, const std::string& task) {
        last_t = t;
        dut.OnStep(m, d, leg, t, task);
      });
  dut.Finish();
  ASSERT_TRUE(std::filesystem::exists(options.mp4_path));
  const int expected = static_cast<int>(std::floor(last_t * options.fps + 1e-9)) + 1;
  EXPECT_EQ(dut.frames(), expected);
  const std::string probe = Capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height,codec_name -of default=noprint_wrappers=1 '" +
      options.mp4_path + "'");
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("width=160"), std::string::npos) << probe;
  EXPECT_NE(probe.find("height=120"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=" + std::to_string(expected)), std::string::npos) << probe;
  ASSERT_EQ(dut.keyframes().size(), 1u);
  EXPECT_TRUE(std::filesystem::exists(dut.keyframes()[0]));
  EXPECT_EQ(r.collisions, 0);
  std::filesystem::remove_all(dir);
}

TEST(VideoTest, OddFrameSizeIsAnError) {
  VideoOptions options;
  options.mp4_path = (std::filesystem::temp_directory_path() / "manitour_odd.mp4").string();
  options.render = {161, 120, true};
  EXPECT_THROW(VideoRecorder(*testing::TiagoScene(), options), InputError);
}

}  // namespace
}  // namespace manitour::sim
