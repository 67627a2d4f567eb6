#include "planner/tasks/tspace_metric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/common/error.h"

namespace manitour::tasks {
namespace {

Eigen::Quaterniond RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q;
}

Task MakeTask(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Task t;
  t.p = p;
  t.q = q;
  return t;
}

TEST(TspaceMetricTest, ZeroOnIdenticalTasksAndSymmetric) {
  std::mt19937_64 rng(7);
  for (TaskKind kind : {TaskKind::kAxis, TaskKind::kPose}) {
    TaskMetricOptions opt;
    opt.kind = kind;
    for (int i = 0; i < 100; ++i) {
      const Task u = MakeTask(Eigen::Vector3d(0.1 * i, 0.2, -0.3), RandomRotation(rng));
      const Task v = MakeTask(Eigen::Vector3d(-0.2, 0.01 * i, 0.5), RandomRotation(rng));
      EXPECT_EQ(TaskDistance(u, u, opt), 0.0);
      EXPECT_NEAR(TaskDistance(u, v, opt), TaskDistance(v, u, opt), 1e-14);
      EXPECT_GT(TaskDistance(u, v, opt), 0.0);
    }
  }
}

TEST(TspaceMetricTest, QuaternionAndItsNegativeAreTheSameRotation) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Quaterniond a = RandomRotation(rng);
    const Eigen::Quaterniond b = RandomRotation(rng);
    Eigen::Quaterniond minus_b;
    minus_b.coeffs() = -b.coeffs();
    EXPECT_NEAR(RotationAngle(a, minus_b), RotationAngle(a, b), 1e-14);
    Eigen::Quaterniond minus_a;
    minus_a.coeffs() = -a.coeffs();
    EXPECT_NEAR(RotationAngle(a, minus_a), 0.0, 1e-15);
    const double angle = RotationAngle(a, b);
    EXPECT_GE(angle, 0.0);
    EXPECT_LE(angle, M_PI);
    EXPECT_NEAR(angle, a.angularDistance(b), 1e-9);
  }
}

TEST(TspaceMetricTest, AccurateAtTinyAngles) {
  for (double angle : {1e-8, 3e-10, 1e-6}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
    const Eigen::Quaterniond base(Eigen::AngleAxisd(0.8, Eigen::Vector3d(0, 1, 1).normalized()));
    const Eigen::Quaterniond turned = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)) * base;
    EXPECT_NEAR(RotationAngle(turned, base) / angle, 1.0, 1e-6) << angle;
    // Approach axes: turn about an axis perpendicular to X.
    const Eigen::Vector3d x = base * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d perp = x.unitOrthogonal();
    const Eigen::Vector3d x2 = Eigen::AngleAxisd(angle, perp) * x;
    EXPECT_NEAR(AxisAngle(x, x2) / angle, 1.0, 1e-6) << angle;
  }
}

TEST(TspaceMetricTest, OppositeAxesArePi) {
  Task u = MakeTask(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  Task v = MakeTask(Eigen::Vector3d::Zero(),
                    Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ())));
  EXPECT_NEAR(DirectionDistance(u, v, TaskKind::kAxis), M_PI, 1e-12);
  EXPECT_NEAR(DirectionDistance(u, v, TaskKind::kPose), M_PI, 1e-12);
  // Pure roll about X: same approach axis, different pose.
  Task w = MakeTask(Eigen::Vector3d::Zero(),
                    Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX())));
  EXPECT_NEAR(DirectionDistance(u, w, TaskKind::kAxis), 0.0, 1e-15);
  EXPECT_NEAR(DirectionDistance(u, w, TaskKind::kPose), 1.0, 1e-12);
}

TEST(TspaceMetricTest, CombinesOriginAndDirectionAsEquation3) {
  const Task u = MakeTask(Eigen::Vector3d(0, 0, 0), Eigen::Quaterniond::Identity());
  const Task v = MakeTask(Eigen::Vector3d(0.3, 0.4, 0),
                          Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())));
  TaskMetricOptions opt;
  opt.k_tasks = 0.2;
  EXPECT_NEAR(TaskDistance(u, v, opt), std::sqrt(0.25 + 0.2 * 0.25), 1e-12);
  opt.k_tasks = 0.0;
  EXPECT_NEAR(TaskDistance(u, v, opt), 0.5, 1e-12);
  opt.k_tasks = -1.0;
  EXPECT_THROW(opt.Validate(), InputError);
}

}  // namespace
}  // namespace manitour::tasks
