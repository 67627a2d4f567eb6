#include "planner/tasks/task_mean.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace manitour::tasks {
namespace {

Eigen::Quaterniond RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q;
}

TEST(TaskMeanTest, MeanRotationIgnoresSignsAndIsTheSymmetricCentre) {
  const Eigen::Quaterniond base(Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, 1, 0).normalized()));
  std::vector<Eigen::Quaterniond> qs;
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)}) {
    qs.push_back(Eigen::Quaterniond(Eigen::AngleAxisd(0.4, axis)) * base);
    Eigen::Quaterniond other = Eigen::Quaterniond(Eigen::AngleAxisd(-0.4, axis)) * base;
    other.coeffs() = -other.coeffs();  // the same rotation with the other sign
    qs.push_back(other);
  }
  const Eigen::Quaterniond dut = MeanRotation(qs);
  EXPECT_NEAR(RotationAngle(dut, base), 0.0, 1e-9);
  // A raw average of the coefficients is a half-turn away with these signs (§7.2).
  Eigen::Quaterniond raw;
  raw.coeffs().setZero();
  for (const auto& q : qs) raw.coeffs() += q.coeffs();
  raw.normalize();
  EXPECT_GT(RotationAngle(raw, base), 3.0);
}

TEST(TaskMeanTest, MeanRotationOfOneIsItself) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20; ++i) {
    const Eigen::Quaterniond q = RandomRotation(rng);
    EXPECT_NEAR(RotationAngle(MeanRotation({q}), q), 0.0, 1e-12);
  }
}

TEST(TaskMeanTest, MeanAxisNormalisesAndFallsBackOnTheMedoid) {
  const Eigen::Vector3d a(1, 0, 0), b(0, 1, 0);
  EXPECT_NEAR((MeanAxis({a, b}) - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 0.0, 1e-15);
  // Opposite axes: the mean vanishes; a member comes back, unit length.
  const Eigen::Vector3d dut = MeanAxis({a, -a});
  EXPECT_NEAR(dut.norm(), 1.0, 1e-15);
  EXPECT_NEAR(std::abs(dut.x()), 1.0, 1e-15);
}

TEST(TaskMeanTest, LocalCoordinatesHaveTheNormOfTheMetric) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (TaskKind kind : {TaskKind::kAxis, TaskKind::kPose}) {
    TaskMetricOptions metric;
    metric.kind = kind;
    metric.k_tasks = 0.3;
    for (int i = 0; i < 50; ++i) {
      Task z, x;
      z.p = Eigen::Vector3d(n(rng), n(rng), n(rng));
      x.p = Eigen::Vector3d(n(rng), n(rng), n(rng));
      z.q = RandomRotation(rng);
      x.q = RandomRotation(rng);
      EXPECT_NEAR(LocalCoordinates(z, x, metric).norm(), TaskDistance(z, x, metric), 1e-12);
      // Displace inverts LocalCoordinates (the direction part up to roll for axis tasks).
      const Task back = Displace(z, LocalCoordinates(z, x, metric), metric);
      EXPECT_NEAR(TaskDistance(back, x, metric), 0.0, 1e-7);
    }
  }
}

TEST(TaskMeanTest, MeanTaskAveragesOriginsAndDirections) {
  std::vector<Task> tasks(2);
  tasks[0].p = Eigen::Vector3d(0, 0, 0);
  tasks[1].p = Eigen::Vector3d(2, 0, 0);
  tasks[0].q = FrameFromAxis(Eigen::Vector3d(1, 0.2, 0));
  tasks[1].q = FrameFromAxis(Eigen::Vector3d(1, -0.2, 0));
  const Task dut = MeanTask(tasks, {0, 1}, TaskKind::kAxis);
  EXPECT_NEAR((dut.p - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((dut.Axis() - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  const Task pose = MeanTask(tasks, {0, 1}, TaskKind::kPose);
  EXPECT_NEAR(RotationAngle(pose.q, pose.q), 0.0, 1e-15);
  EXPECT_NEAR(RotationAngle(pose.q, tasks[0].q), RotationAngle(pose.q, tasks[1].q), 1e-9);
}

}  // namespace
}  // namespace manitour::tasks
