#include "planner/scene/trimesh.h"

#include <gtest/gtest.h>
#include <regex.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/scene/generate.h"
#include "tests/support/regex.h"

namespace manitour::scene {
namespace {

namespace fs = std::filesystem;

using manitour::testing::Matches;

// The cube [0, 1]³ as a loft of two squares.
TriMesh UnitCube() {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  return LoftAlongY({square, square}, {0, 1});
}

TEST(TriMeshTest, CubeIsClosedWithUnitVolumeAndOutwardNormals) {
  const TriMesh dut = UnitCube();
  EXPECT_EQ(dut.triangles.size(), 12u);
  EXPECT_TRUE(IsClosed(dut));
  EXPECT_NEAR(SignedVolume(dut), 1.0, 1e-12);
  for (const Eigen::Vector3i& t : dut.triangles) {
    const Eigen::Vector3d n =
        (dut.vertices[t[1]] - dut.vertices[t[0]]).cross(dut.vertices[t[2]] - dut.vertices[t[0]]);
    const Eigen::Vector3d centre =
        (dut.vertices[t[0]] + dut.vertices[t[1]] + dut.vertices[t[2]]) / 3;
    EXPECT_GT(n.dot(centre - Eigen::Vector3d::Constant(0.5)), 0);  // points away from the centre
  }
}

TEST(TriMeshTest, OpenOrInconsistentMeshesAreNotClosed) {
  TriMesh open = UnitCube();
  open.triangles.pop_back();
  std::string why;
  EXPECT_FALSE(IsClosed(open, &why));
  EXPECT_NE(why.find("edge"), std::string::npos);
  TriMesh flipped = UnitCube();
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_FALSE(IsClosed(flipped));
  EXPECT_FALSE(IsClosed(TriMesh{}));
}

TEST(TriMeshTest, OrientOutwardFixesAnInsideOutMesh) {
  TriMesh dut = UnitCube();
  for (Eigen::Vector3i& t : dut.triangles) std::swap(t[0], t[1]);
  EXPECT_LT(SignedVolume(dut), 0);
  OrientOutward(&dut);
  EXPECT_NEAR(SignedVolume(dut), 1.0, 1e-12);
}

TEST(TriMeshTest, PointTriangleDistanceInEveryRegion) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_NEAR(PointTriangleDistance({0.2, 0.2, 0.5}, a, b, c), 0.5, 1e-15);         // face
  EXPECT_NEAR(PointTriangleDistance({-1, -1, 0}, a, b, c), std::sqrt(2.0), 1e-15);  // vertex a
  EXPECT_NEAR(PointTriangleDistance({2, 0, 1}, a, b, c), std::sqrt(2.0), 1e-15);    // vertex b
  EXPECT_NEAR(PointTriangleDistance({0, 3, 0}, a, b, c), 2.0, 1e-15);               // vertex c
  EXPECT_NEAR(PointTriangleDistance({0.5, -2, 0}, a, b, c), 2.0, 1e-15);            // edge ab
  EXPECT_NEAR(PointTriangleDistance({-0.5, 0.5, 0}, a, b, c), 0.5, 1e-15);          // edge ca
  EXPECT_NEAR(PointTriangleDistance({1, 1, 0}, a, b, c), std::sqrt(0.5), 1e-15);    // edge bc
  EXPECT_NEAR(PointTriangleDistance({0.25, 0.25, 0}, a, b, c), 0.0, 1e-15);         // on it
}

TEST(TriMeshTest, DistanceAndInsideOnTheCube) {
  const TriMesh cube = UnitCube();
  EXPECT_NEAR(DistanceToMesh({0.5, 0.5, 0.5}, cube), 0.5, 1e-12);
  EXPECT_NEAR(DistanceToMesh({0.5, 0.5, 1.25}, cube), 0.25, 1e-12);
  EXPECT_NEAR(DistanceToMesh({2, 2, 0.5}, cube), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(DistanceToMesh({0.3, 0, 0.7}, cube), 0.0, 1e-15);
  EXPECT_TRUE(IsInside({0.5, 0.5, 0.5}, cube));
  EXPECT_TRUE(IsInside({0.001, 0.999, 0.001}, cube));
  EXPECT_FALSE(IsInside({1.001, 0.5, 0.5}, cube));
  EXPECT_FALSE(IsInside({-3, 4, 5}, cube));
}

TEST(TriMeshTest, BinaryStlRoundTripsAndRejectsTruncatedFiles) {
  const fs::path dir =
      fs::temp_directory_path() / ("manitour_trimesh_" + std::to_string(::getpid()));
  const TriMesh cube = UnitCube();
  WriteBinaryStl(dir / "cube.stl", cube, "solid-looking header");
  const std::string bytes = ReadFile(dir / "cube.stl");
  EXPECT_EQ(bytes.size(), 84u + 50u * 12u);
  EXPECT_NE(bytes.compare(0, 5, "solid"), 0);  // never mistaken for ASCII STL
  const TriMesh back = ReadBinaryStl(dir / "cube.stl");
  EXPECT_EQ(back.vertices.size(), 8u);  // welded
  EXPECT_TRUE(IsClosed(back));
  EXPECT_NEAR(SignedVolume(back), 1.0, 1e-6);

  WriteFileAtomic(dir / "cut.stl", bytes.substr(0, bytes.size() - 7));
  try {
    ReadBinaryStl(dir / "cut.stl");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Matches(e.what(),
                        R"(cut\.stl: not a binary STL: 677 bytes, expected 84 \+ 50 \* 12 = 684)"))
        << e.what();
  }
  WriteFileAtomic(dir / "tiny.stl", std::string("solid x\n"));
  EXPECT_THROW(ReadBinaryStl(dir / "tiny.stl"), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace manitour::scene
