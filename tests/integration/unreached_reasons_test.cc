// Reasons that diagnose (issue 11), end to end through `manitour plan`: a standoff too small for
// the closed fingers gives the part-collision cause naming the finger link and the standoff that
// frees it, with a one-line summary and its fix on stderr; a task far above the floor gives
// out-of-reach with the distance against the arm's reach; both round-trip through plan.json.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "planner/common/atomic_file.h"
#include "planner/plan/plan_io.h"
#include "tests/support/cli.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::RunManitour;

// A closed box [lo, hi] as binary STL, outward normals.
void WriteBoxStl(const fs::path& file, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::vector<std::array<Eigen::Vector3d, 3>> tris;
  auto corner = [&](int i) {
    return Eigen::Vector3d(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                           i & 4 ? hi.z() : lo.z());
  };
  // Faces as corner quadruples, counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    tris.push_back({corner(f[0]), corner(f[1]), corner(f[2])});
    tris.push_back({corner(f[0]), corner(f[2]), corner(f[3])});
  }
  std::ofstream out(file, std::ios::binary);
  char header[80] = {};
  out.write(header, 80);
  const uint32_t n = static_cast<uint32_t>(tris.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    const Eigen::Vector3d nrm = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
    float v[12];
    for (int k = 0; k < 3; ++k) v[k] = static_cast<float>(nrm[k]);
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k)
        v[3 + 3 * c + k] = static_cast<float>(t[static_cast<size_t>(c)][k]);
    }
    out.write(reinterpret_cast<const char*>(v), sizeof v);
    const uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

TEST(UnreachedReasonsTest, TooSmallStandoffNamesTheFingerAndFarTaskGivesTheDistance) {
  const fs::path dir = fs::temp_directory_path() / "manitour_unreached_reasons";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A wall 1.2 m in front of the start; three holes at arm height with the approach (+x) into it,
  // and one hole 3 m above the floor.
  WriteBoxStl(dir / "part.stl", Eigen::Vector3d(1.2, -0.6, 0.3), Eigen::Vector3d(1.26, 0.6, 1.3));
  std::ofstream(dir / "tasks.csv") << "name,x,y,z,qw,qx,qy,qz\n"
                                   << "low_a,1.2,-0.2,0.9,1,0,0,0\n"
                                   << "low_b,1.2,0.0,0.9,1,0,0,0\n"
                                   << "low_c,1.2,0.2,0.9,1,0,0,0\n"
                                   << "high,1.2,0.0,3.0,1,0,0,0\n";
  // standoff 0: the fingertips (the TIAGo's working point) would touch the wall.
  std::ofstream(dir / "scene.yaml")
      << "robot: {urdf: " << MANITOUR_SOURCE_DIR << "/models/tiago/tiago.urdf}\n"
      << "part: {mesh: part.stl}\n"
      << "tasks: {file: tasks.csv}\n"
      << "tool: {standoff: 0}\n"
      << "planner: {motion_feedback: 0}\n";
  const fs::path out = dir / "out";
  // stdout and stderr together: the JSON object is the one line that starts with '{', the rest is
  // what the command says on stderr.
  const auto r = RunManitour(
      "plan " + (dir / "scene.yaml").string() + " --json --no-motions --out " + out.string(), true);
  EXPECT_EQ(r.status, 1) << r.output;  // unreached tasks: planned, but not everything
  std::string json_line, err;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);)
    (line.rfind('{', 0) == 0 ? json_line : err) += line + "\n";
  const json s = json::parse(json_line);
  ASSERT_EQ(s["unreached_tasks"].size(), 4u) << r.output;

  const plan::Plan p = plan::ReadPlan(out / "plan.json");
  ASSERT_EQ(p.unreached.size(), 4u);
  for (size_t i = 0; i < p.unreached.size(); ++i) {
    const plan::UnreachedTask& u = p.unreached[i];
    const json& j = s["unreached_tasks"][i];
    // plan.json and the summary agree, field by field.
    EXPECT_EQ(j["task"], p.tasks[static_cast<size_t>(u.task)].name);
    EXPECT_EQ(j["cause"], plan::ToString(u.cause));
    EXPECT_EQ(j["reason"], u.reason);
    EXPECT_EQ(j.value("link", ""), u.link);
    EXPECT_EQ(j["count"], u.count);
    if (p.tasks[static_cast<size_t>(u.task)].name == "high") {
      EXPECT_EQ(u.cause, plan::UnreachedCause::kOutOfReach) << u.reason;
      EXPECT_GT(u.distance_m, u.reach_m) << u.reason;
      EXPECT_GT(u.reach_m, 0.5);
      EXPECT_DOUBLE_EQ(j["distance_m"].get<double>(), u.distance_m);
      EXPECT_NE(u.reason.find("out of reach"), std::string::npos) << u.reason;
    } else {
      EXPECT_EQ(u.cause, plan::UnreachedCause::kPartCollision) << u.reason;
      EXPECT_EQ(u.other, "part");
      EXPECT_NE(u.link.find("finger"), std::string::npos) << u.link;
      EXPECT_GT(u.count, 0);
      // Backed off along the approach the fingers clear the wall: beyond the 0.10 m of the fingers.
      ASSERT_TRUE(std::isfinite(u.standoff_needed_m)) << u.reason;
      EXPECT_GT(u.standoff_needed_m, p.standoff_m);
      EXPECT_LE(u.standoff_needed_m, p.standoff_m + 0.1);
      EXPECT_DOUBLE_EQ(j["standoff_needed_m"].get<double>(), u.standoff_needed_m);
    }
  }
  // The three holes share the cause: one summary line with the fix, in the scene's terms.
  EXPECT_NE(err.find("3 of 4 tasks unreached"), std::string::npos) << err;
  EXPECT_NE(err.find("into the part: raise tool.standoff to >= 0."), std::string::npos) << err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace manitour
