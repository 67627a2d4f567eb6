// End to end through the manitour command: plan the committed scenes, replay them in MuJoCo, and
// the error contract on bad input. These run the real pipeline (IK, GTSP, OMPL, MuJoCo).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "planner/common/atomic_file.h"
#include "planner/report/report_inputs.h"
#include "tests/support/cli.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::RunManitour;

fs::path TempDir(const std::string& name) {
  return testing::FreshTempDir("manitour_pipeline_" + name);
}

TEST(PipelineTest, PylonPlanReachesEveryTaskFromOneBaseStopWithAnOptimalTour) {
  const fs::path dir = TempDir("pylon");
  const auto r = RunManitour("plan scenes/pylon/scene.yaml --json --out " + dir.string(), false);
  ASSERT_EQ(r.status, 0) << r.output;
  const json s = json::parse(r.output);
  EXPECT_EQ(s["tasks"], 18);
  EXPECT_TRUE(s["unreached_tasks"].empty());
  EXPECT_EQ(s["base_stops"], 1);
  EXPECT_LE(s["configurations"].get<int>(), 40);
  EXPECT_TRUE(s["tour_optimal"].get<bool>());
  EXPECT_EQ(s["motion_failures"], 0);
  ASSERT_TRUE(fs::exists(dir / "plan.json"));

  // The replay: no collision, every task within 2 mm and 1°, measured time close to predicted.
  const auto rr = RunManitour("replay " + (dir / "plan.json").string() + " --json", false);
  ASSERT_EQ(rr.status, 0) << rr.output;
  const json rep = json::parse(rr.output);
  EXPECT_EQ(rep["collisions"], 0);
  EXPECT_EQ(rep["tasks"], 18);
  EXPECT_EQ(rep["tasks_reached"], 18);
  EXPECT_LE(rep["max_pose_error_m"].get<double>(), 0.002);
  EXPECT_LE(rep["max_pose_error_rad"].get<double>(), M_PI / 180);
  const double predicted = rep["predicted_time_s"], measured = rep["measured_time_s"];
  EXPECT_NEAR(measured, predicted, 0.05 * predicted);
  EXPECT_TRUE(fs::exists(dir / "replay.json"));
  fs::remove_all(dir);
}

