// The sim commands end to end: manitour render and manitour bench replay.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/support/cli.h"

namespace manitour {
namespace {

using testing::RunManitour;

TEST(SimCliTest, RenderWritesThePngAndReportsItAsJson) {
  const auto out = std::filesystem::temp_directory_path() / "manitour_cli_render.png";
  std::filesystem::remove(out);
  const auto r = RunManitour("render --fast --width 320 --height 240 --json --out " + out.string(),
                             /*merge_stderr=*/false);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j.at("width"), 320);
  EXPECT_EQ(j.at("joints").size(), j.at("q").size());
  EXPECT_GT(std::filesystem::file_size(out),
            320u * 240u * 3u);  // stored deflate: at least raw size
  std::filesystem::remove(out);
}

TEST(SimCliTest, RenderWithWrongNumberOfJointValuesIsAUsageError) {
  const auto r = RunManitour("render --q 1 2 3 --out /tmp/manitour_cli_bad.png");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("manitour: error: --q: expected 11 values"), std::string::npos)
      << r.output;
}

TEST(SimCliTest, BenchReplayPrintsItsFiguresAsJson) {
  const auto r = RunManitour("bench replay --frames 2 --repeats 1 --width 160 --height 120 --json",
                             /*merge_stderr=*/false);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  for (const char* key :
       {"realtime_factor", "ms_per_frame_fast", "ms_per_frame_quality", "collision_check_us"}) {
    EXPECT_GT(j.at(key).get<double>(), 0.0) << key;
  }
  EXPECT_EQ(j.at("collisions"), 0);
  EXPECT_EQ(j.at("tasks_reached"), j.at("tasks"));
}

}  // namespace
}  // namespace manitour
