// The MuJoCo collision checker on the TIAGo scene.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <random>
#include <thread>

#include "planner/common/atomic_file.h"
#include "planner/common/random.h"
#include "planner/motion/swept_check.h"
#include "planner/surface/stl_io.h"
#include "sim/collision_checker.h"
#include "tests/sim/tiago_fixture.h"
#include "tests/support/shell_mesh.h"

namespace manitour::sim {
namespace {

using testing::TiagoHome;
using testing::TiagoModel;
using testing::TiagoScene;

bool IsArm(const std::string& body) {
  return body.rfind("arm_", 0) == 0 || body.rfind("gripper", 0) == 0;
}
bool IsTorsoOrBase(const std::string& body) {
  return body.rfind("torso", 0) == 0 || body == "base_link";
}

TEST(TiagoCollisionTest, HomePoseIsFree) {
  const MujocoCollisionChecker dut(TiagoScene(), TiagoModel().joint_names());
  CollisionPair pair;
  EXPECT_TRUE(dut.IsFree(TiagoHome(), &pair)) << pair.body_a << " - " << pair.body_b;
  Eigen::VectorXd moved = TiagoHome();
  moved.head<3>() << 2.0, -1.0, 1.2;  // anywhere on the floor
  EXPECT_TRUE(dut.IsFree(moved, &pair)) << pair.body_a << " - " << pair.body_b;
}

TEST(TiagoCollisionTest, ArmSwungThroughTheTorsoCollidesAndNamesThePair) {
  const MujocoCollisionChecker dut(TiagoScene(), TiagoModel().joint_names());
  Eigen::VectorXd q = TiagoHome();
  q[4] = 1.5;  // the home pose with arm_1 swung by 1.3 rad: the wrist goes through the torso
  CollisionPair pair;
  ASSERT_FALSE(dut.IsFree(q, &pair));
  const bool arm_torso = (IsArm(pair.body_a) && IsTorsoOrBase(pair.body_b)) ||
                         (IsArm(pair.body_b) && IsTorsoOrBase(pair.body_a));
  EXPECT_TRUE(arm_torso) << pair.body_a << " - " << pair.body_b;
  const auto contacts = dut.Contacts(q);
  ASSERT_FALSE(contacts.empty());
  EXPECT_EQ(contacts[0].kind_a, BodyKind::kRobot);
  EXPECT_EQ(contacts[0].kind_b, BodyKind::kRobot);
  EXPECT_LT(contacts[0].distance_m, 0.0);
}

TEST(TiagoCollisionTest, PartPlacedOnTheRobotCollides) {
  const auto dir = std::filesystem::temp_directory_path() / "manitour_part_on_robot";
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir / "cube.obj",
                  "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                  "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
                  "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  SceneSpec spec = testing::TiagoSpec();
  spec.part.mesh_path = (dir / "cube.obj").string();
  spec.part.scale = 0.3;
  spec.part.X_WP.translation() << 0.05, -0.15, 0.2;  // a 0.3 m cube in the middle of the base
  const MujocoCollisionChecker dut(Scene::Build(spec), TiagoModel().joint_names());
  CollisionPair pair;
  ASSERT_FALSE(dut.IsFree(TiagoHome(), &pair));
  EXPECT_TRUE(pair.body_a == "part" || pair.body_b == "part")
      << pair.body_a << " - " << pair.body_b;
  Eigen::VectorXd away = TiagoHome();
  away[0] = -2.0;  // drive away from it
  EXPECT_TRUE(dut.IsFree(away, &pair)) << pair.body_a << " - " << pair.body_b;
  std::filesystem::remove_all(dir);
}

// 240° of wall, radius 1.0–1.04 m, 1.4 m tall, open behind the robot (−x), around the TIAGo at
// the origin; and a random configuration with the base inside it and the arm anywhere.
struct BarrelWorld {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("manitour_barrel_" + std::to_string(::getpid()));
  std::unique_ptr<MujocoCollisionChecker> checker;
  std::mt19937_64 rng{DeriveSeed(7, "barrel")};
  std::uniform_real_distribution<double> unit{0.0, 1.0};
  BarrelWorld() {
    std::filesystem::create_directories(dir);
    const surface::TriangleMesh shell =
        manitour::testing::ShellMesh(1.0, 1.04, 1.4, -2 * M_PI / 3, 4 * M_PI / 3, 48);
    WriteFileAtomic(dir / "barrel.stl", surface::FormatStlBinary(shell));
    SceneSpec spec = testing::TiagoSpec();
    spec.part.mesh_path = (dir / "barrel.stl").string();
    checker =
        std::make_unique<MujocoCollisionChecker>(Scene::Build(spec), TiagoModel().joint_names());
  }
  ~BarrelWorld() { std::filesystem::remove_all(dir); }
  Eigen::VectorXd Random() {
    const robot::RobotModel& model = TiagoModel();
    Eigen::VectorXd q = TiagoHome();
    q[0] = -0.5 + unit(rng);
    q[1] = -0.4 + 0.8 * unit(rng);
    q[2] = -M_PI + 2 * M_PI * unit(rng);
    for (int i = 3; i < model.num_q(); ++i) {
      q[i] =
          model.lower_limits()[i] + unit(rng) * (model.upper_limits()[i] - model.lower_limits()[i]);
    }
    return q;
  }
};

// MuJoCo collides a mesh as its convex hull: a barrel around the robot would fill its inside. The
// scene collides a concave part through its convex pieces, so the robot standing inside is free
// and the wall itself still collides.
TEST(TiagoCollisionTest, TheRobotStandsFreeInsideAConcavePart) {
  const BarrelWorld world;
  const MujocoCollisionChecker& dut = *world.checker;
  CollisionPair pair;
  EXPECT_TRUE(dut.IsFree(TiagoHome(), &pair)) << pair.body_a << " - " << pair.body_b;
  EXPECT_TRUE(dut.IsFreeWithMargin(TiagoHome(), 0.01, &pair))
      << pair.body_a << " - " << pair.body_b;
  Eigen::VectorXd into_wall = TiagoHome();
  into_wall[0] = 0.85;  // the base (radius ≈ 0.27 m) half through the wall ahead
  ASSERT_FALSE(dut.IsFree(into_wall, &pair));
  EXPECT_TRUE(pair.body_a == "part" || pair.body_b == "part")
      << pair.body_a << " - " << pair.body_b;
  // The drawn part is the mesh itself: one visible geom of the part body (the pieces are hidden).
  const mjModel& m = dut.scene().model();
  int drawn = 0, pieces = 0;
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.body_rootid[m.geom_bodyid[g]] != dut.scene().part_body()) continue;
    (m.geom_group[g] <= 2 ? drawn : pieces) += 1;
  }
  EXPECT_EQ(drawn, 1);
  EXPECT_GE(pieces, 10);
}

