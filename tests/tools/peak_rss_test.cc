// `manitour plan --json` and `manitour replay --json` state the process's peak memory
// (`peak_rss_mb`, issue 15), a positive number of MB of a plausible size.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/cli.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;

const std::string kSmall =
    std::string(MANITOUR_SOURCE_DIR) + "/tests/data/python/pylon6/scene.yaml";

// The last line of `output` as JSON.
nlohmann::json LastLineJson(const std::string& output) {
  const size_t end = output.find_last_not_of('\n');
  const size_t start = output.rfind('\n', end);
  return nlohmann::json::parse(
      output.substr(start == std::string::npos ? 0 : start + 1, end - start));
}

void ExpectPeakRss(const nlohmann::json& j) {
  ASSERT_TRUE(j.contains("peak_rss_mb")) << j.dump();
  ASSERT_TRUE(j["peak_rss_mb"].is_number()) << j.dump();
  // More than the binary and its libraries take, less than the 8 GB the probes cap a run at.
  EXPECT_GT(j["peak_rss_mb"].get<double>(), 10.0);
  EXPECT_LT(j["peak_rss_mb"].get<double>(), 8000.0);
}

TEST(PeakRssTest, PlanAndReplayJsonStateThePeakMemory) {
  const fs::path dir =
      fs::temp_directory_path() / ("manitour_peak_rss_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto plan = testing::RunManitour("plan " + kSmall + " --out " + dir.string() + " --json",
                                         /*merge_stderr=*/false);
  ASSERT_EQ(plan.status, 0) << plan.output;
  ExpectPeakRss(LastLineJson(plan.output));
  const auto replay = testing::RunManitour("replay " + (dir / "plan.json").string() + " --json",
                                           /*merge_stderr=*/false);
  ASSERT_EQ(replay.status, 0) << replay.output;
  ExpectPeakRss(LastLineJson(replay.output));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace manitour
