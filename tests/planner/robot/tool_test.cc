// The tool's working point (issue 11): the robot's metadata places it, scene standoffs are measured
// from it, and the links that belong to the tool are known.
#include "planner/robot/tool.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "planner/common/error.h"
#include "planner/robot/kinematics.h"
#include "planner/robot/model_info.h"
#include "tests/support/regex.h"

namespace manitour::robot {
namespace {

namespace fs = std::filesystem;
const fs::path kTiagoDir = fs::path(MANITOUR_SOURCE_DIR) / "models" / "tiago";

using manitour::testing::Matches;

// A two-joint arm with a flange and a drill whose tip is a link 0.15 m along the flange's X axis,
// and a camera beside the tip.
const char* kDrillUrdf = R"(<?xml version="1.0"?>
<robot name="drill">
  <link name="root"/><link name="l1"/><link name="l2"/><link name="flange"/><link name="drill_tip"/>
  <link name="side"/>
  <joint name="j1" type="revolute"><parent link="root"/><child link="l1"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="10"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="2" effort="10"/></joint>
  <joint name="flange_joint" type="fixed"><parent link="l2"/><child link="flange"/>
    <origin xyz="0.4 0 0" rpy="0 0.3 0"/></joint>
  <joint name="tip_joint" type="fixed"><parent link="flange"/><child link="drill_tip"/>
    <origin xyz="0.15 0 0"/></joint>
  <joint name="side_joint" type="fixed"><parent link="flange"/><child link="side"/>
    <origin xyz="0.15 0.02 0"/></joint>
</robot>)";

ModelInfo DrillInfo(const std::string& working_link, double offset) {
  ModelInfo info;
  info.tool_frame = "flange";
  info.tool.given = true;
  info.tool.working_link = working_link;
  info.tool.working_offset_m = offset;
  return info;
}

RobotModel DrillModel(const std::string& tool_frame) {
  RobotModelOptions o;
  o.tool_frame = tool_frame;
  o.fixed_base = true;
  return RobotModel::FromUrdfString(kDrillUrdf, o, "drill.urdf");
}

TEST(ToolTest, TiagoWorkingPointIsTheClosedFingertips) {
  const ModelInfo info = LoadModelInfo(kTiagoDir / "tiago.yaml");
  ASSERT_TRUE(info.tool.given);
  EXPECT_DOUBLE_EQ(info.tool.working_offset_m, 0.10);
  EXPECT_GT(info.tool.length_m, info.tool.working_offset_m);
  const RobotModel model = RobotModel::FromUrdfFile(info.urdf);
  EXPECT_DOUBLE_EQ(WorkingPointOffset(model, &info), 0.10);
  // The bundled scenes' 0.02 m from the fingertips is exactly the 0.12 m from tool_tip they had.
  EXPECT_EQ(ToolFrameStandoff(0.02, model, &info), 0.12);
  EXPECT_EQ(ToolFrameStandoff(kDefaultWorkingStandoff, model, &info), 0.12);
}

TEST(ToolTest, WithoutMetadataTheWorkingPointIsTheToolFrame) {
  const RobotModel model = RobotModel::FromUrdfFile(kTiagoDir / "tiago.urdf");
  EXPECT_EQ(WorkingPointOffset(model, nullptr), 0.0);
  EXPECT_EQ(ToolFrameStandoff(0.05, model, nullptr), 0.05);
  ModelInfo no_tool;  // metadata without a tool: block
  EXPECT_EQ(ToolFrameStandoff(0.05, model, &no_tool), 0.05);
}

TEST(ToolTest, OffsetIsExpressedInTheToolFrameTheSceneNames) {
  // A scene that names gripper_grasping_frame (same pose as tool_tip) keeps the fingertips' offset.
  const ModelInfo info = LoadModelInfo(kTiagoDir / "tiago.yaml");
  RobotModelOptions o;
  o.tool_frame = "gripper_grasping_frame";
  const RobotModel model = RobotModel::FromUrdfFile(info.urdf, o);
  EXPECT_NEAR(WorkingPointOffset(model, &info), 0.10, 1e-12);
  // gripper_link's X axis is not the approach: the working point is off its axis.
  o.tool_frame = "gripper_link";
  const RobotModel side = RobotModel::FromUrdfFile(info.urdf, o);
  EXPECT_THROW(WorkingPointOffset(side, &info), InputError);
}

TEST(ToolTest, WorkingLinkOriginGivesTheOffset) {
  const RobotModel model = DrillModel("flange");
  const ModelInfo tip = DrillInfo("drill_tip", 0), side = DrillInfo("side", 0),
                  unknown = DrillInfo("no_such_link", 0), along = DrillInfo("", 0.15);
  EXPECT_NEAR(WorkingPointOffset(model, &tip), 0.15, 1e-12);
  EXPECT_NEAR(ToolFrameStandoff(0.01, model, &tip), 0.16, 1e-12);
  // As an offset along the metadata's frame, seen from a tool frame at the tip: 0.
  EXPECT_NEAR(WorkingPointOffset(DrillModel("drill_tip"), &along), 0.0, 1e-12);
  try {
    WorkingPointOffset(model, &side);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Matches(e.what(), "working point \\(side\\) is not on the X axis")) << e.what();
  }
  EXPECT_THROW(WorkingPointOffset(model, &unknown), InputError);
}

TEST(ToolTest, ToolLinksAreThoseMovingRigidlyWithTheToolFrame) {
  const RobotModel model = RobotModel::FromUrdfFile(kTiagoDir / "tiago.urdf");
  for (const char* link : {"gripper_link", "gripper_left_finger_link", "gripper_right_finger_link",
                           "tool_tip", "arm_7_link"}) {
    EXPECT_TRUE(IsToolLink(model, link)) << link;
  }
  for (const char* link :
       {"arm_6_link", "arm_4_link", "head_2_link", "base_link", "no_such_link"}) {
    EXPECT_FALSE(IsToolLink(model, link)) << link;
  }
}

TEST(ToolTest, MalformedToolBlockIsAnErrorNamingTheLineAndKey) {
  const fs::path dir = fs::temp_directory_path() / "manitour_tool_test";
  fs::create_directories(dir);
  const fs::path file = dir / "robot.yaml";
  const auto error_of = [&](const std::string& text) -> std::string {
    std::ofstream(file) << text;
    try {
      LoadModelInfo(file);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_TRUE(Matches(error_of("urdf: r.urdf\ntool:\n  working_point: {offset: -0.1}\n"),
                      "robot\\.yaml:3: tool\\.working_point\\.offset: expected a number >= 0"));
  EXPECT_TRUE(Matches(error_of("urdf: r.urdf\ntool: {working_point: {tip: 0.1}}\n"),
                      "robot\\.yaml:2: tool\\.working_point: unknown key 'tip'"));
  EXPECT_TRUE(Matches(error_of("urdf: r.urdf\ntool: {lenght: 0.2}\n"),
                      "robot\\.yaml:2: unknown key 'tool\\.lenght'"));
  EXPECT_TRUE(Matches(error_of("urdf: r.urdf\ntool: {length: .nan}\n"), "tool\\.length: expected"));
  std::ofstream(file) << "urdf: r.urdf\ntool: {working_point: {link: drill_tip}, length: 0.3}\n";
  const ModelInfo info = LoadModelInfo(file);
  EXPECT_EQ(info.tool.working_link, "drill_tip");
  EXPECT_DOUBLE_EQ(info.tool.length_m, 0.3);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace manitour::robot
