#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "planner/common/error.h"
#include "planner/ik/solver.h"
#include "planner/robot/kinematics.h"
#include "tests/support/regex.h"

namespace manitour::ik {
namespace {

using manitour::testing::Matches;

using robot::RobotModel;

const std::string kTiagoUrdf = std::string(MANITOUR_SOURCE_DIR) + "/models/tiago/tiago.urdf";

Eigen::VectorXd RandomArm(const RobotModel& model, const Eigen::Vector3d& base,
                          std::mt19937_64& rng) {
  Eigen::VectorXd q(model.num_q());
  q.head(model.num_base_joints()) = base.head(model.num_base_joints());
  for (int i = model.num_base_joints(); i < model.num_q(); ++i) {
    q[i] = std::uniform_real_distribution<double>(model.joints()[i].lower,
                                                  model.joints()[i].upper)(rng);
  }
  return q;
}

// A target reached exactly by configuration q, with the standoff applied along the approach.
Target TargetOf(const RobotModel& model, const Eigen::VectorXd& q, TargetKind kind,
                double standoff) {
  robot::KinematicsData data(model);
  Eigen::Isometry3d X = robot::ToolPose(model, q, &data);
  X.translation() += standoff * X.linear().col(0);
  return kind == TargetKind::kAxis ? Target::Axis(X, standoff) : Target::Pose(X, standoff);
}

void ExpectRoundTrip(const RobotModel& model, const IkResult& r, const Target& target) {
  robot::KinematicsData data(model);
  double pos, rot;
  Residual(model, r.q, target, &data, &pos, &rot);
  EXPECT_LT(pos, 1e-6);
  EXPECT_LT(rot, 1e-5);
  EXPECT_TRUE(model.WithinLimits(r.q, 0.0)) << r.q.transpose();
}

class TiagoIkTest : public ::testing::Test {
 protected:
  RobotModel model_ = RobotModel::FromUrdfFile(kTiagoUrdf);
};

TEST_F(TiagoIkTest, FixedBaseRoundTripOnRandomReachableTargets) {
  for (TargetKind kind : {TargetKind::kAxis, TargetKind::kPose}) {
    Solver dut(model_);
    std::mt19937_64 gen(1), rng(2);
    int ok = 0;
    const int samples = 200;
    for (int k = 0; k < samples; ++k) {
      const Eigen::Vector3d base(0.3 * k / samples, -0.2, 0.1 * k);
      const Target target = TargetOf(model_, RandomArm(model_, base, gen), kind, 0.05);
      const IkResult r = dut.SolveFixedBase(base, target, rng);
      if (!r.ok()) continue;
      ++ok;
      ExpectRoundTrip(model_, r, target);
      EXPECT_EQ(r.q.head<3>(), base) << "the base must not move";
    }
    EXPECT_GE(ok, samples * 97 / 100) << "kind " << static_cast<int>(kind);
  }
}

TEST_F(TiagoIkTest, AxisTargetLeavesRollFreeButAlignsTheApproach) {
  Solver dut(model_);
  std::mt19937_64 gen(3), rng(4);
  const Target target =
      TargetOf(model_, RandomArm(model_, Eigen::Vector3d::Zero(), gen), TargetKind::kAxis, 0.1);
  const IkResult r = dut.SolveFixedBase(Eigen::Vector3d::Zero(), target, rng);
  ASSERT_TRUE(r.ok());
  robot::KinematicsData data(model_);
  const Eigen::Isometry3d X = robot::ToolPose(model_, r.q, &data);
  EXPECT_LT((X.linear().col(0) - target.X_WTask.linear().col(0)).norm(), 1e-5);
  // The tool point is standoff in front of the task point (outside, against the approach).
  EXPECT_LT(
      (X.translation() - (target.X_WTask.translation() - 0.1 * target.X_WTask.linear().col(0)))
          .norm(),
      1e-6);
}

TEST_F(TiagoIkTest, WholeBodyKeepsTheBaseInItsRegion) {
  Solver dut(model_);
  std::mt19937_64 gen(5), rng(6);
  int ok = 0;
  const int samples = 100;
  for (int k = 0; k < samples; ++k) {
    const Target target = TargetOf(model_, RandomArm(model_, Eigen::Vector3d(1, 2, 0.5), gen),
                                   TargetKind::kAxis, 0.05);
    const BaseRegion region = BaseRegion::InFrontOf(target);
    const IkResult r = dut.SolveWholeBody(target, region, rng);
    if (!r.ok()) continue;
    ++ok;
    ExpectRoundTrip(model_, r, target);
    EXPECT_TRUE(region.Contains(r.q[0], r.q[1], r.q[2], 1e-9)) << r.q.head<3>().transpose();
  }
  EXPECT_GE(ok, samples * 90 / 100);
}

TEST_F(TiagoIkTest, TargetTwoMetresAboveTheRobotIsNotConvergedQuickly) {
  IkOptions options;
  Solver dut(model_, options);
  std::mt19937_64 rng(7);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0.2, 0.0, 1.46 + 2.0;
  const IkResult r = dut.SolveFixedBase(Eigen::Vector3d::Zero(), Target::Axis(X, 0.0), rng);
  EXPECT_EQ(r.status, IkStatus::kNotConverged);
  EXPECT_GT(r.position_error_m, 1.0);
  EXPECT_LE(r.iterations, options.max_attempts * options.max_iterations);
  EXPECT_TRUE(model_.WithinLimits(r.q));
}

TEST_F(TiagoIkTest, SameSeedGivesTheSameSolution) {
  std::mt19937_64 gen(8);
  const Target target =
      TargetOf(model_, RandomArm(model_, Eigen::Vector3d::Zero(), gen), TargetKind::kAxis, 0.05);
  const BaseRegion region = BaseRegion::InFrontOf(target);
  Solver a(model_), b(model_);
  std::mt19937_64 rng_a(42), rng_b(42);
  const IkResult ra = a.SolveWholeBody(target, region, rng_a);
  const IkResult rb = b.SolveWholeBody(target, region, rng_b);
  EXPECT_EQ(ra.status, rb.status);
  EXPECT_EQ(ra.q, rb.q);
  EXPECT_EQ(ra.iterations, rb.iterations);
}

TEST_F(TiagoIkTest, SolveManyReturnsDistinctSolutions) {
  IkOptions options;
  Solver dut(model_, options);
  std::mt19937_64 gen(9), rng(10);
  const Target target =
      TargetOf(model_, RandomArm(model_, Eigen::Vector3d::Zero(), gen), TargetKind::kAxis, 0.05);
  const std::vector<IkResult> many =
      dut.SolveMany(target, Eigen::Vector3d::Zero(), nullptr, 4, rng);
  ASSERT_GE(many.size(), 2u);
  for (std::size_t i = 0; i < many.size(); ++i) {
    ExpectRoundTrip(model_, many[i], target);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GT((many[i].q - many[j].q).cwiseAbs().maxCoeff(), options.distinct_threshold);
    }
  }
}

// A real, if simple, world: a table top at height `top_m` that the tool frame must stay above.
class TableTopChecker : public CollisionChecker {
 public:
  TableTopChecker(const RobotModel& model, double top_m) : model_(model), top_m_(top_m) {}
  bool IsFree(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionPair* pair) const override {
    robot::KinematicsData data(model_);
    const bool free = robot::ToolPose(model_, q, &data).translation().z() >= top_m_;
    if (!free && pair != nullptr) *pair = {"table", model_.tool_frame()};
    return free;
  }

