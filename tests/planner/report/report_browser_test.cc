// The report in a real browser (issue 14): headless Chromium (Debian's `chromium`) loads a report
// through tests/planner/report/browser_check.js (DevTools protocol over a pipe, Node only) and
// the page is checked: no console errors, one task marker per task, the robot moves between two
// replay times and nothing else does, a click on a task shows its leg, and without WebGL a message
// stands where the view was while the rest of the page is there. Screenshots:
// renders/browser_test/.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "planner/report/html_report.h"
#include "planner/report/viewer.h"
#include "tests/support/browser.h"

namespace manitour::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kOut = fs::path(MANITOUR_SOURCE_DIR) / "renders" / "browser_test";

// A plan of five tasks on a wall at x = 1.5 worked from two stops; the robot (a box and a
// cylinder on one body) drives from x = 0 to x = 0.8 over the replay.
ReportInputs Inputs() {
  ReportInputs in;
  in.title = "browser test";
  plan::Plan& p = in.plan;
  p.scene_file = "wall.yaml";
  p.joint_names = {"base_x", "base_y", "base_yaw"};
  plan::Configuration start;
  start.q = Eigen::Vector3d::Zero();
  p.configurations.push_back(start);
  double t = 0;
  for (int i = 0; i < 5; ++i) {
    tasks::Task task;
    task.name = "t" + std::to_string(i);
    task.p = Eigen::Vector3d(1.5, -0.6 + 0.3 * i, 0.9);
    p.tasks.push_back(task);
    plan::Configuration c;
    c.q = Eigen::Vector3d(0.8, i < 3 ? -0.3 : 0.3, 0);
    c.task = i;
    c.base = i < 3 ? 0 : 1;
    p.configurations.push_back(c);
    p.tour.push_back({i + 1, i, i < 3 ? 1 : 2, 1.0});
    Leg leg;
    leg.kind = i == 0 || i == 3 ? LegKind::kBase : LegKind::kArm;
    leg.to_task = task.name;
    leg.to_vertex = i + 1;
    leg.predicted_s = 1.0;
    p.legs.push_back(leg);
    t += 1.0;
  }
  p.stats.tasks = 5;
  p.stats.base_stops = 2;
  ReplayFacts r;
  r.tasks = r.tasks_reached = 5;
  for (const auto& leg : p.legs) {
    LegFacts l;
    l.kind = ToString(leg.kind);
    l.task = leg.to_task;
    l.predicted_s = 1.0;
    l.measured_s = 1.1;
    l.settled = l.reached = l.has_target = true;
    r.legs.push_back(l);
  }
  r.predicted_time_s = 5.0;
  r.measured_time_s = r.simulated_s = 5.5;
  in.replay = r;
  Shape wall;
  wall.is_part = true;
  wall.name = "part";
  wall.size = Eigen::Vector3d(0.05, 1.0, 0.6);
  wall.pose.translation() = Eigen::Vector3d(1.6, 0, 0.7);
  in.geometry.statics.push_back(wall);
  in.geometry.robot_bodies = {"base_link"};
  Shape body;
  body.body = 0;
  body.size = Eigen::Vector3d(0.25, 0.25, 0.2);
  body.pose.translation() = Eigen::Vector3d(0, 0, 0.2);
  body.rgba = {0.9f, 0.5f, 0.1f, 1.0f};
  Shape mast = body;
  mast.type = Shape::Type::kCylinder;
  mast.size = Eigen::Vector3d(0.08, 0.4, 0);
  mast.pose.translation() = Eigen::Vector3d(0, 0, 0.8);
  in.geometry.robot = {body, mast};
  in.animation.bodies = 1;
  for (int k = 0; k <= 55; ++k) {
    const double s = k / 55.0;
    in.animation.t_s.push_back(0.1 * k);
    in.animation.leg.push_back(std::min(4, static_cast<int>(0.1 * k / 1.1)));
    for (float v : {static_cast<float>(0.8 * s), 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f})
      in.animation.poses.push_back(v);
  }
  in.three_js = ThreeJsText();
  return in;
}

json Check(const fs::path& html, const std::string& flag = "") {
  return testing::CheckInBrowser(html, kOut, flag);
}

class ReportBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(testing::ChromiumPath()))
        << testing::ChromiumPath() << " missing: run tools/install_deps.sh (Debian chromium)";
    ASSERT_FALSE(ThreeJsText().empty())
        << "three.js missing: run tools/install_deps.sh (Debian libjs-three)";
    fs::create_directories(kOut);
    html_ = kOut / "report.html";
    WriteReport(html_, Inputs());
  }
  fs::path html_;
};

