#include "planner/plan/arc_costs.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace manitour::plan {
namespace {

// Configurations [x, y, yaw, j1, j2]: vertices 0 and 1 share a base, 2 stands elsewhere.
struct Fixture {
  Fixture() {
    CspaceMetricOptions o;
    o.joint_velocity_limits = Eigen::Vector2d(1.0, 1.0);
    o.fold = Eigen::Vector2d(0.0, 0.0);
    metric = std::make_unique<CspaceMetric>(o);
    Eigen::VectorXd a(5), b(5), c(5);
    a << 0, 0, 0, 0.5, 0.2;
    b << 0, 0, 0, -0.4, 0.9;
    c << 2, 1, 0.3, 0.1, -0.6;
    q = {a, b, c};
  }
  std::unique_ptr<CspaceMetric> metric;
  std::vector<Eigen::VectorXd> q;
};

TEST(ArcCostsTest, IsTheMetricUntilSomethingIsPlanned) {
  const Fixture f;
  const ArcCosts dut(*f.metric, &f.q);
  for (int u = 0; u < 3; ++u) {
    for (int v = 0; v < 3; ++v) EXPECT_DOUBLE_EQ(dut(u, v), (*f.metric)(f.q[u], f.q[v]));
  }
  EXPECT_EQ(dut.planned_arcs(), 0);
  EXPECT_TRUE(dut.SameBase(0, 1));
  EXPECT_FALSE(dut.SameBase(0, 2));
}

TEST(ArcCostsTest, APlannedDurationReplacesTheMetricBothWays) {
  const Fixture f;
  ArcCosts dut(*f.metric, &f.q);
  dut.SetPlanned(1, 0, 7.5);
  EXPECT_EQ(dut(0, 1), 7.5);
  EXPECT_EQ(dut(1, 0), 7.5);
  EXPECT_DOUBLE_EQ(dut.Metric(0, 1), (*f.metric)(f.q[0], f.q[1]));
  EXPECT_DOUBLE_EQ(dut(0, 2), dut.Metric(0, 2));
  EXPECT_EQ(dut.planned_arcs(), 1);
}

TEST(ArcCostsTest, AFoldExcessRaisesOnlyBaseChangesAndOnlyUpwards) {
  const Fixture f;
  ArcCosts dut(*f.metric, &f.q);
  EXPECT_TRUE(dut.RaiseFold(0, 0.4));
  EXPECT_DOUBLE_EQ(dut(0, 2), dut.Metric(0, 2) + 0.4);
  EXPECT_DOUBLE_EQ(dut(2, 0), dut.Metric(2, 0) + 0.4);
  EXPECT_DOUBLE_EQ(dut(0, 1), dut.Metric(0, 1));  // same base: no fold
  EXPECT_FALSE(dut.RaiseFold(0, 0.3));
  EXPECT_DOUBLE_EQ(dut(0, 2), dut.Metric(0, 2) + 0.4);
  EXPECT_TRUE(dut.RaiseFold(2, 0.1));
  EXPECT_DOUBLE_EQ(dut(0, 2), dut.Metric(0, 2) + 0.5);
}

}  // namespace
}  // namespace manitour::plan
