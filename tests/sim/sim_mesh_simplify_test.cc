// Vertex clustering of heavy visual meshes (sim/mesh_simplify.h) and their fast-frame copies in the
// URDF → MJCF conversion.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <regex>

#include "planner/common/atomic_file.h"
#include "planner/surface/stl_io.h"
#include "sim/mesh_simplify.h"
#include "sim/mesh_stl.h"
#include "sim/urdf_to_mjcf.h"
#include "tests/sim/inline_robot.h"

namespace manitour::sim {
namespace {

namespace fs = std::filesystem;

// A UV sphere of radius 1 as OBJ text: 2 · rings · segments triangles (less the pole caps' halves).
std::string SphereObj(int rings, int segments) {
  std::string obj;
  for (int i = 0; i <= rings; ++i) {
    const double theta = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments;
      obj += "v " + std::to_string(std::sin(theta) * std::cos(phi)) + " " +
             std::to_string(std::sin(theta) * std::sin(phi)) + " " +
             std::to_string(std::cos(theta)) + "\n";
    }
  }
  const auto id = [&](int i, int j) { return std::to_string(1 + i * segments + (j % segments)); };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      if (i > 0) obj += "f " + id(i, j) + " " + id(i + 1, j) + " " + id(i, j + 1) + "\n";
      if (i < rings - 1)
        obj += "f " + id(i, j + 1) + " " + id(i + 1, j) + " " + id(i + 1, j + 1) + "\n";
    }
  }
  return obj;
}

std::string SphereStl(int rings, int segments) {
  // One file per process and shape: ctest runs this file's tests side by side, and a shared name
  // let one test read the other's sphere.
  const fs::path path =
      fs::temp_directory_path() / ("manitour_simplify_sphere_" + std::to_string(::getpid()) + "_" +
                                   std::to_string(rings) + "x" + std::to_string(segments) + ".obj");
  WriteFileAtomic(path, SphereObj(rings, segments));
  const std::string stl = MeshFileToBinaryStl(path.string());
  fs::remove(path);
  return stl;
}

TEST(MeshSimplifyTest, AHeavySphereKeepsItsShapeWithinTheTriangleBudget) {
  const std::string heavy = SphereStl(120, 200);
  ASSERT_GT(surface::StlBinaryTriangleCount(heavy), 40000u);
  const std::string coarse = SimplifyBinaryStl(heavy, 2000);
  const uint32_t n = surface::StlBinaryTriangleCount(coarse);
  EXPECT_LE(n, 2000u);
  EXPECT_GE(n, 500u);  // not collapsed to a handful
  Eigen::Vector3d lo, hi;
  BinaryStlBounds(coarse, &lo, &hi);
  EXPECT_LT((lo + Eigen::Vector3d::Ones()).norm(), 0.15);
  EXPECT_LT((hi - Eigen::Vector3d::Ones()).norm(), 0.15);
  // Every vertex stays near the sphere.
  for (uint32_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) {
      float p[3];
      std::memcpy(p, coarse.data() + 84 + 50 * t + 12 + 12 * k, 12);
      EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 1.0, 0.1);
    }
  }
}

TEST(MeshSimplifyTest, ALightMeshIsReturnedUnchanged) {
  const std::string light = SphereStl(10, 12);
  EXPECT_EQ(SimplifyBinaryStl(light, 20000), light);
}

TEST(MeshSimplifyTest, HeavyVisualMeshesGetAFastCopyAndCollisionMeshesDoNot) {
  const std::string path = testing::WriteInlineUrdf("heavy_visual");
  const fs::path dir = fs::path(path).parent_path();
  WriteFileAtomic(dir / "sphere.obj", SphereObj(120, 200));
  std::string urdf = std::regex_replace(
      std::string(testing::kInlineUrdf),
      std::regex(R"(<geometry><cylinder radius="0.02" length="0.2"/></geometry>)"),
      R"(<geometry><mesh filename="sphere.obj" scale="0.05 0.05 0.05"/></geometry>)");
  WriteFileAtomic(path, urdf);
  UrdfConversionOptions o;
  const RobotMjcf robot = ConvertUrdfFile(path, o);
  ASSERT_EQ(robot.assets.size(), 2u);
  EXPECT_GT(surface::StlBinaryTriangleCount(robot.assets.at("robot_mesh_0.stl")), 20000u);
  EXPECT_LE(surface::StlBinaryTriangleCount(robot.assets.at("robot_mesh_0_fast.stl")),
            static_cast<uint32_t>(o.fast_visual_max_triangles));
  const ModelPtr m = CompileMjcf(StandaloneRobotMjcf(robot), path);
  const int full = IdOf(*m, mjOBJ_GEOM, "upper_visual_0");
  const int fast = IdOf(*m, mjOBJ_GEOM, "upper_visual_0_fast");
  ASSERT_GE(full, 0);
  ASSERT_GE(fast, 0);
  EXPECT_EQ(m->geom_group[full], kQualityVisualGroup);
  EXPECT_EQ(m->geom_group[fast], kFastVisualGroup);
  EXPECT_EQ(m->geom_contype[fast], 0);
  // Off: one geom, the usual visual group.
  o.fast_visual_min_triangles = 0;
  const RobotMjcf plain = ConvertUrdfFile(path, o);
  EXPECT_EQ(plain.assets.size(), 1u);
  EXPECT_EQ(plain.body_xml.find("_fast"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace manitour::sim
