// The scale bench's arithmetic: the growth exponent is the least-squares slope on log–log over
// 300..3000 tasks when two sizes lie there (else over all sizes), the tour hash tells tours apart,
// the table and the curve show every size.
#include "sim/scale_bench.h"

#include <gtest/gtest.h>

#include <cmath>

namespace manitour::sim {
namespace {

TEST(ScaleBenchTest, FitRecoversAPowerLawExactly) {
  const std::vector<double> n = {300, 1000, 2000, 3000};
  std::vector<double> t;
  for (double x : n) t.push_back(0.02 * std::pow(x, 1.25));
  const GrowthFit dut = FitGrowth(n, t);
  EXPECT_NEAR(dut.exponent, 1.25, 1e-12);
  EXPECT_NEAR(dut.log_constant, std::log(0.02), 1e-9);
  EXPECT_EQ(dut.points, 4);
  EXPECT_EQ(dut.lo_tasks, 300);
  EXPECT_EQ(dut.hi_tasks, 3000);
}

TEST(ScaleBenchTest, FitUsesOnly300To3000WhenTwoSizesLieThere) {
  // 100 tasks is far off the line through the others: it must not count.
  const std::vector<double> n = {100, 300, 1000, 3000};
  const std::vector<double> t = {50.0, 3.0, 10.0, 30.0};
  const GrowthFit dut = FitGrowth(n, t);
  EXPECT_EQ(dut.points, 3);
  EXPECT_EQ(dut.lo_tasks, 300);
  // Least squares by hand over (ln 300, ln 3), (ln 1000, ln 10), (ln 3000, ln 30).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 1; i < 4; ++i) {
    const double x = std::log(n[i]), y = std::log(t[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  EXPECT_NEAR(dut.exponent, (3 * sxy - sx * sy) / (3 * sxx - sx * sx), 1e-12);
  EXPECT_NEAR(dut.exponent, 1.0, 1e-12);  // t = n / 100 exactly on these three
}

TEST(ScaleBenchTest, FitFallsBackToAllSizesAndNeedsTwo) {
  const GrowthFit small = FitGrowth({10, 20}, {1.0, 4.0});
  EXPECT_EQ(small.points, 2);
  EXPECT_NEAR(small.exponent, 2.0, 1e-12);
  EXPECT_EQ(FitGrowth({100}, {1.0}).points, 0);
  EXPECT_EQ(FitGrowth({100, 100}, {1.0, 2.0}).points, 0);  // one distinct size
  EXPECT_EQ(FitGrowth({100, 200}, {1.0, 0.0}).points, 0);  // a zero time is skipped
}

TEST(ScaleBenchTest, TourHashIsStableAndOrderSensitive) {
  EXPECT_EQ(TourHash({0, 5, 3, 0}), TourHash({0, 5, 3, 0}));
  EXPECT_NE(TourHash({0, 5, 3, 0}), TourHash({0, 3, 5, 0}));
  EXPECT_EQ(TourHash({}).size(), 16u);
}

TEST(ScaleBenchTest, RowsRoundTripThroughJsonAndShowInTheTableAndCurve) {
  ScaleRow a;
  a.tasks = 300;
  a.reached = 299;
  a.configurations = 2000;
  a.base_stops = 3;
  a.time_s = {{"reachability", 1.5}, {"gtsp_model", 2.0}, {"gtsp_solve", 3.0}, {"total", 7.0}};
  a.plan_s = 7.0;
  a.peak_rss_mb = 321;
  a.tour_hash = TourHash({0, 1, 0});
  ScaleRow b = a;
  b.tasks = 3000;
  b.plan_s = 70.0;
  b.time_s["total"] = 70.0;
  b.gtsp_hit_time_limit = true;
  const ScaleRow back = ScaleRowFromJson(ScaleRowJson(b));
  EXPECT_EQ(ScaleRowJson(back), ScaleRowJson(b));
  const std::string table = FormatScaleTable({a, b});
  EXPECT_NE(table.find("299/300"), std::string::npos) << table;
  EXPECT_NE(table.find("hit"), std::string::npos) << table;
  EXPECT_NE(table.find(a.tour_hash), std::string::npos) << table;
  const GrowthFit fit = FitPlanTime({a, b});
  EXPECT_NEAR(fit.exponent, 1.0, 1e-12);
  EXPECT_NE(FormatGrowth(fit).find("1.00"), std::string::npos);
  const std::string svg = ScaleSvg({a, b}, fit, "scale");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("fit: n^1.00"), std::string::npos);
  EXPECT_NE(svg.find("gtsp_model"), std::string::npos);
}

}  // namespace
}  // namespace manitour::sim