// Motion feedback re-solves the GTSP with the planned durations of the tour's detours: on the
// pylon (whose metric-optimal tour has RRT detours around the part) it gives faster motions.
// The part-aware costs (planner/plan/part_aware_cost.h) see the pylon's detours before the solve,
// so feedback has little or nothing left to correct there; it must never make the motions slower.
TEST(PipelineTest, MotionFeedbackNeverSlowsThePylonMotions) {
  const fs::path a = TempDir("feedback_off"), b = TempDir("feedback_on");
  const auto off = RunManitour(
      "plan scenes/pylon/scene.yaml --json --motion-feedback 0 --out " + a.string(), false);
  const auto on = RunManitour("plan scenes/pylon/scene.yaml --json --out " + b.string(), false);
  ASSERT_EQ(off.status, 0) << off.output;
  ASSERT_EQ(on.status, 0) << on.output;
  const json s0 = json::parse(off.output), s1 = json::parse(on.output);
  EXPECT_EQ(s0["motion_feedback_rounds"], 0);
  // With feedback the tour is proved optimal for the planned durations: on the pylon the metric's
  // optimum (exact synchronised arm moves, part-aware folds) has nothing left to correct, so no
  // re-solve is needed at all.
  EXPECT_TRUE(s1["tour_optimal"].get<bool>());
  EXPECT_GE(s1["motion_feedback_rounds"].get<int>(), 0);
  EXPECT_GE(s1["motion_feedback_arcs"].get<int>(), 0);
  EXPECT_LE(s1["motion_time_s"].get<double>(), s0["motion_time_s"].get<double>() + 1e-9);
  EXPECT_EQ(s1["base_stops"], 1);
  EXPECT_EQ(s1["motion_failures"], 0);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(PipelineTest, SameSeedGivesTheSamePlan) {
  const fs::path a = TempDir("seed_a"), b = TempDir("seed_b");
  ASSERT_EQ(
      RunManitour("plan scenes/pylon/scene.yaml --json --seed 7 --out " + a.string(), false).status,
      0);
  ASSERT_EQ(
      RunManitour("plan scenes/pylon/scene.yaml --json --seed 7 --out " + b.string(), false).status,
      0);
  json pa = json::parse(ReadFile(a / "plan.json")), pb = json::parse(ReadFile(b / "plan.json"));
  pa["stats"].erase("time_s");  // wall-clock timings are the only thing allowed to differ
  pb["stats"].erase("time_s");
  EXPECT_EQ(pa.dump(), pb.dump());
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(PipelineTest, ReducedAirfoilIsPlannedAndReplayedWithoutCollisions) {
  const fs::path dir = TempDir("airfoil_small");
  const auto r =
      RunManitour("plan scenes/airfoil-small/scene.yaml --json --out " + dir.string(), false);
  ASSERT_EQ(r.status, 0) << r.output;
  const json s = json::parse(r.output);
  EXPECT_EQ(s["tasks"], 40);
  EXPECT_TRUE(s["unreached_tasks"].empty());
  const auto rr = RunManitour("replay " + (dir / "plan.json").string() + " --json", false);
  ASSERT_EQ(rr.status, 0) << rr.output;
  const json rep = json::parse(rr.output);
  EXPECT_EQ(rep["collisions"], 0);
  EXPECT_EQ(rep["tasks_reached"], 40);
  fs::remove_all(dir);
}

TEST(PipelineTest, ValidateMetricReplaysPairsAndWritesPlotAndCalibration) {
  const fs::path dir = TempDir("validate");
  const auto r = RunManitour(
      "validate-metric scenes/airfoil-small/scene.yaml --pairs 8 --json --out " + dir.string(),
      false);
  ASSERT_EQ(r.status, 0) << r.output;
  const json v = json::parse(r.output);
  EXPECT_EQ(v["pairs"].get<int>() + v["skipped"].get<int>(), 8);
  EXPECT_GE(v["pairs"].get<int>(), 6);
  EXPECT_GE(v["base_change_pairs"].get<int>(), 1);
  for (const char* k : {"spearman", "spearman_same_base", "spearman_base_change", "pearson"}) {
    EXPECT_GE(v[k].get<double>(), -1.0);
    EXPECT_LE(v[k].get<double>(), 1.0);
  }
  // The fit: a positive arm time scale, non-negative constants, and the calibration is the variant
  // (arm max/l2 × profile) whose Spearman is highest.
  EXPECT_GT(v["fitted"]["arm_scale"].get<double>(), 0.0);
  EXPECT_GE(v["fitted"]["k_config"].get<double>(), 0.0);
  EXPECT_GE(v["fitted"]["k_base"].get<double>(), 0.0);
  ASSERT_EQ(v["fits"].size(), 4u);
  double best_spearman = -2.0;
  for (const json& f : v["fits"])
    best_spearman = std::max(best_spearman, f["spearman"].get<double>());
  EXPECT_DOUBLE_EQ(v["fitted"]["spearman"].get<double>(), best_spearman);
  EXPECT_TRUE(fs::exists(v["plot"].get<std::string>()));
  // The pairs beside the plot, for the report of a plan of the scene in that folder.
  EXPECT_EQ(v["json"], (dir / "metric_validation.json").string());
  const auto facts =
      report::FindMetricValidation("scenes/airfoil-small/scene.yaml", {dir.string()});
  ASSERT_TRUE(facts);
  EXPECT_EQ(facts->pairs.size(), v["pairs"].get<size_t>());
  EXPECT_DOUBLE_EQ(facts->spearman_base_change, v["spearman_base_change"].get<double>());
  EXPECT_NE(ReadFile(v["calibration"].get<std::string>()).find("metric: {k_config: "),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(PipelineTest, ReportWithABrokenMetricValidationIsAnErrorNamingItBeforeTheReplay) {
  const fs::path dir = TempDir("broken_validation");
  ASSERT_EQ(RunManitour("plan scenes/pylon/scene.yaml --out " + dir.string()).status, 0);
  { std::ofstream(dir / "metric_validation.json") << R"({"sampling": "neighbours"})"; }
  const auto r = RunManitour("replay " + (dir / "plan.json").string() + " --report " +
                             (dir / "report").string() + " --out " + (dir / "r").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output, "manitour: error: " + (dir / "metric_validation.json").string() +
                          ": missing field 'scene'\n");
  EXPECT_FALSE(fs::exists(dir / "r" / "replay.json"));
  EXPECT_FALSE(fs::exists(dir / "report" / "report.html"));
  fs::remove_all(dir);
}

TEST(PipelineTest, MissingSceneIsOneLineErrorWithStatus2) {
  const auto r = RunManitour("plan /nonexistent/scene.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output.rfind("manitour: error: ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/scene.yaml"), std::string::npos);
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

TEST(PipelineTest, UnknownSceneKeyIsNamedAndNothingIsWritten) {
  const fs::path dir = TempDir("badkey");
  std::string yaml = ReadFile("scenes/pylon/scene.yaml");
  yaml += "colour: red\n";
  // Keep the scene's relative paths valid by writing it beside the original.
  const fs::path scene = fs::path("scenes/pylon") / "bad_key_test.yaml";
  WriteFileAtomic(scene, yaml);
  const auto r = RunManitour("plan " + scene.string() + " --out " + dir.string());
  fs::remove(scene);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown key 'colour'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
  fs::remove_all(dir);
}

TEST(PipelineTest, ReplayOfSomethingElseIsAnError) {
  const fs::path dir = TempDir("notplan");
  WriteFileAtomic(dir / "x.json", std::string("{\"a\": 1}"));
  const auto r = RunManitour("replay " + (dir / "x.json").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("not a manitour plan"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace manitour
