#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/common/error.h"
#include "planner/surface/primitives.h"
#include "planner/surface/projection.h"
#include "planner/tasks/tspace_metric.h"

namespace manitour::surface {
namespace {

tasks::Task Centroid(const Eigen::Vector3d& p) {
  tasks::Task t;
  t.name = "cluster_0";
  t.p = p;
  return t;
}

TEST(ProjectionTest, CentroidInsideABoxGoesToTheNearestFacePointingIn) {
  const Bvh bvh(MakeBox({2.0, 2.0, 0.4}));  // a plate: top face at z = 0.2
  const Projection dut = ProjectTask(bvh, Centroid({0.3, -0.4, 0.15}));
  EXPECT_EQ(dut.task.name, "cluster_0");
  EXPECT_NEAR((dut.task.p - Eigen::Vector3d(0.3, -0.4, 0.2)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(dut.moved_m, 0.05, 1e-15);
  EXPECT_NEAR((dut.outward_normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
  // Task X points into the part.
  EXPECT_NEAR((dut.task.Axis() + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(dut.task.q.toRotationMatrix().determinant(), 1.0, 1e-12);
  EXPECT_GE(dut.triangle, 0);
}

TEST(ProjectionTest, CentroidOutsideTheSideFaceOfABox) {
  const Bvh bvh(MakeBox({1.0, 1.0, 1.0}));
  const Projection dut = ProjectTask(bvh, Centroid({0.1, -1.5, 0.2}));
  EXPECT_NEAR((dut.task.p - Eigen::Vector3d(0.1, -0.5, 0.2)).norm(), 0.0, 1e-15);
  // Face −y: the approach direction is +y, the case where Gram–Schmidt must not use (0, 1, 0).
  EXPECT_NEAR((dut.task.Axis() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(dut.task.q.toRotationMatrix().determinant(), 1.0, 1e-12);
}

TEST(ProjectionTest, SphereProjectionIsRadialAndOnTheMesh) {
  const TriangleMesh mesh = MakeUvSphere(0.5, 96, 48);
  const Bvh bvh(mesh);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> n(0.0, 1.0);
  const double facet = 0.5 * (1.0 - std::cos(M_PI / 48)) * 2.0;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d dir = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const double r = (i % 2) ? 0.3 : 0.8;  // inside and outside
    const Projection dut = ProjectTask(bvh, Centroid(r * dir));
    EXPECT_NEAR(dut.task.p.norm(), 0.5, facet);
    EXPECT_NEAR(bvh.Closest(dut.task.p).distance, 0.0, 1e-12);  // on the mesh
    // Approach is (nearly) radial inwards: within a facet's angle of −dir.
    EXPECT_LT(tasks::AxisAngle(dut.task.Axis(), -dir), 2.0 * M_PI / 48);
  }
}

TEST(ProjectionTest, NearestVertexOptionUsesAMeshVertex) {
  const TriangleMesh mesh = MakeBox({1.0, 1.0, 1.0});
  const Bvh bvh(mesh);
  ProjectionOptions opt;
  opt.method = ProjectionMethod::kNearestVertex;
  const Projection dut = ProjectTask(bvh, Centroid({0.4, 0.45, 0.3}), opt);
  ASSERT_GE(dut.vertex, 0);
  EXPECT_NEAR((dut.task.p - Eigen::Vector3d(0.5, 0.5, 0.5)).norm(), 0.0, 1e-15);
  // Corner normal: the area-weighted mean of the three faces, pointing out of the corner.
  EXPECT_GT(dut.outward_normal.dot(Eigen::Vector3d(1, 1, 1).normalized()), 0.9);
  EXPECT_LT(dut.task.Axis().dot(Eigen::Vector3d(1, 1, 1)), 0.0);
  EXPECT_EQ(ProjectionMethodFromString(ToString(opt.method)), opt.method);
  EXPECT_THROW(ProjectionMethodFromString("vertex"), InputError);
}

TEST(ProjectionTest, KeepRollFrameTurnsTheCentroidMinimally) {
  const Bvh bvh(MakeBox({1.0, 1.0, 1.0}));
  tasks::Task c = Centroid({0.0, 0.0, 0.45});
  c.q = tasks::FrameFromAxis(Eigen::Vector3d(0.1, 0.0, -1.0));
  ProjectionOptions opt;
  opt.frame = ProjectionFrame::kKeepRoll;
  const Projection dut = ProjectTask(bvh, c, opt);
  EXPECT_NEAR((dut.task.Axis() + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(tasks::RotationAngle(dut.task.q, c.q),
              tasks::AxisAngle(c.Axis(), -Eigen::Vector3d::UnitZ()), 1e-9);
}

}  // namespace
}  // namespace manitour::surface