TEST_F(ReportBrowserTest, ViewerDrawsEveryTaskAnimatesTheRobotAndShowsAClickedTasksLeg) {
  const json r = Check(html_);
  ASSERT_FALSE(r.contains("error")) << r.dump();
  EXPECT_TRUE(r.at("console_errors").empty()) << r.at("console_errors").dump();
  ASSERT_TRUE(r.at("webgl").get<bool>()) << "no WebGL in headless Chromium: " << r.dump();
  EXPECT_EQ(r.at("task_markers"), 5);
  EXPECT_EQ(r.at("plan_tasks"), 5);
  EXPECT_EQ(r.at("timeline_bars"), 5);
  const json& d = r.at("diff");
  EXPECT_GT(d.at("robot").get<int>(), 500) << d.dump();    // the robot moved
  EXPECT_EQ(d.at("elsewhere").get<int>(), 0) << d.dump();  // nothing else did
  const json& c = r.at("click");
  EXPECT_TRUE(c.at("shown").get<bool>()) << c.dump();
  EXPECT_EQ(c.at("shown_task"), c.at("task")) << c.dump();
  EXPECT_NE(c.at("text").get<std::string>().find("measured1.10 s"), std::string::npos) << c.dump();
  std::printf("load %d ms, viewer ready %d ms, %.1f frames/s; screenshots %s, %s\n",
              r.at("load_ms").get<int>(), r.at("ready_ms").get<int>(), r.at("fps").get<double>(),
              r.at("shot_0").get<std::string>().c_str(), r.at("shot_1").get<std::string>().c_str());
}

// tools/bench_report.sh's measurement runs and gives numbers (their values are benchmarks, not
// asserted).
TEST_F(ReportBrowserTest, BenchModeMeasuresTheFirstFrameAndTheFramesDuringPlayback) {
  const json r = Check(html_, "--bench");
  ASSERT_FALSE(r.contains("error")) << r.dump();
  EXPECT_TRUE(r.at("console_errors").empty()) << r.at("console_errors").dump();
  for (const char* k : {"first_frame_ms", "complete_frame_ms", "dom_content_loaded_ms",
                        "load_event_ms", "fps", "play_ms", "draw_calls", "triangles", "programs"}) {
    ASSERT_TRUE(r.at(k).is_number()) << k << ": " << r.dump();
    EXPECT_GT(r.at(k).get<double>(), 0.0) << k;
  }
  // Playback drew frames and advanced the replay's clock.
  EXPECT_GT(r.at("frames").get<int>(), 1);
  EXPECT_GT(r.at("played_s").get<double>(), 0.5) << r.dump();
  EXPECT_EQ(r.at("programs"), 3);  // one Lambert, one line, one sprite program (viewer_js.cc)
  // The surfaces first, the lines and labels with a later frame.
  EXPECT_GT(r.at("complete_frame_ms").get<double>(), r.at("first_frame_ms").get<double>());
  EXPECT_TRUE(r.at("frame_gap_ms").at("median").is_number()) << r.dump();
  std::printf("first frame %.0f ms after navigation, %.1f frames/s (%d draw calls)\n",
              r.at("first_frame_ms").get<double>(), r.at("fps").get<double>(),
              r.at("draw_calls").get<int>());
}

// Firefox (Debian firefox-esr, in a virtual X server: headless Firefox has no WebGL on Linux)
// loads the same page without an error and its 3D view draws. Screenshot:
// renders/browser_test/firefox_viewer.png.
TEST_F(ReportBrowserTest, FirefoxDrawsTheViewWithoutErrors) {
  ASSERT_TRUE(fs::exists(testing::FirefoxPath()))
      << testing::FirefoxPath() << " missing: run tools/install_deps.sh (Debian firefox-esr, xvfb)";
  const json r = testing::CheckInFirefox(html_, kOut);
  ASSERT_FALSE(r.contains("error")) << r.dump();
  EXPECT_TRUE(r.at("console_errors").empty()) << r.at("console_errors").dump();
  ASSERT_TRUE(r.at("webgl").get<bool>()) << "no WebGL in Firefox: " << r.dump();
  EXPECT_EQ(r.at("message"), "");
  EXPECT_EQ(r.at("task_markers"), 5);
  EXPECT_EQ(r.at("timeline_bars"), 5);
  EXPECT_GE(r.at("frames").get<int>(), 3);
  // The part, the robot and the arrows cover much of the canvas; an undrawn canvas is background.
  EXPECT_GT(r.at("drawn_pixels").get<int>(), 5000) << r.dump();
}

TEST_F(ReportBrowserTest, WithoutWebglAMessageStandsAndTheRestOfThePageIsThere) {
  const json r = Check(html_, "--no-webgl");
  ASSERT_FALSE(r.contains("error")) << r.dump();
  EXPECT_TRUE(r.at("console_errors").empty()) << r.at("console_errors").dump();
  EXPECT_FALSE(r.at("webgl").get<bool>());
  EXPECT_NE(r.at("message").get<std::string>().find("WebGL is not available"), std::string::npos)
      << r.dump();
  EXPECT_TRUE(r.at("summary").get<bool>());
  EXPECT_EQ(r.at("timeline_bars"), 5);
  EXPECT_GE(r.at("sections").size(), 5u) << r.dump();
}

}  // namespace
}  // namespace manitour::report
