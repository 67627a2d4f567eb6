#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include "planner/common/error.h"
#include "planner/report/footprint.h"
#include "planner/report/html_report.h"
#include "planner/report/svg.h"
#include "planner/report/timeline.h"
#include "planner/report/viewer.h"

namespace manitour::report {
namespace {

using nlohmann::json;

// The message of the InputError `f` throws, "no error" when it throws none.
template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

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
  const auto n =
      std::distance(std::sregex_iterator(svg.begin(), svg.end(), point), std::sregex_iterator());
  EXPECT_EQ(n, 3);
}

// Two tasks worked from one base stop; one more task unreached.
plan::Plan TinyPlan() {
  plan::Plan p;
  p.scene_file = "s.yaml";
  p.joint_names = {"base_x", "base_y", "base_yaw", "j"};
  for (const char* name : {"h1", "h2", "h3"}) {
    tasks::Task t;
    t.name = name;
    t.p = Eigen::Vector3d(1.0, 0.2 * static_cast<double>(p.tasks.size()), 1.0);
    p.tasks.push_back(t);
  }
  auto config = [](double x, double j, int task) {
    plan::Configuration c;
    c.q = Eigen::Vector4d(x, 0, 0, j);
    c.task = task;
    c.base = task < 0 ? -1 : 0;
    return c;
  };
  p.configurations = {config(0, 0, -1), config(0.5, 1, 0), config(0.5, 2, 1)};
  p.tour = {{0, -1, 0, 0}, {1, 0, 1, 1.0}, {2, 1, 1, 0.5}, {0, -1, 2, 1.0}};
  plan::UnreachedTask u;
  u.task = 2;
  u.reason = "out of reach from every base candidate";
  p.unreached = {u};
  for (int i = 0; i < 3; ++i) {
    Leg leg;
    leg.kind = i == 0 ? LegKind::kBase : LegKind::kArm;
    leg.to_task = i < 2 ? p.tasks[static_cast<size_t>(i)].name : "";
    leg.to_vertex = i < 2 ? i + 1 : 0;
    leg.predicted_s = 1.0 + i;
    p.legs.push_back(leg);
  }
  p.stats.tasks = 3;
  p.stats.base_stops = 1;
  p.stats.time_s = {{"total", 0.5}};
  return p;
}

ReplayFacts TinyReplay() {
  ReplayFacts r;
  r.collisions = 1;
  r.tasks = 2;
  r.tasks_reached = 1;
  r.predicted_time_s = 6.0;
  r.measured_time_s = 7.5;
  for (int i = 0; i < 3; ++i) {
    LegFacts l;
    l.kind = i == 0 ? "base" : "arm";
    l.task = i < 2 ? std::string("h") + std::to_string(i + 1) : "";
    l.predicted_s = 1.0 + i;
    l.measured_s = i == 1 ? 3.5 : 1.0 + i;  // leg 2 differs most
    l.settled = true;
    l.has_target = !l.task.empty();
    l.reached = i == 0;
    l.pose_error_m = i == 1 ? 0.004 : 0.0005;
    r.legs.push_back(l);
  }
  r.contacts.push_back({1, 0.4, "arm_7_link", "part", 0.001});
  return r;
}

MethodRow Row(const std::string& method, double measured) {
  MethodRow r;
  r.method = method;
  r.measured_time_s = measured;
  r.planning_s = 1.0;
  return r;
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t pos = 0; (pos = text.find(what, pos)) != std::string::npos; pos += what.size()) ++n;
  return n;
}

TEST(ReportTest, SummaryComesFirstWithHumanLabels) {
  ReportInputs in;
  in.plan = TinyPlan();
  in.replay = TinyReplay();
  const std::string html = RenderReportHtml(in);
  const size_t summary = html.find("id=\"summary\"");
  ASSERT_NE(summary, std::string::npos);
  EXPECT_LT(summary, html.find("<h2>"));
  for (const char* s : {"1 / 3", "tasks reached in the simulation", "base stops", "7.5 s",
                        "predicted 6.0 s, +25.0 %", "collisions in the simulation"}) {
    EXPECT_NE(html.substr(summary, html.find("<h2>") - summary).find(s), std::string::npos) << s;
  }
  EXPECT_EQ(html.find("motion_feedback_arcs"), std::string::npos);
  EXPECT_EQ(html.find("base_candidates"), std::string::npos);
}

