#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "planner/common/error.h"
#include "planner/robot/kinematics.h"
#include "planner/robot/model_info.h"
#include "tests/support/regex.h"

namespace manitour::robot {
namespace {

using manitour::testing::Matches;

namespace fs = std::filesystem;
const fs::path kTiagoDir = fs::path(MANITOUR_SOURCE_DIR) / "models" / "tiago";

TEST(ModelInfoTest, TiagoMetadataLoadsAndHomeIsTheReferencePose) {
  const ModelInfo info = LoadModelInfo(kTiagoDir / "tiago.yaml");
  EXPECT_EQ(info.tool_frame, "tool_tip");
  EXPECT_TRUE(fs::exists(info.urdf));
  EXPECT_TRUE(fs::exists(info.collision));
  EXPECT_EQ(info.base_joints, (std::vector<std::string>{"base_x", "base_y", "base_yaw"}));
  const RobotModel model = RobotModel::FromUrdfFile(info.urdf);
  const Eigen::VectorXd home = NamedPose(model, info, "home");
  EXPECT_TRUE(model.WithinLimits(home));
  KinematicsData data(model);
  const Eigen::Vector3d p = ToolPose(model, home, &data).translation();
  EXPECT_LT((p - Eigen::Vector3d(0.14117, 0.16832, 0.76942)).norm(), 1e-4);
  for (const auto& [name, joints] : info.named_poses) {
    EXPECT_TRUE(model.WithinLimits(NamedPose(model, info, name))) << name;
  }
  EXPECT_THROW(NamedPose(model, info, "no_such_pose"), InputError);
}

TEST(ModelInfoTest, TiagoDisabledPairsNameRealLinksAndIncludeTheSrdfPairs) {
  const std::vector<DisabledCollision> pairs =
      LoadDisabledCollisions(kTiagoDir / "tiago.collision.yaml");
  const RobotModel model = RobotModel::FromUrdfFile(kTiagoDir / "tiago.urdf");
  ASSERT_GT(pairs.size(), 50u);
  for (const DisabledCollision& p : pairs) {
    EXPECT_GE(model.LinkIndex(p.link_a), 0) << p.link_a;
    EXPECT_GE(model.LinkIndex(p.link_b), 0) << p.link_b;
    EXPECT_NE(p.link_a, p.link_b);
  }
  EXPECT_TRUE(IsDisabled(pairs, "gripper_right_finger_link", "gripper_left_finger_link"));
  EXPECT_TRUE(IsDisabled(pairs, "torso_lift_link", "arm_1_link"));
  EXPECT_TRUE(IsDisabled(pairs, "arm_5_link", "gripper_link"));
  // Pairs the SRDF keeps checking.
  EXPECT_FALSE(IsDisabled(pairs, "arm_4_link", "torso_lift_link"));
  EXPECT_FALSE(IsDisabled(pairs, "gripper_link", "base_link"));
  EXPECT_FALSE(IsDisabled(pairs, "arm_3_link", "head_2_link"));
}

TEST(ModelInfoTest, UnknownKeyIsAnErrorNamingFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / "manitour_model_info_test";
  fs::create_directories(dir);
  const fs::path file = dir / "robot.yaml";
  std::ofstream(file) << "urdf: robot.urdf\ntool_frme: tip\n";
  try {
    LoadModelInfo(file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Matches(e.what(), "robot\\.yaml:2: unknown key 'tool_frme'")) << e.what();
  }
  std::ofstream(file) << "disabled_collisions:\n  - [a]\n";
  EXPECT_THROW(LoadDisabledCollisions(file), InputError);
  fs::remove_all(dir);
}

TEST(ModelInfoTest, DisabledPairsRefuseUnknownKeysAndMalformedPairsWithFileAndLine) {
  auto error_of = [](const std::string& text) {
    try {
      ParseDisabledCollisions(text, "c.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  {
    const std::string m = error_of("robot: r\ndisabled_colisions:\n  - [a, b]\n");
    EXPECT_TRUE(Matches(m, "^c\\.yaml:2: unknown key 'disabled_colisions'$")) << m;
  }
  EXPECT_TRUE(Matches(error_of("disabled_collisions:\n  - [a, b]\n  - [a]\n"),
                      "^c\\.yaml:3: field 'disabled_collisions\\[1\\]': expected a disabled pair"));
  {
    const std::string m = error_of("disabled_collisions:\n  - [a, b, c, d]\n");
    EXPECT_TRUE(Matches(m, "^c\\.yaml:2: field 'disabled_collisions\\[0\\]'")) << m;
  }
  EXPECT_TRUE(Matches(
      error_of("disabled_collisions:\n  - [a, [b]]\n"),
      "^c\\.yaml:2: field 'disabled_collisions\\[0\\]\\[1\\]': expected a non-empty string"));
  EXPECT_TRUE(Matches(
      error_of("disabled_collisions:\n  - [a, b, sometimes]\n"),
      "^c\\.yaml:2: field 'disabled_collisions\\[0\\]\\.reason': expected 'rigid', 'adjacent'"));
  {
    const std::string m = error_of("disabled_collisions:\n  - [a, a]\n");
    EXPECT_TRUE(Matches(m, "expected two different links, found 'a' twice")) << m;
  }
  {
    const std::string m = error_of("disabled_collisions:\n  - {link1: a, link3: b}\n");
    EXPECT_TRUE(Matches(m, "^c\\.yaml:2: unknown key 'disabled_collisions\\[0\\]\\.link3'")) << m;
  }
  {
    const std::string m = error_of("? [x]\n: 1\n");
    EXPECT_TRUE(Matches(m, "^c\\.yaml:1: unknown key '\\?'")) << m;
  }
  {
    const std::string m = error_of("disabled_collisions: [a, b\n");
    EXPECT_TRUE(Matches(m, "^c\\.yaml:[0-9]+: invalid YAML")) << m;
  }
  // The accepted forms: a map with the list, the list alone, pairs as lists or maps.
  EXPECT_EQ(
      ParseDisabledCollisions(
          "robot: r\ndisabled_collisions:\n  - [a, b, never]\n  - {link1: c, link2: d}\n", "c.yaml")
          .size(),
      2u);
  EXPECT_EQ(ParseDisabledCollisions("- [a, b]\n", "c.yaml").size(), 1u);
}

// A map or a list where a name or a number is expected, as a value or as a key: one line naming
// the file, the line and the field, never yaml-cpp's "bad conversion".
TEST(ModelInfoTest, NonScalarWhereAScalarIsExpectedNamesTheFileLineAndField) {
  const fs::path dir =
      fs::temp_directory_path() / ("manitour_model_info_nonscalar_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "robot.yaml";
  const auto error_of = [&](const std::string& text) -> std::string {
    std::ofstream(file) << text;
    try {
      LoadModelInfo(file);
    } catch (const InputError& e) {
      return e.what();
    } catch (const std::exception& e) {
      return std::string("not an InputError: ") + e.what();
    }
    return "";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"urdf: {a: 1}\n", "/robot\\.yaml:1: urdf: expected a string, found a map$"},
      {"urdf: r.urdf\ntool_frame: [a, b]\n",
       "/robot\\.yaml:2: tool_frame: expected a string, found a list of 2$"},
      {"urdf: r.urdf\n[a, b]: x\n", "/robot\\.yaml:2: expected a key name, found a list of 2$"},
      {"urdf: r.urdf\n{a: 1}: x\n", "/robot\\.yaml:2: expected a key name, found a map$"},
      {"urdf: r.urdf\nnamed_poses: {[a]: {j: 1}}\n",
       "/robot\\.yaml:2: named_poses: expected a key name, found a list of 1$"},
      {"urdf: r.urdf\nnamed_poses:\n  home: {{j: 1}: 0.5}\n",
       "/robot\\.yaml:3: named_poses\\.home: expected a key name, found a map$"},
      {"urdf: r.urdf\nnamed_poses:\n  home: {j: [1, 2]}\n",
       "/robot\\.yaml:3: named_poses\\.home\\.j: expected a number, found a list of 2$"},
      {"urdf: r.urdf\ntool: {[x]: 1}\n",
       "/robot\\.yaml:2: tool: expected a key name, found a list of 1$"},
      {"urdf: r.urdf\ntool: {working_point: {[o]: 1}}\n",
       "/robot\\.yaml:2: tool\\.working_point: expected a key name, found a list of 1$"},
      {"urdf: r.urdf\ntool: {length: {m: 1}}\n",
       "/robot\\.yaml:2: tool\\.length: expected a number, found a map$"},
      {"urdf: r.urdf\ninertia: [repair]\n",
       "/robot\\.yaml:2: inertia: expected a string, found a list of 1$"},
      {"urdf: r.urdf\nbase_joints: [a, {b: 1}, c]\n",
       "/robot\\.yaml:2: base_joints: expected a string, found a map$"},
      {"urdf: r.urdf\npackage_path: [a, [b]]\n",
       "/robot\\.yaml:2: package_path: expected a string, found a list of 1$"},
  };
  for (const auto& [text, pattern] : cases) {
    const std::string m = error_of(text);
    EXPECT_TRUE(Matches(m, pattern.c_str())) << text << "\n -> " << m;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace manitour::robot
