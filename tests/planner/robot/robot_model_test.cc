#include "planner/robot/robot_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "planner/common/error.h"
#include "tests/support/regex.h"

namespace manitour::robot {
namespace {

using manitour::testing::Matches;

const std::string kTiagoUrdf = std::string(MANITOUR_SOURCE_DIR) + "/models/tiago/tiago.urdf";

// A generic 6-joint arm without torso: revolute, continuous and fixed joints.
const char* kSixAxisUrdf = R"(<?xml version="1.0"?>
<robot name="six">
  <link name="root"/>
  <link name="l1"/><link name="l2"/><link name="l3"/><link name="l4"/><link name="l5"/><link name="l6"/>
  <link name="flange"/><link name="camera"/>
  <joint name="j1" type="revolute"><parent link="root"/><child link="l1"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="10"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="2" effort="10"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="2" effort="10"/></joint>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/>
    <origin xyz="0.3 0 0" rpy="0.1 0.2 0.3"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" velocity="3" effort="5"/></joint>
  <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/>
    <origin xyz="0.05 0 0"/><axis xyz="0 0.6 0.8"/><limit lower="-2" upper="2" velocity="3" effort="5"/></joint>
  <joint name="j6" type="continuous"><parent link="l5"/><child link="l6"/>
    <origin xyz="0.05 0 0"/><axis xyz="1 0 0"/><limit velocity="4" effort="5"/></joint>
  <joint name="flange_joint" type="fixed"><parent link="l6"/><child link="flange"/><origin xyz="0.1 0 0"/></joint>
  <joint name="camera_joint" type="fixed"><parent link="l3"/><child link="camera"/><origin xyz="0 0.1 0"/></joint>
</robot>)";

TEST(RobotModelTest, TiagoHasTheAgreedJointLayout) {
  const RobotModel dut = RobotModel::FromUrdfFile(kTiagoUrdf);
  const std::vector<std::string> expected = {
      "base_x",      "base_y",      "base_yaw",    "torso_lift_joint", "arm_1_joint", "arm_2_joint",
      "arm_3_joint", "arm_4_joint", "arm_5_joint", "arm_6_joint",      "arm_7_joint"};
  EXPECT_EQ(dut.joint_names(), expected);
  EXPECT_EQ(dut.num_q(), 11);
  EXPECT_EQ(dut.num_base_joints(), 3);
  EXPECT_EQ(dut.name(), "tiago");
  EXPECT_EQ(dut.joints()[3].type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(dut.joints()[3].upper, 0.35);
  EXPECT_DOUBLE_EQ(dut.joints()[9].lower, -1.413717);
  EXPECT_DOUBLE_EQ(dut.joints()[4].velocity, 1.95);
  EXPECT_TRUE(dut.joints()[2].continuous);
  EXPECT_GE(dut.LinkIndex("head_2_link"), 0);
  EXPECT_GE(dut.LinkIndex("gripper_left_finger_link"), 0);
  EXPECT_EQ(dut.links()[dut.tool_link()].name, "tool_tip");
  // Head and finger joints are links, not chain joints.
  EXPECT_EQ(dut.JointIndex("head_1_joint"), -1);
  EXPECT_EQ(dut.links()[dut.LinkIndex("head_1_link")].q_index, -1);
  for (std::size_t i = 1; i < dut.links().size(); ++i) {
    EXPECT_LT(dut.links()[i].parent, static_cast<int>(i)) << "links must be stored parents first";
  }
}

TEST(RobotModelTest, FixedBaseDropsTheVirtualJoints) {
  RobotModelOptions options;
  options.fixed_base = true;
  options.tool_frame = "arm_tool_link";
  const RobotModel dut = RobotModel::FromUrdfFile(kTiagoUrdf, options);
  EXPECT_EQ(dut.num_q(), 8);
  EXPECT_EQ(dut.num_base_joints(), 0);
  EXPECT_EQ(dut.joint_names().front(), "torso_lift_joint");
}

TEST(RobotModelTest, LoadsAGenericSixAxisArm) {
  RobotModelOptions options;
  options.tool_frame = "flange";
  const RobotModel dut = RobotModel::FromUrdfString(kSixAxisUrdf, options);
  EXPECT_EQ(dut.num_q(), 9);
  EXPECT_EQ(dut.joint_names()[3], "j1");
  EXPECT_TRUE(dut.joints()[8].continuous);
  EXPECT_TRUE(std::isinf(dut.upper_limits()[8]));
  EXPECT_NEAR(dut.joints()[7].axis.norm(), 1.0, 1e-12);
  // The camera hangs off l3 and is kept as a link.
  EXPECT_GE(dut.LinkIndex("camera"), 0);
}

TEST(RobotModelTest, LimitsAndNeutral) {
  const RobotModel dut = RobotModel::FromUrdfFile(kTiagoUrdf);
  Eigen::VectorXd q = dut.Neutral();
  EXPECT_TRUE(dut.WithinLimits(q));
  q[6] = 1.2;  // arm_3 upper is 1.570796: fine
  EXPECT_TRUE(dut.WithinLimits(q));
  q[5] = 1.2;  // arm_2 upper is 1.090831
  EXPECT_FALSE(dut.WithinLimits(q));
  q[5] = std::nan("");
  EXPECT_FALSE(dut.WithinLimits(q));
}

TEST(RobotModelTest, UnknownToolFrameIsAnInputErrorNamingTheFrame) {
  RobotModelOptions options;
  options.tool_frame = "no_such_link";
  try {
    RobotModel::FromUrdfFile(kTiagoUrdf, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Matches(e.what(), "tiago\\.urdf: unknown tool frame 'no_such_link'")) << e.what();
  }
}

TEST(RobotModelTest, RevoluteWithoutLimitsIsAnInputErrorNamingTheJoint) {
  const std::string urdf = R"(<robot name="bad"><link name="a"/><link name="b"/>
    <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
    </robot>)";
  RobotModelOptions options;
  options.tool_frame = "b";
  try {
    RobotModel::FromUrdfString(urdf, options, "bad.urdf");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Matches(e.what(), "bad\\.urdf: .*(limit|elbow)")) << e.what();
  }
}

