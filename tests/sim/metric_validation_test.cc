#include "sim/metric_validation.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"

namespace manitour::sim {
namespace {

TEST(MetricValidationTest, SpearmanIsOneForAnyIncreasingRelation) {
  const std::vector<double> x = {0.1, 0.5, 0.2, 3.0, 1.0};
  std::vector<double> y;
  for (double v : x) y.push_back(std::exp(v));  // monotone, not linear
  EXPECT_NEAR(Spearman(x, y), 1.0, 1e-12);
  EXPECT_LT(Pearson(x, y), 0.999);
  std::vector<double> z;
  for (double v : x) z.push_back(-v);
  EXPECT_NEAR(Spearman(x, z), -1.0, 1e-12);
  EXPECT_NEAR(Pearson(x, z), -1.0, 1e-12);
}

TEST(MetricValidationTest, SpearmanAveragesTiedRanks) {
  // x has a tie; ranks (0.5, 0.5, 2, 3) against (0, 1, 2, 3).
  const double s = Spearman({1, 1, 2, 3}, {1, 2, 3, 4});
  EXPECT_GT(s, 0.9);
  EXPECT_LT(s, 1.0);
}

// Base changes all slower than arm moves: the overall Spearman is high even when the base-change
// pairs are ranked backwards, which only the within-kind figure shows.
TEST(MetricValidationTest, WithinKindSpearmanSeesABackwardRankingThatTheOverallHides) {
  std::vector<MetricPair> pairs;
  for (int i = 0; i < 6; ++i) {
    MetricPair same;
    same.predicted_s = 1.0 + 0.1 * i;
    same.measured_s = 1.2 + 0.1 * i;
    pairs.push_back(same);
    MetricPair change;
    change.base_change = true;
    change.predicted_s = 10.0 + i;
    change.measured_s = 20.0 - i;  // backwards
    pairs.push_back(change);
  }
  std::vector<double> p, m;
  for (const auto& x : pairs) {
    p.push_back(x.predicted_s);
    m.push_back(x.measured_s);
  }
  EXPECT_GT(Spearman(p, m), 0.7);
  EXPECT_NEAR(SpearmanOfKind(pairs, false), 1.0, 1e-12);
  EXPECT_NEAR(SpearmanOfKind(pairs, true), -1.0, 1e-12);
  EXPECT_EQ(SpearmanOfKind({pairs[0], pairs[2]}, false), 0.0);  // too few
}

TEST(MetricValidationTest, CalibrationFileSetsTheConstantsAndRejectsUnknownKeys) {
  const auto dir = std::filesystem::temp_directory_path() / "manitour_calibration_test";
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir / "ok.yaml", std::string("metric: {k_config: 1.5, k_base: 0.25, arm: l2}\n"));
  plan::CspaceMetricOptions o;
  ApplyCalibration((dir / "ok.yaml").string(), &o);
  EXPECT_DOUBLE_EQ(o.k_config, 1.5);
  EXPECT_DOUBLE_EQ(o.k_base, 0.25);
  EXPECT_EQ(o.arm, plan::ArmMetric::kL2);
  WriteFileAtomic(dir / "bad.yaml", std::string("metric: {k_confg: 1.5}\n"));
  try {
    ApplyCalibration((dir / "bad.yaml").string(), &o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'metric.k_confg'"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST(MetricValidationTest, CalibrationThatIsAFolderOrHasABadValueIsNamed) {
  // `metric.calibration: .` used to end in "basic_filebuf::underflow … Is a directory".
  plan::CspaceMetricOptions o;
  auto error_of = [&o](const std::string& path) {
    try {
      ApplyCalibration(path, &o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("."), ".: is a folder, expected a file");
  const auto dir = std::filesystem::temp_directory_path() / "manitour_calibration_bad_value";
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir / "c.yaml", std::string("metric: {k_base: fast}\n"));
  EXPECT_NE(error_of((dir / "c.yaml").string())
                .find("c.yaml:1: field 'metric.k_base': expected a number, found 'fast'"),
            std::string::npos)
      << error_of((dir / "c.yaml").string());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace manitour::sim
