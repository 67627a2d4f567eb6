// `manitour robot check` end to end: text and JSON output, the render.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/support/cli.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using testing::RunManitour;

TEST(RobotCliTest, TiagoCheckNamesTheChainAndTheToolFrame) {
  const auto r = RunManitour("robot check models/tiago/tiago.urdf");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("tool frame   tool_tip (metadata)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("arm_4_joint"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no self-collision at home"), std::string::npos) << r.output;
}

TEST(RobotCliTest, VendorCheckPrintsCandidatesAndRendersAsJson) {
  const fs::path png = fs::temp_directory_path() / "manitour_robot_check.png";
  fs::remove(png);
  const auto r = RunManitour(
      "robot check tests/data/vendor_robot/vendor_arm.urdf --json --fast "
      "--width 160 --height 120 --render " +
          png.string(),
      /*merge_stderr=*/false);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j.at("chain").size(), 4u);
  EXPECT_EQ(j.at("chain")[0].at("name"), "shoulder_joint");
  EXPECT_EQ(j.at("tool_frame"), "tool_tip");
  ASSERT_EQ(j.at("contacts").size(), 1u);
  EXPECT_NE(
      j.at("candidates_yaml").get<std::string>().find("- [base_link, upper_arm_link, default]"),
      std::string::npos);
  EXPECT_EQ(j.at("repaired_inertia_links").size(), 4u);
  EXPECT_GT(j.at("render").at("render_ms").get<double>(), 0.0);
  EXPECT_GT(fs::file_size(png), 160u * 120u * 3u);
  fs::remove(png);
}

TEST(RobotCliTest, AMissingUrdfIsABadInput) {
  const auto r = RunManitour("robot check /nonexistent/robot.urdf");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("manitour: error:"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace manitour
