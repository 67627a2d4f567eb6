// The generated scenes: closed binary meshes, tasks on the surface pointing into the part, the
// counts of the thesis, placements that suit the TIAGo, loadable scene files, determinism.
#include "planner/scene/generate.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <set>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/scene/scene.h"
#include "planner/surface/bvh.h"
#include "planner/surface/stl_io.h"
#include "planner/tasks/task_io.h"

namespace manitour::scene {
namespace {

namespace fs = std::filesystem;

class GenerateTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("manitour_generate_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

size_t ExpectedCount(const std::string& kind) {
  return kind == "pylon" ? 18 : kind == "airfoil" ? 336 : 40;
}

TEST_P(GenerateTest, WritesAClosedBinaryMeshWithTasksOnItsSurfacePointingInside) {
  const GeneratedScene generated = GenerateScene(GetParam());
  const fs::path out = dir_ / GetParam();
  const fs::path urdf = dir_ / "models" / "tiago" / "tiago.urdf";
  WriteFileAtomic(urdf, std::string("<robot name='r'/>"));
  WriteGeneratedScene(generated, out, urdf);

  // Binary STL: size 84 + 50 n, header not "solid".
  const std::string bytes = ReadFile(out / "part.stl");
  EXPECT_NE(bytes.compare(0, 5, "solid"), 0);
  const surface::TriangleMesh mesh = surface::ReadStlBinary(out / "part.stl");
  EXPECT_EQ(bytes.size(), 84 + 50 * mesh.triangles.size());
  std::string why;
  EXPECT_TRUE(mesh.IsClosedAndOriented(&why)) << why;
  EXPECT_GT(mesh.SignedVolume(), 0.005);  // outward normals, and not a sliver (m³)
  const surface::Bvh bvh(mesh);

  // Tasks read back through the tasks module: on the surface, X into the part.
  const std::vector<tasks::Task> tasks_P = tasks::ReadTasks(out / "tasks.csv");
  ASSERT_EQ(tasks_P.size(), ExpectedCount(GetParam()));
  std::set<std::string> names;
  for (const tasks::Task& t : tasks_P) {
    names.insert(t.name);
    EXPECT_LE(bvh.Closest(t.p).distance, 1e-6) << t.name;
    EXPECT_TRUE(bvh.Contains(t.p + 1e-3 * t.Axis())) << t.name << " +1 mm along X is outside";
    EXPECT_FALSE(bvh.Contains(t.p - 1e-3 * t.Axis())) << t.name << " -1 mm along X is inside";
    EXPECT_NEAR(t.q.norm(), 1.0, 1e-12);
  }
  EXPECT_EQ(names.size(), tasks_P.size());

  // The scene file loads and points at what was written.
  const Scene scene = LoadScene(out / "scene.yaml");
  EXPECT_TRUE(fs::equivalent(scene.robot.urdf, urdf));
  EXPECT_EQ(RelativePath(urdf, out), "../models/tiago/tiago.urdf");
  EXPECT_TRUE(fs::equivalent(scene.part.mesh, out / "part.stl"));
  EXPECT_TRUE(fs::equivalent(scene.tasks.file, out / "tasks.csv"));
  EXPECT_TRUE(scene.part.X_WP.isApprox(generated.X_WP(), 1e-12));
  EXPECT_EQ(scene.obstacles.size(), generated.obstacles.size());
  EXPECT_EQ(scene.tasks.kind, TaskKind::kAxis);
}

TEST_P(GenerateTest, PlacementSuitsTheTiago) {
  const GeneratedScene generated = GenerateScene(GetParam());
  const Eigen::Isometry3d X_WP = generated.X_WP();
  for (const tasks::Task& t : generated.tasks_P) {
    const Eigen::Vector3d p_W = X_WP * t.p;
    EXPECT_GE(p_W.z(), 0.55) << t.name;
    EXPECT_LE(p_W.z(), 1.1) << t.name;
    EXPECT_GE(p_W.x(), 1.0) << t.name;  // the base must drive to reach anything
    EXPECT_LE(p_W.x(), 1.5) << t.name;
    // Approach from the robot's side: X points away from the robot (+x) and not upward.
    const Eigen::Vector3d x_W = X_WP.linear() * t.Axis();
    EXPECT_GT(x_W.x(), 0.5) << t.name;
    EXPECT_LE(x_W.z(), 1e-9) << t.name;
  }
  // The base (radius 0.27 m) fits between the origin and the part and the stand.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9);
  for (const Eigen::Vector3d& v : generated.part_P.vertices) lo = lo.cwiseMin(X_WP * v);
  EXPECT_GT(lo.x(), 0.9);
  EXPECT_GT(lo.z(), 0.5);  // at working height, on its stand
  for (const Obstacle& o : generated.obstacles) {
    EXPECT_GT(o.X_WO.translation().x() - o.size_m.x() / 2, lo.x()) << o.name;
    EXPECT_NEAR(o.X_WO.translation().z() - o.size_m.z() / 2, 0.0, 1e-12) << o.name;  // on the floor
    for (const Eigen::Vector3d& v : generated.part_P.vertices) {
      const Eigen::Vector3d p_O = o.X_WO.inverse() * (X_WP * v);
      const bool inside = (p_O.cwiseAbs() - o.size_m / 2).maxCoeff() < -1e-6;
      EXPECT_FALSE(inside) << o.name << " holds a vertex of the part";
    }
  }
}

TEST_P(GenerateTest, GenerationIsDeterministic) {
  const GeneratedScene a = GenerateScene(GetParam());
  const GeneratedScene b = GenerateScene(GetParam());
  EXPECT_EQ(surface::FormatStlBinary(a.part_P), surface::FormatStlBinary(b.part_P));
  EXPECT_EQ(tasks::FormatTasksCsv(a.tasks_P), tasks::FormatTasksCsv(b.tasks_P));
  EXPECT_EQ(FormatSceneYaml(a, "r.urdf"), FormatSceneYaml(b, "r.urdf"));
}

INSTANTIATE_TEST_SUITE_P(Kinds, GenerateTest,
                         ::testing::Values("pylon", "airfoil", "airfoil-small"),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s) c = c == '-' ? '_' : c;
                           return s;
                         });

TEST(PylonTest, EighteenHolesTwoRowsOnOneFaceWithOneOrientation) {
  const GeneratedScene dut = GeneratePylon();
  ASSERT_EQ(dut.tasks_P.size(), 18u);
  std::set<double> rows, columns, faces;
  for (const tasks::Task& t : dut.tasks_P) {
    EXPECT_TRUE(t.q.isApprox(dut.tasks_P[0].q, 1e-15));
    rows.insert(t.p.z());
    columns.insert(t.p.y());
    faces.insert(t.p.x());
  }
  EXPECT_EQ(rows.size(), 2u);
  EXPECT_EQ(columns.size(), 9u);
  EXPECT_EQ(faces.size(), 1u);
  EXPECT_NEAR(*columns.rbegin() - *columns.begin(), 0.6, 1e-9);  // one base stop's worth
  // Tapered: the beam is lower at one end than at the other.
  const Eigen::AlignedBox3d bounds = dut.part_P.Bounds();
  const Eigen::Vector3d lo = bounds.min(), hi = bounds.max();
  double top_at_min_y = 0, top_at_max_y = 0;
  for (const Eigen::Vector3d& v : dut.part_P.vertices) {
    if (v.y() == lo.y()) top_at_min_y = std::max(top_at_min_y, v.z());
    if (v.y() == hi.y()) top_at_max_y = std::max(top_at_max_y, v.z());
  }
  EXPECT_GT(top_at_min_y - top_at_max_y, 0.1);
  EXPECT_NEAR(hi.y() - lo.y(), 1.5, 1e-9);
}

TEST(AirfoilTest, UpperAndBackFacesHoldTheLayoutOfNguyenEtAl) {
  const GeneratedScene dut = GenerateAirfoil();
  const Eigen::Matrix3d R_WP = dut.X_WP().linear();
  int upper = 0, back = 0;
  for (const tasks::Task& t : dut.tasks_P) {
    const Eigen::Vector3d x_W = R_WP * t.Axis();
    if (t.name[0] == 'v') {
      ++back;
      EXPECT_TRUE(x_W.isApprox(Eigen::Vector3d::UnitX(), 1e-12)) << t.name;  // vertical face
    } else {
      ++upper;
      EXPECT_GT(x_W.x(), 0.3) << t.name;  // inclined: into the part, down and away
      EXPECT_LT(x_W.z(), -0.3) << t.name;
    }
  }
  EXPECT_EQ(upper, 288);
  EXPECT_EQ(back, 48);
  const Eigen::Vector3d size = dut.part_P.Bounds().sizes();
  EXPECT_NEAR(size.y(), 2.0, 1e-9);
  EXPECT_NEAR(size.x(), 0.5 * AirfoilOptions().cut_at_chord,
              0.03);  // cut of the 0.5 m chord
}

TEST(AirfoilTest, SmallIsASubsetOfTheFullLayout) {
  AirfoilOptions small;
  small.small = true;
  const GeneratedScene dut = GenerateAirfoil(small);
  const GeneratedScene full = GenerateAirfoil();
  std::map<std::string, tasks::Task> by_name;
  for (const tasks::Task& t : full.tasks_P) by_name[t.name] = t;
  ASSERT_EQ(dut.tasks_P.size(), 40u);
  for (const tasks::Task& t : dut.tasks_P) {
    ASSERT_EQ(by_name.count(t.name), 1u) << t.name;
    EXPECT_EQ(by_name[t.name].p, t.p);
  }
  EXPECT_EQ(surface::FormatStlBinary(dut.part_P), surface::FormatStlBinary(full.part_P));
}

// The cube [0, 1]³ as a loft of two squares: closed, unit volume, outward normals, also when
// built inside out.
TEST(LoftAlongYTest, CubeIsClosedWithUnitVolumeAndOutwardNormals) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const surface::TriangleMesh dut = LoftAlongY({square, square}, {0, 1});
  EXPECT_EQ(dut.triangles.size(), 12u);
  EXPECT_TRUE(dut.IsClosedAndOriented());
  EXPECT_NEAR(dut.SignedVolume(), 1.0, 1e-12);
  for (size_t t = 0; t < dut.size(); ++t) {
    const Eigen::Vector3i& f = dut.triangles[t];
    const Eigen::Vector3d centre =
        (dut.vertices[f[0]] + dut.vertices[f[1]] + dut.vertices[f[2]]) / 3;
    EXPECT_GT(dut.FaceNormal(t).dot(centre - Eigen::Vector3d::Constant(0.5)), 0);
  }
  const std::vector<Eigen::Vector2d> reversed(square.rbegin(), square.rend());
  EXPECT_NEAR(LoftAlongY({reversed, reversed}, {0, 1}).SignedVolume(), 1.0, 1e-12);
}

