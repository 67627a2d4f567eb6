// Swept checks on a world of exact geometry: a "robot" whose only coordinate q[0] turns a point at
// 1 m from the axis, and a wall 4 mm thick that the point crosses at angle 0.31 rad. A joint step
// of 0.02 rad moves the point 20 mm, five times the wall's thickness.
#include "planner/motion/swept_check.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/motion/path_planner.h"
#include "planner/motion/tour_motion.h"
#include "planner/robot/robot_model.h"
#include "tests/support/planar_world.h"

namespace manitour::motion {
namespace {

class ThinWall : public testing::MarginWorld {
 public:
  bool IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin,
                        CollisionPair* pair) const override {
    // Distance (m) of the point at angle q[0] on the unit circle from the wall's mid-line.
    const double d = std::abs(q[0] - 0.31) * 1.0 - 0.002;
    const bool free = d >= margin;
    if (!free && pair) *pair = {"point", "wall"};
    return free;
  }
};

TEST(SweptCheckTest, JointStepAloneStepsOverAThinWallAndTheSweepStepDoesNot) {
  ThinWall wall;
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(1, 0.0),
                        b = Eigen::VectorXd::Constant(1, 0.6);
  // 0.02 rad per check: samples at 0.30 and 0.32 are 10 mm from the mid-line, both free.
  EXPECT_TRUE(SegmentIsFree(wall, a, b, 0.02, 0.0));
  SweepResolution r;
  r.check_step = 0.02;
  r.lever_arm_m = Eigen::VectorXd::Constant(1, 1.0);
  r.sweep_step_m = 0.002;
  CollisionPair pair;
  double where = -1;
  EXPECT_FALSE(SweptSegmentIsFree(wall, a, b, r, 0.0, &pair, &where));
  EXPECT_EQ(pair.body_b, "wall");
  EXPECT_NEAR(where * 0.6, 0.31, 0.004);
}

TEST(SweptCheckTest, PathCheckAgreesWithItsSegmentsWhicheverSegmentIsBlocked) {
  ThinWall wall;
  SweepResolution r;
  r.check_step = 0.02;
  r.lever_arm_m = Eigen::VectorXd::Constant(1, 1.0);
  r.sweep_step_m = 0.002;
  const auto q = [](double x) { return Eigen::VectorXd::Constant(1, x); };
  // The wall at 0.31 rad: a path that stays on one side is free, one that crosses it in its
  // first, middle or last segment is not; a waypoint on the wall is not either.
  const std::vector<std::vector<Eigen::VectorXd>> paths = {
      {q(0.0), q(0.1), q(0.25)},        {q(0.0), q(0.2), q(-0.3), q(0.29)},
      {q(0.6), q(0.35), q(1.0)},        {q(0.0), q(0.6), q(0.5), q(0.9)},
      {q(0.0), q(0.1), q(0.2), q(0.5)}, {q(0.9), q(0.5), q(0.0), q(0.2)},
      {q(0.0), q(0.31), q(0.0)}};
  for (const auto& path : paths) {
    bool segments = true;
    for (size_t k = 1; k < path.size(); ++k)
      segments = segments && SweptSegmentIsFree(wall, path[k - 1], path[k], r, 0.0);
    EXPECT_EQ(SweptPathIsFree(wall, path, r, 0.0), segments)
        << path.front()[0] << " ... " << path.back()[0];
  }
  EXPECT_TRUE(SweptPathIsFree(wall, paths[0], r, 0.0));
  EXPECT_FALSE(SweptPathIsFree(wall, paths[3], r, 0.0));
}

TEST(SweptCheckTest, StepsFollowTheLongestLeverAndTheJointStep) {
  SweepResolution r;
  r.check_step = 0.1;
  r.lever_arm_m = Eigen::Vector2d(1.0, 0.5);
  r.sweep_step_m = 0.01;
  // Sweep bound 1.0·0.2 + 0.5·0.4 = 0.4 m → 40 steps; joint step alone: 4.
  EXPECT_EQ(r.Steps(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.2, -0.4)), 40);
  r.lever_arm_m.resize(0);
  EXPECT_EQ(r.Steps(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.2, -0.4)), 4);
  EXPECT_EQ(r.Steps(Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0)), 1);
}

TEST(SweptCheckTest, TrajectoryCheckFindsTheContactBetweenSamples) {
  ThinWall wall;
  // Samples every 0.05 rad: none inside the wall.
  std::vector<TrajectoryPoint> points;
  for (int i = 0; i <= 12; ++i) {
    points.push_back({0.1 * i, Eigen::VectorXd::Constant(1, 0.05 * i), Eigen::VectorXd()});
  }
  SweepResolution r;
  r.check_step = 1.0;
  EXPECT_TRUE(CheckTrajectory(wall, points, r, 0.0).clean);  // 1 check per sample interval
  r.lever_arm_m = Eigen::VectorXd::Constant(1, 1.0);
  r.sweep_step_m = 0.001;
  const TrajectoryCheck c = CheckTrajectory(wall, points, r, 0.0);
  EXPECT_FALSE(c.clean);
  EXPECT_NEAR(c.t_s, 0.31 / 0.05 * 0.1, 0.01);
  EXPECT_EQ(c.pair.body_a, "point");
}

TEST(SweptCheckTest, LeverArmsBoundTheChainAfterEachJoint) {
  // Two revolute joints 0.5 m apart, the tool 0.3 m past the second; a prismatic joint first.
  const std::string urdf = R"(<robot name="r">
    <link name="base"/><link name="l0"/><link name="l1"/><link name="l2"/><link name="tool"/>
    <joint name="slide" type="prismatic"><parent link="base"/><child link="l0"/>
      <axis xyz="0 0 1"/><limit lower="0" upper="0.3" velocity="0.1" effort="1"/></joint>
    <joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/>
      <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
    <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
      <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
    <joint name="t" type="fixed"><parent link="l2"/><child link="tool"/><origin xyz="0.3 0 0"/></joint>
  </robot>)";
  robot::RobotModelOptions o;
  o.tool_frame = "tool";
  o.fixed_base = true;
  const robot::RobotModel model = robot::RobotModel::FromUrdfString(urdf, o);
  ASSERT_EQ(model.num_q(), 3);
  const Eigen::VectorXd lever = LeverArms(model, 0.1);
  EXPECT_DOUBLE_EQ(lever[0], 1.0);
  EXPECT_NEAR(lever[1], 0.5 + 0.3 + 0.1, 1e-12);
  EXPECT_NEAR(lever[2], 0.3 + 0.1, 1e-12);
}

}  // namespace
}  // namespace manitour::motion
