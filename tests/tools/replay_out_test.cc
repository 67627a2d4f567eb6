// `manitour replay PLAN --out OUT` and `manitour plan SCENE --out OUT`: OUT is a folder (created
// when missing) unless it names a .json file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "tests/support/cli.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using testing::RunManitour;

class ReplayOutTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs each test of the suite as its own process, in parallel.
    dir_ = fs::temp_directory_path() / ("manitour_replay_out_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const auto r = RunManitour(
        "plan scenes/pylon/scene.yaml --json --motion-feedback 0 --out " + dir_.string(), false);
    ASSERT_EQ(r.status, 0) << r.output;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path ReplayOutTest::dir_;

TEST_F(ReplayOutTest, AFolderThatDoesNotExistYetIsCreatedAndHoldsReplayJson) {
  const fs::path out = dir_ / "new" / "replay_folder";
  ASSERT_FALSE(fs::exists(out));
  const auto r = RunManitour(
      "replay " + (dir_ / "plan.json").string() + " --json --out " + out.string(), false);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_directory(out));
  EXPECT_TRUE(fs::is_regular_file(out / "replay.json"));
}

TEST_F(ReplayOutTest, ANameEndingInJsonIsAFile) {
  const fs::path out = dir_ / "sub" / "mine.json";
  const auto r = RunManitour(
      "replay " + (dir_ / "plan.json").string() + " --json --out " + out.string(), false);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out));
}

// plan's --out as replay's: a name ending in .json is the plan file itself (not a folder of that
// name holding plan.json).
TEST_F(ReplayOutTest, PlanWritesANameEndingInJsonAsTheFile) {
  const fs::path out = dir_ / "plans" / "pylon.json";
  const auto r =
      RunManitour("plan scenes/pylon/scene.yaml --json --no-motions --out " + out.string(), false);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out));
  EXPECT_FALSE(fs::exists(out / "plan.json"));
}

// --compare writes a folder of plans: a file name is refused before planning, exit 2.
TEST_F(ReplayOutTest, PlanCompareRefusesAJsonFileName) {
  const fs::path out = dir_ / "compare.json";
  const auto r = RunManitour("plan scenes/pylon/scene.yaml --compare --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--compare writes a folder"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace manitour
