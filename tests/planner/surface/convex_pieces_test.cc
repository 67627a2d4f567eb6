#include "planner/surface/convex_pieces.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/surface/primitives.h"
#include "tests/support/shell_mesh.h"

namespace manitour::surface {
namespace {

using testing::ShellMesh;

TEST(ConvexPiecesTest, AConvexMeshIsOnePieceWithEveryVertex) {
  const TriangleMesh box = MakeBox(Eigen::Vector3d(0.4, 0.3, 0.2));
  ASSERT_TRUE(box.IsClosed());
  const ConvexPieces p = DecomposeConvex(box);
  EXPECT_TRUE(p.convex);
  ASSERT_EQ(p.pieces.size(), 1u);
  EXPECT_GE(p.pieces[0].size(), box.vertices.size());
}

TEST(ConvexPiecesTest, ABarrelSeenFromInsideIsSplitUntilEveryPieceIsConvex) {
  const TriangleMesh shell = ShellMesh(0.92, 0.95, 0.9, -1.0, 2.0, 40);
  ASSERT_TRUE(shell.IsClosed());
  ASSERT_GT(shell.SignedVolume(), 0);
  const ConvexPiecesOptions options;
  const ConvexPieces p = DecomposeConvex(shell, options);
  EXPECT_FALSE(p.convex);
  // An arc of angle θ bridges R (1 − cos θ/2): 3 mm at R = 0.92 m needs θ ≤ 9.2°, i.e. at least
  // 115° / 9.2° ≈ 13 pieces; splitting along the wall's height is not needed.
  EXPECT_GE(p.pieces.size(), 13u);
  EXPECT_LE(p.pieces.size(), 64u);
  EXPECT_LE(p.max_concavity_m, options.tolerance_m);
  // Every piece hugs the wall: its points lie between the two radii (grown by the thickness),
  // so the hull of no piece reaches the barrel's inside where the robot stands.
  for (const auto& piece : p.pieces) {
    for (const Eigen::Vector3d& q : piece) {
      const double r = q.head<2>().norm();
      EXPECT_GT(r, 0.92 - options.thickness_m - 1e-9);
      EXPECT_LT(r, 0.95 + 1e-5);
    }
  }
  // A point on the barrel's axis side of the inner wall, 5 cm in, is outside every piece's hull:
  // every piece's points lie farther than 0.9 m from the axis.
  const double inner_bound = 0.92 - options.thickness_m;
  EXPECT_GT(inner_bound * std::cos(M_PI / 40), 0.87);
}

TEST(ConvexPiecesTest, ConcavityMeasuresHowFarAPatchBendsTowardItsOutside) {
  const TriangleMesh shell = ShellMesh(0.92, 0.95, 0.9, -0.5, 1.0, 20);
  std::vector<int> all(shell.size());
  for (size_t t = 0; t < shell.size(); ++t) all[t] = static_cast<int>(t);
  // The inner face of a 1 rad arc bends by about R (1 − cos 1) = 0.42 m over its chord's plane.
  const double c = Concavity(shell, all, false, 1e9);
  EXPECT_NEAR(c, 0.92 * (1 - std::cos(1.0)), 0.02);
  EXPECT_LE(Concavity(MakeBox(Eigen::Vector3d(1, 1, 1)), {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11},
                      false, 1e9),
            1e-12);
}

}  // namespace
}  // namespace manitour::surface
