#include "planner/surface/mesh_header.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "planner/common/error.h"
#include "planner/surface/mesh.h"
#include "tests/support/regex.h"

namespace manitour::surface {
namespace {

using testing::ExpectInputError;

const std::string kPlyTriangle =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
    "z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 "
    "1 2\n";

TEST(MeshHeaderTest, CountsTheFileCanHoldAreAccepted) {
  EXPECT_NO_THROW(CheckMeshHeader(kPlyTriangle, kPlyTriangle.size(), "t.ply"));
  EXPECT_NO_THROW(CheckMeshHeader("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 40, "t.off"));
  EXPECT_NO_THROW(CheckMeshHeader("solid x\nendsolid x\n", 19, "t.stl"));
}

// Found by the mesh fuzz target: a .off file without the OFF keyword, whose first word assimp
// takes as the vertex count (it asked for 28 GB).
TEST(MeshHeaderTest, OffFileWithoutItsKeywordHasItsCountsChecked) {
  const std::string off = "6666666661 \n \n6540 \x01";
  ExpectInputError([&] { CheckMeshHeader(off, off.size(), "k.off"); },
                   "^k\\.off: header declares 6666666661 vertices, more than the file's 20 bytes "
                   "can hold$");
  EXPECT_NO_THROW(CheckMeshHeader("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 36, "k.off"));
}

// Found by the mesh fuzz target: assimp's COLLADA reader crashes on a data array without a
// positive count, and reserves any count it is given.
// Found by the mesh fuzz target: assimp aborts (a failed assertion in its triangulation) on a
// PLY header that declares the same element twice.
// Found by the mesh fuzz target: a face of fewer than three indices (here a vertex line read as
// a face, the header declaring one vertex too few) makes assimp abort in its triangulation.
TEST(MeshHeaderTest, AsciiPlyFaceOfFewerThanThreeIndicesIsRefused) {
  std::string ply = kPlyTriangle;
  ply.replace(ply.find("element vertex 3"), 16, "element vertex 2");
  ExpectInputError([&] { CheckMeshHeader(ply, ply.size(), "short.ply"); },
                   "^short\\.ply: PLY 'face' entry 0: expected a list of at least 3 indices, found "
                   "'0 1 0'$");
}

TEST(MeshHeaderTest, PlyElementDeclaredTwiceIsRefused) {
  std::string ply = kPlyTriangle;
  ply.replace(ply.find("end_header"), 10,
              "element face 1\nproperty list uchar int vertex_indices\nend_header");
  ExpectInputError([&] { CheckMeshHeader(ply, ply.size(), "twice.ply"); },
                   "^twice\\.ply: PLY header: element 'face' declared twice$");
}

TEST(MeshHeaderTest, ColladaArraysWithoutAPositiveCountAreRefused) {
  const auto dae = [](const std::string& count) {
    return "<?xml version=\"1.0\"?>\n<COLLADA version=\"1.4.1\">\n<library_geometries>\n"
           "<float_array id=\"p\"" +
           count + ">0 0 0 1 0 0 0 1 0</float_array>\n</library_geometries></COLLADA>\n";
  };
  const std::string ok = dae(" count=\"9\"");
  EXPECT_NO_THROW(CheckMeshHeader(ok, ok.size(), "m.dae"));
  for (const std::string bad : {"", " count=\"\"", " count=\"0\"", " count=\"-5\""}) {
    const std::string text = dae(bad);
    ExpectInputError([&] { CheckMeshHeader(text, text.size(), "m.dae"); },
                     "^m\\.dae:4: COLLADA <float_array>( has no count attribute|: expected "
                     "count=\"N\" with N > 0, found count=\"-?[0-9]*\")");
  }
  const std::string stray = ok + "<p>0 3`2 1</p>";
  ExpectInputError([&] { CheckMeshHeader(stray, stray.size(), "m.dae"); },
                   "^m\\.dae:6: COLLADA <p> holds a character that is no digit or space "
                   "\\(expected indices\\)$");
  const std::string indices = ok + "<p>0 3 2\n 1</p><vcount>3</vcount>";
  EXPECT_NO_THROW(CheckMeshHeader(indices, indices.size(), "m.dae"));
  const std::string huge = dae(" count=\"400000000\"");
  ExpectInputError([&] { CheckMeshHeader(huge, huge.size(), "m.dae"); },
                   "^m\\.dae: header declares 400000000 <float_array> values, more than the "
                   "file's [0-9]+ bytes can hold$");
}

TEST(MeshHeaderTest, MoreTrianglesThanTheLimitAreRefusedFromTheHeader) {
  // A binary STL header counting 10⁷ triangles, in a file of exactly the size that implies.
  std::string stl(80, ' ');
  const uint32_t n = 10000000;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  ExpectInputError([&] { CheckMeshHeader(stl, 84 + 50ull * n, "big.stl"); },
                   "^big\\.stl: 10000000 triangles, more than the 2000000 a mesh may have "
                   "\\(simplify it, or set MANITOUR_MAX_TRIANGLES to raise the limit\\)$");
  // The same count in a file of another size is not a binary STL header (an ASCII file starting
  // with these bytes): left to the reader.
  EXPECT_NO_THROW(CheckMeshHeader(stl, 84 + 50ull * n + 1, "big.stl"));
  std::string ply = kPlyTriangle;
  ply.replace(ply.find("element face 1"), 14, "element face 2000001");
  ExpectInputError([&] { CheckMeshHeader(ply, 1ull << 30, "big.ply"); },
                   "^big\\.ply: 2000001 triangles, more than the 2000000");
  ExpectInputError([] { CheckMeshHeader("OFF\n3 2000001 0\n", 1ull << 30, "big.off"); },
                   "^big\\.off: 2000001 triangles");
  EXPECT_NO_THROW(CheckMeshHeader("OFF\n3 2000000 0\n", 1ull << 30, "ok.off"));
  EXPECT_EQ(MaxMeshTriangles(), kDefaultMaxMeshTriangles);
}

// Found by the mesh fuzz target: assimp's PLY reader crashes on a NUL byte in ASCII vertex data,
// even when the magic word is damaged.
TEST(MeshHeaderTest, AnAsciiPlyWithANulByteIsRefusedBeforeAssimpCrashes) {
  std::string ply = "\x01" + kPlyTriangle;
  ply.replace(ply.find("1 0 0\n0 1 0"), 5, std::string("1 0") + '\0' + '\0');
  ExpectInputError([&] { CheckMeshHeader(ply, ply.size(), "n.ply"); },
                   "^n\\.ply: ASCII PLY contains a NUL byte \\(a binary or damaged file\\?\\)$");
  EXPECT_NO_THROW(CheckMeshHeader(kPlyTriangle, kPlyTriangle.size(), "t.ply"));
}

TEST(MeshHeaderTest, AbsurdPlyAndOffCountsAreRefused) {
  std::string ply = kPlyTriangle;
  ply.replace(ply.find("vertex 3"), 8, "vertex 99999999999");
  ExpectInputError([&] { CheckMeshHeader(ply, ply.size(), "p.ply"); },
                   "^p\\.ply: header declares 99999999999 'vertex' entries, more than the file's "
                   "[0-9]+ bytes can hold$");
  ExpectInputError(
      [&] {
        CheckMeshHeader("ply\nformat ascii 1.0\nelement vertex x\nend_header\n", 50, "q.ply");
      },
      "^q\\.ply: PLY header: expected a count after 'element vertex', found 'x'$");
  ExpectInputError([] { CheckMeshHeader("OFF\n# c\n1000000 1 0\n", 22, "o.off"); },
                   "^o\\.off: header declares 1000000 vertices");
  ExpectInputError([] { CheckMeshHeader("OFF 3 99999999999 0\n", 20, "f.off"); },
                   "^f\\.off: header declares 99999999999 faces");
  // Found by mesh_fuzz (CI's make fuzz-smoke): assimp reads the digits before the backquote.
  ExpectInputError([] { CheckMeshHeader("OFF\n 4 0666666666661`\n t\n", 24, "g.off"); },
                   "^g\\.off: OFF header: expected the number of faces, found "
                   "'0666666666661`'$");
  ExpectInputError([] { CheckMeshHeader("OFF99999999999\n4 4 0\n", 21, "n.off"); },
                   "^n\\.off: header declares 99999999999 vertices");
  EXPECT_NO_THROW(CheckMeshHeader("nOFF\n3\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 40, "d.off"));
  ExpectInputError([] { CheckMeshHeader("nOFF 3 3 99999 0\n", 17, "e.off"); },
                   "^e\\.off: header declares 99999 faces");
  ExpectInputError([] { CheckMeshHeader("OFF\n-4 1 0\n", 12, "v.off"); },
                   "^v\\.off: OFF header: expected the number of vertices, found '-4'$");
}

TEST(MeshHeaderTest, LoadMeshRefusesAbsurdHeaderBeforeAssimp) {
  const auto path = std::filesystem::temp_directory_path() / "manitour_mesh_header_test.ply";
  std::string ply = kPlyTriangle;
  ply.replace(ply.find("vertex 3"), 8, "vertex 99999999999");
  std::ofstream(path) << ply;
  ExpectInputError([&] { LoadMesh(path); }, "header declares 99999999999 'vertex' entries");
  std::ofstream(path) << kPlyTriangle;
  EXPECT_EQ(LoadMesh(path).triangles.size(), 1u);
  std::filesystem::remove(path);
  ExpectInputError([] { LoadMesh("/dev/zero"); }, "^/dev/zero: is not a regular file");
}

TEST(MeshHeaderTest, PlyWithoutEndHeaderIsRefusedBeforeAssimpHangs) {
  // Found by mesh_fuzz (make fuzz-smoke in CI): assimp's PLY reader never returns on a header
  // without its end_header line.
  std::string ply = kPlyTriangle;
  ply.erase(ply.find("end_header\n"), 11);
  ExpectInputError([&] { CheckMeshHeader(ply, ply.size(), "h.ply"); },
                   "^h\\.ply: PLY header: no 'end_header' line");
  const auto path = std::filesystem::temp_directory_path() / "manitour_mesh_header_no_end.ply";
  std::ofstream(path) << ply;
  ExpectInputError([&] { LoadMesh(path); }, "no 'end_header' line");
  std::filesystem::remove(path);
}

TEST(MeshHeaderTest, PlyWhoseMagicWordIsDamagedIsStillCheckedByItsName) {
  // Found by mesh_fuzz: assimp reads a .ply file whose first three letters are "ply" in any case,
  // and hangs on one without end_header ("plyJfo…", "PLY\r").
  ExpectInputError(
      [] { CheckMeshHeader("plyJfo\nformat ascii 1.0\nelement vertex 3\n", 40, "d.ply"); },
      "^d\\.ply: PLY header: no 'end_header' line");
  ExpectInputError([] { CheckMeshHeader("PLY\r\nformat ascii 1.0\n", 40, "u.PLY"); },
                   "^u\\.PLY: PLY header: no 'end_header' line");
  EXPECT_NO_THROW(CheckMeshHeader("plywood\n", 8, "a.obj"));  // an OBJ is not read as PLY
}

TEST(MeshHeaderTest, OffWithInconsistentFacesIsAnInputErrorNotAnAssimpAbort) {
  // Found by mesh_fuzz: assimp's OFF reader builds a face whose index count disagrees with the
  // triangulation step, which then aborts on an internal assertion. Validating the imported data
  // first (aiProcess_ValidateDataStructure) turns it into an import error.
  const auto path = std::filesystem::temp_directory_path() / "manitour_mesh_header_bad_face.off";
  std::string off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 ";
  off += std::string(9, '\0');
  off += "1 2 3\n";
  std::ofstream(path, std::ios::binary) << off;
  EXPECT_THROW(LoadMesh(path), InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace manitour::surface
