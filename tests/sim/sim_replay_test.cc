// Replay of synthetic legs on the TIAGo in MuJoCo physics.
#include <gtest/gtest.h>

#include "planner/common/error.h"
#include "planner/robot/kinematics.h"
#include "sim/collision_checker.h"
#include "sim/replay.h"
#include "tests/sim/tiago_fixture.h"

namespace manitour::sim {
namespace {

using testing::TiagoHome;
using testing::TiagoModel;
using testing::TiagoScene;

Eigen::VectorXd Unfolded() {
  Eigen::VectorXd q = TiagoHome();
  q.segment(3, 8) << 0.30, 0.21, -0.2, -2.2, 1.15, -1.57, 0.2, 0.0;  // play_motion unfold_arm
  return q;
}

Eigen::Isometry3d ToolAt(const Eigen::VectorXd& q) {
  robot::KinematicsData kin(TiagoModel());
  return robot::ToolPose(TiagoModel(), q, &kin);
}

TEST(ReplayTest, ArmAndBaseLegsReachTheirGoalsWithoutCollisions) {
  const Replayer dut(TiagoScene(), TiagoModel().joint_names());
  const Eigen::VectorXd v = TiagoModel().velocity_limits() * 0.5;
  const Eigen::VectorXd home = TiagoHome(), unfolded = Unfolded();
  Eigen::VectorXd driven = home;
  driven.head<3>() << 0.6, 0.2, 0.5;
  Eigen::VectorXd driven_unfolded = unfolded;
  driven_unfolded.head<3>() = driven.head<3>();
  std::vector<Leg> legs = {SmoothLeg(LegKind::kUnfold, home, unfolded, v),
                           SmoothLeg(LegKind::kFold, unfolded, home, v),
                           SmoothLeg(LegKind::kBase, home, driven, v),
                           SmoothLeg(LegKind::kUnfold, driven, driven_unfolded, v)};
  legs[0].to_task = "t0";
  legs[3].to_task = "t1";
  const std::map<std::string, Eigen::Isometry3d> targets = {{"t0", ToolAt(unfolded)},
                                                            {"t1", ToolAt(driven_unfolded)}};
  const ReplayResult r = dut.Run(home, legs, targets);
  ASSERT_EQ(r.legs.size(), legs.size());
  EXPECT_EQ(r.collisions, 0);
  for (const auto& leg : r.legs) {
    for (const auto& c : leg.contacts)
      ADD_FAILURE() << c.body_a << " - " << c.body_b << " at " << c.t_s;
    EXPECT_TRUE(leg.settled) << ToString(leg.kind);
    // Measured time: the reference plus a short settling, never shorter than the reference.
    EXPECT_GE(leg.measured_s, leg.predicted_s - 1e-9);
    EXPECT_LE(leg.measured_s, leg.predicted_s + 0.6) << ToString(leg.kind);
  }
  EXPECT_EQ(r.tasks, 2);
  EXPECT_EQ(r.tasks_reached, 2);
  EXPECT_LE(r.max_pose_error_m, 0.002);
  EXPECT_LE(r.max_pose_error_rad, M_PI / 180.0);
}

TEST(ReplayTest, CollidingMotionIsDetectedAndNamesTheBodies) {
  const Replayer dut(TiagoScene(), TiagoModel().joint_names());
  Eigen::VectorXd into_torso = TiagoHome();
  into_torso[4] =
      1.5;  // the home pose with arm_1 swung by 1.3 rad: the wrist goes through the torso
  // The checker agrees that the goal is in collision.
  ASSERT_FALSE(MujocoCollisionChecker(TiagoScene(), TiagoModel().joint_names()).IsFree(into_torso));
  const std::vector<Leg> legs = {
      SmoothLeg(LegKind::kArm, TiagoHome(), into_torso, TiagoModel().velocity_limits() * 0.5)};
  const ReplayResult r = dut.Run(TiagoHome(), legs);
  ASSERT_GT(r.collisions, 0);
  const ReplayContact& c = r.legs[0].contacts[0];
  EXPECT_FALSE(c.body_a.empty());
  EXPECT_FALSE(c.body_b.empty());
  EXPECT_EQ(c.kind_a, BodyKind::kRobot);
  EXPECT_GT(c.t_s, 0.0);
  EXPECT_GT(c.depth_m, 0.0);
  bool arm_named = false;
  for (const auto& contact : r.legs[0].contacts) {
    arm_named |= contact.body_a.rfind("arm_", 0) == 0 || contact.body_b.rfind("arm_", 0) == 0;
  }
  EXPECT_TRUE(arm_named);
}

TEST(ReplayTest, MalformedLegIsAnErrorNamingIt) {
  const Replayer dut(TiagoScene(), TiagoModel().joint_names());
  Leg bad;
  bad.points.push_back({0.0, Eigen::VectorXd::Zero(3), {}});
  try {
    dut.Run(TiagoHome(), {bad});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("legs[0].points[0]: expected 11 joint values"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace manitour::sim
