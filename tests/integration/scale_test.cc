// `manitour bench scale` end to end on two tiny sizes without motions: the table's structure (one
// row per size with its stage times, memory and tour), scale.json and scale.svg written, and the
// same seed planning the same tour when run again; `scene generate scale` writes the part.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "planner/common/atomic_file.h"
#include "planner/tasks/task_io.h"
#include "tests/support/cli.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::RunManitour;

json Bench(const fs::path& dir) {
  const auto r = RunManitour(
      "bench scale --tasks 16,32 --no-motions --seed 3 --threads 2 --json --out " + dir.string(),
      false);
  EXPECT_EQ(r.status, 0) << r.output;
  return json::parse(r.output);
}

// Each test's folders are removed when it ends, pass or fail (the suite leaves nothing in /tmp).
class ScaleTest : public ::testing::Test {
 protected:
  fs::path TempDir(const std::string& name) {
    dirs_.push_back(
        testing::FreshTempDir("manitour_scale_" + name + "_" + std::to_string(::getpid())));
    return dirs_.back();
  }
  void TearDown() override {
    std::error_code ec;
    for (const fs::path& d : dirs_) fs::remove_all(d, ec);
  }

 private:
  std::vector<fs::path> dirs_;
};

TEST_F(ScaleTest, BenchPrintsOneRowPerSizeAndTheSameSeedPlansTheSameTour) {
  const fs::path a = TempDir("a"), b = TempDir("b");
  const json first = Bench(a);
  ASSERT_EQ(first["rows"].size(), 2u);
  int k = 0;
  for (const json& row : first["rows"]) {
    SCOPED_TRACE(row.dump());
    EXPECT_EQ(row["tasks"], k++ == 0 ? 16 : 32);
    EXPECT_EQ(row["error"], "");
    EXPECT_EQ(row["reached"], row["tasks"]);
    EXPECT_GE(row["configurations"].get<int>(), row["tasks"].get<int>());
    EXPECT_GE(row["base_stops"].get<int>(), 1);
    for (const char* stage : {"bases", "reachability", "gtsp_model", "gtsp_solve", "total"})
      EXPECT_TRUE(row["time_s"].contains(stage)) << stage;
    EXPECT_FALSE(row["time_s"].contains("motions"));
    EXPECT_GT(row["plan_s"].get<double>(), 0.0);
    EXPECT_GE(row["wall_s"].get<double>(), row["plan_s"].get<double>());
    EXPECT_GT(row["cpu_s"].get<double>(), 0.0);
    EXPECT_GT(row["peak_rss_mb"].get<double>(), 10.0);
    EXPECT_FALSE(row["gtsp_hit_time_limit"].get<bool>());
    EXPECT_GT(row["tour_cost_s"].get<double>(), 0.0);
    EXPECT_EQ(row["tour_hash"].get<std::string>().size(), 16u);
    EXPECT_TRUE(fs::exists(row["plan_file"].get<std::string>()));
  }
  EXPECT_EQ(first["growth"]["points"], 2);
  EXPECT_TRUE(fs::exists(a / "scale.json"));
  EXPECT_EQ(ReadFile(a / "scale.svg").rfind("<svg", 0), 0u);
  EXPECT_EQ(tasks::ReadTasks(a / "n32" / "tasks.csv").size(), 32u);

  const json second = Bench(b);
  ASSERT_EQ(second["rows"].size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(first["rows"][i]["tour_hash"], second["rows"][i]["tour_hash"]) << i;
    EXPECT_EQ(first["rows"][i]["tour_cost_s"], second["rows"][i]["tour_cost_s"]) << i;
    const json pa = json::parse(ReadFile(first["rows"][i]["plan_file"].get<std::string>()));
    const json pb = json::parse(ReadFile(second["rows"][i]["plan_file"].get<std::string>()));
    EXPECT_EQ(pa["tour"], pb["tour"]) << i;
  }
}

TEST_F(ScaleTest, SceneGenerateWritesExactlyTheAskedHoles) {
  const fs::path dir = TempDir("generate");
  const auto r = RunManitour("scene generate scale --tasks 37 --json --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const json out = json::parse(r.output);
  EXPECT_EQ(out["kind"], "scale-n37");
  EXPECT_EQ(out["tasks"], 37);
  EXPECT_EQ(tasks::ReadTasks(dir / "tasks.csv").size(), 37u);
  EXPECT_NE(RunManitour("scene generate scale --tasks 0 --out " + dir.string()).status, 0);
}

}  // namespace
}  // namespace manitour
