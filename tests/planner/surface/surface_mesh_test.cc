#include <gtest/gtest.h>
#include <regex.h>

#include <cmath>
#include <filesystem>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/surface/mesh.h"
#include "planner/surface/primitives.h"
#include "planner/surface/stl_io.h"
#include "tests/support/regex.h"

namespace manitour::surface {
namespace {

namespace fs = std::filesystem;

fs::path TempDir() {
  const fs::path dir =
      fs::temp_directory_path() /
      ("manitour_mesh_test_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

using manitour::testing::ExpectInputError;

TEST(MeshTest, PrimitivesAreClosedWithOutwardNormals) {
  const TriangleMesh box = MakeBox({1.0, 2.0, 3.0});
  EXPECT_EQ(box.size(), 12u);
  EXPECT_TRUE(box.IsClosed());
  EXPECT_NEAR(box.SignedVolume(), 6.0, 1e-12);
  for (size_t t = 0; t < box.size(); ++t) {
    const auto& f = box.triangles[t];
    const Eigen::Vector3d centre =
        (box.vertices[f[0]] + box.vertices[f[1]] + box.vertices[f[2]]) / 3.0;
    EXPECT_GT(box.FaceNormal(t).dot(centre), 0.0);  // outward from the centre
  }
  const TriangleMesh sphere = MakeUvSphere(0.5, 32, 16);
  EXPECT_EQ(sphere.size(), 2u * 32 * 15);
  EXPECT_TRUE(sphere.IsClosed());
  EXPECT_NEAR(sphere.SignedVolume(), 4.0 / 3.0 * M_PI * 0.125, 0.02);
  EXPECT_GT(sphere.SignedVolume(), 0.0);
}

TEST(MeshTest, BinaryStlRoundTripsThroughAssimpWithPoseAndScale) {
  const fs::path dir = TempDir();
  const TriangleMesh box = MakeBox({1.0, 2.0, 3.0});
  WriteStlBinary(dir / "box.stl", box);
  EXPECT_EQ(fs::file_size(dir / "box.stl"), 84u + 50u * 12u);
  MeshLoadOptions opt;
  opt.scale = 2.0;
  opt.pose.translation() = Eigen::Vector3d(1.0, 0.0, 0.5);
  opt.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const TriangleMesh dut = LoadMesh(dir / "box.stl", opt);
  EXPECT_EQ(dut.size(), 12u);
  EXPECT_EQ(dut.vertices.size(), 8u);  // identical vertices joined
  EXPECT_TRUE(dut.IsClosed());
  EXPECT_NEAR(dut.SignedVolume(), 48.0, 1e-5);
  const Eigen::AlignedBox3d b = dut.Bounds();
  // Scaled to 2 × 4 × 6, turned a quarter about z (x ↔ y), then moved.
  EXPECT_NEAR(b.min().x(), 1.0 - 2.0, 1e-6);
  EXPECT_NEAR(b.max().y(), 1.0, 1e-6);
  EXPECT_NEAR(b.max().z(), 3.5, 1e-6);
  fs::remove_all(dir);
}

TEST(MeshTest, OpenOrInconsistentMeshesAreNotClosedAndOriented) {
  EXPECT_TRUE(MakeBox({1, 1, 1}).IsClosedAndOriented());
  TriangleMesh open = MakeBox({1, 1, 1});
  open.triangles.pop_back();
  std::string why;
  EXPECT_FALSE(open.IsClosed());
  EXPECT_FALSE(open.IsClosedAndOriented(&why));
  EXPECT_NE(why.find("edge"), std::string::npos);
  TriangleMesh flipped = MakeBox({1, 1, 1});
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_TRUE(flipped.IsClosed());  // every edge still has two triangles
  EXPECT_FALSE(flipped.IsClosedAndOriented());
  EXPECT_FALSE(TriangleMesh{}.IsClosed());
  EXPECT_FALSE(TriangleMesh{}.IsClosedAndOriented(&why));
  EXPECT_EQ(why, "no triangles");
}

TEST(MeshTest, BinaryStlReadsBackWeldedAndRejectsTruncatedFiles) {
  const fs::path dir = TempDir();
  WriteStlBinary(dir / "cube.stl", MakeBox({1, 1, 1}), "solid-looking header");
  const std::string bytes = ReadFile(dir / "cube.stl");
  EXPECT_EQ(bytes.size(), 84u + 50u * 12u);
  EXPECT_NE(bytes.compare(0, 5, "solid"), 0);  // never mistaken for ASCII STL
  const TriangleMesh back = ReadStlBinary(dir / "cube.stl");
  EXPECT_EQ(back.vertices.size(), 8u);  // welded
  EXPECT_TRUE(back.IsClosedAndOriented());
  EXPECT_NEAR(back.SignedVolume(), 1.0, 1e-6);

  WriteFileAtomic(dir / "cut.stl", bytes.substr(0, bytes.size() - 7));
  ExpectInputError([&] { ReadStlBinary(dir / "cut.stl"); },
                   R"(cut\.stl: not a binary STL: 677 bytes, expected 84 \+ 50 \* 12 = 684)");
  WriteFileAtomic(dir / "tiny.stl", std::string("solid x\n"));
  ExpectInputError([&] { ReadStlBinary(dir / "tiny.stl"); },
                   "tiny.stl: not a binary STL: 8 bytes, expected at least 84");
  fs::remove_all(dir);
}

TEST(MeshTest, LoadsAsciiStlObjAndPly) {
  const fs::path dir = TempDir();
  const TriangleMesh sphere = MakeUvSphere(0.3, 12, 6);
  WriteStlAscii(dir / "s.stl", sphere);
  EXPECT_EQ(LoadMesh(dir / "s.stl").size(), sphere.size());
  std::string obj, ply;
  for (const auto& v : sphere.vertices)
    obj += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
           std::to_string(v.z()) + "\n";
  for (const auto& f : sphere.triangles)
    obj += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " +
           std::to_string(f[2] + 1) + "\n";
  WriteFileAtomic(dir / "s.obj", obj);
  const TriangleMesh from_obj = LoadMesh(dir / "s.obj");
  EXPECT_EQ(from_obj.size(), sphere.size());
  EXPECT_NEAR(from_obj.SignedVolume(), sphere.SignedVolume(), 1e-4);
  ply = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(sphere.vertices.size()) +
        "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
        std::to_string(sphere.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : sphere.vertices)
    ply += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  for (const auto& f : sphere.triangles)
    ply += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) +
           "\n";
  WriteFileAtomic(dir / "s.ply", ply);
  EXPECT_EQ(LoadMesh(dir / "s.ply").size(), sphere.size());
  fs::remove_all(dir);
}

TEST(MeshTest, InsideOutMeshIsReoriented) {
  const fs::path dir = TempDir();
  TriangleMesh box = MakeBox({1, 1, 1});
  for (auto& f : box.triangles) std::swap(f[1], f[2]);
  EXPECT_LT(box.SignedVolume(), 0.0);
  WriteStlBinary(dir / "inverted.stl", box);
  EXPECT_NEAR(LoadMesh(dir / "inverted.stl").SignedVolume(), 1.0, 1e-6);
  MeshLoadOptions keep;
  keep.orient_outward = false;
  EXPECT_NEAR(LoadMesh(dir / "inverted.stl", keep).SignedVolume(), -1.0, 1e-6);
  fs::remove_all(dir);
}

TEST(MeshTest, BadMeshFilesAreInputErrorsNamingTheFile) {
  const fs::path dir = TempDir();
  const std::string missing = (dir / "missing.stl").string();
  ExpectInputError([&] { LoadMesh(missing); }, "missing.stl: cannot open mesh file");
  WriteFileAtomic(dir / "empty.stl", std::string());
  ExpectInputError([&] { LoadMesh(dir / "empty.stl"); }, "empty.stl: ");
  WriteStlBinary(dir / "zero.stl", TriangleMesh{});
  ExpectInputError([&] { LoadMesh(dir / "zero.stl"); }, "zero.stl: ");
  WriteFileAtomic(dir / "junk.obj", std::string("this is not a mesh\n"));
  ExpectInputError([&] { LoadMesh(dir / "junk.obj"); }, "junk.obj: ");
  // A truncated binary STL.
  const std::string full = FormatStlBinary(MakeBox({1, 1, 1}));
  WriteFileAtomic(dir / "truncated.stl", full.substr(0, full.size() / 2));
  ExpectInputError([&] { LoadMesh(dir / "truncated.stl"); }, "truncated.stl: ");
  MeshLoadOptions bad;
  bad.scale = -1.0;
  WriteStlBinary(dir / "ok.stl", MakeBox({1, 1, 1}));
  ExpectInputError([&] { LoadMesh(dir / "ok.stl", bad); },
                   "ok.stl: mesh scale: expected a number > 0");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace manitour::surface
