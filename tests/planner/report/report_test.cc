#include <gtest/gtest.h>

#include <regex>

#include "planner/report/html_report.h"
#include "planner/report/svg.h"

namespace manitour::report {
namespace {

using nlohmann::json;

TEST(ReportTest, Base64MatchesRfc4648Vectors) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

TEST(ReportTest, ScatterHasOnePointPerSampleAndEscapesText) {
  ScatterSeries s{"a<b", "#000", {1, 2, 3}, {1.1, 2.2, 2.9}};
  ScatterOptions o;
  o.title = "t & u";
  const std::string svg = ScatterSvg({s}, o);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("t &amp; u"), std::string::npos);
  EXPECT_NE(svg.find("a&lt;b"), std::string::npos);
  const std::regex point("<circle cx=\"[0-9.]+\" cy=\"[0-9.]+\" r=\"3\"");
  const auto n = std::distance(std::sregex_iterator(svg.begin(), svg.end(), point), std::sregex_iterator());
  EXPECT_EQ(n, 3);
}

json TinyPlan() {
  json p;
  p["scene"] = "s.yaml";
  p["method"] = "clustered";
  p["seed"] = 1;
  p["joint_names"] = {"base_x", "base_y", "base_yaw", "j"};
  p["tasks"] = {{{"name", "h1"}, {"xyz", {1.0, 0.0, 1.0}}, {"quat", {1, 0, 0, 0}}},
                {{"name", "h2"}, {"xyz", {1.0, 0.2, 1.0}}, {"quat", {1, 0, 0, 0}}}};
  p["configurations"] = {{{"q", {0, 0, 0, 0}}, {"task", -1}, {"base", -1}},
                         {{"q", {0.5, 0, 0, 1}}, {"task", 0}, {"base", 0}},
                         {{"q", {0.5, 0, 0, 2}}, {"task", 1}, {"base", 0}}};
  p["tour"] = {{{"vertex", 0}, {"task", -1}, {"base_stop", 0}},
               {{"vertex", 1}, {"task", 0}, {"base_stop", 1}},
               {{"vertex", 2}, {"task", 1}, {"base_stop", 1}},
               {{"vertex", 0}, {"task", -1}, {"base_stop", 2}}};
  p["unreached_tasks"] = json::array();
  p["stats"] = {{"tasks", 2}, {"configurations", 2}, {"time_s", {{"total", 0.5}}}};
  return p;
}

TEST(ReportTest, PageHasEverySectionAndTheReplayVerdict) {
  ReportInputs in;
  in.plan = TinyPlan();
  in.replay = {{"collisions", 1},
               {"tasks_reached", 2},
               {"tasks", 2},
               {"legs", {{{"kind", "arm"}, {"predicted_s", 1.0}, {"measured_s", 1.2}}}},
               {"contacts", {{{"leg", 0}, {"time_s", 0.4}, {"body_a", "arm_7_link"}, {"body_b", "part"}}}}};
  in.compare = {{"compare", {{{"method", "clustered"}, {"configurations", 36}},
                             {{"method", "naive"}, {"configurations", 324}}}}};
  in.video = "video.mp4";
  const std::string html = RenderReportHtml(in);
  for (const char* s : {"<h2>Scene</h2>", "<h2>Counts per stage</h2>", "<h2>Time per stage (s)</h2>",
                        "<h2>Tour</h2>", "<h2>Replay in MuJoCo</h2>", "1 collision(s)",
                        "arm_7_link", "<h2>Comparison of methods</h2>", "324", "video.mp4",
                        "Every task is reached."}) {
    EXPECT_NE(html.find(s), std::string::npos) << s;
  }
  // One base stop is drawn (both tasks from the same base).
  const auto top = html.find("Tour over the part");
  ASSERT_NE(top, std::string::npos);
  const std::string tour = html.substr(top, html.find("<h2>Replay in MuJoCo</h2>") - top);
  EXPECT_NE(tour.find(">1</text>"), std::string::npos);
  EXPECT_EQ(tour.find(">2</text>"), std::string::npos);
}

}  // namespace
}  // namespace manitour::report
