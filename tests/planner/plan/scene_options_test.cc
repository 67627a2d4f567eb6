#include "planner/plan/scene_options.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "planner/plan/planner.h"
#include "planner/robot/robot_model.h"

namespace manitour::plan {
namespace {

constexpr char kMinimal[] = R"(robot: {urdf: robot.urdf}
part: {mesh: part.stl}
tasks: {file: tasks.csv}
)";

// A scene file that sets nothing gives the library's default options: PlannerOptions{} is what
// `manitour plan` runs.
TEST(SceneOptionsTest, ASceneThatSetsNothingGivesTheLibraryDefaults) {
  const scene::Scene s = scene::ParseScene(kMinimal, "/tmp/scene.yaml");
  const PlannerOptions dut = PlannerOptionsFromScene(s);
  const PlannerOptions defaults;
  EXPECT_EQ(nlohmann::json::parse(OptionsJson(dut, "r")),
            nlohmann::json::parse(OptionsJson(defaults, "r")));
  EXPECT_EQ(dut.configs.fixed_base_ik.max_attempts, defaults.configs.fixed_base_ik.max_attempts);
  EXPECT_EQ(dut.configs.isodata.metric.k_tasks, defaults.configs.isodata.metric.k_tasks);
  EXPECT_EQ(dut.configs.isodata.sigma_max, defaults.configs.isodata.sigma_max);
  EXPECT_EQ(dut.metric.base, defaults.metric.base);
  EXPECT_EQ(dut.gtsp.time_limit_s, defaults.gtsp.time_limit_s);
  EXPECT_EQ(dut.gtsp.stagnation_per_cluster, defaults.gtsp.stagnation_per_cluster);
  EXPECT_EQ(dut.motion_feedback_rounds, defaults.motion_feedback_rounds);
  // And the defaults are the scene format's (planner/scene/README.md).
  const scene::Scene file_defaults;
  EXPECT_EQ(defaults.configs.standoff_m, file_defaults.tool.standoff_m);
  EXPECT_EQ(defaults.configs.isodata.k_init, file_defaults.isodata.k_init);
  EXPECT_EQ(defaults.configs.isodata.alpha, file_defaults.isodata.alpha);
  EXPECT_EQ(defaults.configs.isodata.l_min, file_defaults.isodata.l_min_m);
  EXPECT_EQ(defaults.task_metric.k_tasks, file_defaults.metric.k_tasks);
  EXPECT_EQ(defaults.metric.k_base, file_defaults.metric.k_base);
  EXPECT_EQ(defaults.metric.profile, file_defaults.metric.profile);
  EXPECT_EQ(defaults.configs.n_config, file_defaults.n_config);
}

// The base limits are set once, in the motion options: the metric the GTSP's costs come from
// times the base moves with the limits the motions execute.
TEST(SceneOptionsTest, TheMetricTakesTheMotionsBaseLimits) {
  const robot::RobotModel model = robot::RobotModel::FromUrdfFile(std::string(MANITOUR_SOURCE_DIR) +
                                                                  "/models/tiago/tiago.urdf");
  PlannerOptions o = PlannerOptionsFromScene(scene::ParseScene(kMinimal, "/tmp/scene.yaml"));
  o.motion.base.v_lin_mps = 0.6;
  o.motion.base.a_lin_mps2 = 0.3;
  o.motion.base.w_radps = 0.7;
  o.motion.base.alpha_radps2 = 0.8;
  o.motion.base.reverse = false;
  const CspaceMetricOptions dut = ResolveMetricOptions(model, o, model.Neutral());
  EXPECT_EQ(dut.base_limits.v_lin_mps, 0.6);
  EXPECT_EQ(dut.base_limits.a_lin_mps2, 0.3);
  EXPECT_EQ(dut.base_limits.w_radps, 0.7);
  EXPECT_EQ(dut.base_limits.alpha_radps2, 0.8);
  EXPECT_FALSE(dut.base_limits.reverse);
  // A base move of 2 m straight ahead at 0.6 m/s and 0.3 m/s²: 2 s cruising + 2 s accelerating.
  EXPECT_NEAR(CspaceMetric(dut).Base({0, 0, 0}, {2, 0, 0}), 2.0 / 0.6 + 0.6 / 0.3, 1e-12);
}

TEST(SceneOptionsTest, EverySceneKeyReachesItsOption) {
  const std::string yaml = std::string(kMinimal) + R"(tool: {standoff: 0.2}
metric: {k_tasks: 0.7, k_config: 0.8, k_base: 0.9, arm: l2, profile: velocity}
isodata: {k_init: 3, n_min: 2, i_max: 7, sigma_max: 0.5, l_min: 0.4, p_max: 1, alpha: 0.3}
n_config: 5
seed: 42
planner: {ik_branches: 2, time_limit_s: 3, threads: 1, motion_feedback: 2}
)";
  const PlannerOptions dut = PlannerOptionsFromScene(scene::ParseScene(yaml, "/tmp/scene.yaml"));
  EXPECT_EQ(dut.configs.standoff_m, 0.2);
  EXPECT_EQ(dut.task_metric.k_tasks, 0.7);
  EXPECT_EQ(dut.configs.isodata.metric.k_tasks, 0.7);
  EXPECT_EQ(dut.metric.k_config, 0.8);
  EXPECT_EQ(dut.metric.k_base, 0.9);
  EXPECT_EQ(dut.metric.arm, ArmMetric::kL2);
  EXPECT_EQ(dut.metric.profile, TimeProfile::kVelocity);
  EXPECT_EQ(dut.configs.isodata.k_init, 3);
  EXPECT_EQ(dut.configs.isodata.n_min, 2);
  EXPECT_EQ(dut.configs.isodata.i_max, 7);
  EXPECT_EQ(dut.configs.isodata.sigma_max, 0.5);
  EXPECT_EQ(dut.configs.isodata.l_min, 0.4);
  EXPECT_EQ(dut.configs.isodata.p_max, 1);
  EXPECT_EQ(dut.configs.isodata.alpha, 0.3);
  EXPECT_EQ(dut.configs.n_config, 5);
  EXPECT_EQ(dut.configs.seed, 42u);
  EXPECT_EQ(dut.configs.ik_branches, 2);
  EXPECT_EQ(dut.gtsp.time_limit_s, 3.0);
  EXPECT_EQ(dut.configs.threads, 1);
  EXPECT_EQ(dut.motion_feedback_rounds, 2);
}

}  // namespace
}  // namespace manitour::plan