 private:
  const RobotModel& model_;
  double top_m_;
};

TEST_F(TiagoIkTest, RejectedSolutionsAreCountedByPairWithTheLastConfiguration) {
  // A target under the table top: every converged attempt is rejected.
  std::mt19937_64 gen(21);
  Eigen::VectorXd q = RandomArm(model_, Eigen::Vector3d::Zero(), gen);
  robot::KinematicsData data(model_);
  const double tool_z = robot::ToolPose(model_, q, &data).translation().z();
  const TableTopChecker table(model_, tool_z + 0.3);
  IkOptions options;
  options.collision_checker = &table;
  Solver dut(model_, options);
  std::mt19937_64 rng(22);
  const Target target = Target::Pose(robot::ToolPose(model_, q, &data));
  const IkResult r = dut.SolveFixedBase(Eigen::Vector3d::Zero(), target, rng);
  ASSERT_EQ(r.status, IkStatus::kInCollision);
  ASSERT_EQ(r.rejected.size(), 1u);  // (tool_tip, table) and (table, tool_tip) are one pair
  EXPECT_EQ(r.rejected[0].first.body_a, "table");
  EXPECT_GE(r.rejected[0].second, 1);
  EXPECT_LE(r.rejected[0].second, r.attempts);
  ASSERT_EQ(r.q_rejected.size(), model_.num_q());
  EXPECT_FALSE(table.IsFree(r.q_rejected, nullptr));
  double pos = 0, rot = 0;
  Residual(model_, r.q_rejected, target, &data, &pos, &rot);
  EXPECT_LT(pos, 1e-6);

  // SolveMany finds none and hands back the failure; a batch returns it as the query's one result.
  std::mt19937_64 rng2(23);
  IkResult failure;
  EXPECT_TRUE(dut.SolveMany(target, Eigen::Vector3d::Zero(), nullptr, 3, rng2, &failure).empty());
  EXPECT_EQ(failure.status, IkStatus::kInCollision);
  EXPECT_FALSE(failure.rejected.empty());
  IkQuery query;
  query.target = target;
  query.num_solutions = 3;
  const auto batch = SolveBatch(model_, options, {query}, 5, 1);
  ASSERT_EQ(batch.size(), 1u);
  ASSERT_EQ(batch[0].size(), 1u);
  EXPECT_EQ(batch[0][0].status, IkStatus::kInCollision);
}

TEST_F(TiagoIkTest, BatchResultsDoNotDependOnTheThreadCount) {
  std::mt19937_64 gen(11);
  std::vector<IkQuery> queries;
  for (int k = 0; k < 40; ++k) {
    IkQuery query;
    query.base = Eigen::Vector3d(0.1 * k, 0, 0);
    query.target = TargetOf(model_, RandomArm(model_, query.base, gen), TargetKind::kAxis, 0.05);
    query.whole_body = (k % 3 == 0);
    query.region = BaseRegion::InFrontOf(query.target);
    query.num_solutions = (k % 5 == 0) ? 3 : 1;
    queries.push_back(query);
  }
  const auto one = SolveBatch(model_, {}, queries, 99, 1);
  const auto two = SolveBatch(model_, {}, queries, 99, 2);
  ASSERT_EQ(one.size(), queries.size());
  int ok = 0;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    ASSERT_EQ(one[i].size(), two[i].size());
    for (std::size_t j = 0; j < one[i].size(); ++j) {
      EXPECT_EQ(one[i][j].q, two[i][j].q);
      ok += one[i][j].ok();
    }
  }
  EXPECT_GT(ok, 30);
}

