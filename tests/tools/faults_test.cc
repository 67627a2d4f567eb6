// The failures users meet outside their inputs: a full disk (a file-size limit stands in for it),
// an output folder that cannot be created, ffmpeg or OSMesa missing. Each is one clean error line
// with exit status 2 and leaves no half-written output; the plan stays written when only the video
// fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "planner/plan/plan_io.h"
#include "tests/support/cli.h"
#include "tests/support/regex.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using testing::Matches;

const std::string kBinary = std::string(MANITOUR_BINARY_DIR) + "/manitour";
const std::string kPylon = std::string(MANITOUR_SOURCE_DIR) + "/scenes/pylon/scene.yaml";
const std::string kSmall =
    std::string(MANITOUR_SOURCE_DIR) + "/tests/data/python/pylon6/scene.yaml";

testing::CommandResult Shell(const std::string& script) {
  const std::string cmd = "sh -c '" + script + "' 2>&1";
  testing::CommandResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int st = ::pclose(pipe);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

fs::path TempDir() {
  const fs::path dir =
      fs::temp_directory_path() /
      ("manitour_faults_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// replay.json is complete and names no video, but why there is none.
void ExpectReplayWithoutVideo(const fs::path& path) {
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["video"].is_null()) << j["video"];
  EXPECT_NE(j.value("video_error", "").find("cannot write the video"), std::string::npos);
  EXPECT_EQ(j["tasks_reached"], j["tasks"]);
}

// No file in `dir` is a temporary left behind by an atomic write.
void ExpectNoTemporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST(FaultsTest, FullDiskWhileWritingThePlanIsACleanErrorAndLeavesNoPlan) {
  const fs::path dir = TempDir();
  // 2 blocks of 512 bytes: plan.json (tens of KB) cannot be written; SIGXFSZ ignored so that the
  // write fails with EFBIG as it would with ENOSPC.
  const auto r = Shell("trap \"\" XFSZ; ulimit -f 2; " + kBinary + " plan " + kPylon + " --out " +
                       dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Matches(r.output, "manitour: error: .*plan\\.json: write failed: File too large"))
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
  ExpectNoTemporaries(dir);
  fs::remove_all(dir);
}

TEST(FaultsTest, OutputFolderThatCannotBeCreatedIsNamed) {
  const auto r = testing::RunManitour("plan " + kPylon + " --out /proc/manitour_cannot_be_here");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Matches(
      r.output, "manitour: error: --out: cannot create the folder '/proc/manitour_cannot_be_here'"))
      << r.output;
}

TEST(FaultsTest, MissingFfmpegIsACleanErrorAndThePlanStays) {
  const fs::path dir = TempDir();
  const auto plan = testing::RunManitour("plan " + kPylon + " --out " + dir.string() + " --json");
  ASSERT_EQ(plan.status, 0) << plan.output;
  const auto r = Shell("PATH=/nonexistent " + kBinary + " replay " + (dir / "plan.json").string() +
                       " --video " + (dir / "v.mp4").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Matches(r.output,
                      "manitour: error: .*v\\.mp4: cannot write the video: ffmpeg is not on PATH"))
      << r.output;
  EXPECT_TRUE(fs::exists(dir / "plan.json"));
  EXPECT_FALSE(fs::exists(dir / "v.mp4"));
  // Only the video failed: the replay itself is written, without a video.
  ExpectReplayWithoutVideo(dir / "replay.json");
  ExpectNoTemporaries(dir);
  fs::remove_all(dir);
}

// OSMesa is loaded when something renders: the binary does not need it to start, and a missing
// one (MANITOUR_OSMESA naming a library that is not there stands in for an uninstalled package) is
// named by what renders; a replay still writes replay.json, without the video.
TEST(FaultsTest, MissingOsmesaIsNamedByWhatRendersAndTheReplayStays) {
  const auto needed = Shell("readelf -d " + kBinary);
  ASSERT_EQ(needed.status, 0) << needed.output;
  EXPECT_TRUE(Matches(needed.output, ".*NEEDED.*libmujoco.*")) << needed.output;
  EXPECT_FALSE(Matches(needed.output, ".*OSMesa.*")) << needed.output;

  const fs::path dir = TempDir();
  const std::string missing = "MANITOUR_OSMESA=" + (dir / "libOSMesa.so.8").string() + " ";
  const auto plan =
      Shell(missing + kBinary + " plan " + kSmall + " --out " + dir.string() + " --json");
  ASSERT_EQ(plan.status, 0) << plan.output;
  const std::string why =
      "off-screen rendering needs OSMesa, which cannot be loaded \\(.*libOSMesa\\.so\\.8: cannot "
      "open shared object file: No such file or directory\\): install the Debian package "
      "libosmesa6, or set MANITOUR_OSMESA to the library's path\n";
  const auto replay = Shell(missing + kBinary + " replay " + (dir / "plan.json").string() +
                            " --video " + (dir / "v.mp4").string());
  EXPECT_EQ(replay.status, 2) << replay.output;
  EXPECT_TRUE(Matches(replay.output, "manitour: error: .*v\\.mp4: cannot write the video: " + why))
      << replay.output;
  ExpectReplayWithoutVideo(dir / "replay.json");
  EXPECT_FALSE(fs::exists(dir / "v.mp4"));
  const auto render = Shell(missing + kBinary + " render --urdf " + MANITOUR_SOURCE_DIR +
                            "/models/tiago/tiago.urdf --out " + (dir / "robot.png").string());
  EXPECT_EQ(render.status, 2) << render.output;
  EXPECT_TRUE(Matches(render.output, "manitour: error: " + why)) << render.output;
  EXPECT_FALSE(fs::exists(dir / "robot.png"));
  ExpectNoTemporaries(dir);
  fs::remove_all(dir);
}

// pylon6's plan.json (tests/data/python/pylon6) in a fresh folder.
fs::path SmallPlan() {
  const fs::path dir = TempDir();
  const auto r = testing::RunManitour("plan " + kSmall + " --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.output;
  return dir;
}

TEST(FaultsTest, FullDiskWhileWritingTheVideoNamesTheCauseAndKeepsTheReplay) {
  const fs::path dir = SmallPlan();
  // 40 blocks of 512 bytes: replay.json (a few KB) fits, the MP4 (hundreds of KB) does not.
  const auto r =
      Shell("trap \"\" XFSZ; ulimit -f 40; " + kBinary + " replay " + (dir / "plan.json").string() +
            " --video " + (dir / "v.mp4").string() + " --fast");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(
      Matches(r.output, "manitour: error: .*v\\.mp4: cannot write the video: .*File too large"))
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "v.mp4"));
  ExpectReplayWithoutVideo(dir / "replay.json");
  ExpectNoTemporaries(dir);
  fs::remove_all(dir);
}

