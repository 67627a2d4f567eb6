// The MuJoCo scene: URDF → MJCF conversion of the TIAGo, composition, and planner FK = MuJoCo FK.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/common/random.h"
#include "planner/robot/kinematics.h"
#include "sim/scene.h"
#include "tests/sim/tiago_fixture.h"

namespace manitour::sim {
namespace {

using testing::TiagoHome;
using testing::TiagoModel;
using testing::TiagoScene;

TEST(MujocoSceneTest, TiagoHasPlanarBaseJointsFirstAndEveryLinkAsBody) {
  const Scene& dut = *TiagoScene();
  const mjModel& m = dut.model();
  EXPECT_EQ(NameOf(m, mjOBJ_JOINT, 0), "base_x");
  EXPECT_EQ(NameOf(m, mjOBJ_JOINT, 1), "base_y");
  EXPECT_EQ(NameOf(m, mjOBJ_JOINT, 2), "base_yaw");
  EXPECT_EQ(m.jnt_type[0], mjJNT_SLIDE);
  EXPECT_EQ(m.jnt_type[2], mjJNT_HINGE);
  for (const auto& link : TiagoModel().links()) {
    EXPECT_GE(IdOf(m, mjOBJ_BODY, link.name), 0) << link.name;
    EXPECT_EQ(dut.Kind(IdOf(m, mjOBJ_BODY, link.name)), BodyKind::kRobot) << link.name;
  }
  EXPECT_GE(dut.tool_site(), 0);
  // A position actuator on every joint, named like it.
  EXPECT_EQ(m.nu, m.njnt);
  for (int a = 0; a < m.nu; ++a) {
    EXPECT_EQ(NameOf(m, mjOBJ_ACTUATOR, a), NameOf(m, mjOBJ_JOINT, m.actuator_trnid[2 * a]));
    EXPECT_GT(m.actuator_gainprm[a * mjNGAIN], 0.0);
  }
}

TEST(MujocoSceneTest, JointLimitsMatchThePlannerModel) {
  const mjModel& m = TiagoScene()->model();
  for (const auto& joint : TiagoModel().joints()) {
    const int j = IdOf(m, mjOBJ_JOINT, joint.name);
    ASSERT_GE(j, 0) << joint.name;
    if (std::isfinite(joint.lower)) {
      EXPECT_TRUE(m.jnt_limited[j]) << joint.name;
      EXPECT_DOUBLE_EQ(m.jnt_range[2 * j], joint.lower) << joint.name;
      EXPECT_DOUBLE_EQ(m.jnt_range[2 * j + 1], joint.upper) << joint.name;
    } else {
      EXPECT_FALSE(m.jnt_limited[j]) << joint.name;
    }
  }
}

TEST(MujocoSceneTest, WheelsAndCastersRestOnTheFloor) {
  const auto& resting = TiagoScene()->robot().floor_resting_bodies;
  for (const char* body : {"wheel_left_link", "wheel_right_link"}) {
    EXPECT_NE(std::find(resting.begin(), resting.end(), body), resting.end()) << body;
  }
  for (const auto& b : resting) {
    EXPECT_EQ(b.find("arm"), std::string::npos) << b;
  }
}

TEST(MujocoSceneTest, PlannerFkEqualsMujocoToolSiteAt1000RandomConfigurations) {
  const robot::RobotModel& model = TiagoModel();
  const Scene& scene = *TiagoScene();
  const mjModel& m = scene.model();
  DataPtr d = MakeData(m);
  const std::vector<int> adr = scene.QposAddresses(model.joint_names());
  robot::KinematicsData kin(model);
  std::mt19937_64 rng(DeriveSeed(7, "fk-test"));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::VectorXd lo = model.lower_limits(), hi = model.upper_limits();
  double worst_p = 0.0, worst_r = 0.0;
  for (int k = 0; k < 1000; ++k) {
    Eigen::VectorXd q(model.num_q());
    for (int i = 0; i < q.size(); ++i) {
      const double a = std::isfinite(lo[i]) ? lo[i] : -3.0;
      const double b = std::isfinite(hi[i]) ? hi[i] : 3.0;
      q[i] = a + unit(rng) * (b - a);
      d->qpos[adr[i]] = q[i];
    }
    mj_kinematics(&m, d.get());
    const Eigen::Isometry3d& X_WT = robot::ToolPose(model, q, &kin);
    const int s = scene.tool_site();
    const Eigen::Vector3d p(d->site_xpos[3 * s], d->site_xpos[3 * s + 1], d->site_xpos[3 * s + 2]);
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R(r, c) = d->site_xmat[9 * s + 3 * r + c];
    }
    worst_p = std::max(worst_p, (p - X_WT.translation()).norm());
    worst_r = std::max(worst_r, (R - X_WT.linear()).norm());
  }
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_r, 1e-9);
}

TEST(MujocoSceneTest, WrittenSceneReloadsFromDiskWithTheSameModelSizes) {
  const Scene& scene = *TiagoScene();
  const auto dir = std::filesystem::temp_directory_path() / "manitour_scene_test";
  std::filesystem::remove_all(dir);
  scene.Write(dir.string());
  char error[1000] = "";
  mjModel* m = mj_loadXML((dir / "scene.xml").c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->nbody, scene.model().nbody);
  EXPECT_EQ(m->ngeom, scene.model().ngeom);
  EXPECT_EQ(m->nu, scene.model().nu);
  mj_deleteModel(m);
  std::filesystem::remove_all(dir);
}

TEST(MujocoSceneTest, PartAndObstaclesBecomeNamedBodies) {
  const auto dir = std::filesystem::temp_directory_path() / "manitour_scene_part";
  std::filesystem::create_directories(dir);
  // A 1 m cube as an OBJ file (assimp reads it; converted to binary STL).
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
      "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  WriteFileAtomic(dir / "cube.obj", obj);
  SceneSpec spec = testing::TiagoSpec();
  spec.part.mesh_path = (dir / "cube.obj").string();
  spec.part.scale = 0.5;
  spec.part.X_WP.translation() << 2.0, 0.0, 0.0;
  ObstacleSpec box;
  box.box_size_m << 0.5, 0.5, 1.0;
  box.X_WO.translation() << 0.0, 2.0, 0.5;
  spec.obstacles.push_back(box);
  const auto dut = Scene::Build(spec);
  ASSERT_GE(dut->part_body(), 0);
  EXPECT_EQ(dut->Kind(dut->part_body()), BodyKind::kPart);
  const int obstacle = IdOf(dut->model(), mjOBJ_BODY, "obstacle_0");
  ASSERT_GE(obstacle, 0);
  EXPECT_EQ(dut->Kind(obstacle), BodyKind::kObstacle);
  EXPECT_GT(dut->view_center().x(), 0.5);  // the camera aims between robot and part
  std::filesystem::remove_all(dir);
}

TEST(MujocoSceneTest, NonPositivePartScaleIsAnErrorNamingTheField) {
  SceneSpec spec = testing::TiagoSpec();
  spec.part.mesh_path = testing::ModelPath("tiago.urdf");
  spec.part.scale = 0.0;
  try {
    Scene::Build(spec);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("part.mesh: scale"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace manitour::sim
