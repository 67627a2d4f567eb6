// manitour robot check as a library call (sim/robot_check.h), on the TIAGo and on the vendor-like
// fixture of tests/data/vendor_robot/.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/robot/model_info.h"
#include "sim/robot_check.h"

namespace manitour::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kSource(MANITOUR_SOURCE_DIR);
const std::string kTiago = (kSource / "models" / "tiago" / "tiago.urdf").string();
const std::string kVendor =
    (kSource / "tests" / "data" / "vendor_robot" / "vendor_arm.urdf").string();

const CheckedJoint* Find(const std::vector<CheckedJoint>& joints, const std::string& name) {
  for (const auto& j : joints) {
    if (j.name == name) return &j;
  }
  return nullptr;
}

TEST(RobotCheckTest, TiagoChainLimitsToolFrameAndNoContactAtHome) {
  RobotCheckOptions o;
  o.urdf_path = kTiago;
  const RobotCheckResult r = CheckRobot(o);
  EXPECT_EQ(r.tool_frame, "tool_tip");
  EXPECT_EQ(r.tool_frame_source, "metadata");
  EXPECT_EQ(r.base_joints, (std::vector<std::string>{"base_x", "base_y", "base_yaw"}));
  ASSERT_EQ(r.chain.size(), 8u);  // torso + 7 arm joints
  EXPECT_EQ(r.chain.front().name, "torso_lift_joint");
  EXPECT_EQ(r.chain.front().type, "prismatic");
  const CheckedJoint* arm6 = Find(r.chain, "arm_6_joint");
  ASSERT_NE(arm6, nullptr);
  EXPECT_NEAR(arm6->upper, 1.413717, 1e-6);  // wrist-2017 (models/README.md)
  EXPECT_GT(arm6->velocity, 0.0);
  EXPECT_NE(Find(r.off_chain, "head_1_joint"), nullptr);
  EXPECT_EQ(Find(r.off_chain, "arm_1_joint"), nullptr);
  EXPECT_EQ(r.pose, "home");
  EXPECT_GT(r.disabled_pairs, 50);
  EXPECT_TRUE(r.repaired_inertia_links.empty());
  EXPECT_TRUE(r.contacts.empty()) << ContactsAsDisabledPairsYaml(r);
}

TEST(RobotCheckTest, VendorRobotContactAtHomeIsACandidateInTheDisabledPairsFormat) {
  RobotCheckOptions o;
  o.urdf_path = kVendor;
  const RobotCheckResult r = CheckRobot(o);
  ASSERT_EQ(r.chain.size(), 4u);
  EXPECT_EQ(r.chain[0].name, "shoulder_joint");
  EXPECT_EQ(r.chain[3].name, "wrist_joint");
  EXPECT_EQ(r.tool_frame, "tool_tip");
  EXPECT_EQ(r.repaired_inertia_links.size(), 4u);
  EXPECT_EQ(r.pose, "home");
  ASSERT_EQ(r.contacts.size(), 1u) << ContactsAsDisabledPairsYaml(r);
  EXPECT_EQ(r.contacts[0].link_a, "base_link");
  EXPECT_EQ(r.contacts[0].link_b, "upper_arm_link");
  EXPECT_NEAR(r.contacts[0].depth_m, 0.02, 0.003);
  // The candidates are a valid disabled-pairs file; with it the pose is free.
  const fs::path pairs = fs::temp_directory_path() / "manitour_robot_check_pairs.yaml";
  WriteFileAtomic(pairs, ContactsAsDisabledPairsYaml(r));
  const auto read = robot::LoadDisabledCollisions(pairs);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_TRUE(robot::IsDisabled(read, "upper_arm_link", "base_link"));
  o.pairs_path = pairs.string();
  const RobotCheckResult again = CheckRobot(o);
  EXPECT_TRUE(again.contacts.empty());
  EXPECT_EQ(again.disabled_pairs, 1);
  fs::remove(pairs);
}

TEST(RobotCheckTest, WithoutMetadataTheLongestChainEndIsTheGuessedToolFrame) {
  const fs::path dir = fs::temp_directory_path() / "manitour_robot_check_guess";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string urdf = ReadFile(kVendor);
  const std::string tool = "  <joint name=\"tool_joint\"";
  urdf = urdf.substr(0, urdf.find(tool)) + "</robot>\n";  // no tool_tip link
  WriteFileAtomic(dir / "arm.urdf", urdf);
  RobotCheckOptions o;
  o.urdf_path = (dir / "arm.urdf").string();
  o.package_path = {(kSource / "tests" / "data" / "vendor_robot" / "ros_ws" / "src").string()};
  const RobotCheckResult r = CheckRobot(o);
  EXPECT_EQ(r.tool_frame, "wrist_link");
  EXPECT_EQ(r.tool_frame_source, "guessed");
  EXPECT_EQ(r.pose, "neutral");
  EXPECT_EQ(r.chain.size(), 4u);
  fs::remove_all(dir);
}

TEST(RobotCheckTest, UnknownToolFrameOrPoseIsAnInputError) {
  RobotCheckOptions o;
  o.urdf_path = kVendor;
  o.tool_frame = "no_such_link";
  EXPECT_THROW(CheckRobot(o), InputError);
  o.tool_frame = "";
  o.pose = "no_such_pose";
  EXPECT_THROW(CheckRobot(o), InputError);
}

}  // namespace
}  // namespace manitour::sim
