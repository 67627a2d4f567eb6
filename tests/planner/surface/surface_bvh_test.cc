#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "planner/surface/bvh.h"
#include "planner/surface/primitives.h"
#include "planner/surface/triangle_bound.h"

namespace manitour::surface {
namespace {

// Brute force over all triangles.
double BruteForceDistance(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3d q =
        ClosestPointOnTriangle(p, mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]);
    best = std::min(best, (q - p).norm());
  }
  return best;
}

TEST(BvhTest, ClosestPointOnTriangleCoversEveryRegion) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  auto cp = [&](double x, double y, double z) {
    return ClosestPointOnTriangle({x, y, z}, a, b, c);
  };
  EXPECT_NEAR((cp(0.2, 0.3, 0.7) - Eigen::Vector3d(0.2, 0.3, 0)).norm(), 0, 1e-15);  // face
  EXPECT_NEAR((cp(-1, -1, 0.5) - a).norm(), 0, 1e-15);                               // vertex A
  EXPECT_NEAR((cp(2, -0.5, 0) - b).norm(), 0, 1e-15);                                // vertex B
  EXPECT_NEAR((cp(-0.2, 3, 1) - c).norm(), 0, 1e-15);                                // vertex C
  EXPECT_NEAR((cp(0.5, -2, 0) - Eigen::Vector3d(0.5, 0, 0)).norm(), 0, 1e-15);       // edge AB
  EXPECT_NEAR((cp(-2, 0.5, 0) - Eigen::Vector3d(0, 0.5, 0)).norm(), 0, 1e-15);       // edge AC
  EXPECT_NEAR((cp(1, 1, 0) - Eigen::Vector3d(0.5, 0.5, 0)).norm(), 0, 1e-15);        // edge BC
  // Degenerate triangle (collinear): the closest point of the segment.
  const Eigen::Vector3d q = ClosestPointOnTriangle({0.5, 1, 0}, a, b, Eigen::Vector3d(2, 0, 0));
  EXPECT_NEAR((q - Eigen::Vector3d(0.5, 0, 0)).norm(), 0, 1e-15);
}

TEST(BvhTest, ClosestPointOnTriangleBeatsSampling) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)),
        c(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const Eigen::Vector3d q = ClosestPointOnTriangle(p, a, b, c);
    // q lies in the triangle's plane, and no sampled point of the triangle is closer.
    EXPECT_NEAR((q - a).dot((b - a).cross(c - a).normalized()), 0.0, 1e-12);
    const double dq = (q - p).norm();
    for (int s = 0; s <= 20; ++s) {
      for (int t = 0; s + t <= 20; ++t) {
        const Eigen::Vector3d x = a + (b - a) * (s / 20.0) + (c - a) * (t / 20.0);
        EXPECT_LE(dq, (x - p).norm() + 1e-12);
      }
    }
  }
}

