// package:// resolution through a package path (option, ROS_PACKAGE_PATH, AMENT_PREFIX_PATH, the
// folders above the URDF), on the vendor-like fixture tests/data/vendor_robot/.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "planner/common/error.h"
#include "planner/robot/package_path.h"

namespace manitour::robot {
namespace {

namespace fs = std::filesystem;
const fs::path kFixture = fs::path(MANITOUR_SOURCE_DIR) / "tests" / "data" / "vendor_robot";
const fs::path kPackage = kFixture / "ros_ws" / "src" / "vendor_arm";  // package.xml names it
const char* kUri = "package://vendor_arm_description/meshes/base.dae";

// Clears the ROS variables for one test and restores them after.
class PackagePathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : {"ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH"}) {
      const char* v = std::getenv(name);
      saved_.emplace_back(name, v ? std::optional<std::string>(v) : std::nullopt);
      unsetenv(name);
    }
  }
  void TearDown() override {
    for (const auto& [name, value] : saved_) {
      if (value)
        setenv(name.c_str(), value->c_str(), 1);
      else
        unsetenv(name.c_str());
    }
  }
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

TEST_F(PackagePathTest, AnOptionFolderFindsThePackageByItsPackageXml) {
  PackageSearchOptions o;
  o.package_path = {kFixture / "ros_ws" / "src"};  // the folder is vendor_arm, the package is not
  const fs::path found = ResolvePackageUri(kUri, o, "robot.urdf");
  EXPECT_TRUE(fs::equivalent(found, kPackage / "meshes" / "base.dae")) << found;
  // The package folder itself is a package-path entry too.
  o.package_path = {kPackage};
  EXPECT_TRUE(
      fs::equivalent(ResolvePackageUri(kUri, o, "robot.urdf"), kPackage / "meshes" / "base.dae"));
}

TEST_F(PackagePathTest, RosPackagePathIsSearchedEntryByEntry) {
  const std::string list = "/nonexistent/one:" + (kFixture / "ros_ws").string();  // crawled below
  setenv("ROS_PACKAGE_PATH", list.c_str(), 1);
  PackageSearchOptions o;
  EXPECT_TRUE(
      fs::equivalent(ResolvePackageUri(kUri, o, "robot.urdf"), kPackage / "meshes" / "base.dae"));
  o.use_environment = false;
  EXPECT_THROW(ResolvePackageUri(kUri, o, "robot.urdf"), InputError);
}

TEST_F(PackagePathTest, AmentPrefixPathLooksInShareOfEachPrefix) {
  const fs::path prefix = fs::temp_directory_path() / "manitour_ament_prefix";
  fs::remove_all(prefix);
  fs::create_directories(prefix / "share" / "vendor_arm_description" / "meshes");
  fs::copy_file(kPackage / "meshes" / "base.dae",
                prefix / "share" / "vendor_arm_description" / "meshes" / "base.dae");
  setenv("AMENT_PREFIX_PATH", ("/opt/ros/none:" + prefix.string()).c_str(), 1);
  const fs::path found = ResolvePackageUri(kUri, {}, "robot.urdf");
  EXPECT_EQ(found, prefix / "share" / "vendor_arm_description" / "meshes" / "base.dae");
  fs::remove_all(prefix);
}

TEST_F(PackagePathTest, OptionFoldersComeBeforeTheEnvironment) {
  const fs::path prefix = fs::temp_directory_path() / "manitour_ament_prefix_order";
  fs::remove_all(prefix);
  fs::create_directories(prefix / "share" / "vendor_arm_description" / "meshes");
  fs::copy_file(kPackage / "meshes" / "base.dae",
                prefix / "share" / "vendor_arm_description" / "meshes" / "base.dae");
  setenv("AMENT_PREFIX_PATH", prefix.string().c_str(), 1);
  PackageSearchOptions o;
  o.package_path = {kFixture / "ros_ws" / "src"};
  EXPECT_TRUE(
      fs::equivalent(ResolvePackageUri(kUri, o, "robot.urdf"), kPackage / "meshes" / "base.dae"));
  fs::remove_all(prefix);
}

TEST_F(PackagePathTest, TheFoldersAboveTheUrdfAreSearchedLast) {
  PackageSearchOptions o;
  o.urdf_dir = kPackage / "meshes";  // as if the URDF were inside the package
  EXPECT_TRUE(
      fs::equivalent(ResolvePackageUri(kUri, o, "robot.urdf"), kPackage / "meshes" / "base.dae"));
}

TEST_F(PackagePathTest, AMissingFileNamesTheUriThePackageAndEveryPlaceLooked) {
  const fs::path prefix = fs::temp_directory_path() / "manitour_empty_prefix";
  setenv("ROS_PACKAGE_PATH", "/nonexistent/ros", 1);
  setenv("AMENT_PREFIX_PATH", prefix.string().c_str(), 1);
  PackageSearchOptions o;
  o.package_path = {"/nonexistent/option", kFixture / "ros_ws" / "src"};
  o.urdf_dir = kFixture;
  try {
    ResolvePackageUri("package://vendor_arm_description/meshes/missing.dae", o, "arm.urdf");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("arm.urdf: package://vendor_arm_description/meshes/missing.dae not found"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("package 'vendor_arm_description'"), std::string::npos) << m;
    for (const std::string& place : std::vector<std::string>{
             "/nonexistent/option/vendor_arm_description/meshes/missing.dae (package path)",
             "/nonexistent/ros/vendor_arm_description/meshes/missing.dae (ROS_PACKAGE_PATH)",
             (prefix / "share/vendor_arm_description/meshes/missing.dae").string() +
                 " (AMENT_PREFIX_PATH)",
             (kFixture / "vendor_arm_description/meshes/missing.dae").string() +
                 " (above the URDF)",
             (kPackage / "meshes/missing.dae").string() +
                 " (package path, package.xml of vendor_arm_description)"}) {
      EXPECT_NE(m.find(place), std::string::npos) << place << "\n" << m;
    }
  }
}

TEST_F(PackagePathTest, AUriWithoutPackageOrPathIsAnError) {
  EXPECT_THROW(ResolvePackageUri("package://", {}, "x"), InputError);
  EXPECT_THROW(ResolvePackageUri("package://only_a_package", {}, "x"), InputError);
  EXPECT_THROW(ResolvePackageUri("meshes/a.dae", {}, "x"), InputError);
}

TEST(SplitPathListTest, DropsEmptyEntries) {
  EXPECT_EQ(SplitPathList("a::b:"), (std::vector<fs::path>{"a", "b"}));
  EXPECT_TRUE(SplitPathList("").empty());
}

}  // namespace
}  // namespace manitour::robot