TEST(FaultsTest, FullDiskWhileWritingTheReplayIsACleanErrorAndLeavesNoReplay) {
  const fs::path dir = SmallPlan();
  const auto r =
      Shell("trap \"\" XFSZ; ulimit -f 2; " + kBinary + " replay " + (dir / "plan.json").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Matches(r.output, "manitour: error: .*replay\\.json: write failed: File too large"))
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "replay.json"));
  ExpectNoTemporaries(dir);
  fs::remove_all(dir);
}

TEST(FaultsTest, OutputFolderThatExistsButCannotBeWrittenIsNamed) {
  // /proc/self exists and takes no new files, even for root (a read-only folder would not stop
  // root).
  const auto r = testing::RunManitour("plan " + kSmall + " --out /proc/self");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(
      Matches(r.output, "^manitour: error: /proc/self/plan\\.json: cannot open for writing\n$"))
      << r.output;
}

TEST(FaultsTest, DemoWithoutFfmpegWritesPlanReplayAndReportAndNamesFfmpeg) {
  const fs::path dir = TempDir();
  const auto r = Shell("PATH=/nonexistent " + kBinary + " demo --scene " + kSmall +
                       " --no-compare --fast --out " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Matches(
      r.output, "manitour: error: .*video\\.mp4: cannot write the video: ffmpeg is not on PATH"))
      << r.output;
  EXPECT_NO_THROW(plan::ReadPlan(dir / "plan.json"));
  ExpectReplayWithoutVideo(dir / "replay.json");
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  EXPECT_FALSE(fs::exists(dir / "video.mp4"));
  ExpectNoTemporaries(dir);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace manitour
