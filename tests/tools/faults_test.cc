// The failures users meet outside their inputs: a full disk (a file-size limit stands in for it),
// an output folder that cannot be created, ffmpeg missing from PATH. Each is one clean error line
// with exit status 2 and leaves no half-written output; the plan stays written when only the video
// fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/cli.h"
#include "tests/support/regex.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using testing::Matches;

const std::string kBinary = std::string(MANITOUR_BINARY_DIR) + "/manitour";
const std::string kPylon = std::string(MANITOUR_SOURCE_DIR) + "/scenes/pylon/scene.yaml";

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
  EXPECT_TRUE(Matches(r.output, "manitour: error: /proc/manitour_cannot_be_here.*cannot"))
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
  ExpectNoTemporaries(dir);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace manitour