TEST(ReportTest, UnreachedTasksAreListedWithTheirReasons) {
  ReportInputs in;
  in.plan = TinyPlan();
  in.replay = TinyReplay();
  const std::string html = RenderReportHtml(in);
  EXPECT_NE(html.find("planning: out of reach from every base candidate"), std::string::npos);
  EXPECT_NE(html.find("simulation: tool 4.00 mm"), std::string::npos);  // h2 was not reached
  EXPECT_EQ(html.find("tasks are reached"), std::string::npos);
  // In the top view: a red cross for h3.
  EXPECT_EQ(Count(html, "class=\"unreached\""), 1u);
  EXPECT_EQ(Count(html, "class=\"task\""), 2u);
}

TEST(ReportTest, TimelineHasOneBarPerLegAndMarksTheMostDifferent) {
  ReportInputs in;
  in.plan = TinyPlan();
  in.replay = TinyReplay();
  const std::string html = RenderReportHtml(in);
  EXPECT_EQ(Count(html, "class=\"leg\""), 3u);
  EXPECT_EQ(MostDifferentLegs(in.replay->legs, 1), std::vector<int>{1});
  EXPECT_NE(html.find("leg 2: +1.500 s"), std::string::npos);
  // Legs that agree within the threshold are not marked.
  EXPECT_EQ(MostDifferentLegs(in.replay->legs, 3, 0.01), std::vector<int>{1});
}

TEST(ReportTest, ComparisonIsSortedByMeasuredTimeWithPercentages) {
  ReportInputs in;
  in.plan = TinyPlan();
  in.compare = {Row("naive", 150), Row("clustered", 100), Row("two-stage", 120)};
  const std::string html = RenderReportHtml(in);
  const size_t c = html.find("<td>clustered</td>"), t = html.find("<td>two-stage</td>"),
               n = html.find("<td>naive</td>");
  ASSERT_NE(c, std::string::npos);
  EXPECT_LT(c, t);
  EXPECT_LT(t, n);
  EXPECT_NE(html.find("+50.0 %"), std::string::npos);
  EXPECT_NE(html.find("+20.0 %"), std::string::npos);
}

TEST(ReportTest, TopViewDrawsThePartFootprintAndObstacles) {
  ReportInputs in;
  in.plan = TinyPlan();
  Shape part;
  part.is_part = true;
  part.size = Eigen::Vector3d(0.5, 0.1, 0.2);
  part.pose.translation() = Eigen::Vector3d(1.2, 0, 0.5);
  Shape obstacle = part;
  obstacle.is_part = false;
  obstacle.name = "stand_left";
  in.geometry.statics = {part, obstacle};
  const std::string html = RenderReportHtml(in);
  EXPECT_EQ(Count(html, "<polygon class=\"part\""), 1u);
  EXPECT_EQ(Count(html, "<g class=\"obstacle\"><title>stand_left"), 1u);
  EXPECT_NE(html.find("class=\"base-path\""), std::string::npos);
}

TEST(ReportTest, AReplayOfAnotherPlanIsAnError) {
  ReportInputs in;
  in.plan = TinyPlan();
  in.replay = TinyReplay();
  in.replay->legs.pop_back();
  EXPECT_THROW(RenderReportHtml(in), InputError);
}