TEST(RobotModelTest, RevoluteWithEmptyRangeIsAnInputErrorNamingTheJoint) {
  const std::string urdf = R"(<robot name="bad"><link name="a"/><link name="b"/>
    <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit effort="1" velocity="1"/></joint></robot>)";
  RobotModelOptions options;
  options.tool_frame = "b";
  try {
    RobotModel::FromUrdfString(urdf, options, "bad.urdf");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Matches(e.what(), "bad\\.urdf: revolute joint 'elbow' has no position"))
        << e.what();
  }
}

TEST(RobotModelTest, HugeOrInfiniteLimitsAreAnInputErrorNamingTheJoint) {
  // ±1e308 would reach OMPL as an infinite extent ("The fraction of the extent must be larger than
  // 0").
  for (const std::string limit :
       {"lower=\"-1e308\" upper=\"1e308\" velocity=\"1\"",
        "lower=\"-1\" upper=\"1\" velocity=\"inf\"", "lower=\"-1\" upper=\"1\" velocity=\"nan\""}) {
    const std::string urdf = R"(<robot name="bad"><link name="a"/><link name="b"/>
      <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
      <limit effort="1" )" + limit +
                             R"(/></joint></robot>)";
    RobotModelOptions options;
    options.tool_frame = "b";
    try {
      RobotModel::FromUrdfString(urdf, options, "huge.urdf");
      FAIL() << "expected InputError for " << limit;
    } catch (const InputError& e) {
      EXPECT_TRUE(
          Matches(e.what(),
                  "^huge\\.urdf: (.*joint 'elbow': expected limits at most 1000 apart, found lower "
                  "= -1e\\+308"
                  "|not a valid URDF.*velocity value \\((inf|nan)\\) is not a valid float)"))
          << e.what();
    }
  }
}

TEST(RobotModelTest, DeeplyNestedXmlIsAnInputErrorNotAStackOverflow) {
  std::string urdf = "<robot name=\"r\">";
  for (int i = 0; i < 100000; ++i) urdf += "<link>";
  EXPECT_THROW(RobotModel::FromUrdfString(urdf, {}, "deep.urdf"), InputError);
}

// Found by the urdf fuzz target: urdfdom accepts these, and the link tree then loops (the planner
// failed an internal check; the MJCF conversion would recurse forever).
TEST(RobotModelTest, JointsThatMakeTheLinksLoopAreAnInputErrorNamingThem) {
  const std::string head =
      "<robot name=\"r\"><link name=\"base\"/><link name=\"l1\"/><link name=\"l2\"/>"
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>"
      "<joint name=\"j2\" type=\"fixed\"><parent link=\"l1\"/><child link=\"l2\"/></joint>";
  RobotModelOptions options;
  options.tool_frame = "l2";
  const auto error_of = [&](const std::string& urdf) -> std::string {
    try {
      RobotModel::FromUrdfString(urdf, options, "loop.urdf");
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error_of(head + "<joint name=\"j3\" type=\"fixed\"><parent link=\"l2\"/>"
                            "<child link=\"l2\"/></joint></robot>"),
            "loop.urdf: joint 'j3' joins link 'l2' to itself (expected a tree of links)");
  EXPECT_EQ(error_of(head + "<joint name=\"j3\" type=\"fixed\"><parent link=\"base\"/>"
                            "<child link=\"l2\"/></joint></robot>"),
            "loop.urdf: link 'l2' is the child of two joints, 'j2' and 'j3' (expected a tree of "
            "links)");
  EXPECT_NO_THROW(RobotModel::FromUrdfString(head + "</robot>", options, "tree.urdf"));
}

// Found by the urdf fuzz target (ASan: TinyXML read past the text): a UTF-8 lead byte at the very
// end of the text. An InputError, and under make test-asan no overflow.
TEST(RobotModelTest, Utf8LeadByteAtTheEndIsAnInputErrorNotAnOverflow) {
  for (const char* tail : {"<ax\xc4", "<ax\xe2", "<ax\xf0"}) {
    EXPECT_THROW(RobotModel::FromUrdfString(
                     std::string("<robot name=\"r\"><link name=\"a\"/>") + tail, {}, "tail.urdf"),
                 InputError);
  }
}

TEST(RobotModelTest, NotAUrdfIsAnInputErrorNamingTheFile) {
  EXPECT_THROW(
      {
        try {
          RobotModel::FromUrdfString("<mujoco model='x'><worldbody/></mujoco>", {}, "scene.xml");
        } catch (const InputError& e) {
          EXPECT_TRUE(Matches(e.what(), "scene\\.xml: not a valid URDF")) << e.what();
          throw;
        }
      },
      InputError);
  EXPECT_THROW(RobotModel::FromUrdfString("this is not xml", {}, "junk.txt"), InputError);
  EXPECT_THROW(RobotModel::FromUrdfFile("/nonexistent/robot.urdf"), InputError);
}

TEST(RobotModelTest, FloatingJointOnTheChainIsRejected) {
  const std::string urdf = R"(<robot name="bad"><link name="a"/><link name="b"/>
    <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>)";
  RobotModelOptions options;
  options.tool_frame = "b";
  try {
    RobotModel::FromUrdfString(urdf, options, "float.urdf");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Matches(e.what(), "float\\.urdf: joint 'free' .* is floating")) << e.what();
  }
}

}  // namespace
}  // namespace manitour::robot
