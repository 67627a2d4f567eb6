// Hostile inputs handed to the command: each gives one line `manitour: error: …` naming the file
// and what is wrong, exit status 2, within the test's time and an 8 GiB address-space cap (the run
// is wrapped in `ulimit -v` and `timeout`), never a crash, a hang or an out-of-memory abort.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/cli.h"
#include "tests/support/regex.h"
#include "tests/support/temp_dir_fixture.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using testing::Matches;

const fs::path kSource = MANITOUR_SOURCE_DIR;

class HostileInputTest : public testing::TempDirTest {
 protected:
  HostileInputTest() : TempDirTest("manitour_hostile_") {}
  // A pylon scene in dir_ with `replace` applied to its lines (key → new line).
  fs::path Scene(const std::string& part_line, const std::string& tasks_line,
                 const std::string& extra = "") const {
    const std::string text = "robot: {urdf: " + (kSource / "models/tiago/tiago.urdf").string() +
                             "}\n" + part_line + "\n" + tasks_line + "\n" + extra;
    return Write("scene.yaml", text);
  }
  std::string PylonPart() const {
    return "part: {mesh: " + (kSource / "scenes/pylon/part.stl").string() +
           ", pose: {xyz: [1.2, 0, 0]}}";
  }
  std::string PylonTasks() const {
    return "tasks: {file: " + (kSource / "scenes/pylon/tasks.csv").string() + "}";
  }

