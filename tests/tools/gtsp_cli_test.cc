// The `manitour gtsp …` and `manitour bench gtsp` command lines (DESIGN.md contract).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "planner/gtsp/gtsplib.h"
#include "tests/support/cli.h"

namespace manitour {
namespace {

using testing::RunManitour;

std::string Instance(const std::string& name) {
  return std::string(MANITOUR_SOURCE_DIR) + "/tests/data/gtsplib/" + name + ".gtsp";
}

TEST(GtspCliTest, SolvePrintsTheJsonContract) {
  const auto r = RunManitour("gtsp solve " + Instance("11berlin52") +
                                 " --json --seed 3 --max-iterations 300 --time-limit 30",
                             /*merge_stderr=*/false);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["clusters"], 11);
  EXPECT_EQ(j["vertices"], 52);
  ASSERT_EQ(j["tour"].size(), 11u);
  for (const auto& v : j["tour"]) {
    EXPECT_GE(v.get<int>(), 1);
    EXPECT_LE(v.get<int>(), 52);
  }
  EXPECT_EQ(j["cost"], 4040);
  EXPECT_GE(j["time_s"].get<double>(), 0.0);
}

TEST(GtspCliTest, WarmStartFromATourFile) {
  const std::string tour = std::string(MANITOUR_BINARY_DIR) + "/gtsp_cli_test.tour";
  ASSERT_EQ(RunManitour("gtsp solve " + Instance("20kroA100") +
                        " --max-iterations 5 --time-limit 30 --tour-out " + tour)
                .status,
            0);
  const auto r = RunManitour("gtsp solve " + Instance("20kroA100") + " --json --warm-start " +
                                 tour + " --max-iterations 1 --time-limit 30",
                             false);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_LE(j["cost"].get<double>(), j["initial_cost"].get<double>());
  std::filesystem::remove(tour);
}

TEST(GtspCliTest, MalformedFileIsExitTwoNamingTheLine) {
  const std::string bad = std::string(MANITOUR_BINARY_DIR) + "/gtsp_cli_test_bad.gtsp";
  std::ofstream(bad) << "NAME : bad\nTYPE : GTSP\nDIMENSION : 2\nGTSP_SETS : 1\n"
                        "EDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 zero 1\n";
  const auto r = RunManitour("gtsp solve " + bad);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("manitour: error: " + bad + ":8: expected the x coordinate of node 2"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(RunManitour("gtsp solve " + Instance("11berlin52") + " --mode turbo").status, 2);
  std::filesystem::remove(bad);
}

TEST(GtspCliTest, ExportAtspWritesTsplib) {
  const std::string out = std::string(MANITOUR_BINARY_DIR) + "/gtsp_cli_test.atsp";
  const auto r =
      RunManitour("gtsp export-atsp " + Instance("4br17") + " " + out + " --json", false);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output)["nodes"], 17);
  const gtsp::Instance back = gtsp::ReadGtspLib(out);
  EXPECT_EQ(back.num_vertices(), 17);
  EXPECT_FALSE(back.symmetric());
  std::filesystem::remove(out);
}

TEST(GtspCliTest, BenchReportsGapToTheOptimumTable) {
  const auto r = RunManitour("bench gtsp --json --time-limit-per-cluster 0.2 " +
                                 Instance("11berlin52") + " " + Instance("5gr24"),
                             false);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["instances"].size(), 2u);
  EXPECT_EQ(j["instances"][0]["optimum"], 4040);
  EXPECT_GE(j["mean_gap_percent"].get<double>(), 0.0);
  EXPECT_LT(j["mean_gap_percent"].get<double>(), 1.0);
}

}  // namespace
}  // namespace manitour