TEST(TiagoCollisionTest, ConcurrentChecksAgreeWithSequentialOnes) {
  const MujocoCollisionChecker dut(TiagoScene(), TiagoModel().joint_names());
  const robot::RobotModel& model = TiagoModel();
  std::mt19937_64 rng(DeriveSeed(3, "threads"));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < 400; ++k) {
    Eigen::VectorXd q = TiagoHome();
    for (int i = 3; i < model.num_q(); ++i) {
      q[i] =
          model.lower_limits()[i] + unit(rng) * (model.upper_limits()[i] - model.lower_limits()[i]);
    }
    qs.push_back(q);
  }
  std::vector<char> sequential(qs.size());
  for (size_t k = 0; k < qs.size(); ++k) sequential[k] = dut.IsFree(qs[k]);
  std::vector<char> parallel(qs.size());
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (size_t k = t; k < qs.size(); k += 4) parallel[k] = dut.IsFree(qs[k]);
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(sequential, parallel);
  const long n_free = std::count(sequential.begin(), sequential.end(), 1);
  EXPECT_GT(n_free, 0);  // the sample has both outcomes, so the comparison means something
  EXPECT_LT(n_free, static_cast<long>(qs.size()));
}

// The pair list (the checks' geom pairs listed once, each culled by its bounding spheres, stopping
// at the first contact) answers what a whole mj_collision pass answers: self-collisions with the
// excludes and the parent filter, the part's convex pieces, the floor with and without a margin.
TEST(TiagoCollisionTest, ThePairListAnswersAsMjCollisionDoes) {
  BarrelWorld world;
  const MujocoCollisionChecker& dut = *world.checker;
  ASSERT_TRUE(dut.uses_pair_list());
  EXPECT_GT(dut.num_geom_pairs(), 0u);
  for (const double margin : {0.0, 0.02}) {
    int free = 0, blocked = 0, self = 0;
    for (int k = 0; k < 1500; ++k) {
      const Eigen::VectorXd q = world.Random();
      CollisionPair a, b;
      const bool listed = dut.IsFreeWithMargin(q, margin, &a);
      ASSERT_EQ(listed, dut.IsFreeByMjCollision(q, margin, &b))
          << "margin " << margin << ", sample " << k << ": " << a.body_a << " - " << a.body_b
          << " / " << b.body_a << " - " << b.body_b;
      (listed ? free : blocked) += 1;
      if (!listed && a.body_a != "part" && a.body_b != "part") ++self;
    }
    // Both outcomes, and self-collisions among the blocked: the comparison means something.
    EXPECT_GT(free, 100) << "margin " << margin;
    EXPECT_GT(blocked, 100) << "margin " << margin;
    EXPECT_GT(self, 10) << "margin " << margin;
  }
}

