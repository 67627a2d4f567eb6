// A vendor-like robot description (tests/data/vendor_robot/): package:// meshes in COLLADA through
// a package path, invalid inertias repaired with one warning or refused with one error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "planner/common/error.h"
#include "planner/robot/model_info.h"
#include "sim/urdf_to_mjcf.h"

namespace manitour::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kFixture = fs::path(MANITOUR_SOURCE_DIR) / "tests" / "data" / "vendor_robot";
const std::string kUrdf = (kFixture / "vendor_arm.urdf").string();
const std::vector<std::string> kInvalidLinks = {"shoulder_link", "upper_arm_link", "forearm_link",
                                                "wrist_link"};

UrdfConversionOptions WithPackagePath() {
  UrdfConversionOptions o;
  o.package_path = {(kFixture / "ros_ws" / "src").string()};
  o.package_path_from_environment = false;
  o.print_warnings = false;
  return o;
}

TEST(VendorRobotTest, InvalidInertiasAreRepairedWithOneWarningNamingEveryLinkAndMujocoLoadsIt) {
  const RobotMjcf robot = ConvertUrdfFile(kUrdf, WithPackagePath());
  ASSERT_EQ(robot.warnings.size(), 1u);
  const std::string& w = robot.warnings[0];
  EXPECT_NE(w.find("invalid inertia on 4 links"), std::string::npos) << w;
  for (const std::string& link : kInvalidLinks)
    EXPECT_NE(w.find(link + ": "), std::string::npos) << w;
  EXPECT_EQ(w.find("base_link"), std::string::npos) << w;  // valid links are not named
  EXPECT_EQ(robot.repaired_inertia_links, kInvalidLinks);
  const ModelPtr m = CompileMjcf(StandaloneRobotMjcf(robot), kUrdf);
  for (const std::string& link : kInvalidLinks) {
    const int b = IdOf(*m, mjOBJ_BODY, link);
    ASSERT_GE(b, 0) << link;
    const mjtNum* d = m->body_inertia + 3 * b;
    EXPECT_GT(d[0], 0);
    EXPECT_GE(d[0] + d[1], d[2]) << link;
    EXPECT_GE(d[1] + d[2], d[0]) << link;
    EXPECT_GE(d[0] + d[2], d[1]) << link;
  }
  // The valid link keeps its numbers.
  const int base = IdOf(*m, mjOBJ_BODY, "base_link");
  EXPECT_NEAR(m->body_mass[base], 20.0, 1e-12);
  EXPECT_NEAR(
      m->body_inertia[3 * base] + m->body_inertia[3 * base + 1] + m->body_inertia[3 * base + 2],
      1.2, 1e-12);
  // The COLLADA meshes are there: the base box is 0.5 × 0.4 × 0.25 m.
  const int geom = IdOf(*m, mjOBJ_GEOM, "base_link_collision_0");
  ASSERT_GE(geom, 0);
  EXPECT_NEAR(m->geom_rbound[geom], 0.5 * std::sqrt(0.25 + 0.16 + 0.0625), 1e-4);
  // COLLADA Z_UP coordinates are taken as they are (ROS frames are Z up): the box's centre is at
  // z = 0.175 m in base_link, not turned onto the y axis.
  EXPECT_NEAR(m->geom_pos[3 * geom + 0], 0.0, 1e-6);
  EXPECT_NEAR(m->geom_pos[3 * geom + 1], 0.0, 1e-6);
  EXPECT_NEAR(m->geom_pos[3 * geom + 2], 0.175, 1e-6);
}

TEST(VendorRobotTest, ErrorModeNamesEveryInvalidLinkInOneError) {
  UrdfConversionOptions o = WithPackagePath();
  o.inertia = robot::InertiaPolicy::kError;
  try {
    ConvertUrdfFile(kUrdf, o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(kUrdf + ": invalid inertia on 4 links (", 0), 0u) << m;
    for (const std::string& link : kInvalidLinks)
      EXPECT_NE(m.find(link + ": "), std::string::npos) << m;
    EXPECT_NE(m.find("violate A + B >= C"), std::string::npos) << m;
  }
}

TEST(VendorRobotTest, TheMetadataSetsThePackagePathAndThePolicy) {
  const robot::ModelInfo info = robot::LoadModelInfo(kFixture / "vendor_arm.yaml");
  ASSERT_EQ(info.package_path.size(), 1u);
  EXPECT_TRUE(fs::equivalent(info.package_path[0], kFixture / "ros_ws" / "src"));
  EXPECT_EQ(info.inertia, robot::InertiaPolicy::kRepair);
  UrdfConversionOptions o;
  o.package_path_from_environment = false;
  o.print_warnings = false;
  ApplyModelInfo(info, &o);
  EXPECT_EQ(ConvertUrdfFile(kUrdf, o).warnings.size(), 1u);
}

TEST(VendorRobotTest, RosPackagePathFindsTheMeshes) {
  const char* saved = std::getenv("ROS_PACKAGE_PATH");
  const std::string restore = saved ? saved : "";
  setenv("ROS_PACKAGE_PATH", (kFixture / "ros_ws" / "src").string().c_str(), 1);
  UrdfConversionOptions o;
  o.print_warnings = false;
  EXPECT_NO_THROW(ConvertUrdfFile(kUrdf, o));
  if (saved)
    setenv("ROS_PACKAGE_PATH", restore.c_str(), 1);
  else
    unsetenv("ROS_PACKAGE_PATH");
}

TEST(VendorRobotTest, WithoutAPackagePathTheErrorNamesThePackageAndThePlacesLooked) {
  UrdfConversionOptions o;
  o.package_path_from_environment = false;
  try {
    ConvertUrdfFile(kUrdf, o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("package://vendor_arm_description/meshes/base.dae not found: package "
                     "'vendor_arm_description'"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find((kFixture / "vendor_arm_description" / "meshes" / "base.dae").string()),
              std::string::npos)
        << m;
  }
}

}  // namespace
}  // namespace manitour::sim
