// `manitour bench ik --json` keeps the JSON contract of issue 4 (timings are not asserted: they are
// figures, not pass/fail).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/cli.h"

namespace manitour {
namespace {

TEST(IkBenchTest, JsonHasEveryModeAndKey) {
  const auto r =
      testing::RunManitour("bench ik --samples 20 --seed 3 --json", /*merge_stderr=*/false);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  for (const char* mode : {"fixed_5dof", "fixed_6dof", "whole_5dof"}) {
    ASSERT_TRUE(j["modes"].contains(mode)) << mode;
    const nlohmann::json& m = j["modes"][mode];
    for (const char* key : {"success_rate", "median_us", "p95_us", "kdl_success_rate",
                            "kdl_median_us", "speedup_vs_kdl"}) {
      ASSERT_TRUE(m.contains(key)) << mode << "." << key;
      EXPECT_GE(m[key].get<double>(), 0.0);
    }
    EXPECT_LE(m["success_rate"].get<double>(), 1.0);
    EXPECT_LE(m["kdl_success_rate"].get<double>(), 1.0);
    EXPECT_GT(m["success_rate"].get<double>(), 0.5) << mode;
    EXPECT_LE(m["median_us"].get<double>(), m["p95_us"].get<double>());
  }
  // The KDL chain built from the URDF reproduces the planner's forward kinematics.
  EXPECT_LT(j["kdl_chain_fk_error_m"].get<double>(), 1e-9);
}

TEST(IkBenchTest, BadSamplesIsAUsageError) {
  const auto r = testing::RunManitour("bench ik --samples 0");
  EXPECT_EQ(r.status, 2) << r.output;
}

}  // namespace
}  // namespace manitour
