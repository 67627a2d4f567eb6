#include "planner/motion/time_parametrization.h"

#include <gtest/gtest.h>

#include <cmath>

namespace manitour::motion {
namespace {

TEST(TimeParametrizationTest, RestToRestTimeTrapezoidAndTriangle) {
  // Trapezoid: 2 m at 1 m/s, 1 m/s²: 1 s accelerating, 1 s cruising, 1 s braking.
  EXPECT_NEAR(RestToRestTime(2.0, 1.0, 1.0), 3.0, 1e-12);
  // Triangle: 0.25 m at 1 m/s, 1 m/s² peaks at 0.5 m/s after 0.5 s.
  EXPECT_NEAR(RestToRestTime(0.25, 1.0, 1.0), 1.0, 1e-12);
  EXPECT_EQ(RestToRestTime(0.0, 1.0, 1.0), 0.0);
}

TEST(TimeParametrizationTest, RespectsEveryJointsSpeedAndAccelerationLimits) {
  std::vector<Eigen::VectorXd> w(3, Eigen::VectorXd(3));
  w[0] << 0, 0, 0;
  w[1] << 1.0, -0.3, 0.05;
  w[2] << 0.2, 0.9, 0.05;
  Eigen::Vector3d v(2.0, 0.5, 0.07), a(1.0, 4.0, 0.2);
  TimingOptions opt;
  opt.dt_s = 0.002;
  const auto ref = TimeParametrize(w, v, a, opt);
  ASSERT_GT(ref.size(), 10u);
  EXPECT_EQ(ref.front().t_s, 0.0);
  EXPECT_TRUE(ref.front().q.isApprox(w[0]));
  EXPECT_TRUE(ref.back().q.isApprox(w[2]));
  // Synchronising joints with limits of different shapes may lengthen a segment a little, never
  // shorten it below the slowest joint's own rest-to-rest time.
  const double lower_bound = SegmentDuration(w[0], w[1], v, a) + SegmentDuration(w[1], w[2], v, a);
  EXPECT_GE(ref.back().t_s, lower_bound - 1e-9);
  EXPECT_LE(ref.back().t_s, 1.1 * lower_bound);
  for (size_t i = 1; i < ref.size(); ++i) {
    const double dt = ref[i].t_s - ref[i - 1].t_s;
    ASSERT_GT(dt, 0.0);
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(std::abs(ref[i].qd[j]), v[j] * (1 + 1e-6)) << "joint " << j << " at " << ref[i].t_s;
      // Finite-difference acceleration, away from the exact waypoint samples.
      if (dt > 0.0015 && i + 1 < ref.size() && ref[i + 1].t_s - ref[i].t_s > 0.0015) {
        EXPECT_LE(std::abs(ref[i].qd[j] - ref[i - 1].qd[j]) / dt, a[j] * 1.01 + 1e-6);
      }
    }
  }
}

TEST(TimeParametrizationTest, StaysOnTheStraightSegment) {
  std::vector<Eigen::VectorXd> w(2, Eigen::VectorXd(2));
  w[0] << 0.0, 0.0;
  w[1] << 1.0, 0.5;
  const auto ref = TimeParametrize(w, Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 2));
  for (const auto& p : ref) EXPECT_NEAR(p.q[1], 0.5 * p.q[0], 1e-12);
}

TEST(TimeParametrizationTest, ZeroLengthPathHasZeroDuration) {
  std::vector<Eigen::VectorXd> w(2, Eigen::VectorXd::Ones(4));
  const auto ref = TimeParametrize(w, Eigen::VectorXd::Ones(4), Eigen::VectorXd::Ones(4));
  ASSERT_EQ(ref.size(), 1u);
  EXPECT_EQ(ref.back().t_s, 0.0);
}

}  // namespace
}  // namespace manitour::motion
