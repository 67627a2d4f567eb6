// Inputs far larger than the demo's (issue 15, "Size"): each is handled within bounded memory or
// refused up front with one line naming the limit and how to raise it. Every run is capped (address
// space and time, tests/support/cli.h), so an input that would take gigabytes or hours fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "tests/support/cli.h"
#include "tests/support/regex.h"
#include "tests/support/temp_dir_fixture.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using testing::Matches;

const fs::path kSource = MANITOUR_SOURCE_DIR;
constexpr long kFourGiB = 4L << 20;  // KiB

class SizeLimitsTest : public testing::TempDirTest {
 protected:
  SizeLimitsTest() : TempDirTest("manitour_size_") {}
  fs::path Scene(const std::string& part_mesh, const std::string& tasks_line) const {
    return Write("scene.yaml", "robot: {urdf: " + (kSource / "models/tiago/tiago.urdf").string() +
                                   "}\npart: {mesh: " + part_mesh +
                                   ", pose: {xyz: [1.2, 0, 0]}}\n" + tasks_line +
                                   "\ntool: {standoff: 0.02}\nn_config: 2\nseed: 1\n");
  }
  static std::string PylonTasks() {
    return "tasks: {file: " + (kSource / "scenes/pylon/tasks.csv").string() + "}";
  }
  static std::string PylonPart() { return (kSource / "scenes/pylon/part.stl").string(); }
};

using Triangle = std::array<std::array<float, 3>, 3>;

std::vector<Triangle> ReadBinaryStl(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  std::vector<Triangle> out(n);
  for (uint32_t t = 0; t < n; ++t) std::memcpy(out[t].data(), bytes.data() + 84 + 50 * t + 12, 36);
  return out;
}

void WriteBinaryStl(const fs::path& path, const std::vector<Triangle>& triangles) {
  std::ofstream out(path, std::ios::binary);
  out << std::string(80, ' ');
  const auto n = static_cast<uint32_t>(triangles.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  const std::array<float, 3> normal = {0, 0, 0};
  const uint16_t attribute = 0;
  for (const Triangle& t : triangles) {
    out.write(reinterpret_cast<const char*>(normal.data()), 12);
    out.write(reinterpret_cast<const char*>(t.data()), 36);
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
}

// Each triangle cut into four at its edges' midpoints, `rounds` times: the same surface.
std::vector<Triangle> Subdivide(std::vector<Triangle> mesh, int rounds) {
  const auto mid = [](const std::array<float, 3>& a, const std::array<float, 3>& b) {
    return std::array<float, 3>{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
  };
  for (int r = 0; r < rounds; ++r) {
    std::vector<Triangle> finer;
    finer.reserve(mesh.size() * 4);
    for (const Triangle& t : mesh) {
      const auto m01 = mid(t[0], t[1]), m12 = mid(t[1], t[2]), m20 = mid(t[2], t[0]);
      finer.push_back({t[0], m01, m20});
      finer.push_back({m01, t[1], m12});
      finer.push_back({m20, m12, t[2]});
      finer.push_back({m01, m12, m20});
    }
    mesh = std::move(finer);
  }
  return mesh;
}

double TourCost(const std::string& json) {
  const std::string key = "\"tour_cost_s\":";
  const size_t at = json.find(key);
  return at == std::string::npos ? -1.0 : std::stod(json.substr(at + key.size()));
}

TEST_F(SizeLimitsTest, MillionLineTasksFileIsRefusedAtTheLimitWithinBoundedMemory) {
  std::string csv = "name,x,y,z,qw,qx,qy,qz\n";
  csv.reserve(40'000'000);
  for (int i = 0; i < 1'000'000; ++i) {
    csv += "t" + std::to_string(i) + ",-0.1," + std::to_string(-0.3 + 0.6 * (i % 1000) / 1000.0) +
           ",0.88,1,0,0,0\n";
  }
  const fs::path tasks = Write("tasks.csv", csv);
  const std::string scene = Scene(PylonPart(), "tasks: {file: " + tasks.string() + "}").string();
  // Before the limit: 5.4 GB and no answer after two minutes.
  const testing::CommandResult r = testing::RunManitourCapped(
      "plan " + scene + " --no-motions --out " + (dir_ / "out").string(), kFourGiB, 60);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Matches(r.output,
                      "manitour: error: .*tasks\\.csv:10002: more than 10000 tasks, "
                      "the most a plan takes by default \\(a scene's tasks\\.max_count "
                      "raises it\\)\n"))
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "plan.json"));
}

