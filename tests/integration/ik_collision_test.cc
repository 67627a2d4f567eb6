// IK with collision-aware acceptance on the MuJoCo-backed checker (sim/collision_checker.h): a
// solution in collision is never returned when collision checking is on.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>

#include "planner/ik/solver.h"
#include "planner/robot/kinematics.h"
#include "planner/robot/robot_model.h"
#include "sim/collision_checker.h"
#include "sim/scene.h"

namespace manitour::ik {
namespace {

std::string ModelPath(const std::string& file) {
  return std::string(MANITOUR_SOURCE_DIR) + "/models/tiago/" + file;
}

class IkCollisionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::SceneSpec spec;
    spec.urdf_path = ModelPath("tiago.urdf");
    spec.disabled_pairs_path = ModelPath("tiago.collision.yaml");
    // A table in front of the robot: many IK solutions for targets just above it hit it.
    sim::ObstacleSpec table;
    table.name = "table";
    table.box_size_m = Eigen::Vector3d(0.6, 1.2, 0.7);
    table.X_WO.translation() = Eigen::Vector3d(0.85, 0.0, 0.35);
    spec.obstacles.push_back(table);
    scene_ = sim::Scene::Build(spec);
    model_ = std::make_unique<robot::RobotModel>(
        robot::RobotModel::FromUrdfFile(ModelPath("tiago.urdf")));
    checker_ = std::make_unique<sim::MujocoCollisionChecker>(scene_, model_->joint_names());
  }
  static void TearDownTestSuite() {
    checker_.reset();
    model_.reset();
    scene_.reset();
  }

  // Targets just above the table top and around the robot, approach pointing down or forward.
  static std::vector<Target> Targets(int count, uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(0.45, 0.75), uy(-0.45, 0.2), uz(0.70, 0.95),
        coin(0, 1);
    std::vector<Target> targets;
    for (int i = 0; i < count; ++i) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() << ux(rng), uy(rng), uz(rng);
      if (coin(rng) < 0.5) {
        X.linear() =
            Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // x down
      }
      targets.push_back(Target::Axis(X, 0.05));
    }
    return targets;
  }

  static std::shared_ptr<const sim::Scene> scene_;
  static std::unique_ptr<robot::RobotModel> model_;
  static std::unique_ptr<sim::MujocoCollisionChecker> checker_;
};

std::shared_ptr<const sim::Scene> IkCollisionTest::scene_;
std::unique_ptr<robot::RobotModel> IkCollisionTest::model_;
std::unique_ptr<sim::MujocoCollisionChecker> IkCollisionTest::checker_;

TEST_F(IkCollisionTest, HomePoseIsFreeAndTheTableIsSeen) {
  Eigen::VectorXd q(11);
  q << 0, 0, 0, 0.15, 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0;
  EXPECT_TRUE(checker_->IsFree(q));
  q[0] = 0.8;  // drive the base into the table
  CollisionPair pair;
  EXPECT_FALSE(checker_->IsFree(q, &pair));
}

TEST_F(IkCollisionTest, ASolutionInCollisionIsNeverReturned) {
  const std::vector<Target> targets = Targets(60, 1);
  IkOptions plain;
  IkOptions checked;
  checked.collision_checker = checker_.get();
  Solver without(*model_, plain), with(*model_, checked);
  int colliding_without = 0, ok_with = 0, in_collision_status = 0, rescued = 0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    std::mt19937_64 rng_a(100 + i), rng_b(100 + i);
    const IkResult a = without.SolveFixedBase(Eigen::Vector3d::Zero(), targets[i], rng_a);
    CollisionPair pa;
    if (a.ok() && !checker_->IsFree(a.q, &pa)) {
      ++colliding_without;
      if (std::getenv("IK_DEBUG")) std::printf("%s - %s\n", pa.body_a.c_str(), pa.body_b.c_str());
    }
    const IkResult b = with.SolveFixedBase(Eigen::Vector3d::Zero(), targets[i], rng_b);
    if (b.ok()) {
      ++ok_with;
      CollisionPair pair;
      EXPECT_TRUE(checker_->IsFree(b.q, &pair))
          << "target " << i << ": " << pair.body_a << " – " << pair.body_b;
    }
    if (b.status == IkStatus::kInCollision) ++in_collision_status;
    if (b.ok() && a.ok() && !checker_->IsFree(a.q)) ++rescued;
  }
  // The scene is built so that plain IK does produce colliding solutions (the test is meaningful),
  // and collision-aware IK still solves most targets.
  EXPECT_GT(colliding_without, 3);
  EXPECT_GT(ok_with, 20);
  EXPECT_GT(rescued, 0) << "a rejected solution must lead to another attempt";
  std::printf("plain colliding %d, checked ok %d, in_collision %d, rescued %d of %zu\n",
              colliding_without, ok_with, in_collision_status, rescued, targets.size());
}

TEST_F(IkCollisionTest, WholeBodyAndBatchSolutionsAreFree) {
  const std::vector<Target> targets = Targets(30, 2);
  IkOptions checked;
  checked.collision_checker = checker_.get();
  std::vector<IkQuery> queries;
  for (const Target& t : targets) {
    IkQuery q;
    q.target = t;
    q.whole_body = true;
    q.region = BaseRegion::InFrontOf(t);
    q.num_solutions = 2;
    queries.push_back(q);
  }
  const auto results = SolveBatch(*model_, checked, queries, 5, 2);
  int found = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    for (const IkResult& r : results[i]) {
      if (!r.ok()) {  // no solution: the one result is the failure, with its diagnostics
        EXPECT_EQ(results[i].size(), 1u);
        continue;
      }
      ++found;
      EXPECT_TRUE(checker_->IsFree(r.q));
      EXPECT_TRUE(queries[i].region.Contains(r.q[0], r.q[1], r.q[2]));
    }
  }
  EXPECT_GT(found, 20);
}

}  // namespace
}  // namespace manitour::ik