TEST(BvhTest, ExactClosestPointsOnABox) {
  const Bvh dut(MakeBox({2.0, 1.0, 0.5}));  // half sizes 1, 0.5, 0.25
  // Outside, above the top face.
  SurfacePoint sp = dut.Closest({0.3, -0.2, 1.0});
  EXPECT_NEAR((sp.point - Eigen::Vector3d(0.3, -0.2, 0.25)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(sp.distance, 0.75, 1e-15);
  EXPECT_NEAR((sp.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
  // Inside, nearest to the +x face.
  sp = dut.Closest({0.9, 0.1, 0.0});
  EXPECT_NEAR((sp.point - Eigen::Vector3d(1.0, 0.1, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((sp.normal - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);
  // Outside a corner.
  sp = dut.Closest({3, 3, 3});
  EXPECT_NEAR((sp.point - Eigen::Vector3d(1.0, 0.5, 0.25)).norm(), 0.0, 1e-15);
  // Outside an edge.
  sp = dut.Closest({0.4, -2.0, -2.0});
  EXPECT_NEAR((sp.point - Eigen::Vector3d(0.4, -0.5, -0.25)).norm(), 0.0, 1e-15);
}

TEST(BvhTest, MatchesBruteForceOnASphere) {
  const TriangleMesh mesh = MakeUvSphere(0.7, 64, 32);
  const Bvh dut(mesh);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  // The faceted sphere: its inscribed radius is within r·(1 − cos(π/32)) of the true sphere.
  const double facet = 0.7 * (1.0 - std::cos(M_PI / 32)) * 2.0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const SurfacePoint sp = dut.Closest(p);
    EXPECT_NEAR(sp.distance, BruteForceDistance(mesh, p), 1e-14);
    EXPECT_NEAR((sp.point - p).norm(), sp.distance, 1e-14);
    EXPECT_NEAR(sp.distance, std::abs(p.norm() - 0.7), facet);
    EXPECT_GT(sp.normal.dot(sp.point), 0.0);  // outward
  }
}

// The float lower bound never exceeds the exact squared distance (up to its stated factor), for
// ordinary, thin and tiny triangles, far and near points, and an origin away from the triangles.
TEST(BvhTest, TriangleLowerBoundNeverExceedsTheDistance) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d origin(0.3, -0.2, 0.9);
  internal::TriangleBounds bounds(origin);
  std::vector<std::array<Eigen::Vector3d, 3>> tris;
  for (int i = 0; i < 300; ++i) {
    const double scale = i % 3 == 0 ? 1e-4 : 1.0;  // a third of them sub-millimetre
    const Eigen::Vector3d a(u(rng), u(rng), u(rng));
    Eigen::Vector3d b = a + scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
    Eigen::Vector3d c = a + scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
    if (i % 5 == 1)
      c = a + (b - a) * 0.5 + 1e-9 * Eigen::Vector3d(u(rng), u(rng), u(rng));  // sliver
    bounds.Add(a, b, c);
    tris.push_back({a, b, c});
  }
  int tight = 0;
  for (int q = 0; q < 300; ++q) {
    const double reach = q % 2 == 0 ? 0.01 : 3.0;
    const Eigen::Vector3d p =
        tris[q % tris.size()][0] + reach * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const internal::TriangleBounds::Query query = bounds.MakeQuery(p);
    for (size_t i = 0; i < tris.size(); ++i) {
      const auto& t = tris[i];
      const double d2 = (ClosestPointOnTriangle(p, t[0], t[1], t[2]) - p).squaredNorm();
      const double lb = bounds.LowerBound2(i, query);
      ASSERT_LE(lb, d2 * (1.0 + 1e-6) + 1e-30) << "triangle " << i << ", query " << q;
      if (lb > 0.5 * d2) ++tight;
    }
  }
  // Not the trivial bound: most pairs are bounded within a factor 2.
  EXPECT_GT(tight, 300 * 300 / 2);
}

// Far from the origin (the float data is relative to the mesh's centre) and with long slivers,
// the BVH still returns the exact nearest triangle.
TEST(BvhTest, MatchesBruteForceFarFromTheOriginWithSlivers) {
  TriangleMesh mesh = MakeUvSphere(0.5, 96, 48);  // thin triangles near the poles
  const Eigen::Vector3d offset(2500.0, -1800.0, 40.0);
  for (auto& v : mesh.vertices) v += offset;
  const Bvh dut(mesh);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    const double reach = i % 2 == 0 ? 0.52 : 5.0;
    const Eigen::Vector3d p = offset + reach * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const SurfacePoint sp = dut.Closest(p);
    EXPECT_NEAR(sp.distance, BruteForceDistance(mesh, p), 1e-12) << "query " << i;
  }
}

TEST(BvhTest, RaysAndSegmentsHitTheNearestFace) {
  const Bvh dut(MakeBox({2.0, 2.0, 2.0}));
  auto hit = dut.Raycast({-5, 0.1, 0.2}, {1, 0, 0});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 4.0, 1e-12);
  EXPECT_NEAR((hit->point - Eigen::Vector3d(-1, 0.1, 0.2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((hit->normal + Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  EXPECT_FALSE(dut.Raycast({-5, 0.1, 0.2}, {-1, 0, 0}).has_value());      // pointing away
  EXPECT_FALSE(dut.Raycast({-5, 0.1, 0.2}, {1, 0, 0}, 3.9).has_value());  // too short
  EXPECT_FALSE(dut.Raycast({-5, 3, 0}, {1, 0, 0}).has_value());           // passes beside
  // From inside, the ray leaves through the far face; a segment ending inside hits nothing.
  hit = dut.Raycast({0, 0, 0}, {0, 0, 3});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 1.0, 1e-12);
  EXPECT_FALSE(dut.IntersectSegment({0, 0, 0}, {0.5, 0.5, 0.5}).has_value());
  const auto seg = dut.IntersectSegment({0.3, 0.2, 5}, {0.3, 0.2, -5});
  ASSERT_TRUE(seg.has_value());
  EXPECT_NEAR(seg->point.z(), 1.0, 1e-12);
}

TEST(BvhTest, ContainsByParity) {
  const Bvh dut(MakeUvSphere(1.0, 48, 24));
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    if (std::abs(p.norm() - 1.0) < 0.02) continue;  // too close to the facets to tell
    EXPECT_EQ(dut.Contains(p), p.norm() < 1.0) << p.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

}  // namespace
}  // namespace manitour::surface
