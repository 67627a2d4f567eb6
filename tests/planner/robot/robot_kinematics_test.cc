#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "planner/robot/kinematics.h"
#include "planner/robot/robot_model.h"

namespace manitour::robot {
namespace {

const std::string kTiagoUrdf = std::string(MANITOUR_SOURCE_DIR) + "/models/tiago/tiago.urdf";

// [x, y, yaw, torso, arm_1..arm_7]
Eigen::VectorXd TiagoQ(double x, double y, double yaw, double torso,
                       std::initializer_list<double> arm) {
  Eigen::VectorXd q(11);
  q << x, y, yaw, torso, 0, 0, 0, 0, 0, 0, 0;
  int i = 4;
  for (double v : arm) q[i++] = v;
  return q;
}

Eigen::VectorXd RandomWithinLimits(const RobotModel& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(model.num_q());
  for (int i = 0; i < model.num_q(); ++i) {
    const Joint& j = model.joints()[i];
    const double lo = std::isfinite(j.lower) ? j.lower : -2.0;
    const double hi = std::isfinite(j.upper) ? j.upper : 2.0;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

class TiagoKinematicsTest : public ::testing::Test {
 protected:
  RobotModel model_ = RobotModel::FromUrdfFile(kTiagoUrdf);
  KinematicsData data_{model_};

  Eigen::Vector3d LinkPosition(const std::string& name) const {
    return data_.X_WL[model_.LinkIndex(name)].translation();
  }
};

// Reference poses of tiago_facts.md §3 (grasp frame = tool_tip), base at the origin.
TEST_F(TiagoKinematicsTest, ZeroPoseMatchesTheReferenceTable) {
  ForwardKinematics(model_, Eigen::VectorXd::Zero(11), &data_);
  EXPECT_TRUE(LinkPosition("torso_lift_link").isApprox(Eigen::Vector3d(-0.062, 0, 0.8885), 1e-9));
  EXPECT_LT((LinkPosition("arm_1_link") - Eigen::Vector3d(0.09305, 0.014, 0.7375)).norm(), 1e-4);
  EXPECT_LT((LinkPosition("arm_4_link") - Eigen::Vector3d(0.08705, -0.42250, 0.68650)).norm(),
            1e-4);
  EXPECT_LT((LinkPosition("arm_6_link") - Eigen::Vector3d(0.11405, -0.73450, 0.70650)).norm(),
            1e-4);
  EXPECT_LT((LinkPosition("arm_tool_link") - Eigen::Vector3d(0.11405, -0.78050, 0.70650)).norm(),
            1e-4);
  EXPECT_LT(
      (LinkPosition("gripper_grasping_frame") - Eigen::Vector3d(0.11405, -0.93108, 0.70650)).norm(),
      1e-4);
  EXPECT_LT((LinkPosition("head_2_link") - Eigen::Vector3d(0.125, 0, 0.9865)).norm(), 1e-4);
  // Approach axis (tool X) points along -y at q = 0.
  EXPECT_LT((data_.X_WT.linear().col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-9);
}

TEST_F(TiagoKinematicsTest, HomePoseMatchesTheReference) {
  ForwardKinematics(model_, TiagoQ(0, 0, 0, 0.15, {0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0}),
                    &data_);
  EXPECT_LT((data_.X_WT.translation() - Eigen::Vector3d(0.14117, 0.16832, 0.76942)).norm(), 1e-4);
  EXPECT_LT((LinkPosition("arm_tool_link") - Eigen::Vector3d(0.14793, 0.15963, 0.61925)).norm(),
            1e-4);
  ForwardKinematics(model_, TiagoQ(0, 0, 0, 0.0, {0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0}),
                    &data_);
  EXPECT_NEAR(data_.X_WT.translation().z(), 0.61942, 1e-4);
}

TEST_F(TiagoKinematicsTest, ForwardReachMatchesTheReference) {
  ForwardKinematics(model_, TiagoQ(0, 0, 0, 0.35, {M_PI / 2, 0, 0, 0, 0, 0, 0}), &data_);
  EXPECT_LT((LinkPosition("arm_tool_link") - Eigen::Vector3d(0.88755, 0.035, 1.0565)).norm(), 1e-4);
  EXPECT_LT((data_.X_WT.translation() - Eigen::Vector3d(1.03812, 0.035, 1.0565)).norm(), 1e-4);
}

TEST_F(TiagoKinematicsTest, BaseJointsMoveTheWholeRobot) {
  const Eigen::VectorXd q0 = TiagoQ(0, 0, 0, 0.15, {0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0});
  Eigen::VectorXd q1 = q0;
  q1.head<3>() << 1.5, -0.7, 0.9;
  const Eigen::Isometry3d X0 = ToolPose(model_, q0, &data_);
  const Eigen::Isometry3d X1 = ToolPose(model_, q1, &data_);
  const Eigen::Isometry3d expected = BasePose(1.5, -0.7, 0.9) * X0;
  EXPECT_TRUE(X1.matrix().isApprox(expected.matrix(), 1e-12));
}

TEST_F(TiagoKinematicsTest, ChainAndAllLinkForwardKinematicsAgree) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = RandomWithinLimits(model_, rng);
    const Eigen::Isometry3d X_chain = ToolPose(model_, q, &data_);
    ForwardKinematics(model_, q, &data_);
    EXPECT_LT((X_chain.matrix() - data_.X_WT.matrix()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(X_chain.linear().determinant(), 1.0, 1e-12);
  }
}

// Central finite differences of the tool pose against the analytic Jacobian [v; ω].
void ExpectJacobianMatchesFiniteDifferences(const RobotModel& model, int samples, uint64_t seed) {
  KinematicsData data(model);
  std::mt19937_64 rng(seed);
  const double h = 1e-6;
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd q = RandomWithinLimits(model, rng);
    Jacobian J;
    ToolJacobian(model, q, &data, &J);
    ASSERT_EQ(J.cols(), model.num_q());
    const Eigen::Isometry3d X = data.X_WT;
    for (int i = 0; i < model.num_q(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d Xp = ToolPose(model, qp, &data);
      const Eigen::Isometry3d Xm = ToolPose(model, qm, &data);
      const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
      // ω from R(q+h) R(q-h)^T ≈ exp([2hω]×).
      const Eigen::AngleAxisd aa(Xp.linear() * Xm.linear().transpose());
      const Eigen::Vector3d w = aa.axis() * aa.angle() / (2 * h);
      EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-6) << "joint " << i;
      EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-6) << "joint " << i;
    }
    (void)X;
  }
}

TEST_F(TiagoKinematicsTest, JacobianMatchesFiniteDifferences) {
  ExpectJacobianMatchesFiniteDifferences(model_, 50, 11);
}

TEST(GenericKinematicsTest, JacobianMatchesFiniteDifferencesOnASkewedArm) {
  const char* urdf =
      R"(<robot name="skew"><link name="r"/><link name="a"/><link name="b"/><link name="c"/><link name="t"/>
    <joint name="s" type="prismatic"><parent link="r"/><child link="a"/><origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.1"/>
      <axis xyz="1 1 0"/><limit lower="-0.5" upper="0.5" velocity="1" effort="1"/></joint>
    <joint name="h1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.3 0 0" rpy="1 0.5 0"/>
      <axis xyz="0.2 0.3 0.9"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
    <joint name="h2" type="continuous"><parent link="b"/><child link="c"/><origin xyz="0 0.25 0.1"/>
      <axis xyz="0 -1 0"/><limit velocity="1" effort="1"/></joint>
    <joint name="f" type="fixed"><parent link="c"/><child link="t"/><origin xyz="0.2 0 0.05" rpy="0 1 0"/></joint>
    </robot>)";
  RobotModelOptions options;
  options.tool_frame = "t";
  ExpectJacobianMatchesFiniteDifferences(RobotModel::FromUrdfString(urdf, options), 50, 5);
  options.fixed_base = true;
  ExpectJacobianMatchesFiniteDifferences(RobotModel::FromUrdfString(urdf, options), 50, 6);
}

}  // namespace
}  // namespace manitour::robot