  // Runs the command capped at 8 GiB of address space and 60 s; expects exit 2 and one error line
  // matching `pattern`.
  void ExpectCleanError(const std::string& args, const std::string& pattern) const {
    const testing::CommandResult r = testing::RunManitourCapped(args + " --json");
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_TRUE(Matches(r.output, "manitour: error: " + pattern)) << args << "\n"
                                                                  << r.output << " !~ " << pattern;
    EXPECT_EQ(r.output.find("json.exception"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
};

TEST_F(HostileInputTest, DevicesAsInputsAreRefusedBeforeReading) {
  // /dev/zero never ends: reading it whole would take all memory.
  ExpectCleanError("plan /dev/zero", "/dev/zero: is not a regular file");
  ExpectCleanError("replay /dev/urandom", "/dev/urandom: is not a regular file");
  ExpectCleanError("gtsp solve /dev/zero", "/dev/zero: is not a regular file");
  ExpectCleanError("plan " + Scene(PylonPart(), "tasks: {file: /dev/zero.csv}").string(),
                   "/dev/zero.csv: cannot open file");
}

TEST_F(HostileInputTest, FifoTasksFileIsRefusedWithoutWaitingForAWriter) {
  const fs::path fifo = dir_ / "tasks.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectCleanError("plan " + Scene(PylonPart(), "tasks: {file: " + fifo.string() + "}").string(),
                   ".*tasks\\.csv: is not a regular file");
}

TEST_F(HostileInputTest, FoldersAndSymlinkLoopsAreNamed) {
  fs::create_symlink(dir_ / "loop_b.yaml", dir_ / "loop_a.yaml");
  fs::create_symlink(dir_ / "loop_a.yaml", dir_ / "loop_b.yaml");
  ExpectCleanError("plan " + (dir_ / "loop_a.yaml").string(),
                   ".*loop_a\\.yaml: (cannot open file: )?Too many levels of symbolic links");
  ExpectCleanError("plan " + dir_.string(), ".*: is a folder, expected a file");
  ExpectCleanError(
      "plan " + Scene(PylonPart(), PylonTasks(), "metric: {calibration: .}\n").string(),
      ".*: is a folder, expected a file");
}

TEST_F(HostileInputTest, PlyHeaderDeclaringAbsurdCountsIsRefused) {
  const fs::path ply =
      Write("part.ply",
            "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\n"
            "property float y\nproperty float z\nelement face 1\n"
            "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  ExpectCleanError("plan " + Scene("part: {mesh: " + ply.string() + "}", PylonTasks()).string(),
                   ".*part\\.ply: header declares 99999999999 'vertex' entries, more than the "
                   "file's [0-9]+ bytes can hold");
}

// Found by the mesh fuzz target: assimp's COLLADA reader dereferences a null pointer on a data
// array without a count (the command died of SIGSEGV, printing nothing).
TEST_F(HostileInputTest, ColladaPartWithAnArrayWithoutCountIsRefusedNotACrash) {
  const fs::path dae = Write(
      "part.dae",
      "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
      "version=\"1.4.1\"><library_geometries><geometry id=\"t\"><mesh><source id=\"p\">"
      "<float_array id=\"pa\">0 0 0 1 0 0 0 1 0</float_array><technique_common><accessor "
      "source=\"#pa\" count=\"3\" stride=\"3\"><param name=\"X\" type=\"float\"/><param "
      "name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor>"
      "</technique_common></source><vertices id=\"v\"><input semantic=\"POSITION\" "
      "source=\"#p\"/></vertices><triangles count=\"1\"><input semantic=\"VERTEX\" "
      "source=\"#v\" offset=\"0\"/><p>0 1 2</p></triangles></mesh></geometry>"
      "</library_geometries><library_visual_scenes><visual_scene id=\"s\"><node id=\"n\">"
      "<instance_geometry url=\"#t\"/></node></visual_scene></library_visual_scenes><scene>"
      "<instance_visual_scene url=\"#s\"/></scene></COLLADA>\n");
  ExpectCleanError("plan " + Scene("part: {mesh: " + dae.string() + "}", PylonTasks()).string(),
                   ".*part\\.dae:2: COLLADA <float_array> has no count attribute \\(expected "
                   "count=\"N\", N > 0\\)");
}

TEST_F(HostileInputTest, ObstacleMeshWithNanVertexIsRefusedLikeThePart) {
  // A binary STL of one triangle whose second vertex has x = NaN.
  std::string stl(80, ' ');
  auto put = [&stl](const void* p, size_t n) { stl.append(static_cast<const char*>(p), n); };
  const uint32_t count = 1;
  put(&count, 4);
  const float nan = std::nanf(""), v[12] = {0, 0, 1, 0, 0, 0, nan, 0, 0, 0, 1, 0};
  put(v, sizeof v);
  stl.append(2, '\0');
  const fs::path mesh = Write("nan.stl", stl);
  ExpectCleanError(
      "plan " + Scene(PylonPart(), PylonTasks(), "obstacles:\n  - {mesh: " + mesh.string() + "}\n")
                    .string(),
      ".*nan\\.stl: mesh has a non-finite vertex");
  ExpectCleanError("plan " + Scene("part: {mesh: " + mesh.string() + "}", PylonTasks()).string(),
                   ".*nan\\.stl: mesh has a non-finite vertex");
}

TEST_F(HostileInputTest, GtspDimensionBeyondTheFileSizeIsRefusedBeforeAllocating) {
  std::string text =
      "NAME : big\nTYPE : GTSP\nDIMENSION : 20000\nGTSP_SETS : 2\nEDGE_WEIGHT_TYPE : EXPLICIT\n"
      "EDGE_WEIGHT_FORMAT : FULL_MATRIX\nEDGE_WEIGHT_SECTION\n";
  for (int i = 0; i < 14000; ++i) text += "1 ";
  ExpectCleanError(
      "gtsp solve " + Write("big.gtsp", text).string(),
      ".*big\\.gtsp:3: DIMENSION 20000 is more vertices than the file's [0-9]+ bytes can hold");
  const std::string small =
      "NAME : s\nTYPE : TSP\nDIMENSION : 3\nEDGE_WEIGHT_TYPE : EXPLICIT\n"
      "EDGE_WEIGHT_FORMAT : FULL_MATRIX\nEDGE_WEIGHT_SECTION\n0 1 1\n1 0 1\n1 1 0\nEOF\n";
  ExpectCleanError("gtsp solve " + Write("s.gtsp", small).string() + " --max-removal nan",
                   "--max-removal: expected a fraction in \\(0, 1\\], found nan");
}

TEST_F(HostileInputTest, DeeplyNestedUrdfIsRefusedWithoutOverflowingTheStack) {
  std::string urdf = "<robot name=\"r\">";
  for (int i = 0; i < 100000; ++i) urdf += "<a>";
  for (int i = 0; i < 100000; ++i) urdf += "</a>";
  urdf += "</robot>\n";
  const fs::path file = Write("deep.urdf", urdf);
  const fs::path scene = Write("scene.yaml", "robot: {urdf: " + file.string() + "}\n" +
                                                 PylonPart() + "\n" + PylonTasks() + "\n");
  ExpectCleanError("plan " + scene.string(),
                   ".*deep\\.urdf: XML elements nested 100001 deep, more than the 256");
}

TEST_F(HostileInputTest, PlanJsonWithImpossibleValuesIsRefusedByReplay) {
  // A tiny plan.json: the replay must refuse it while reading, before loading the scene.
  const std::string plan =
      R"({"format": "manitour-plan", "version": 1, "scene": "none.yaml", "seed": 1,
    "method": "clustered", "options": {}, "joint_names": ["base_x", "base_y", "base_yaw", "j1"],
    "standoff_m": 0.05, "tasks": [], "fictitious_tasks": [], "base_candidates": [],
    "configurations": [{"q": [0, 0, 0, 0], "task": -1, "base": -1}], "tour": [], "unreached_tasks": [],
    "limits": {"num_base_dofs": 99, "lower": [-1, -1, -1, -1], "upper": [1, 1, 1, 1],
               "v_max": [1, 1, 1, 1], "a_max": [1, 1, 1, 1]},
    "motion": {"dt_s": 0.01, "margin_m": 0.02, "base": {"v_lin_mps": 1, "a_lin_mps2": 1, "w_radps": 1, "alpha_radps2": 1}},
    "fold": [0, 0, 0, 0], "legs": [], "motion_failures": []})";
  ExpectCleanError(
      "replay " + Write("plan.json", plan).string(),
      ".*plan\\.json: field 'limits\\.num_base_dofs': expected an integer in \\[0, 3\\], found 99");
  ExpectCleanError(
      "replay " + Write("bad.json", "{\"format\": \"manitour-plan\", \"version\": 1,,}").string(),
      ".*bad\\.json: not valid JSON: line 1, column [0-9]+: ");
}

}  // namespace
}  // namespace manitour
