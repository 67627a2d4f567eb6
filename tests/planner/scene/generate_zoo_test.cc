// The zoo generators: every family and seed gives a closed part with 20–150 tasks on its surface
// pointing into it, at heights a mobile manipulator works at, clear of the robot's start; scene
// files a user would write (no tool key) that load; the same seed the same bytes, another seed
// another scene.
#include "planner/scene/generate_zoo.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <set>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/scene/scene.h"
#include "planner/surface/bvh.h"
#include "planner/surface/stl_io.h"
#include "planner/tasks/task_io.h"

namespace manitour::scene {
namespace {

namespace fs = std::filesystem;

constexpr int kSeeds = 6;

class ZooFamilyTest : public ::testing::TestWithParam<std::string> {};

// The distance (m) from the xy origin to the box's footprint (an upright box of any yaw).
double FootprintDistanceFromOrigin(const Obstacle& o) {
  const Eigen::Vector3d p_O = o.X_WO.inverse() * Eigen::Vector3d::Zero();
  const Eigen::Vector2d half = o.size_m.head<2>() / 2;
  return (p_O.head<2>().cwiseAbs() - half).cwiseMax(0.0).norm();
}

TEST_P(ZooFamilyTest, EverySeedGivesAClosedPartWithTasksOnItsSurfacePointingInside) {
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const GeneratedScene dut = GenerateZooScene(GetParam(), seed);
    EXPECT_EQ(dut.kind, GetParam() + "-s" + std::to_string(seed));
    std::string why;
    ASSERT_TRUE(dut.part_P.IsClosedAndOriented(&why)) << why;
    EXPECT_GT(dut.part_P.SignedVolume(), 1e-3);  // outward normals, not a sliver (m³)
    const surface::Bvh bvh(dut.part_P);
    ASSERT_GE(dut.tasks_P.size(), 20u);
    ASSERT_LE(dut.tasks_P.size(), 150u);
    std::set<std::string> names;
    const Eigen::Isometry3d X_WP = dut.X_WP();
    for (const tasks::Task& t : dut.tasks_P) {
      names.insert(t.name);
      EXPECT_LE(bvh.Closest(t.p).distance, 1e-6) << t.name;
      EXPECT_TRUE(bvh.Contains(t.p + 1e-3 * t.Axis())) << t.name << ": X does not point in";
      EXPECT_FALSE(bvh.Contains(t.p - 1e-3 * t.Axis())) << t.name << ": -X is inside";
      const Eigen::Vector3d p_W = X_WP * t.p;
      EXPECT_GE(p_W.z(), 0.4) << t.name;
      EXPECT_LE(p_W.z(), 1.2) << t.name;
      EXPECT_GE(p_W.x(), 0.6) << t.name << " is near the robot's start";
      for (const Obstacle& o : dut.obstacles) {
        const Eigen::Vector3d p_O = o.X_WO.inverse() * p_W;
        EXPECT_FALSE((p_O.cwiseAbs() - o.size_m / 2).maxCoeff() < -1e-3)
            << t.name << " is inside " << o.name;
      }
    }
    EXPECT_EQ(names.size(), dut.tasks_P.size()) << "task names are not unique";
    // The robot (base radius 0.27 m) starts at the origin: part and obstacles keep clear of it.
    for (const Eigen::Vector3d& v : dut.part_P.vertices) {
      EXPECT_GE((X_WP * v).head<2>().norm(), 0.6);
    }
    for (const Obstacle& o : dut.obstacles) {
      EXPECT_GE(FootprintDistanceFromOrigin(o), 0.35) << o.name;
      EXPECT_GT(o.size_m.minCoeff(), 0.0) << o.name;
    }
  }
}

TEST_P(ZooFamilyTest, SameSeedSameBytesAndAnotherSeedAnotherScene) {
  auto bytes = [&](uint64_t seed) {
    const GeneratedScene s = GenerateZooScene(GetParam(), seed);
    return surface::FormatStlBinary(s.part_P) + tasks::FormatTasksCsv(s.tasks_P) +
           FormatZooSceneYaml(s, "robot.urdf");
  };
  EXPECT_EQ(bytes(3), bytes(3));
  EXPECT_NE(bytes(3), bytes(4));
  const GeneratedScene a = GenerateZooScene(GetParam(), 1), b = GenerateZooScene(GetParam(), 2);
  EXPECT_FALSE(a.part_xyz.isApprox(b.part_xyz) && a.tasks_P.size() == b.tasks_P.size() &&
               a.part_P.vertices.size() == b.part_P.vertices.size() &&
               a.part_P.vertices.back().isApprox(b.part_P.vertices.back()))
      << "seeds 1 and 2 drew the same part";
}

TEST_P(ZooFamilyTest, WritesASceneFileWithoutToolKeyThatLoads) {
  const fs::path dir =
      fs::temp_directory_path() / ("manitour_zoo_" + std::to_string(::getpid()) + "_" + GetParam());
  const fs::path urdf = dir / "models" / "robot.urdf";
  WriteFileAtomic(urdf, std::string("<robot name='r'/>"));
  const GeneratedScene generated = GenerateZooScene(GetParam(), 7);
  WriteZooScene(generated, dir / "scene", urdf);
  const std::string yaml = ReadFile(dir / "scene" / "scene.yaml");
  EXPECT_FALSE(std::regex_search(yaml, std::regex("(^|\\n)\\s*(tool|metric|isodata):")))
      << "a zoo scene sets only what a new user writes:\n"
      << yaml;
  const Scene loaded = LoadScene(dir / "scene" / "scene.yaml");
  EXPECT_EQ(loaded.tool.standoff_m, ToolSpec{}.standoff_m);  // the library's default applies
  EXPECT_EQ(fs::weakly_canonical(loaded.robot.urdf), fs::weakly_canonical(urdf));
  EXPECT_EQ(loaded.obstacles.size(), generated.obstacles.size());
  EXPECT_TRUE(loaded.part.X_WP.isApprox(generated.X_WP(), 1e-12));
  const std::vector<tasks::Task> tasks = tasks::ReadTasks(loaded.tasks.file);
  ASSERT_EQ(tasks.size(), generated.tasks_P.size());
  const surface::TriangleMesh mesh = surface::ReadStlBinary(loaded.part.mesh);
  EXPECT_TRUE(mesh.IsClosedAndOriented());
  const surface::Bvh bvh(mesh);
  for (size_t i = 0; i < tasks.size(); ++i) {
    EXPECT_LE((tasks[i].p - generated.tasks_P[i].p).norm(), 1e-9);
    EXPECT_LE(bvh.Closest(tasks[i].p).distance, 1e-5);  // float32 vertices in the STL
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Families, ZooFamilyTest, ::testing::ValuesIn(ZooFamilies()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

TEST(ZooTest, HasTenFamiliesCoveringTheIssuesKinds) {
  const std::vector<std::string>& dut = ZooFamilies();
  EXPECT_EQ(dut.size(), 10u);
  for (const char* f : {"cylinder", "barrel-out", "barrel-in", "box-faces", "panel-convex",
                        "panel-concave", "stand", "obstacles", "wall"}) {
    EXPECT_TRUE(IsZooFamily(f)) << f;
  }
  EXPECT_FALSE(IsZooFamily("pylon"));
}

TEST(ZooTest, UnknownFamilyIsAnInputErrorListingTheFamilies) {
  try {
    GenerateZooScene("teapot", 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'teapot'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("barrel-in"), std::string::npos) << e.what();
  }
}

TEST(ZooTest, ObstacleFamiliesHaveObstaclesAndPlainOnesNone) {
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    EXPECT_GE(GenerateZooScene("obstacles", seed).obstacles.size(), 2u);
    EXPECT_GE(GenerateZooScene("wall", seed).obstacles.size(), 1u);
    EXPECT_EQ(GenerateZooScene("stand", seed).obstacles.size(), 4u);
    EXPECT_TRUE(GenerateZooScene("cylinder", seed).obstacles.empty());
  }
}

}  // namespace
}  // namespace manitour::scene