TEST_F(TiagoIkTest, InvalidOptionsNameTheField) {
  IkOptions options;
  options.posture_gain = 1.5;
  try {
    Solver dut(model_, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Matches(e.what(), "posture_gain")) << e.what();
  }
}

TEST_F(TiagoIkTest, NearbyTargetsGiveNearbySolutions) {
  // The preferred posture as secondary objective: two targets 1 cm apart are solved by nearby
  // configurations (the first attempt of each starts from the same posture).
  Solver dut(model_);
  std::mt19937_64 rng(14);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0.75, -0.25, 0.9;
  int compared = 0;
  for (int k = 0; k < 10; ++k) {
    X.translation().y() = -0.3 + 0.05 * k;
    Eigen::Isometry3d Y = X;
    Y.translation().z() += 0.01;
    const IkResult a = dut.SolveFixedBase(Eigen::Vector3d::Zero(), Target::Axis(X, 0.05), rng);
    const IkResult b = dut.SolveFixedBase(Eigen::Vector3d::Zero(), Target::Axis(Y, 0.05), rng);
    if (!a.ok() || !b.ok() || a.attempts > 1 || b.attempts > 1) continue;
    ++compared;
    EXPECT_LT((a.q - b.q).cwiseAbs().maxCoeff(), 0.2) << "k " << k;
  }
  EXPECT_GE(compared, 5);
}