TEST_F(SizeLimitsTest, TasksMaxCountRaisesOrLowersTheLimit) {
  // The pylon's 18 tasks: refused under max_count 17 (at the 18th task, line 19), planned under 18.
  const std::string tasks = (kSource / "scenes/pylon/tasks.csv").string();
  const std::string low =
      Scene(PylonPart(), "tasks: {file: " + tasks + ", max_count: 17}").string();
  testing::CommandResult r =
      testing::RunManitourCapped("plan " + low + " --no-motions --out " + (dir_ / "low").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Matches(r.output,
                      "manitour: error: .*tasks\\.csv:19: more than 17 tasks, the "
                      "scene's tasks\\.max_count\n"))
      << r.output;
  const std::string high =
      Scene(PylonPart(), "tasks: {file: " + tasks + ", max_count: 18}").string();
  r = testing::RunManitourCapped("plan " + high + " --no-motions --out " +
                                 (dir_ / "high").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "high" / "plan.json"));
  const std::string zero =
      Scene(PylonPart(), "tasks: {file: " + tasks + ", max_count: 0}").string();
  r = testing::RunManitourCapped("plan " + zero + " --no-motions");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Matches(r.output, "manitour: error: .*tasks\\.max_count.*")) << r.output;
}

TEST_F(SizeLimitsTest, TenMillionTriangleMeshIsRefusedFromItsHeader) {
  // A binary STL whose header counts 10⁷ triangles and whose size matches (a sparse file: 500 MB
  // that take no disk).
  const fs::path stl = dir_ / "part.stl";
  {
    std::ofstream out(stl, std::ios::binary);
    out << std::string(80, ' ');
    const uint32_t n = 10'000'000;
    out.write(reinterpret_cast<const char*>(&n), 4);
  }
  fs::resize_file(stl, 84 + 50ull * 10'000'000);
  const std::string scene = Scene(stl.string(), PylonTasks()).string();
  const testing::CommandResult r =
      testing::RunManitourCapped("plan " + scene + " --no-motions", kFourGiB, 60);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Matches(r.output,
                      "manitour: error: .*part\\.stl: 10000000 triangles, more than the "
                      "2000000 a mesh may have \\(simplify it, or set "
                      "MANITOUR_MAX_TRIANGLES to raise the limit\\)\n"))
      << r.output;
  // The variable lowers the limit as it raises it.
  const testing::CommandResult low = testing::RunShell(
      "MANITOUR_MAX_TRIANGLES=19 " + std::string(MANITOUR_BINARY_DIR) + "/manitour plan " +
      Scene(PylonPart(), PylonTasks()).string() + " --no-motions 2>&1");
  EXPECT_EQ(low.status, 2) << low.output;
  EXPECT_TRUE(Matches(low.output, ".*part\\.stl: 20 triangles, more than the 19 a mesh may have"))
      << low.output;
}

TEST_F(SizeLimitsTest, PartAboveMujocosMeshLimitIsSimulatedAsACopyAndPlansTheSameTour) {
  // The pylon's 20 triangles cut into 327,680 (the same surface): more than the 200,000 MuJoCo
  // reads from one mesh file.
  const std::vector<Triangle> fine = Subdivide(ReadBinaryStl(PylonPart()), 7);
  ASSERT_EQ(fine.size(), 327680u);
  WriteBinaryStl(dir_ / "fine.stl", fine);
  const testing::CommandResult coarse =
      testing::RunManitourCapped("plan " + Scene(PylonPart(), PylonTasks()).string() +
                                 " --no-motions --json --out " + (dir_ / "coarse").string());
  ASSERT_EQ(coarse.status, 0) << coarse.output;
  const testing::CommandResult r = testing::RunManitourCapped(
      "plan " + Scene((dir_ / "fine.stl").string(), PylonTasks()).string() +
          " --no-motions --json --out " + (dir_ / "fine").string(),
      kFourGiB, 120);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(Matches(r.output,
                      "manitour: warning: .*fine\\.stl: 327680 triangles, more than the "
                      "200000 MuJoCo reads from one mesh: simulated as a [0-9]+-triangle "
                      "copy \\(vertex clustering, vertices moved up to [0-9.]+ mm\\)\n"))
      << r.output;
  EXPECT_GT(TourCost(r.output), 0.0);
  EXPECT_NEAR(TourCost(r.output), TourCost(coarse.output), 1e-6) << r.output;
}

TEST_F(SizeLimitsTest, GtspLibFileWithAHundredThousandClustersIsSolvedWithinBoundedMemory) {
  // 10⁵ clusters of three vertices within 1 km of their centre, the centres uniform in 1,000 km².
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> centre(0, 1e6), offset(-1e3, 1e3);
  constexpr int kClusters = 100'000;
  std::string text = "NAME : big\nTYPE : GTSP\nDIMENSION : " + std::to_string(3 * kClusters) +
                     "\nGTSP_SETS : " + std::to_string(kClusters) +
                     "\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n";
  for (int s = 0; s < kClusters; ++s) {
    const double x = centre(random), y = centre(random);
    for (int k = 1; k <= 3; ++k) {
      text += std::to_string(3 * s + k) + " " + std::to_string(x + offset(random)) + " " +
              std::to_string(y + offset(random)) + "\n";
    }
  }
  text += "GTSP_SET_SECTION\n";
  for (int s = 0; s < kClusters; ++s) {
    text += std::to_string(s + 1) + " " + std::to_string(3 * s + 1) + " " +
            std::to_string(3 * s + 2) + " " + std::to_string(3 * s + 3) + " -1\n";
  }
  text += "EOF\n";
  const fs::path file = Write("big.gtsp", text);
  // 122 MB resident on the measuring machine: a 2 GiB address-space cap is ample.
  const testing::CommandResult r = testing::RunManitourCapped(
      "gtsp solve " + file.string() + " --time-limit 3 --json", 2L << 20, 120);
  ASSERT_EQ(r.status, 0) << r.output.substr(0, 2000);
  EXPECT_TRUE(Matches(r.output, "\\{.*\"clusters\":100000,.*\"vertices\":300000.*\\}\n"))
      << r.output.substr(0, 2000);
  const size_t tour = r.output.find("\"tour\":[");
  ASSERT_NE(tour, std::string::npos);
  const size_t end = r.output.find(']', tour);
  const size_t commas = std::count(r.output.begin() + static_cast<std::ptrdiff_t>(tour),
                                   r.output.begin() + static_cast<std::ptrdiff_t>(end), ',');
  EXPECT_EQ(commas + 1, static_cast<size_t>(kClusters));  // one vertex per cluster
}

