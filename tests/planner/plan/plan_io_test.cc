#include "planner/plan/plan_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/plan/gtsp_model.h"
#include "tests/support/regex.h"

namespace manitour::plan {
namespace {

Eigen::VectorXd Q(std::initializer_list<double> v) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

Plan SmallPlan() {
  Plan p;
  p.scene_file = "scenes/test/scene.yaml";
  p.seed = 42;
  p.method = Method::kNaive;
  p.options_json = R"({"n_config":2})";
  p.joint_names = {"base_x", "base_y", "base_yaw", "j1"};
  tasks::Task t;
  t.name = "h1";
  t.p = Eigen::Vector3d(1, 2, 3);
  t.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  p.tasks = {t};
  p.configurations = {{Q({0, 0, 0, 0.1}), -1, -1}, {Q({1, 0, 0.5, 0.7}), 0, 0}};
  p.base_candidates.push_back({Eigen::Vector3d(1, 0, 0.5), 3, -1, 0, Q({1, 0, 0.5, 0.7})});
  p.tour = {{0, -1, 0, 0.0}, {1, 0, 1, 2.5}, {0, -1, 2, 2.5}};
  p.limits.num_base_dofs = 3;
  p.limits.lower = Q({-10, -10, -std::numeric_limits<double>::infinity(), -1});
  p.limits.upper = Q({10, 10, std::numeric_limits<double>::infinity(), 1});
  p.limits.v_max = Q({1, 1, 1, 2});
  p.limits.a_max = Q({1, 1, 1, 3});
  p.fold = Q({0, 0, 0, 0.1});
  std::vector<motion::TourStop> stops = {{p.configurations[0].q, 0, ""},
                                         {p.configurations[1].q, 1, "h1"},
                                         {p.configurations[0].q, 0, ""}};
  Leg arm;
  arm.kind = LegKind::kArm;
  arm.to_task = "h1";
  arm.to_vertex = 1;
  arm.waypoints = {Q({1, 0, 0.5, 0.1}), Q({1, 0, 0.5, 0.7})};
  arm.points = motion::LegReference(arm, p.limits, p.motion);
  arm.predicted_s = arm.points.back().t_s;
  Leg base;
  base.kind = LegKind::kBase;
  base.waypoints =
      motion::RotateDriveRotate(Q({0, 0, 0, 0.1}), Q({1, 0, 0.5, 0.1}), DiffDriveLimits{});
  base.points = motion::LegReference(base, p.limits, p.motion);
  base.predicted_s = base.points.back().t_s;
  p.legs = {base, arm};
  p.unreached = {};
  p.stats.tasks = 1;
  p.stats.configurations = 1;
  p.stats.time_s = {{"total", 1.5}};
  return p;
}

TEST(PlanIoTest, RoundTripKeepsEverythingAndRecomputesReferences) {
  const Plan p = SmallPlan();
  const auto path = std::filesystem::temp_directory_path() / "manitour_plan_io_test.json";
  WritePlan(path, p);
  const Plan q = ReadPlan(path);
  std::filesystem::remove(path);
  EXPECT_EQ(q.scene_file, p.scene_file);
  EXPECT_EQ(q.seed, 42u);
  EXPECT_EQ(q.method, Method::kNaive);
  ASSERT_EQ(q.tasks.size(), 1u);
  EXPECT_TRUE(q.tasks[0].p.isApprox(p.tasks[0].p));
  EXPECT_NEAR(q.tasks[0].q.angularDistance(p.tasks[0].q), 0.0, 1e-12);
  ASSERT_EQ(q.configurations.size(), 2u);
  EXPECT_TRUE(q.configurations[1].q.isApprox(p.configurations[1].q));
  EXPECT_TRUE(std::isinf(q.limits.upper[2]));
  ASSERT_EQ(q.legs.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(q.legs[i].kind, p.legs[i].kind);
    ASSERT_EQ(q.legs[i].points.size(), p.legs[i].points.size());
    EXPECT_DOUBLE_EQ(q.legs[i].points.back().t_s, p.legs[i].predicted_s);
  }
  EXPECT_EQ(q.tour.size(), 3u);
  EXPECT_EQ(q.tour[1].base_stop, 1);
  EXPECT_DOUBLE_EQ(q.stats.time_s.at("total"), 1.5);
  EXPECT_EQ(PlanToJson(q).dump(), PlanToJson(p).dump());
}

TEST(PlanIoTest, NotAPlanIsAnErrorNamingTheFile) {
  try {
    PlanFromJson(nlohmann::json{{"format", "other"}}, "x.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex("^x\\.json: not a manitour plan")));
  }
}

TEST(PlanIoTest, MissingFieldIsNamed) {
  nlohmann::json j = PlanToJson(SmallPlan());
  j["limits"].erase("v_max");
  try {
    PlanFromJson(j, "p.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex("missing field 'limits\\.v_max'")))
        << e.what();
  }
}

TEST(PlanIoTest, WrongWaypointSizeIsAnError) {
  nlohmann::json j = PlanToJson(SmallPlan());
  j["legs"][0]["waypoints"][0] = {1.0, 2.0};
  EXPECT_THROW(PlanFromJson(j, "p.json"), InputError);
}

TEST(GtspModelTest, StartIsItsOwnClusterAndTourStartsAndEndsThere) {
  std::vector<Configuration> cfg = {{Q({0, 0, 0, 0}), -1, -1},
                                    {Q({1, 0, 0, 0.5}), 2, 0},
                                    {Q({1, 0, 0, -0.5}), 2, 0},
                                    {Q({1, 0, 0, 0.9}), 5, 0},
                                    {Q({2, 0, 0, 0.9}), 5, 1}};
  auto metric = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return (a - b).cwiseAbs().sum();
  };
  std::vector<int> cluster_task;
  gtsp::Instance inst = BuildGtspInstance(cfg, metric, {}, &cluster_task);
  EXPECT_EQ(inst.num_clusters(), 3);
  EXPECT_EQ(cluster_task, (std::vector<int>{-1, 2, 5}));
  EXPECT_EQ(inst.cluster_of(0), 0);
  EXPECT_DOUBLE_EQ(inst.Cost(1, 4), metric(cfg[1].q, cfg[4].q));
  const auto steps = TourSteps(inst, {3, 0, 1}, cfg);
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(steps.front().vertex, 0);
  EXPECT_EQ(steps.back().vertex, 0);
  EXPECT_EQ(steps[1].vertex, 1);
  EXPECT_EQ(steps[2].vertex, 3);
  EXPECT_EQ(CountBaseStops(steps), 1);  // vertices 1 and 3 share base (1, 0, 0)
  // The on-demand oracle gives the same costs as the dense one.
  GtspModelOptions lazy;
  lazy.dense_limit = 2;
  gtsp::Instance inst2 = BuildGtspInstance(cfg, metric, lazy);
  EXPECT_FALSE(inst2.dense());
  EXPECT_DOUBLE_EQ(inst2.Cost(2, 4), inst.Cost(2, 4));
}

}  // namespace
}  // namespace manitour::plan

// ---- Hostile plan.json: each field a replay trusts is checked when the plan is read
// -----------------

namespace manitour::plan {
namespace {

using manitour::testing::ExpectInputError;

// Expects PlanFromJson of SmallPlan's JSON after `edit` to fail with a message matching `pattern`.
template <typename Edit>
void ExpectRejected(Edit edit, const std::string& pattern) {
  nlohmann::json j = PlanToJson(SmallPlan());
  edit(j);
  ExpectInputError([&] { PlanFromJson(j, "p.json"); }, pattern);
}

TEST(PlanIoHostileTest, NumBaseDofsBeyondTheJointsIsRefused) {
  ExpectRejected(
      [](auto& j) { j["limits"]["num_base_dofs"] = 99; },
      "^p\\.json: field 'limits\\.num_base_dofs': expected an integer in \\[0, 3\\], found 99$");
  ExpectRejected([](auto& j) { j["limits"]["num_base_dofs"] = 2; },
                 "limits\\.num_base_dofs': expected 0 .* or 3");
}

TEST(PlanIoHostileTest, ZeroOrNegativeSpeedLimitsAreRefusedByName) {
  ExpectRejected([](auto& j) { j["motion"]["base"]["v_lin_mps"] = 0; },
                 "^p\\.json: field 'motion\\.base\\.v_lin_mps': expected a limit > 0");
  ExpectRejected([](auto& j) { j["motion"]["base"]["a_lin_mps2"] = -1; },
                 "field 'motion\\.base\\.a_lin_mps2': expected a number in \\[0, ");
  ExpectRejected(
      [](auto& j) {
        j["limits"]["v_max"] = {0, 0, 0, 0};
      },
      "field 'limits\\.v_max\\[3\\]': expected a finite limit > 0 for joint 'j1', found 0");
  ExpectRejected([](auto& j) { j["limits"]["a_max"][3] = -2; }, "field 'limits\\.a_max\\[3\\]'");
  ExpectRejected([](auto& j) { j["limits"]["lower"][3] = 5; },
                 "field 'limits\\.upper\\[3\\]': expected an upper limit at or above");
}

TEST(PlanIoHostileTest, MotionsTooLongForTheReplayAreRefused) {
  // A waypoint of 1e308 (read as infinity), a speed limit of 1e-300, a joint scaled by 10⁶, a base
  // waypoint 10⁶ m away, and a sampling period of 1e-9 s would each never finish or exhaust memory.
  ExpectRejected([](auto& j) { j["legs"][1]["waypoints"][1][3] = 1e308; },
                 "field 'legs\\[1\\]\\.waypoints\\[1\\]\\[3\\]': expected a finite number");
  ExpectRejected([](auto& j) { j["limits"]["v_max"][3] = 1e-300; },
                 "^p\\.json: the legs' motions last .* more than the");
  ExpectRejected([](auto& j) { j["legs"][1]["waypoints"][1][3] = 0.7e6; },
                 "the legs' motions last");
  ExpectRejected([](auto& j) { j["legs"][0]["waypoints"].back()[0] = 1e6; },
                 "the legs' motions last");
  ExpectRejected([](auto& j) { j["motion"]["dt_s"] = 1e-9; },
                 "reference samples, more than .* \\(raise motion\\.dt_s\\)$");
  ExpectRejected([](auto& j) { j["motion"]["dt_s"] = 0; }, "field 'motion\\.dt_s'");
}

TEST(PlanIoHostileTest, OutOfRangeIndicesAreRefused) {
  ExpectRejected([](auto& j) { j["configurations"] = nlohmann::json::array(); },
                 "field 'configurations': expected at least the start configuration");
  ExpectRejected([](auto& j) { j["tour"][1]["vertex"] = 7; },
                 "field 'tour\\[1\\]\\.vertex': expected an integer in \\[0, 1\\], found 7");
  ExpectRejected([](auto& j) { j["tour"][1]["task"] = 3; }, "field 'tour\\[1\\]\\.task'");
  ExpectRejected([](auto& j) { j["tour"][1]["base_stop"] = -1; },
                 "field 'tour\\[1\\]\\.base_stop'");
  ExpectRejected([](auto& j) { j["configurations"][1]["base"] = 5; },
                 "field 'configurations\\[1\\]\\.base'");
  ExpectRejected([](auto& j) { j["base_candidates"][0]["fictitious"] = 0; },
                 "field 'base_candidates\\[0\\]\\.fictitious'");
  ExpectRejected([](auto& j) { j["legs"][0]["to_vertex"] = 9; }, "field 'legs\\[0\\]\\.to_vertex'");
}

TEST(PlanIoHostileTest, ShortFoldAndWrongSizesAreRefused) {
  ExpectRejected([](auto& j) { j["fold"] = {0.0}; },
                 "field 'fold': expected a list of 4 numbers, found a list of 1");
  ExpectRejected(
      [](auto& j) {
        j["legs"][0]["waypoints"][0] = {1.0, 2.0};
      },
      "field 'legs\\[0\\]\\.waypoints\\[0\\]': expected a list of 4 numbers");
  ExpectRejected([](auto& j) { j["joint_names"] = nlohmann::json::array(); },
                 "field 'joint_names'");
}

TEST(PlanIoHostileTest, TypeErrorsAreInPlainWords) {
  ExpectRejected(
      [](auto& j) { j["seed"] = "x"; },
      "^p\\.json: field 'seed': expected a non-negative integer, found the string \"x\"$");
  ExpectRejected([](auto& j) { j["stats"]["tasks"] = "many"; },
                 "^p\\.json: field 'stats\\.tasks': expected an integer");
  ExpectRejected([](auto& j) { j["legs"][0]["waypoints"] = 3; },
                 "field 'legs\\[0\\]\\.waypoints': expected a list, found 3");
  nlohmann::json j = PlanToJson(SmallPlan());
  j["tasks"][0]["xyz"][1] = "two";
  try {
    PlanFromJson(j, "p.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
  }
}

TEST(PlanIoHostileTest, SyntaxErrorsSayWhereWithoutLibraryText) {
  const auto dir = std::filesystem::temp_directory_path() / "manitour_plan_io_hostile";
  std::filesystem::create_directories(dir);
  const auto path = dir / "plan.json";
  for (const std::string text :
       {"{\"format\": \"manitour-plan\",\n  \"version\": tru}", "{\"a\": [1, 2", "", "\xff\xfe",
        "{\"format\": \"manitour-plan\", \"version\": 1e3001}"}) {
    WriteFileAtomic(path, text);
    try {
      ReadPlan(path);
      FAIL() << text;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(
          manitour::testing::Matches(what,
                                     "plan\\.json: not valid JSON: (line [0-9]+, column [0-9]+|the "
                                     "file ends early|number overflow parsing '1e3001')"))
          << what;
      EXPECT_EQ(what.find("json.exception"), std::string::npos) << what;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace manitour::plan
