// The scene zoo end to end through the manitour command: `bench zoo` plans and replays two small
// zoo scenes (the real pipeline: IK, GTSP, OMPL, MuJoCo) and every task is either reached or given
// a reason; the scene files it wrote parse; `scene generate` with the same family and seed writes
// the same bytes, with another seed another scene.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "planner/common/atomic_file.h"
#include "planner/scene/scene.h"
#include "planner/tasks/task_io.h"
#include "tests/support/cli.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::RunManitour;

fs::path TempDir(const std::string& name) { return testing::FreshTempDir("manitour_zoo_" + name); }

// Two of the smallest zoo scenes (see `manitour scene generate`): a box with holes on three faces
// and a tube on a stand.
constexpr const char* kFamilies = "box-faces,stand";
constexpr int kSeed = 2;

std::string Bytes(const fs::path& dir) {
  return ReadFile(dir / "scene.yaml") + ReadFile(dir / "part.stl") + ReadFile(dir / "tasks.csv");
}

TEST(ZooTest, BenchPlansAndReplaysTwoScenesWithEveryTaskReachedOrExplained) {
  const fs::path dir = TempDir("bench");
  // The scene files say nothing about the tool, as a new user writes them: the robot's metadata
  // gives the working point the standoff is measured from.
  const auto r =
      RunManitour(std::string("bench zoo --families ") + kFamilies + " --first-seed " +
                      std::to_string(kSeed) + " --seeds 1 --threads 2 --json --out " + dir.string(),
                  false);
  ASSERT_EQ(r.status, 0) << r.output;
  const json out = json::parse(r.output);
  ASSERT_EQ(out["rows"].size(), 2u);
  int reached_total = 0;
  for (const json& row : out["rows"]) {
    SCOPED_TRACE(row["scene"].get<std::string>());
    const int tasks = row["tasks"], reached = row["reached"];
    int explained = 0;
    for (const auto& [reason, n] : row["unreached"].items()) {
      EXPECT_FALSE(reason.empty());
      explained += n.get<int>();
    }
    EXPECT_EQ(reached + explained, tasks) << "a task is neither reached nor given a reason";
    EXPECT_GE(tasks, 20);
    EXPECT_LE(tasks, 150);
    reached_total += reached;
    if (reached > 0) {
      EXPECT_TRUE(row["replayed"].get<bool>());
      EXPECT_GT(row["tour_cost_s"].get<double>(), 0.0);
      EXPECT_GT(row["motion_over_tour"].get<double>(), 0.0);
      EXPECT_LE(row["replay_tasks_reached"].get<int>(), reached);
      // What the planner accepts replays without contact (issue 11): no leg it could not make
      // clean, and none touching anything in physics.
      EXPECT_EQ(row["motion_failures"].get<int>(), 0);
      EXPECT_EQ(row["contacts"].get<int>(), 0);
      EXPECT_TRUE(
          fs::exists(fs::path(row["scene_file"].get<std::string>()).parent_path() / "replay.json"));
    }
    // The scene file the bench wrote is what a user would load.
    const scene::Scene s = scene::LoadScene(row["scene_file"].get<std::string>());
    EXPECT_EQ(tasks::ReadTasks(s.tasks.file).size(), static_cast<size_t>(tasks));
  }
  EXPECT_GT(reached_total, 0)
      << "the zoo scenes plan with the default standoff from the fingertips";
  const json summary = out["summary"];
  EXPECT_EQ(summary["scenes"], 2);
  EXPECT_GE(summary["worst_motion_over_tour"].get<double>(),
            summary["median_motion_over_tour"].get<double>());
  EXPECT_TRUE(fs::exists(dir / "zoo.json"));

  // `scene generate` draws the same scene from the same family and seed, another from another.
  const fs::path again = TempDir("again"), other = TempDir("other");
  const fs::path urdf = fs::path(MANITOUR_SOURCE_DIR) / "models/tiago/tiago.urdf";
  const json first = out["rows"][0];
  const std::string family = first["family"];
  ASSERT_EQ(RunManitour("scene generate " + family + " --seed " + std::to_string(kSeed) +
                            " --urdf " + urdf.string() + " --out " + again.string(),
                        false)
                .status,
            0);
  ASSERT_EQ(RunManitour("scene generate " + family + " --seed " + std::to_string(kSeed + 1) +
                            " --urdf " + urdf.string() + " --out " + other.string(),
                        false)
                .status,
            0);
  const fs::path written = fs::path(first["scene_file"].get<std::string>()).parent_path();
  EXPECT_EQ(Bytes(again), Bytes(written));
  EXPECT_NE(ReadFile(other / "part.stl") + ReadFile(other / "tasks.csv"),
            ReadFile(written / "part.stl") + ReadFile(written / "tasks.csv"));
}

}  // namespace
}  // namespace manitour
