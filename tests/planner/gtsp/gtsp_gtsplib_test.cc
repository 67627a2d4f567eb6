#include <gtest/gtest.h>

#include <filesystem>

#include "planner/common/error.h"
#include "planner/gtsp/gtsplib.h"
#include "planner/gtsp/tsplib_distance.h"
#include "tests/planner/gtsp/test_instances.h"

namespace manitour::gtsp {
namespace {

// True iff `message` starts with `prefix` (std::regex trips GCC 12's -Wmaybe-uninitialized
// under the sanitizers).
bool StartsWith(const std::string& message, const std::string& prefix) {
  return message.compare(0, prefix.size(), prefix) == 0;
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseGtspLib(text, "bad.gtsp");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kHeader =
    "NAME : tiny\nTYPE : GTSP\nDIMENSION : 4\nGTSP_SETS : 2\nEDGE_WEIGHT_TYPE : EUC_2D\n";
const char* kCoords = "NODE_COORD_SECTION\n1 0 0\n2 3 4\n3 0 1.5\n4 6 8\n";
const char* kSets = "GTSP_SET_SECTION\n1 1 3 -1\n2 2 4 -1\nEOF\n";

TEST(GtspLibTest, ParsesCoordinatesWithTsplibRounding) {
  const Instance dut = ParseGtspLib(std::string(kHeader) + kCoords + kSets, "tiny.gtsp");
  EXPECT_EQ(dut.name, "tiny");
  EXPECT_EQ(dut.num_vertices(), 4);
  EXPECT_EQ(dut.num_clusters(), 2);
  EXPECT_EQ(dut.cluster_of(2), 0);
  EXPECT_EQ(dut.Cost(0, 1), 5.0);
  EXPECT_EQ(dut.Cost(2, 1), 4.0);  // sqrt(9 + 6.25) = 3.905 → nint 4
  EXPECT_TRUE(dut.symmetric());
}

TEST(GtspLibTest, DistanceFunctionsFollowTsplib) {
  CoordNode a{0, 0}, b{3, 4.1}, c{10, 0};
  EXPECT_EQ(TsplibDistance(EdgeWeightType::kEuc2d, a, b), 5.0);  // 5.08
  EXPECT_EQ(TsplibDistance(EdgeWeightType::kCeil2d, a, b), 6.0);
  EXPECT_EQ(TsplibDistance(EdgeWeightType::kAtt, a, c), 4.0);  // sqrt(10) = 3.16 → 4
}

TEST(GtspLibTest, ExplicitFormatsDescribeTheSameMatrix) {
  // The symmetric matrix [[0,1,2],[1,0,3],[2,3,0]] in four formats.
  const std::string head =
      "TYPE : GTSP\nDIMENSION : 3\nGTSP_SETS : 2\nEDGE_WEIGHT_TYPE : EXPLICIT\n";
  const std::string sets = "GTSP_SET_SECTION\n1 1 -1\n2 2 3 -1\nEOF\n";
  const std::vector<std::pair<std::string, std::string>> forms = {
      {"FULL_MATRIX", "0 1 2\n1 0 3\n2 3 0\n"},
      {"UPPER_ROW", "1 2\n3\n"},
      {"LOWER_DIAG_ROW", "0\n1 0\n2 3 0\n"},
      {"UPPER_DIAG_ROW", "0 1 2\n0 3\n0\n"},
      {"LOWER_ROW", "1\n2 3\n"}};
  for (const auto& [format, body] : forms) {
    const Instance dut = ParseGtspLib(
        head + "EDGE_WEIGHT_FORMAT : " + format + "\nEDGE_WEIGHT_SECTION\n" + body + sets, format);
    EXPECT_EQ(dut.Cost(0, 1), 1.0) << format;
    EXPECT_EQ(dut.Cost(2, 0), 2.0) << format;
    EXPECT_EQ(dut.Cost(1, 2), 3.0) << format;
    EXPECT_EQ(dut.Cost(2, 1), 3.0) << format;
  }
}

TEST(GtspLibTest, ParseErrorsNameTheLine) {
  const std::string coords_bad = "NODE_COORD_SECTION\n1 0 0\n2 3 x\n3 0 1.5\n4 6 8\n";
  EXPECT_TRUE(StartsWith(ErrorOf(std::string(kHeader) + coords_bad + kSets),
                         "bad.gtsp:8: expected the y coordinate of node 2, "
                         "found 'x'"));
  const std::string sets_bad = "GTSP_SET_SECTION\n1 1 3 -1\n2 2 9 -1\nEOF\n";
  EXPECT_TRUE(StartsWith(ErrorOf(std::string(kHeader) + kCoords + sets_bad),
                         "bad.gtsp:13: expected a vertex id in [1, 4]"));
  const std::string sets_dup = "GTSP_SET_SECTION\n1 1 3 -1\n2 2 3 4 -1\nEOF\n";
  EXPECT_TRUE(StartsWith(ErrorOf(std::string(kHeader) + kCoords + sets_dup),
                         "bad.gtsp:13: vertex 3 is in set 1 and again"));
  EXPECT_TRUE(StartsWith(ErrorOf("NAME : x\nDIMENSION : many\n"),
                         "bad.gtsp:2: expected a positive integer for "
                         "DIMENSION, found 'many'"));
  EXPECT_TRUE(StartsWith(ErrorOf("NAME : x\nEDGE_WEIGHT_TYPE : XRAY1\n"),
                         "bad.gtsp:2: unsupported EDGE_WEIGHT_TYPE 'XRAY1'"));
  EXPECT_TRUE(
      StartsWith(ErrorOf("NAME : x\nWHAT IS THIS\n"), "bad.gtsp:2: expected 'KEY : VALUE'"));
  // Truncated: the file ends inside the coordinate section.
  const std::string truncated = ErrorOf(std::string(kHeader) + "NODE_COORD_SECTION\n1 0 0\n");
  EXPECT_TRUE(StartsWith(truncated, "bad.gtsp:"));
  EXPECT_NE(truncated.find("expected a node id, found the end of the file"), std::string::npos);
  EXPECT_THROW(ReadGtspLib("/nonexistent/x.gtsp"), InputError);
}

TEST(GtspLibTest, WriteThenReadGivesTheSameInstance) {
  const Instance a = testing::RandomInstance(9, 3, false, 5);
  const Instance b = ParseGtspLib(FormatGtspLib(a, "round"), "round.gtsp");
  ASSERT_EQ(b.num_vertices(), 9);
  EXPECT_FALSE(b.symmetric());
  for (int u = 0; u < 9; ++u) {
    EXPECT_EQ(b.cluster_of(u), a.cluster_of(u));
    for (int v = 0; v < 9; ++v) {
      if (u != v) {
        EXPECT_EQ(b.Cost(u, v), a.Cost(u, v));
      }
    }
  }
}

// tests/data/gtsplib holds at least one file of every edge-weight type and explicit format that
// GTSP-LIB uses (EUC_2D, CEIL_2D, GEO, GEOM, ATT; FULL_MATRIX, LOWER/UPPER_DIAG_ROW, UPPER_ROW).
TEST(GtspLibTest, ReadsEveryTestDataFile) {
  const std::filesystem::path dir = std::filesystem::path(testing::GtspLibPath("x")).parent_path();
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".gtsp" || entry.file_size() > 700000) continue;
    const Instance inst = ReadGtspLib(entry.path().string());
    EXPECT_GE(inst.num_clusters(), 2) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 27);
}

TEST(GtspLibTest, CoordinatesBeyondIntegerDistancesAreRefused) {
  // Distances are rounded through a 64-bit integer: 1e300 would overflow the conversion.
  const std::string coords = "NODE_COORD_SECTION\n1 0 0\n2 1e300 4\n3 0 1.5\n4 6 8\n";
  EXPECT_TRUE(StartsWith(ErrorOf(std::string(kHeader) + coords + kSets),
                         "bad.gtsp:8: expected coordinates of node 2 within ±1e15"))
      << ErrorOf(std::string(kHeader) + coords + kSets);
}

TEST(GtspLibTest, CountsBeyondTheFileSizeAreRefusedBeforeAllocating) {
  // A 28 KB file declaring 20,000 vertices would allocate a 3.2 GB matrix before failing.
  std::string big =
      "NAME : big\nTYPE : GTSP\nDIMENSION : 20000\nGTSP_SETS : 2\nEDGE_WEIGHT_TYPE : EXPLICIT\n"
      "EDGE_WEIGHT_FORMAT : FULL_MATRIX\nEDGE_WEIGHT_SECTION\n";
  for (int i = 0; i < 14000; ++i) big += "1 ";
  EXPECT_TRUE(
      StartsWith(ErrorOf(big), "bad.gtsp:3: DIMENSION 20000 is more vertices than the file's"));
  EXPECT_TRUE(StartsWith(ErrorOf("NAME : x\nGTSP_SETS : 100000\n"),
                         "bad.gtsp:2: GTSP_SETS 100000 is more sets"));
  // DIMENSION fits the file but the matrix does not: refused at the section, before its n² doubles.
  std::string matrix =
      "NAME : m\nTYPE : TSP\nDIMENSION : 3000\nEDGE_WEIGHT_TYPE : EXPLICIT\n"
      "EDGE_WEIGHT_FORMAT : FULL_MATRIX\nEDGE_WEIGHT_SECTION\n";
  for (int i = 0; i < 6000; ++i) matrix += "1 ";
  EXPECT_TRUE(StartsWith(ErrorOf(matrix),
                         "bad.gtsp:6: EDGE_WEIGHT_SECTION of DIMENSION 3000 needs 9000000 weights"))
      << ErrorOf(matrix);
}

}  // namespace
}  // namespace manitour::gtsp
