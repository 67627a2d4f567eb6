// URDF → MJCF conversion on small inline robots: structure, errors, disabled pairs, meshes.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "sim/collision_checker.h"
#include "sim/urdf_to_mjcf.h"
#include "tests/sim/inline_robot.h"

namespace manitour::sim {
namespace {

using testing::kInlineUrdf;

std::string ErrorOf(const std::string& urdf, const UrdfConversionOptions& options = {}) {
  try {
    ConvertUrdf(urdf, "robot.urdf", options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfToMjcfTest, EveryLinkIsABodyAndEveryJointHasAPositionServo) {
  const RobotMjcf robot = ConvertUrdf(kInlineUrdf, "inline");
  const ModelPtr m = CompileMjcf(StandaloneRobotMjcf(robot), "inline");
  for (const char* link : {"base_footprint", "body", "wheel", "upper", "fore", "tip", "tool_tip"}) {
    EXPECT_GE(IdOf(*m, mjOBJ_BODY, link), 0) << link;
  }
  EXPECT_EQ(robot.joint_names, (std::vector<std::string>{"base_x", "base_y", "base_yaw",
                                                         "upper_joint", "fore_joint"}));
  ASSERT_EQ(m->nu, 5);
  const int upper = IdOf(*m, mjOBJ_JOINT, "upper_joint");
  EXPECT_TRUE(m->jnt_limited[upper]);
  EXPECT_EQ(m->jnt_range[2 * upper], -2.0);
  EXPECT_EQ(m->jnt_range[2 * upper + 1], 2.0);
  // Frame-only links become sites; the servo is critically damped at the bounding inertia.
  EXPECT_GE(IdOf(*m, mjOBJ_SITE, "tool_tip"), 0);
  const int a = IdOf(*m, mjOBJ_ACTUATOR, "upper_joint");
  const double kp = m->actuator_gainprm[a * mjNGAIN];
  const double damping = m->dof_damping[m->jnt_dofadr[upper]];
  EXPECT_NEAR(kp / damping, 2 * M_PI * 6.0 / 2.0, 1e-9);  // ω / (2ζ)
  EXPECT_EQ(m->actuator_forcerange[2 * a + 1], 10.0);     // URDF effort
}

TEST(UrdfToMjcfTest, WheelRestsOnTheFloorAndTheSphereDoesNot) {
  const RobotMjcf robot = ConvertUrdf(kInlineUrdf, "inline");
  EXPECT_EQ(robot.floor_resting_bodies, std::vector<std::string>{"wheel"});
}

TEST(UrdfToMjcfTest, NotUrdfIsAnErrorNamingTheSource) {
  EXPECT_TRUE(std::regex_search(ErrorOf("<mujoco/>"), std::regex("^robot.urdf: not a valid URDF")))
      << ErrorOf("<mujoco/>");
}

TEST(UrdfToMjcfTest, RevoluteJointWithoutLimitsIsAnErrorNamingTheJoint) {
  std::string urdf = kInlineUrdf;
  urdf = std::regex_replace(
      urdf,
      std::regex(
          R"(<limit lower="-2" upper="2" effort="10" velocity="1"/></joint>\n  <joint name="tip_joint")"),
      "</joint>\n  <joint name=\"tip_joint\"");
  const std::string error = ErrorOf(urdf);
  // urdfdom itself may reject it; either way the message says what is wrong.
  EXPECT_TRUE(std::regex_search(error, std::regex("limit|fore_joint"))) << error;
}

TEST(UrdfToMjcfTest, DisabledPairWithUnknownLinkIsAnError) {
  UrdfConversionOptions options;
  options.disabled_pairs = {{"body", "no_such_link", ""}};
  EXPECT_TRUE(std::regex_search(ErrorOf(kInlineUrdf, options),
                                std::regex("disabled pair .*no_such_link.*no link")))
      << ErrorOf(kInlineUrdf, options);
}

TEST(UrdfToMjcfTest, ReservedBaseJointNameIsAnError) {
  std::string urdf =
      std::regex_replace(std::string(kInlineUrdf), std::regex("upper_joint"), "base_x");
  EXPECT_NE(ErrorOf(urdf).find("'base_x' is reserved"), std::string::npos) << ErrorOf(urdf);
}

TEST(UrdfToMjcfTest, MeshGeometryIsConvertedToBinaryStl) {
  const std::string path = testing::WriteInlineUrdf("mesh_robot");
  const auto dir = std::filesystem::path(path).parent_path();
  // An ASCII STL, which MuJoCo 2.2.2 would reject: the converter writes binary STL instead.
  WriteFileAtomic(dir / "tetra.stl",
                  "solid t\nfacet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 0.1 0\n"
                  "vertex 0.1 0 0\nendloop\nendfacet\nfacet normal 0 -1 0\nouter loop\n"
                  "vertex 0 0 0\nvertex 0.1 0 0\nvertex 0 0 0.1\nendloop\nendfacet\n"
                  "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 0.1\n"
                  "vertex 0 0.1 0\nendloop\nendfacet\nfacet normal 1 1 1\nouter loop\n"
                  "vertex 0.1 0 0\nvertex 0 0.1 0\nvertex 0 0 0.1\nendloop\nendfacet\n"
                  "endsolid t\n");
  std::string urdf = std::regex_replace(
      std::string(kInlineUrdf),
      std::regex(R"(<geometry><cylinder radius="0.02" length="0.2"/></geometry>)"),
      R"(<geometry><mesh filename="tetra.stl" scale="2 2 2"/></geometry>)");
  WriteFileAtomic(path, urdf);
  const RobotMjcf robot = ConvertUrdfFile(path);
  ASSERT_EQ(robot.assets.size(), 1u);
  const std::string& stl = robot.assets.begin()->second;
  EXPECT_EQ(stl.size(), 84u + 50u * 4u);  // binary: header, count, four triangles
  const ModelPtr m = CompileMjcf(StandaloneRobotMjcf(robot), path);
  ASSERT_EQ(m->nmesh, 1);
  EXPECT_EQ(m->mesh_vertnum[0], 4);
  std::filesystem::remove_all(dir);
}

// The checker on the inline robot: the tip's box overlaps the body's sphere at q = 0.
SceneSpec InlineSpec(const std::string& name, const std::string& pairs_yaml = "") {
  SceneSpec spec;
  spec.urdf_path = testing::WriteInlineUrdf(name);
  if (!pairs_yaml.empty()) {
    spec.disabled_pairs_path =
        (std::filesystem::path(spec.urdf_path).parent_path() / "pairs.yaml").string();
    WriteFileAtomic(spec.disabled_pairs_path, pairs_yaml);
  }
  return spec;
}

const std::vector<std::string> kInlineJoints = {"base_x", "base_y", "base_yaw", "upper_joint",
                                                "fore_joint"};

TEST(InlineCollisionTest, SelfCollisionIsReportedUnlessThePairIsDisabled) {
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(5);
  Eigen::VectorXd q_free = q0;
  q_free[4] = 2.0;
  MujocoCollisionChecker checked(Scene::Build(InlineSpec("self_checked")), kInlineJoints);
  CollisionPair pair;
  EXPECT_FALSE(checked.IsFree(q0, &pair));
  EXPECT_EQ(std::minmax(pair.body_a, pair.body_b),
            std::minmax(std::string("body"), std::string("tip")));
  EXPECT_TRUE(checked.IsFree(q_free));
  MujocoCollisionChecker disabled(
      Scene::Build(InlineSpec("self_disabled", "disabled_collisions:\n  - [tip, body]\n")),
      kInlineJoints);
  EXPECT_TRUE(disabled.IsFree(q0));
}

TEST(InlineCollisionTest, MarginCatchesNearMissesAndIgnoresTheFloorUnderTheBase) {
  SceneSpec spec = InlineSpec("margin");
  ObstacleSpec wall;
  wall.box_size_m << 0.2, 2.0, 2.0;
  wall.X_WO.translation() << -1.0, 0.0, 1.0;  // near face at x = -0.9, behind the robot
  spec.obstacles.push_back(wall);
  MujocoCollisionChecker dut(Scene::Build(spec), kInlineJoints);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  q[4] = 2.0;
  q[0] = -0.9 + 0.1 + 0.01;  // body sphere 1 cm from the wall
  EXPECT_TRUE(dut.IsFree(q));
  EXPECT_TRUE(dut.IsFreeWithMargin(q, 0.005));
  CollisionPair pair;
  EXPECT_FALSE(dut.IsFreeWithMargin(q, 0.02, &pair));
  EXPECT_EQ(std::minmax(pair.body_a, pair.body_b),
            std::minmax(std::string("body"), std::string("obstacle_0")));
  q[0] = -0.9 + 0.1 - 0.01;  // 1 cm into the wall
  EXPECT_FALSE(dut.IsFree(q, &pair));
}

TEST(InlineCollisionTest, UnknownJointNameIsAnError) {
  EXPECT_THROW(MujocoCollisionChecker(Scene::Build(InlineSpec("unknown_joint")),
                                      {"base_x", "no_such_joint"}),
               InputError);
}

}  // namespace
}  // namespace manitour::sim