TEST_F(TiagoIkTest, TimeBudgetStopsAfterTheFirstAttempt) {
  IkOptions options;
  options.time_budget_s = 1e-9;
  Solver dut(model_, options);
  std::mt19937_64 rng(15);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0.0, 0.0, 3.5;
  const IkResult r = dut.SolveFixedBase(Eigen::Vector3d::Zero(), Target::Axis(X), rng);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.attempts, 1);
}

TEST(PlanarIkTest, TargetJustBeyondAJointLimitIsAtLimits) {
  // Two 5 cm links, joints limited to ±1 rad: the target of q = (1.1, 0) is 5 mm out of reach.
  const char* urdf =
      R"(<robot name="planar"><link name="r"/><link name="a"/><link name="b"/><link name="t"/>
    <joint name="j1" type="revolute"><parent link="r"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
    <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.05 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
    <joint name="f" type="fixed"><parent link="b"/><child link="t"/><origin xyz="0.05 0 0"/></joint></robot>)";
  robot::RobotModelOptions mo;
  mo.tool_frame = "t";
  mo.fixed_base = true;
  const RobotModel model = RobotModel::FromUrdfString(urdf, mo);
  Eigen::VectorXd q(2);
  q << 1.1, 0.0;
  robot::KinematicsData data(model);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = robot::ToolPose(model, q, &data).translation();
  IkOptions options;
  options.max_attempts = 5;
  Solver dut(model, options);
  std::mt19937_64 rng(16);
  // An axis target would also constrain the approach; use the position with the matching axis.
  X.linear() = robot::ToolPose(model, q, &data).linear();
  const IkResult r = dut.SolveFixedBase(Eigen::Vector3d::Zero(), Target::Pose(X), rng);
  EXPECT_EQ(r.status, IkStatus::kAtLimits) << ToString(r.status) << " " << r.position_error_m;
  EXPECT_TRUE(model.WithinLimits(r.q, 0.0));
  EXPECT_GT(r.position_error_m, 1e-3);
}

TEST(GenericIkTest, SixAxisArmWithoutTorsoSolvesPoses) {
  const char* urdf = R"(<robot name="six"><link name="root"/>
    <link name="l1"/><link name="l2"/><link name="l3"/><link name="l4"/><link name="l5"/><link name="l6"/><link name="tip"/>
    <joint name="j1" type="revolute"><parent link="root"/><child link="l1"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="1"/></joint>
    <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="2" effort="1"/></joint>
    <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0.4 0 0"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" velocity="2" effort="1"/></joint>
    <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0.3 0 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" velocity="2" effort="1"/></joint>
    <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/><origin xyz="0.05 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="2" effort="1"/></joint>
    <joint name="j6" type="revolute"><parent link="l5"/><child link="l6"/><origin xyz="0.05 0 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" velocity="2" effort="1"/></joint>
    <joint name="t" type="fixed"><parent link="l6"/><child link="tip"/><origin xyz="0.1 0 0"/></joint></robot>)";
  robot::RobotModelOptions mo;
  mo.tool_frame = "tip";
  mo.fixed_base = true;
  const RobotModel model = RobotModel::FromUrdfString(urdf, mo);
  Solver dut(model);
  std::mt19937_64 gen(12), rng(13);
  int ok = 0;
  for (int k = 0; k < 50; ++k) {
    const Target target =
        TargetOf(model, RandomArm(model, Eigen::Vector3d::Zero(), gen), TargetKind::kPose, 0.0);
    const IkResult r = dut.SolveFixedBase(Eigen::Vector3d::Zero(), target, rng);
    if (!r.ok()) continue;
    ++ok;
    ExpectRoundTrip(model, r, target);
  }
  EXPECT_GE(ok, 48);
}

}  // namespace
}  // namespace manitour::ik