TEST(ReportTest, ReplayJsonWithAMissingFieldIsAnErrorNamingIt) {
  json j = {{"collisions", 0},
            {"tasks", 1},
            {"tasks_reached", 1},
            {"max_pose_error_m", 0.0},
            {"max_pose_error_rad", 0.0},
            {"predicted_time_s", 1.0},
            {"measured_time_s", 1.1},
            {"simulated_s", 1.1},
            {"mujoco_warnings", json::object()},
            {"contacts", json::array()},
            {"legs",
             {{{"kind", "arm"},
               {"task", "h1"},
               {"predicted_s", 1.0},
               {"measured_s", 1.1},
               {"settled", true},
               {"pose_error_m", 0.0},
               {"pose_error_rad", 0.0},
               {"reached", true},
               {"contacts", json::array()}}}}};
  EXPECT_EQ(ReplayFactsFromJson(j).legs.size(), 1u);
  // One line naming the file and the field's path (the words of plan/json_fields.h).
  json renamed = j;
  renamed.erase("collisions");
  renamed["collision_count"] = 0;
  EXPECT_EQ(ErrorOf([&] { ReplayFactsFromJson(renamed, "r.json"); }),
            "r.json: missing field 'collisions'");
  json bad_leg = j;
  bad_leg["legs"][0].erase("measured_s");
  EXPECT_EQ(ErrorOf([&] { ReplayFactsFromJson(bad_leg, "r.json"); }),
            "r.json: missing field 'legs[0].measured_s'");
  json wrong_type = j;
  wrong_type["tasks_reached"] = "all";
  EXPECT_EQ(ErrorOf([&] { ReplayFactsFromJson(wrong_type, "r.json"); }),
            "r.json: field 'tasks_reached': expected an integer, found the string \"all\"");
  json not_bool = j;
  not_bool["legs"][0]["reached"] = 1;
  EXPECT_EQ(ErrorOf([&] { ReplayFactsFromJson(not_bool, "r.json"); }),
            "r.json: field 'legs[0].reached': expected true or false, found 1");
  json negative = j;
  negative["collisions"] = -2;
  EXPECT_EQ(ErrorOf([&] { ReplayFactsFromJson(negative, "r.json"); }),
            "r.json: field 'collisions': expected an integer in [0, 2147483647], found -2");
  json no_such_leg = j;
  no_such_leg["contacts"] = {
      {{"leg", 1}, {"time_s", 0.5}, {"body_a", "a"}, {"body_b", "b"}, {"depth_m", 0.001}}};
  EXPECT_EQ(ErrorOf([&] { ReplayFactsFromJson(no_such_leg, "r.json"); }),
            "r.json: field 'contacts[0].leg': expected an integer in [0, 0], found 1");
  no_such_leg["contacts"][0]["leg"] = 0;
  EXPECT_EQ(ReplayFactsFromJson(no_such_leg, "r.json").contacts.at(0).body_b, "b");
}

