#include "planner/scene/scene.h"

#include <gtest/gtest.h>
#include <regex.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "tests/support/regex.h"

namespace manitour::scene {
namespace {

namespace fs = std::filesystem;

using manitour::testing::Matches;

class SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("manitour_scene_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Write(const std::string& yaml) {
    const fs::path path = dir_ / "scene.yaml";
    WriteFileAtomic(path, yaml);
    return path;
  }

  // Loads `yaml` and returns the InputError message ("" when it loaded).
  std::string ErrorOf(const std::string& yaml) {
    try {
      LoadScene(Write(yaml));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

constexpr char kMinimal[] = R"(
robot: {urdf: robot.urdf}
part: {mesh: part.stl}
tasks: {file: tasks.csv}
)";

TEST_F(SceneTest, FullSceneIsReadWithEveryField) {
  const fs::path path = Write(R"(
robot:
  urdf: ../models/tiago.urdf
  tool_frame: gripper_tip
  start: [0, 0, 0, 0.15, 0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0]
  fold: [0.1, 0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0]
part: {mesh: part.stl, pose: {xyz: [1.2, 0.1, 0.3], rpy: [0.1, 0.2, 0.3]}, scale: 0.001}
tasks: {file: /abs/tasks.csv, kind: pose}
obstacles:
  - {box: [0.75, 1.0, 0.5], pose: {xyz: [0.1, 0, 0.375]}, name: stand}
  - {mesh: fixture.obj, pose: {xyz: [2, 1, 0], quat: [0, 0, 0, 2]}, scale: 2}
tool: {standoff: 0.07}
metric: {k_tasks: 0.4, k_config: 1.5, k_base: 0.25, arm: l2, calibration: cal.yaml}
isodata: {k_init: 6, n_min: 2, i_max: 30, sigma_max: 0.3, l_min: 0.1, p_max: 3, alpha: 0.25}
n_config: 3
seed: 18446744073709551615
planner: {ik_branches: 2, time_limit_s: 5.5, threads: 2}
)");
  const Scene dut = LoadScene(path);
  EXPECT_EQ(dut.file, path);
  EXPECT_EQ(dut.robot.urdf, dir_ / "../models/tiago.urdf");
  EXPECT_EQ(dut.robot.tool_frame, "gripper_tip");
  ASSERT_EQ(dut.robot.start.size(), 11u);
  EXPECT_DOUBLE_EQ(dut.robot.start[3], 0.15);
  ASSERT_EQ(dut.robot.fold.size(), 8u);
  EXPECT_DOUBLE_EQ(dut.robot.fold[0], 0.1);
  EXPECT_EQ(dut.part.mesh, dir_ / "part.stl");
  EXPECT_DOUBLE_EQ(dut.part.scale, 0.001);
  EXPECT_TRUE(dut.part.X_WP.translation().isApprox(Eigen::Vector3d(1.2, 0.1, 0.3)));
  // URDF rpy: R = Rz(0.3)·Ry(0.2)·Rx(0.1).
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  EXPECT_TRUE(dut.part.X_WP.linear().isApprox(R, 1e-12));
  EXPECT_EQ(dut.tasks.file, fs::path("/abs/tasks.csv"));
  EXPECT_EQ(dut.tasks.kind, TaskKind::kPose);
  ASSERT_EQ(dut.obstacles.size(), 2u);
  EXPECT_EQ(dut.obstacles[0].shape, Obstacle::Shape::kBox);
  EXPECT_EQ(dut.obstacles[0].name, "stand");
  EXPECT_TRUE(dut.obstacles[0].size_m.isApprox(Eigen::Vector3d(0.75, 1.0, 0.5)));
  EXPECT_DOUBLE_EQ(dut.obstacles[0].X_WO.translation().z(), 0.375);
  EXPECT_EQ(dut.obstacles[1].shape, Obstacle::Shape::kMesh);
  EXPECT_EQ(dut.obstacles[1].name, "obstacle_1");
  EXPECT_EQ(dut.obstacles[1].mesh, dir_ / "fixture.obj");
  EXPECT_DOUBLE_EQ(dut.obstacles[1].scale, 2.0);
  // quat [0, 0, 0, 2] is normalised: a half turn about z.
  EXPECT_TRUE(dut.obstacles[1].X_WO.linear().isApprox(
      Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
  EXPECT_DOUBLE_EQ(dut.tool.standoff_m, 0.07);
  EXPECT_DOUBLE_EQ(dut.metric.k_tasks, 0.4);
  EXPECT_DOUBLE_EQ(dut.metric.k_config, 1.5);
  EXPECT_DOUBLE_EQ(dut.metric.k_base, 0.25);
  EXPECT_EQ(dut.metric.arm, ArmMetric::kL2);
  EXPECT_EQ(dut.metric.rotation, RotationDistance::kFull);  // follows kind: pose
  EXPECT_EQ(dut.metric.calibration, dir_ / "cal.yaml");
  EXPECT_EQ(dut.isodata.k_init, 6);
  EXPECT_EQ(dut.isodata.n_min, 2);
  EXPECT_EQ(dut.isodata.i_max, 30);
  EXPECT_DOUBLE_EQ(dut.isodata.sigma_max_m, 0.3);
  EXPECT_DOUBLE_EQ(dut.isodata.l_min_m, 0.1);
  EXPECT_EQ(dut.isodata.p_max, 3);
  EXPECT_DOUBLE_EQ(dut.isodata.alpha, 0.25);
  EXPECT_EQ(dut.n_config, 3);
  EXPECT_EQ(dut.seed, 18446744073709551615ull);
  EXPECT_EQ(dut.planner.ik_branches, 2);
  EXPECT_DOUBLE_EQ(dut.planner.time_limit_s, 5.5);
  EXPECT_EQ(dut.planner.threads, 2);
}

TEST_F(SceneTest, MinimalSceneGetsTheDocumentedDefaults) {
  const Scene dut = LoadScene(Write(kMinimal));
  const Scene defaults;
  EXPECT_EQ(dut.robot.tool_frame, "tool_tip");
  EXPECT_TRUE(dut.robot.start.empty());
  EXPECT_TRUE(dut.robot.fold.empty());
  EXPECT_TRUE(dut.part.X_WP.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(dut.part.scale, 1.0);
  EXPECT_EQ(dut.tasks.kind, TaskKind::kAxis);
  EXPECT_EQ(dut.metric.rotation, RotationDistance::kAxis);
  EXPECT_TRUE(dut.obstacles.empty());
  EXPECT_EQ(dut.tool.standoff_m, 0.02);  // of the working point (planner/robot/tool.h)
  EXPECT_EQ(dut.metric.k_config, defaults.metric.k_config);
  EXPECT_EQ(dut.metric.arm, ArmMetric::kMax);
  EXPECT_TRUE(dut.metric.calibration.empty());
  EXPECT_EQ(dut.isodata.k_init, defaults.isodata.k_init);
  EXPECT_EQ(dut.isodata.n_min, 1);
  EXPECT_EQ(dut.n_config, 2);
  EXPECT_EQ(dut.seed, 1u);
  EXPECT_EQ(dut.planner.ik_branches, 1);
}

TEST_F(SceneTest, ExplicitRotationOverridesTheKindDefault) {
  const Scene dut = LoadScene(Write(std::string(kMinimal) + "metric: {rotation: full}\n"));
  EXPECT_EQ(dut.tasks.kind, TaskKind::kAxis);
  EXPECT_EQ(dut.metric.rotation, RotationDistance::kFull);
}

TEST_F(SceneTest, UnknownKeysNameTheKeyPathTheFileAndTheLine) {
  EXPECT_TRUE(Matches(
      ErrorOf("robot: {urdf: r.urdf}\npart:\n  mesh: p.stl\n  colour: red\ntasks: {file: t.csv}\n"),
      R"(scene\.yaml:4: unknown key 'part\.colour')"));
  EXPECT_TRUE(
      Matches(ErrorOf(std::string(kMinimal) + "sed: 3\n"), R"(scene\.yaml:5: unknown key 'sed')"));
  EXPECT_TRUE(Matches(
      ErrorOf(std::string(kMinimal) + "obstacles:\n  - {box: [1, 1, 1], pos: {xyz: [0, 0, 0]}}\n"),
      R"(scene\.yaml:[0-9]+: unknown key 'obstacles\[0\]\.pos')"));
  EXPECT_TRUE(Matches(
      ErrorOf("robot: {urdf: r.urdf}\npart: {mesh: p.stl, pose: {xyz: [0, 0, 0], ypr: [0, 0, 0]}}\n"
              "tasks: {file: t.csv}\n"),
      R"(unknown key 'part\.pose\.ypr')"));
}

TEST_F(SceneTest, MissingRequiredKeysAreNamed) {
  EXPECT_TRUE(Matches(ErrorOf("part: {mesh: p.stl}\ntasks: {file: t.csv}\n"),
                      R"(scene\.yaml.*missing required key 'robot')"));
  EXPECT_TRUE(
      Matches(ErrorOf("robot: {tool_frame: x}\npart: {mesh: p.stl}\ntasks: {file: t.csv}\n"),
              R"(scene\.yaml:1: missing required key 'robot\.urdf')"));
  EXPECT_TRUE(Matches(ErrorOf("robot: {urdf: r}\npart: {mesh: p.stl}\ntasks: {kind: axis}\n"),
                      R"(missing required key 'tasks\.file')"));
}

TEST_F(SceneTest, WrongTypesNameTheFieldAndWhatWasFound) {
  EXPECT_TRUE(Matches(ErrorOf(std::string(kMinimal) + "n_config: two\n"),
                      R"(scene\.yaml:5: field 'n_config': expected an integer.*found 'two')"));
  EXPECT_TRUE(Matches(ErrorOf(std::string(kMinimal) + "isodata: {sigma_max: [1]}\n"),
                      R"(field 'isodata\.sigma_max': expected a number, found a list of 1)"));
  EXPECT_TRUE(Matches(
      ErrorOf("robot: {urdf: r}\npart: {mesh: p.stl, pose: {xyz: [1, 2]}}\ntasks: {file: t}\n"),
      R"(field 'part\.pose\.xyz': expected a list of 3 numbers, found a list of 2)"));
  EXPECT_TRUE(
      Matches(ErrorOf("robot: {urdf: r, start: [0, a]}\npart: {mesh: p}\ntasks: {file: t}\n"),
              R"(field 'robot\.start\[1\]': expected a number, found 'a')"));
  EXPECT_TRUE(Matches(ErrorOf(std::string(kMinimal) + "metric: {arm: L3}\n"),
                      R"(field 'metric\.arm': expected 'max' or 'l2', found 'L3')"));
  EXPECT_TRUE(Matches(ErrorOf("robot: {urdf: r}\npart: {mesh: p}\ntasks: {file: t, kind: 6dof}\n"),
                      R"(field 'tasks\.kind': expected 'axis' or 'pose', found '6dof')"));
  EXPECT_TRUE(Matches(ErrorOf("robot: r.urdf\npart: {mesh: p}\ntasks: {file: t}\n"),
                      R"(field 'robot': expected a map, found 'r\.urdf')"));
  EXPECT_TRUE(Matches(ErrorOf(std::string(kMinimal) + "seed: -1\n"),
                      R"(field 'seed': expected a non-negative integer, found '-1')"));
}

TEST_F(SceneTest, OutOfRangeAndNonFiniteValuesAreRejected) {
  EXPECT_TRUE(Matches(ErrorOf("robot: {urdf: r}\npart: {mesh: p, scale: 0}\ntasks: {file: t}\n"),
                      R"(field 'part\.scale': expected a number in \(0, inf\), found '0')"));
  EXPECT_TRUE(Matches(ErrorOf(std::string(kMinimal) + "tool: {standoff: -0.01}\n"),
                      R"(field 'tool\.standoff': expected a number in \[0, inf\))"));
  EXPECT_TRUE(Matches(ErrorOf(std::string(kMinimal) + "isodata: {k_init: 0}\n"),
                      R"(field 'isodata\.k_init': expected an integer in \[1, )"));
  EXPECT_TRUE(Matches(ErrorOf(std::string(kMinimal) + "isodata: {alpha: 1}\n"),
                      R"(field 'isodata\.alpha': expected a number in \(0, 1\))"));
  EXPECT_TRUE(Matches(ErrorOf(std::string(kMinimal) + "metric: {k_config: .nan}\n"),
                      R"(field 'metric\.k_config': expected a finite number, found '\.nan')"));
  EXPECT_TRUE(Matches(ErrorOf(std::string(kMinimal) + "obstacles:\n  - {box: [1, 0, 1]}\n"),
                      R"(field 'obstacles\[0\]\.box': expected 3 positive side lengths)"));
  EXPECT_TRUE(Matches(
      ErrorOf("robot: {urdf: r}\npart: {mesh: p, pose: {quat: [0, 0, 0, 0]}}\ntasks: {file: t}\n"),
      R"(field 'part\.pose\.quat': expected a non-zero quaternion)"));
}

TEST_F(SceneTest, InconsistentChoicesAreRejected) {
  EXPECT_TRUE(Matches(ErrorOf(std::string(kMinimal) + "obstacles:\n  - {pose: {xyz: [0, 0, 0]}}\n"),
                      R"(field 'obstacles\[0\]': expected a 'box' or a 'mesh' key)"));
  EXPECT_TRUE(
      Matches(ErrorOf(std::string(kMinimal) + "obstacles:\n  - {box: [1, 1, 1], mesh: m.stl}\n"),
              R"(expected either 'box' or 'mesh', found both)"));
  EXPECT_TRUE(Matches(
      ErrorOf("robot: {urdf: r}\npart: {mesh: p, pose: {rpy: [0, 0, 0], quat: [1, 0, 0, 0]}}\n"
              "tasks: {file: t}\n"),
      R"(expected either 'rpy' or 'quat', found both)"));
  EXPECT_TRUE(Matches(ErrorOf(std::string(kMinimal) + "obstacles: {box: [1, 1, 1]}\n"),
                      R"(field 'obstacles': expected a list of obstacles, found a map)"));
}

TEST_F(SceneTest, DuplicateKeysAreRejected) {
  EXPECT_TRUE(Matches(ErrorOf(std::string(kMinimal) + "seed: 1\nseed: 2\n"),
                      R"(scene\.yaml:6: duplicate key 'seed')"));
}

TEST_F(SceneTest, BrokenFilesNameTheFile) {
  EXPECT_TRUE(Matches(ErrorOf("robot: {urdf: [\n"), R"(scene\.yaml:[0-9]+: invalid YAML)"));
  EXPECT_TRUE(Matches(ErrorOf(""), R"(scene\.yaml: empty scene file)"));
  EXPECT_TRUE(Matches(ErrorOf("- a\n- b\n"), R"(scene\.yaml: expected a map)"));
  try {
    LoadScene(dir_ / "missing.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace manitour::scene