TEST(AirfoilTest, MalformedProfilesAreInputErrors) {
  AirfoilOptions bad;
  bad.naca = "24x2";
  EXPECT_THROW(GenerateAirfoil(bad), InputError);
  bad.naca = "2400";
  EXPECT_THROW(GenerateAirfoil(bad), InputError);
  EXPECT_THROW(GenerateScene("wing"), InputError);
}

}  // namespace
}  // namespace manitour::scene

namespace manitour::scene {
namespace {

// The committed scenes under scenes/ are exactly what the generators write today, and they load.
TEST(CommittedScenesTest, AreUpToDateAndLoad) {
  const fs::path root(MANITOUR_SOURCE_DIR);
  for (const std::string kind : {"pylon", "airfoil", "airfoil-small"}) {
    const fs::path dir = root / "scenes" / kind;
    const GeneratedScene generated = GenerateScene(kind);
    EXPECT_EQ(ReadFile(dir / "part.stl"),
              surface::FormatStlBinary(generated.part_P, "binary STL, manitour scene " + kind))
        << kind << ": regenerate with `manitour scene generate " << kind << " --out scenes/" << kind
        << "`";
    EXPECT_EQ(ReadFile(dir / "tasks.csv"), tasks::FormatTasksCsv(generated.tasks_P)) << kind;
    EXPECT_EQ(ReadFile(dir / "scene.yaml"),
              FormatSceneYaml(generated, "../../models/tiago/tiago.urdf"))
        << kind;
    const Scene scene = LoadScene(dir / "scene.yaml");
    EXPECT_TRUE(fs::is_regular_file(scene.robot.urdf)) << scene.robot.urdf;
    EXPECT_TRUE(fs::equivalent(scene.robot.urdf, root / "models" / "tiago" / "tiago.urdf"));
    EXPECT_EQ(tasks::ReadTasks(scene.tasks.file).size(), ExpectedCount(kind));
  }
}

}  // namespace
}  // namespace manitour::scene
