// The pylon's report from the real pipeline (issue 14): planned, replayed in MuJoCo with
// `replay --report`, and loaded in headless Chromium: one arrow per task of the plan, the TIAGo
// drawn from its MJCF geoms and moving between two replay times (and nothing else moving), no
// console error, under 5 MB. Screenshots: renders/browser_test/pylon/.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "planner/common/atomic_file.h"
#include "tests/support/browser.h"
#include "tests/support/cli.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json ViewerData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"viewer-data\">";
  const size_t a = html.find(open);
  if (a == std::string::npos) return nullptr;
  const size_t b = html.find("</script>", a);
  std::string text = html.substr(a + open.size(), b - a - open.size());
  text = std::regex_replace(text, std::regex("<\\\\/"), "</");
  return json::parse(text);
}

TEST(ReportPipelineTest, PylonReportShowsEveryTaskAndTheMovingRobotInABrowser) {
  ASSERT_TRUE(fs::exists(testing::ChromiumPath())) << "run tools/install_deps.sh (Debian chromium)";
  const fs::path dir = fs::temp_directory_path() / "manitour_report_pipeline";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto p =
      testing::RunManitour("plan scenes/pylon/scene.yaml --json --out " + dir.string(), false);
  ASSERT_EQ(p.status, 0) << p.output;
  // A metric validation of the scene beside the plan (as `validate-metric --out DIR` writes it;
  // made up here, a real one replays pairs for minutes): the report shows its scatter.
  json validation = {{"scene", "scenes/pylon/scene.yaml"},
                     {"sampling", "neighbours"},
                     {"skipped", 0},
                     {"spearman", 0.9},
                     {"spearman_same_base", 0.8},
                     {"spearman_base_change", 0.7},
                     {"fitted", {{"spearman", 0.95}}},
                     {"pair_detail", json::array()}};
  for (int i = 0; i < 7; ++i) {
    validation["pair_detail"].push_back(
        {{"base_change", i % 2 == 1}, {"predicted_s", 0.5 * i}, {"measured_s", 0.55 * i}});
  }
  WriteFileAtomic(dir / "metric_validation.json", validation.dump());
  const auto r = testing::RunManitour(
      "replay " + (dir / "plan.json").string() + " --json --report " + (dir / "report").string(),
      false);
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path html = dir / "report" / "report.html";
  ASSERT_TRUE(fs::exists(html));
  EXPECT_LT(fs::file_size(html), 5u << 20);
  const std::string text = ReadFile(html);
  EXPECT_NE(text.find("18 / 18"), std::string::npos);
  const size_t scatter = text.find("<div id=\"metric-validation\">");
  ASSERT_NE(scatter, std::string::npos);
  const std::string section = text.substr(scatter, text.find("</div>", scatter) - scatter);
  const std::regex point("<circle [^>]* r=\"3\"");
  EXPECT_EQ(std::distance(std::sregex_iterator(section.begin(), section.end(), point),
                          std::sregex_iterator()),
            7);
  EXPECT_NE(section.find("<b>0.800</b> within the same-base pairs"), std::string::npos);
  // replay.json's MuJoCo warnings are in the report: none in the pylon's replay.
  EXPECT_EQ(json::parse(ReadFile(dir / "replay.json")).at("mujoco_warnings"), json::object());
  EXPECT_NE(text.find("None: the simulation stayed stable."), std::string::npos);
  const json data = ViewerData(text);
  ASSERT_FALSE(data.is_null());
  EXPECT_EQ(data.at("tasks").size(), 18u);
  EXPECT_GT(data.at("robot").at("bodies").size(), 10u);
  int parts = 0, obstacles = 0;
  for (const auto& s : data.at("statics")) (s.at("part").get<bool>() ? parts : obstacles)++;
  EXPECT_EQ(parts, 1);
  EXPECT_EQ(obstacles, 2);  // the two stands
  // 10 samples per simulated second.
  const double duration = data.at("anim").at("t").back();
  EXPECT_NEAR(static_cast<double>(data.at("anim").at("t").size()), 10 * duration, 2.0);

  const json b = testing::CheckInBrowser(
      html, fs::path(MANITOUR_SOURCE_DIR) / "renders" / "browser_test" / "pylon");
  ASSERT_FALSE(b.contains("error")) << b.dump();
  EXPECT_TRUE(b.at("console_errors").empty()) << b.at("console_errors").dump();
  ASSERT_TRUE(b.at("webgl").get<bool>());
  EXPECT_EQ(b.at("task_markers"), 18);
  EXPECT_GT(b.at("diff").at("robot").get<int>(), 500) << b.at("diff").dump();
  EXPECT_EQ(b.at("diff").at("elsewhere").get<int>(), 0) << b.at("diff").dump();
  EXPECT_EQ(b.at("click").at("shown_task"), b.at("click").at("task")) << b.at("click").dump();
  std::printf("pylon report %.2f MB; load %d ms, viewer ready %d ms, %.1f frames/s\n",
              static_cast<double>(fs::file_size(html)) / (1 << 20), b.at("load_ms").get<int>(),
              b.at("ready_ms").get<int>(), b.at("fps").get<double>());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace manitour