TEST(ReportTest, ReplayJsonMujocoWarningsAreTypedCounts) {
  json j = {{"collisions", 0},
            {"tasks", 0},
            {"tasks_reached", 0},
            {"max_pose_error_m", 0.0},
            {"max_pose_error_rad", 0.0},
            {"predicted_time_s", 0.0},
            {"measured_time_s", 0.0},
            {"simulated_s", 0.0},
            {"contacts", json::array()},
            {"legs", json::array()},
            {"mujoco_warnings", {{"bad_qacc", 3}, {"contact_full", 1}}}};
  const ReplayFacts r = ReplayFactsFromJson(j, "r.json");
  EXPECT_EQ(r.mujoco_warnings, (std::map<std::string, int>{{"bad_qacc", 3}, {"contact_full", 1}}));
  auto message = [](const json& bad) {
    try {
      ReplayFactsFromJson(bad, "r.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  json missing = j;
  missing.erase("mujoco_warnings");
  EXPECT_EQ(message(missing), "r.json: missing field 'mujoco_warnings'");
  json not_object = j;
  not_object["mujoco_warnings"] = json::array({1});
  EXPECT_EQ(message(not_object),
            "r.json: field 'mujoco_warnings': expected an object of counts by kind, found a list "
            "of 1");
  for (const json& count : {json("3"), json(-1), json(1.5)}) {
    json bad = j;
    bad["mujoco_warnings"]["bad_qacc"] = count;
    EXPECT_EQ(
        message(bad).rfind("r.json: field 'mujoco_warnings.bad_qacc': expected an integer", 0), 0u)
        << message(bad);
  }
}

TEST(ReportTest, MujocoWarningsAreShownAndAWarningWhenAny) {
  ReportInputs in;
  in.plan = TinyPlan();
  in.replay = TinyReplay();
  const std::string quiet = RenderReportHtml(in);
  const size_t cards = quiet.find("id=\"summary\""), end = quiet.find("<h2>");
  const std::string quiet_cards = quiet.substr(cards, end - cards);
  EXPECT_NE(quiet_cards.find("<div class=\"card ok\"><div class=\"v\">0</div><div "
                             "class=\"l\">MuJoCo warnings"),
            std::string::npos)
      << quiet_cards;
  EXPECT_EQ(quiet.find("id=\"mujoco-warnings\""), std::string::npos);
  EXPECT_NE(quiet.find("None: the simulation stayed stable."), std::string::npos);
  EXPECT_EQ(quiet.find("bad_qacc"), std::string::npos);

  in.replay->mujoco_warnings = {{"bad_qacc", 2}, {"contact_full", 5}};
  const std::string html = RenderReportHtml(in);
  const size_t summary = html.find("id=\"summary\""), first = html.find("<h2>");
  const std::string top = html.substr(summary, first - summary);
  EXPECT_NE(top.find("<div class=\"card bad\"><div class=\"v\">7</div><div class=\"l\">MuJoCo "
                     "warnings"),
            std::string::npos)
      << top;
  // The visible warning is above the first section and names each kind in plain words.
  const size_t warning = top.find("<p class=\"warning\" id=\"mujoco-warnings\">");
  ASSERT_NE(warning, std::string::npos) << top;
  EXPECT_NE(top.find("unstable simulation: bad accelerations (NaN or huge) (2 ×)", warning),
            std::string::npos)
      << top;
  EXPECT_NE(top.find("the contact buffer was full (contacts were dropped) (5 ×)", warning),
            std::string::npos)
      << top;
  EXPECT_EQ(html.find("bad_qacc"), std::string::npos);  // no raw key names
  EXPECT_EQ(Count(html, "<td class=\"num bad\">2</td>"), 1u);
  EXPECT_EQ(MujocoWarningLabel("new_kind"), "new_kind");
}

TEST(ReportTest, CompareRowWithAMissingFieldIsAnError) {
  json row = {{"method", "naive"},  {"configurations", 3},  {"base_candidates", 2},
              {"base_stops", 1},    {"unreached_tasks", 0}, {"time_s", 1.0},
              {"tour_cost_s", 2.0}, {"motion_time_s", 3.0}, {"measured_time_s", 3.5},
              {"collisions", 0}};
  EXPECT_DOUBLE_EQ(MethodRowFromJson(row).measured_time_s, 3.5);
  json renamed = row;
  renamed.erase("collisions");
  EXPECT_EQ(ErrorOf([&] { MethodRowFromJson(renamed, "compare.json", "[1]"); }),
            "compare.json: missing field '[1].collisions'");
  row["tour_cost_s"] = nullptr;
  EXPECT_EQ(ErrorOf([&] { MethodRowFromJson(row); }),
            "compare.json: field 'tour_cost_s': expected a number, found null");
}

TEST(ReportTest, ViewerHoldsEveryTaskAndTheSampledPoses) {
  ReportInputs in;
  in.plan = TinyPlan();
  in.replay = TinyReplay();
  in.geometry.robot_bodies = {"base_link"};
  Shape link;
  link.body = 0;
  link.size = Eigen::Vector3d(0.2, 0.2, 0.1);
  in.geometry.robot = {link};
  in.animation.bodies = 1;
  in.animation.t_s = {0.0, 0.1};
  in.animation.leg = {0, 0};
  in.animation.poses = {0, 0, 0, 1, 0, 0, 0, 0.5f, 0, 0, 1, 0, 0, 0};
  const json data = json::parse(ViewerDataJson(in, in.replay->legs));
  EXPECT_EQ(data.at("tasks").size(), 3u);
  EXPECT_EQ(data.at("tasks")[2].at("stop"), -1);
  EXPECT_EQ(data.at("tasks")[2].at("color"), "#e00000");
  EXPECT_EQ(data.at("tasks")[1].at("leg"), 1);
  EXPECT_EQ(data.at("anim").at("t").size(), 2u);
  // 14 int16 values → 28 bytes → 40 base64 characters.
  EXPECT_EQ(data.at("anim").at("poses").get<std::string>().size(), 40u);
  // Without three.js the page still has the viewer's script, which shows a message.
  in.three_js = "";
  const std::string html = RenderReportHtml(in);
  EXPECT_NE(html.find("id=\"viewer-message\""), std::string::npos);
}

json MetricValidationJson(const std::string& scene) {
  json pairs = json::array();
  for (int i = 0; i < 5; ++i) {
    pairs.push_back({{"base_change", i >= 3}, {"predicted_s", 1.0 + i}, {"measured_s", 1.1 + i}});
  }
  return {{"scene", scene},
          {"sampling", "neighbours"},
          {"skipped", 1},
          {"spearman", 0.9},
          {"spearman_same_base", 0.875},
          {"spearman_base_change", 0.0},
          {"fitted", {{"spearman", 0.95}}},
          {"pair_detail", pairs}};
}

TEST(ReportTest, MetricValidationIsAScatterByKindWithSpearmanPerKind) {
  ReportInputs in;
  in.plan = TinyPlan();
  EXPECT_EQ(RenderReportHtml(in).find("Metric validation"), std::string::npos);
  in.metric_validation = MetricValidationFromJson(MetricValidationJson("s.yaml"));
  const std::string html = RenderReportHtml(in);
  const size_t a = html.find("<div id=\"metric-validation\">");
  ASSERT_NE(a, std::string::npos);
  const std::string section = html.substr(a, html.find("</div>", a) - a);
  // Three same-base points in one colour, two base-change points in another, and y = x.
  EXPECT_EQ(Count(section, "r=\"3\" fill=\"#1f77b4\""), 3u);
  EXPECT_EQ(Count(section, "r=\"3\" fill=\"#d62728\""), 2u);
  EXPECT_EQ(Count(section, "stroke-dasharray=\"4 3\""), 1u);
  EXPECT_NE(section.find("<b>0.875</b> within the same-base pairs"), std::string::npos) << section;
  // Two base-change pairs are too few for a rank correlation: no figure rather than 0.
  EXPECT_NE(section.find("<b>–</b> within the base-change pairs"), std::string::npos) << section;
  EXPECT_NE(section.find("1 skipped"), std::string::npos);
  // Its clip path does not share an id with the legs' scatter.
  EXPECT_NE(section.find("clipPath id=\"plot-metric\""), std::string::npos);
}

TEST(ReportTest, MetricValidationJsonWithAMissingFieldIsAnErrorNamingIt) {
  EXPECT_EQ(MetricValidationFromJson(MetricValidationJson("s.yaml")).pairs.size(), 5u);
  for (const char* key : {"scene", "spearman_same_base", "pair_detail", "fitted"}) {
    json j = MetricValidationJson("s.yaml");
    j.erase(key);
    EXPECT_EQ(ErrorOf([&] { MetricValidationFromJson(j, "mv.json"); }),
              std::string("mv.json: missing field '") + key + "'");
  }
  json bad = MetricValidationJson("s.yaml");
  bad["pair_detail"][2].erase("measured_s");
  EXPECT_EQ(ErrorOf([&] { MetricValidationFromJson(bad, "mv.json"); }),
            "mv.json: missing field 'pair_detail[2].measured_s'");
  json no_fit = MetricValidationJson("s.yaml");
  no_fit["fitted"].erase("spearman");
  EXPECT_EQ(ErrorOf([&] { MetricValidationFromJson(no_fit, "mv.json"); }),
            "mv.json: missing field 'fitted.spearman'");
}

TEST(ReportTest, FindMetricValidationTakesTheFirstFileAndOnlyOfTheSameScene) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / "manitour_report_test_mv";
  fs::remove_all(root);
  fs::create_directories(root / "a");
  fs::create_directories(root / "b");
  const std::string scene = (root / "scene.yaml").string();
  auto write = [](const fs::path& p, const std::string& text) { std::ofstream(p) << text; };
  std::string note;
  EXPECT_FALSE(FindMetricValidation(scene, {(root / "a").string()}, &note));
  EXPECT_EQ(note, "");
  json other = MetricValidationJson(scene);
  other["pair_detail"].erase(0);
  write(root / "b" / "metric_validation.json", other.dump());
  // The scene named another way (an extra "./") is the same file.
  write(root / "a" / "metric_validation.json",
        MetricValidationJson((root / "." / "scene.yaml").string()).dump());
  const auto found =
      FindMetricValidation(scene, {(root / "a").string(), (root / "b").string()}, &note);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->pairs.size(), 5u);
  EXPECT_EQ(FindMetricValidation(scene, {(root / "b").string()})->pairs.size(), 4u);
  // Of another scene: none, and a note that says so.
  EXPECT_FALSE(
      FindMetricValidation((root / "other.yaml").string(), {(root / "a").string()}, &note));
  EXPECT_NE(note.find("not " + (root / "other.yaml").string()), std::string::npos) << note;
  // A broken file is an error naming it.
  write(root / "a" / "metric_validation.json", "{\"scene\": ");
  EXPECT_EQ(ErrorOf([&] { FindMetricValidation(scene, {(root / "a").string()}); })
                .rfind((root / "a" / "metric_validation.json").string() +
                           ": not valid JSON: the file ends early",
                       0),
            0u);
  fs::remove_all(root);
}

TEST(ReportTest, BodiesFixedOnAMovingBodyAreNotSampled) {
  // Body 0 drives along x and turns; body 1 rides on it 0.1 m up; body 2 turns on its own.
  PoseSamples p;
  p.bodies = 3;
  for (int k = 0; k < 4; ++k) {
    const double yaw = 0.3 * k;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    const Eigen::Quaterniond spin(Eigen::AngleAxisd(0.5 * k, Eigen::Vector3d::UnitX()));
    const Eigen::Vector3d p0(0.2 * k, 0, 0), p1 = p0 + q * Eigen::Vector3d(0.05, 0, 0.1);
    p.t_s.push_back(0.1 * k);
    p.leg.push_back(0);
    for (const auto& [x, r] : {std::pair{p0, q}, std::pair{p1, q}, std::pair{p1, spin}}) {
      for (double v : {x.x(), x.y(), x.z(), r.w(), r.x(), r.y(), r.z()})
        p.poses.push_back(static_cast<float>(v));
    }
  }
  const RigidAttachments dut = FindRigidAttachments(p);
  EXPECT_EQ(dut.moving, (std::vector<int>{0, 2}));
  ASSERT_EQ(dut.fixed.size(), 1u);
  EXPECT_EQ(dut.fixed[0].body, 1);
  EXPECT_EQ(dut.fixed[0].to, 0);
  EXPECT_TRUE(dut.fixed[0].X_ToBody.translation().isApprox(Eigen::Vector3d(0.05, 0, 0.1), 1e-5));
  // The viewer's data: only the moving bodies' poses (2 bodies × 4 samples × 7 int16 = 112 bytes
  // → 152 base64 characters).
  ReportInputs in;
  in.plan = TinyPlan();
  in.geometry.robot_bodies = {"base", "mast", "wheel"};
  in.animation = p;
  const json data = json::parse(ViewerDataJson(in, {}));
  EXPECT_EQ(data.at("anim").at("bodies"), 2);
  EXPECT_EQ(data.at("anim").at("moving"), json::array({0, 2}));
  EXPECT_EQ(data.at("anim").at("poses").get<std::string>().size(), 152u);
  EXPECT_EQ(data.at("robot").at("fixed").size(), 1u);
  EXPECT_EQ(data.at("robot").at("fixed")[0].at("to"), 0);
  // Without samples every body is moving.
  PoseSamples none;
  none.bodies = 2;
  EXPECT_EQ(FindRigidAttachments(none).moving, (std::vector<int>{0, 1}));
}

TEST(ReportTest, ConvexHullKeepsTheCornersOnly) {
  const auto hull = ConvexHull({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.2, 0.7}, {1, 0}});
  EXPECT_EQ(hull.size(), 4u);
}

TEST(ReportTest, SimplifiedMeshFitsTheBudget) {
  Mesh grid;
  const int n = 60;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j)
      grid.vertices.emplace_back(i / 60.0f, j / 60.0f, 0.1f * std::sin(i * 0.2f));
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j;
      grid.triangles.emplace_back(a, a + 1, a + n + 1);
      grid.triangles.emplace_back(a + 1, a + n + 2, a + n + 1);
    }
  }
  const Mesh small = SimplifyMesh(grid, 2000);
  EXPECT_LE(small.triangles.size(), 2000u);
  EXPECT_GT(small.triangles.size(), 200u);
  EXPECT_EQ(SimplifyMesh(grid, 1000000).triangles.size(), grid.triangles.size());
}

}  // namespace
}  // namespace manitour::report
