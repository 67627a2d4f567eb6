// The scale part: exactly N holes on the surface of a closed tank, pointing into it, at working
// height, clear of the robot's start and of the saddles; the part grows with N at a constant
// spacing; the same N gives the same bytes.
#include "planner/scene/generate_scale.h"

#include <gtest/gtest.h>

#include <set>

#include "planner/common/error.h"
#include "planner/scene/generate.h"
#include "planner/surface/bvh.h"
#include "planner/surface/stl_io.h"
#include "planner/tasks/task_io.h"

namespace manitour::scene {
namespace {

// A part with more holes than a task file may hold by default says so in its scene.
TEST(GenerateScaleTest, SceneOverTheDefaultTaskLimitRaisesIt) {
  ScaleOptions o;
  o.tasks = static_cast<int>(tasks::kDefaultMaxTasks) + 1;
  EXPECT_NE(FormatSceneYaml(GenerateScale(o), "r.urdf")
                .find("tasks: {file: tasks.csv, kind: axis, max_count: 10001}\n"),
            std::string::npos);
  o.tasks = 300;
  EXPECT_NE(
      FormatSceneYaml(GenerateScale(o), "r.urdf").find("tasks: {file: tasks.csv, kind: axis}\n"),
      std::string::npos);
}

TEST(GenerateScaleTest, ExactlyNHolesOnAClosedTankPointingInside) {
  for (int n : {1, 8, 37, 300}) {
    SCOPED_TRACE(n);
    ScaleOptions o;
    o.tasks = n;
    const GeneratedScene dut = GenerateScale(o);
    EXPECT_EQ(dut.kind, "scale-n" + std::to_string(n));
    std::string why;
    ASSERT_TRUE(dut.part_P.IsClosedAndOriented(&why)) << why;
    EXPECT_GT(dut.part_P.SignedVolume(), 0.1);
    const surface::Bvh bvh(dut.part_P);
    ASSERT_EQ(dut.tasks_P.size(), static_cast<size_t>(n));
    std::set<std::string> names;
    const Eigen::Isometry3d X_WP = dut.X_WP();
    for (const tasks::Task& t : dut.tasks_P) {
      names.insert(t.name);
      EXPECT_LE(bvh.Closest(t.p).distance, 1e-6) << t.name;
      EXPECT_TRUE(bvh.Contains(t.p + 1e-3 * t.Axis())) << t.name;
      EXPECT_FALSE(bvh.Contains(t.p - 1e-3 * t.Axis())) << t.name;
      const Eigen::Vector3d p_W = X_WP * t.p;
      EXPECT_GE(p_W.z(), 0.55) << t.name;
      EXPECT_LE(p_W.z(), 1.1) << t.name;
      EXPECT_GE(p_W.x(), 0.95) << t.name;
      for (const Obstacle& o2 : dut.obstacles) {
        const Eigen::Vector3d p_O = o2.X_WO.inverse() * p_W;
        EXPECT_FALSE((p_O.cwiseAbs() - o2.size_m / 2).maxCoeff() < 1e-2) << t.name;
      }
    }
    EXPECT_EQ(names.size(), dut.tasks_P.size());
    EXPECT_GE(dut.obstacles.size(), 2u);
  }
}

TEST(GenerateScaleTest, GrowsWithNAtConstantSpacingAndIsDeterministic) {
  auto length = [](int n) {
    ScaleOptions o;
    o.tasks = n;
    const GeneratedScene s = GenerateScale(o);
    double lo = 1e9, hi = -1e9;
    for (const tasks::Task& t : s.tasks_P) lo = std::min(lo, t.p.y()), hi = std::max(hi, t.p.y());
    return hi - lo;
  };
  EXPECT_NEAR(length(800), 99 * 0.06, 1e-9);    // 100 columns
  EXPECT_NEAR(length(3000), 374 * 0.06, 1e-9);  // 375 columns
  ScaleOptions o;
  o.tasks = 50;
  const GeneratedScene a = GenerateScale(o), b = GenerateScale(o);
  EXPECT_EQ(surface::FormatStlBinary(a.part_P) + tasks::FormatTasksCsv(a.tasks_P) +
                FormatScaleSceneYaml(a, "robot.urdf", 7),
            surface::FormatStlBinary(b.part_P) + tasks::FormatTasksCsv(b.tasks_P) +
                FormatScaleSceneYaml(b, "robot.urdf", 7));
  EXPECT_NE(FormatScaleSceneYaml(a, "robot.urdf", 7).find("seed: 7\n"), std::string::npos);
  o.tasks = 0;
  EXPECT_THROW(GenerateScale(o), InputError);
}

}  // namespace
}  // namespace manitour::scene
