#include "planner/plan/arc_costs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <utility>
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

// Fixture's vertices and two more: 3 on vertex 2's base, 4 on the first base (near vertex 0).
struct TwoStops : Fixture {
  TwoStops() {
    Eigen::VectorXd v(5);
    v << 2, 1, 0.3, 0.7, 0.4;
    q.push_back(v);
    v << 0, 0, 0, 0.45, 0.25;
    q.push_back(v);
  }
};

TEST(ArcCostsTest, VerticesOnOneBaseShareAStop) {
  const TwoStops f;
  const IndexedCspaceMetric dut(*f.metric, &f.q);
  EXPECT_EQ(dut.num_stops(), 2);
  EXPECT_EQ(dut.stop(0), 0);
  EXPECT_EQ(dut.stop(1), 0);
  EXPECT_EQ(dut.stop(4), 0);
  EXPECT_EQ(dut.stop(2), 1);
  EXPECT_EQ(dut.stop(3), 1);
  EXPECT_TRUE(dut.stop_base(1).isApprox(Eigen::Vector3d(2, 1, 0.3)));
}

TEST(ArcCostsTest, ASlowBaseMoveRaisesEveryArcBetweenItsTwoStopsAndOnlyUpwards) {
  const TwoStops f;
  ArcCosts dut(*f.metric, &f.q);
  const double base = dut.BaseTerm(0, 2);
  EXPECT_DOUBLE_EQ(base, f.metric->Base(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 1, 0.3)));
  EXPECT_DOUBLE_EQ(dut.BaseTerm(0, 1), 0.0);
  EXPECT_FALSE(dut.RaiseBase(0, 2, base * 0.5));  // faster than the term: nothing
  EXPECT_TRUE(dut.RaiseBase(1, 3, base + 2.0));
  for (int u : {0, 1, 4}) {
    for (int v : {2, 3}) {
      EXPECT_DOUBLE_EQ(dut(u, v), dut.Metric(u, v) + 2.0) << u << "-" << v;
      EXPECT_DOUBLE_EQ(dut(v, u), dut.Metric(v, u) + 2.0);
    }
  }
  EXPECT_DOUBLE_EQ(dut(0, 1), dut.Metric(0, 1));  // an arm move drives nowhere
  EXPECT_FALSE(dut.RaiseBase(0, 2, base + 1.0));
  EXPECT_DOUBLE_EQ(dut(0, 2), dut.Metric(0, 2) + 2.0);
  EXPECT_FALSE(dut.RaiseBase(0, 1, 5.0));  // one stop: no base move
}

TEST(ArcCostsTest, AnArmDetourRaisesTheBlockedMovesNearItsEndsOnly) {
  const TwoStops f;
  ArcCosts dut(*f.metric, &f.q);
  // The detour found from 0 to 1; vertex 4 is 0's nearest neighbour on the stop. The move 4–1 is
  // blocked, 4–0 is not asked about (0 is an end of the detour itself, not a pair across it).
  std::vector<std::pair<int, int>> asked;
  const auto blocked = [&](int a, int b) {
    asked.emplace_back(std::min(a, b), std::max(a, b));
    return std::min(a, b) == 1 && std::max(a, b) == 4;
  };
  EXPECT_EQ(dut.RaiseAround(0, 1, 1.5, 2, blocked), 1);
  EXPECT_DOUBLE_EQ(dut(4, 1), dut.Metric(4, 1) + 1.5);
  EXPECT_DOUBLE_EQ(dut(1, 4), dut.Metric(1, 4) + 1.5);
  EXPECT_DOUBLE_EQ(dut(0, 1), dut.Metric(0, 1));  // the detour itself is SetPlanned's business
  EXPECT_DOUBLE_EQ(dut(0, 4), dut.Metric(0, 4));
  for (const auto& [a, b] : asked) {
    EXPECT_LT(b, 5);
    EXPECT_NE(a, b);
    EXPECT_FALSE(a == 0 && b == 1);
  }
  // Other stops are never raised, and nothing is raised across stops.
  EXPECT_EQ(dut.RaiseAround(0, 2, 1.5, 2, blocked), 0);
  EXPECT_DOUBLE_EQ(dut(2, 3), dut.Metric(2, 3));
  // Optimistic costs drop the estimate's raises (lower bounds for an exact proof).
  dut.SetOptimistic(true);
  EXPECT_DOUBLE_EQ(dut(4, 1), dut.indexed()(4, 1));
}

}  // namespace
}  // namespace manitour::plan