std::string ChainUrdf(int links, int every_revolute) {
  std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"long\">\n<link name=\"base_link\"/>\n";
  std::string parent = "base_link";
  for (int i = 0; i < links; ++i) {
    const std::string link = "l" + std::to_string(i);
    urdf += "<link name=\"" + link +
            "\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" iyy=\"1e-4\" izz=\"1e-4\" "
            "ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><geometry><cylinder "
            "radius=\"0.01\" length=\"0.004\"/></geometry></collision></link>\n";
    const bool revolute = i % every_revolute == 0;
    urdf += "<joint name=\"j" + std::to_string(i) + "\" type=\"" +
            (revolute ? "revolute" : "fixed") + "\"><parent link=\"" + parent +
            "\"/><child link=\"" + link + "\"/><origin xyz=\"0 0 0.005\"/><axis xyz=\"0 1 0\"/>" +
            (revolute ? "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/>" : "") +
            "</joint>\n";
    parent = link;
  }
  return urdf + "<link name=\"tool\"/><joint name=\"jt\" type=\"fixed\"><parent link=\"" + parent +
         "\"/><child link=\"tool\"/></joint>\n</robot>\n";
}

TEST_F(SizeLimitsTest, UrdfWithFiveHundredLinksIsCheckedOrRefusedByItsDepth) {
  // TIAGo with 463 more links on fixed joints (sensor frames, say): 500 links, checked as usual.
  std::ifstream in(kSource / "models/tiago/tiago.urdf");
  std::string tiago((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::vector<std::string> parents = {"base_link", "torso_lift_link", "arm_3_link",
                                            "arm_7_link"};
  std::string extra;
  for (int i = 0; i < 463; ++i) {
    extra += "<link name=\"frame" + std::to_string(i) + "\"/><joint name=\"frame_joint" +
             std::to_string(i) + "\" type=\"fixed\"><parent link=\"" + parents[i % 4] +
             "\"/><child link=\"frame" + std::to_string(i) +
             "\"/><origin xyz=\"0 0 0.01\"/></joint>\n";
  }
  const size_t end = tiago.rfind("</robot>");
  ASSERT_NE(end, std::string::npos);
  tiago.insert(end, extra);
  // With TIAGo's metadata and disabled pairs beside it, as a user's copy would be.
  const fs::path wide = Write("wide.urdf", tiago);
  fs::copy_file(kSource / "models/tiago/tiago.yaml", dir_ / "wide.yaml");
  fs::copy_file(kSource / "models/tiago/tiago.collision.yaml", dir_ / "tiago.collision.yaml");
  const testing::CommandResult r =
      testing::RunManitourCapped("robot check " + wide.string(), kFourGiB, 120);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(Matches(r.output, ".*contacts +no self-collision at home\n.*")) << r.output;

  // 500 links in one chain (a revolute joint every 50): deeper than MuJoCo's XML reader nests.
  const fs::path chain = Write("chain.urdf", ChainUrdf(500, 50));
  const testing::CommandResult deep = testing::RunManitourCapped(
      "robot check " + chain.string() + " --tool-frame tool", kFourGiB, 60);
  EXPECT_EQ(deep.status, 2) << deep.output;
  EXPECT_TRUE(Matches(deep.output,
                      "manitour: error: .*chain\\.urdf: links nested 502 deep \\(from "
                      "'base_link' to 'tool'\\); MuJoCo reads at most 96 nested "
                      "bodies: merge the links that hang on fixed joints into their "
                      "parents\n"))
      << deep.output;
  // 94 links (96 bodies with the base and the tool) is the deepest chain MuJoCo compiles.
  const fs::path ok = Write("chain94.urdf", ChainUrdf(94, 10));
  const testing::CommandResult fits =
      testing::RunManitourCapped("robot check " + ok.string() + " --tool-frame tool", kFourGiB, 60);
  EXPECT_EQ(fits.status, 0) << fits.output;
}

}  // namespace
}  // namespace manitour
