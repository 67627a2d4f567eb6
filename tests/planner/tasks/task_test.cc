#include "planner/tasks/task.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/common/error.h"

namespace manitour::tasks {
namespace {

void ExpectRightHandedWithX(const Eigen::Quaterniond& q, const Eigen::Vector3d& d) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  EXPECT_NEAR((R.col(0) - d.normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

TEST(TaskTest, FrameFromAxisIsRightHandedWithXAlongD) {
  for (const Eigen::Vector3d& d :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 0, 1),
        Eigen::Vector3d(0, 0, -2), Eigen::Vector3d(0.3, -0.2, 0.9), Eigen::Vector3d(0, 1, 0),
        Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1e-9, 1, 0)}) {
    SCOPED_TRACE(d.transpose());
    ExpectRightHandedWithX(FrameFromAxis(d), d);
  }
}

TEST(TaskTest, FrameFromAxisFollowsGramSchmidtOfYThenZ) {
  // d = x: Gram–Schmidt of {x, y, z} gives the identity.
  EXPECT_NEAR(
      FrameFromAxis(Eigen::Vector3d::UnitX()).angularDistance(Eigen::Quaterniond::Identity()), 0.0,
      1e-12);
  // d = z: e2 = y, e3 = z × y = −x.
  const Eigen::Matrix3d R = FrameFromAxis(Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR((R.col(1) - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((R.col(2) + Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
}

TEST(TaskTest, AlignAxisKeepsRollWhenAlreadyAligned) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(AlignAxis(q, Eigen::Vector3d(3, 0, 0)).angularDistance(q), 0.0, 1e-12);
  const Eigen::Vector3d d(0.2, 0.5, -0.4);
  ExpectRightHandedWithX(AlignAxis(q, d), d);
  ExpectRightHandedWithX(AlignAxis(q, -Eigen::Vector3d::UnitX()), -Eigen::Vector3d::UnitX());
}

TEST(TaskTest, TransformTaskMovesOriginAndAxis) {
  Task t;
  t.name = "a";
  t.p = Eigen::Vector3d(1, 0, 0);
  t.q = Eigen::Quaterniond::Identity();
  const Eigen::Isometry3d X_WP =
      PoseFromXyzRpy(Eigen::Vector3d(1.2, 0, 0.5), Eigen::Vector3d(0, 0, M_PI / 2));
  const Task dut = TransformTask(X_WP, t);
  EXPECT_EQ(dut.name, "a");
  EXPECT_NEAR((dut.p - Eigen::Vector3d(1.2, 1.0, 0.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((dut.Axis() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((dut.Pose().matrix() - (X_WP * t.Pose()).matrix()).norm(), 0.0, 1e-12);
  EXPECT_EQ(TransformTasks(X_WP, {t, t}).size(), 2u);
}

TEST(TaskTest, RpyIsFixedAxesXYZ) {
  const Eigen::Isometry3d X =
      PoseFromXyzRpy(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 0.2, 0.3));
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_NEAR((X.linear() - expected).norm(), 0.0, 1e-15);
}

TEST(TaskTest, KindNamesRoundTrip) {
  EXPECT_EQ(TaskKindFromString(ToString(TaskKind::kAxis)), TaskKind::kAxis);
  EXPECT_EQ(TaskKindFromString(ToString(TaskKind::kPose)), TaskKind::kPose);
  EXPECT_THROW(TaskKindFromString("roll"), InputError);
}

}  // namespace
}  // namespace manitour::tasks