// A configuration clear by `extra` covers every configuration whose robot points move less than
// that (bounded by the lever arms): each such neighbour is free with the margin.
TEST(TiagoCollisionTest, AClearConfigurationCoversItsNeighbourhood) {
  BarrelWorld world;
  const Eigen::VectorXd lever = motion::LeverArms(TiagoModel());
  const double margin = 0.01, extra = 0.06;
  int clear = 0, free_not_clear = 0;
  for (int k = 0; k < 600; ++k) {
    const Eigen::VectorXd q = world.Random();
    if (!world.checker->IsClearWithin(q, margin, extra)) {
      free_not_clear += world.checker->IsFreeWithMargin(q, margin);
      continue;
    }
    ++clear;
    EXPECT_TRUE(world.checker->IsFreeWithMargin(q, margin)) << "sample " << k;
    for (int t = 0; t < 20; ++t) {
      Eigen::VectorXd dq =
          Eigen::VectorXd::NullaryExpr(q.size(), [&] { return world.unit(world.rng) - 0.5; });
      dq *= extra / motion::SweepLength(q, q + dq, lever);  // every point moves at most extra
      CollisionPair pair;
      EXPECT_TRUE(world.checker->IsFreeWithMargin(q + dq, margin, &pair))
          << "sample " << k << ", neighbour " << t << ": " << pair.body_a << " - " << pair.body_b;
    }
  }
  // Both kinds among the free configurations: the cover is neither always nor never given.
  EXPECT_GT(clear, 20);
  EXPECT_GT(free_not_clear, 20);
}

// The checker without its cover (IsClearWithin's default: never clear).
class Uncovered : public CollisionChecker {
 public:
  explicit Uncovered(const CollisionChecker& inner) : inner_(inner) {}
  bool IsFree(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionPair* pair) const override {
    return inner_.IsFree(q, pair);
  }
  bool IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin,
                        CollisionPair* pair) const override {
    return inner_.IsFreeWithMargin(q, margin, pair);
  }

 private:
  const CollisionChecker& inner_;
};

// Passing over covered configurations gives the dense check's verdict and first failure, with
// fewer checks.
TEST(TiagoCollisionTest, CoveredTrajectoryChecksGiveTheUncoveredVerdict) {
  BarrelWorld world;
  const Uncovered uncovered(*world.checker);
  motion::SweepResolution resolution;
  resolution.lever_arm_m = motion::LeverArms(TiagoModel());
  resolution.sweep_step_m = 0.005;
  int clean = 0, blocked = 0;
  long covered_checks = 0, dense_checks = 0;
  for (int k = 0; k < 60; ++k) {
    Eigen::VectorXd a = world.Random();
    while (!world.checker->IsFreeWithMargin(a, 0.01)) a = world.Random();
    Eigen::VectorXd b = a;  // an arm move on one base, of up to 0.6 rad per joint
    for (int i = 3; i < b.size(); ++i) b[i] += 1.2 * (world.unit(world.rng) - 0.5);
    std::vector<TrajectoryPoint> points;
    for (int i = 0; i <= 10; ++i) points.push_back({0.1 * i, a + (b - a) * (0.1 * i), {}});
    const motion::TrajectoryCheck fast =
        motion::CheckTrajectory(*world.checker, points, resolution, 0.01);
    const motion::TrajectoryCheck dense =
        motion::CheckTrajectory(uncovered, points, resolution, 0.01);
    ASSERT_EQ(fast.clean, dense.clean) << "leg " << k;
    EXPECT_EQ(fast.t_s, dense.t_s) << "leg " << k;
    (fast.clean ? clean : blocked) += 1;
    covered_checks += fast.checks;
    dense_checks += dense.checks;
  }
  EXPECT_GT(clean, 3);
  EXPECT_GT(blocked, 3);
  EXPECT_LT(covered_checks, dense_checks);
}

}  // namespace
}  // namespace manitour::sim
