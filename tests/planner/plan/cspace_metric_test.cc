#include "planner/plan/cspace_metric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/common/error.h"
#include "planner/motion/tour_motion.h"

namespace manitour::plan {
namespace {

// A TIAGo-like metric: torso + 7 arm joints.
CspaceMetricOptions TiagoOptions() {
  CspaceMetricOptions opt;
  opt.joint_velocity_limits.resize(8);
  opt.joint_velocity_limits << 0.07, 2.7, 3.66, 4.58, 4.58, 1.95, 1.76, 1.76;
  opt.fold.resize(8);
  opt.fold << 0.15, 0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0.0;
  return opt;
}

Eigen::VectorXd RandomConfig(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Eigen::VectorXd c(n);
  for (int i = 0; i < n; ++i) c[i] = u(rng);
  return c;
}

TEST(CspaceMetricTest, ZeroOnIdenticalAndSymmetric) {
  std::mt19937_64 rng(1);
  for (ArmMetric arm : {ArmMetric::kMax, ArmMetric::kL2}) {
    for (BaseMetric base : {BaseMetric::kManhattan, BaseMetric::kRotateDriveRotate}) {
      CspaceMetricOptions opt = TiagoOptions();
      opt.arm = arm;
      opt.base = base;
      const CspaceMetric dut(opt);
      for (int i = 0; i < 200; ++i) {
        const Eigen::VectorXd a = RandomConfig(rng, 11);
        Eigen::VectorXd b = RandomConfig(rng, 11);
        if (i % 2) b.head<3>() = a.head<3>();  // half of the pairs share the base
        EXPECT_EQ(dut(a, a), 0.0);
        EXPECT_NEAR(dut(a, b), dut(b, a), 1e-12);
        EXPECT_GT(dut(a, b), 0.0);
      }
    }
  }
}

TEST(CspaceMetricTest, SameBaseIsTheArmTermOnly) {
  CspaceMetricOptions opt = TiagoOptions();
  const CspaceMetric dut(opt);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(11), b = a;
  a.head<3>() << 1.0, 2.0, 0.5;
  b.head<3>() << 1.0, 2.0, 0.5 + 2.0 * M_PI;  // the same yaw, wrapped
  b[3] = 0.07;                                // torso: 1 s at 0.07 m/s
  b[4] = 1.35;                                // arm_1: 0.5 s at 2.7 rad/s
  const CspaceCost cost = dut.Evaluate(a, b);
  EXPECT_FALSE(cost.base_moves);
  EXPECT_NEAR(cost.total_s, 1.0, 1e-12);  // eq. 10: the slowest joint
  opt.arm = ArmMetric::kL2;
  EXPECT_NEAR(CspaceMetric(opt)(a, b), std::sqrt(1.0 + 0.25), 1e-12);  // eq. 11
}

TEST(CspaceMetricTest, MaxIsAtMostL2) {
  std::mt19937_64 rng(2);
  CspaceMetricOptions opt = TiagoOptions();
  const CspaceMetric max_metric(opt);
  opt.arm = ArmMetric::kL2;
  const CspaceMetric l2_metric(opt);
  for (int i = 0; i < 500; ++i) {
    const Eigen::VectorXd a = RandomConfig(rng, 11);
    const Eigen::VectorXd b = RandomConfig(rng, 11);
    EXPECT_LE(max_metric(a, b), l2_metric(a, b) + 1e-12);
    EXPECT_LE(l2_metric(a, b), std::sqrt(8.0) * max_metric(a, b) + 1e-9);
  }
}

TEST(CspaceMetricTest, BaseChangeAddsFoldAndUnfold) {
  CspaceMetricOptions opt = TiagoOptions();
  opt.k_config = 2.0;
  opt.k_base = 0.5;
  const CspaceMetric dut(opt);
  Eigen::VectorXd a(11), b(11);
  a << 0, 0, 0, opt.fold;
  b << 0, 0, 0, opt.fold;
  a[4] += 0.54;                        // 0.2 s away from the fold pose
  b[5] += 3.66;                        // 1.0 s away from the fold pose
  b.head<3>() << 1.0, -2.0, M_PI / 2;  // Manhattan 3 m, Δyaw π/2
  const CspaceCost cost = dut.Evaluate(a, b);
  EXPECT_TRUE(cost.base_moves);
  EXPECT_NEAR(cost.fold_s, 0.2, 1e-12);
  EXPECT_NEAR(cost.unfold_s, 1.0, 1e-12);
  EXPECT_NEAR(cost.base_s, 3.0 / 1.0 * (1.0 + 0.5 * M_PI / 2), 1e-12);  // eq. 9 / v_lin
  EXPECT_NEAR(cost.total_s, 0.2 + 2.0 * cost.base_s + 1.0, 1e-12);
  // Even an arm that does not move pays fold + unfold when the base moves.
  Eigen::VectorXd c = a;
  c[0] += 0.5;
  EXPECT_NEAR(dut(a, c), 0.2 + 2.0 * 0.5 + 0.2, 1e-12);
}

TEST(CspaceMetricTest, YawDifferencesAreWrapped) {
  CspaceMetricOptions opt = TiagoOptions();
  const CspaceMetric dut(opt);
  EXPECT_NEAR(dut.Base({0, 0, 3.0}, {1, 0, -3.0}), 1.0 * (1.0 + (2 * M_PI - 6.0)), 1e-12);
  EXPECT_NEAR(WrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-15);
  EXPECT_NEAR(std::abs(WrapAngle(M_PI)), M_PI, 1e-15);
}

TEST(CspaceMetricTest, RotateDriveRotateTimes) {
  CspaceMetricOptions opt = TiagoOptions();
  opt.base = BaseMetric::kRotateDriveRotate;
  opt.base_limits.w_radps = 1.0;
  const CspaceMetric dut(opt);
  // Facing the goal: straight drive.
  EXPECT_NEAR(dut.Base({0, 0, 0}, {2, 0, 0}), 2.0, 1e-12);
  // Sideways: a quarter turn, drive, a quarter turn back.
  EXPECT_NEAR(dut.Base({0, 0, 0}, {0, 2, 0}), M_PI / 2 + 2.0 + M_PI / 2, 1e-12);
  // Backwards: drives in reverse rather than turning round.
  EXPECT_NEAR(dut.Base({0, 0, 0}, {-2, 0, 0}), 2.0, 1e-12);
  // Pure rotation.
  EXPECT_NEAR(dut.Base({1, 1, 0}, {1, 1, 1.0}), 1.0, 1e-12);
  opt.base_limits.reverse = false;
  EXPECT_NEAR(CspaceMetric(opt).Base({0, 0, 0}, {-2, 0, 0}), 2 * M_PI + 2.0, 1e-12);
}

// TiagoOptions with the trapezoid profile and the accelerations planner/motion times motions with.
CspaceMetricOptions TrapezoidOptions() {
  CspaceMetricOptions opt = TiagoOptions();
  opt.profile = TimeProfile::kTrapezoid;
  opt.joint_acceleration_limits = Eigen::VectorXd::Constant(8, motion::kDefaultArmAccel);
  opt.joint_acceleration_limits[0] = motion::kDefaultPrismaticAccel;
  opt.base = BaseMetric::kRotateDriveRotate;
  return opt;
}

TEST(CspaceMetricTest, TrapezoidArmTermCountsAccelerationPhases) {
  CspaceMetricOptions opt = TrapezoidOptions();
  Eigen::VectorXd a = Eigen::VectorXd::Zero(11), b = a;
  b[3] = 0.07;  // torso 0.07 m at 0.07 m/s, 0.2 m/s²: trapezoid, 1 s + 0.35 s
  b[4] = 1.35;  // arm_1 1.35 rad at 2.7 rad/s, 2 rad/s²: triangle, 2·sqrt(1.35 / 2)
  const double torso = 1.0 + 0.07 / 0.2, arm1 = 2.0 * std::sqrt(1.35 / 2.0);
  // kMax is the synchronised straight move: in the shared profile's parameter the torso limits
  // the speed (0.07 / 0.07 = 1 per s) and arm_1 the acceleration (2 / 1.35 per s²), so it takes
  // 1 + 1.35 / 2 s, longer than either joint alone (1.35 s, 1.64 s).
  const double synchronised = 1.0 + 1.35 / 2.0;
  EXPECT_NEAR(CspaceMetric(opt)(a, b), synchronised, 1e-12);
  EXPECT_GT(synchronised, std::max(torso, arm1));
  opt.arm = ArmMetric::kL2;
  EXPECT_NEAR(CspaceMetric(opt)(a, b), std::hypot(torso, arm1), 1e-12);
  // Acceleration only adds time: the trapezoid metric bounds the velocity-only one from above.
  std::mt19937_64 rng(5);
  for (ArmMetric arm : {ArmMetric::kMax, ArmMetric::kL2}) {
    CspaceMetricOptions t = TrapezoidOptions(), v = TrapezoidOptions();
    t.arm = v.arm = arm;
    v.profile = TimeProfile::kVelocity;
    const CspaceMetric trapezoid(t), velocity(v);
    for (int i = 0; i < 200; ++i) {
      const Eigen::VectorXd c1 = RandomConfig(rng, 11), c2 = RandomConfig(rng, 11);
      EXPECT_GT(trapezoid(c1, c2), velocity(c1, c2));
      EXPECT_NEAR(trapezoid(c1, c2), trapezoid(c2, c1), 1e-12);
    }
  }
}

TEST(CspaceMetricTest, TrapezoidMetricIsTheTimeOfTheStraightMotion) {
  // What the metric predicts is what planner/motion's time parametrisation gives a straight arm
  // move, and a rotate–drive–rotate base move, under the same limits.
  const CspaceMetric dut(TrapezoidOptions());
  const CspaceMetricOptions& o = dut.options();
  Eigen::VectorXd v(11), acc(11);
  v << 1, 1, 1, o.joint_velocity_limits;
  acc << 1, 1, 1, o.joint_acceleration_limits;
  std::mt19937_64 rng(9);
  for (int i = 0; i < 100; ++i) {
    Eigen::VectorXd c1 = RandomConfig(rng, 11), c2 = RandomConfig(rng, 11);
    c2.head<3>() = c1.head<3>();
    EXPECT_NEAR(dut(c1, c2), motion::SegmentDuration(c1, c2, v, acc), 1e-12);
    c2.head<3>() = RandomConfig(rng, 3);
    EXPECT_NEAR(dut.Base(c1.head<3>(), c2.head<3>()), motion::BaseMoveTime(c1, c2, o.base_limits),
                1e-9);
  }
}

TEST(CspaceMetricTest, IndexedMetricEqualsTheMetric) {
  for (TimeProfile profile : {TimeProfile::kVelocity, TimeProfile::kTrapezoid}) {
    CspaceMetricOptions opt = TrapezoidOptions();
    opt.profile = profile;
    opt.k_config = 0.7;
    const CspaceMetric metric(opt);
    std::mt19937_64 rng(11);
    std::vector<Eigen::VectorXd> q;
    for (int i = 0; i < 40; ++i) {
      q.push_back(RandomConfig(rng, 11));
      if (i % 3 && i > 0)
        q.back().head<3>() = q[static_cast<size_t>(i - 1)].head<3>();  // same stops
    }
    const IndexedCspaceMetric indexed(metric, &q);
    for (int u = 0; u < 40; ++u) {
      for (int v = 0; v < 40; ++v) {
        EXPECT_NEAR(indexed(u, v), metric(q[static_cast<size_t>(u)], q[static_cast<size_t>(v)]),
                    1e-12);
      }
    }
  }
}

TEST(CspaceMetricTest, FixedBaseRobotHasNoBaseTerm) {
  CspaceMetricOptions opt;
  opt.base_dofs = 0;
  opt.joint_velocity_limits = Eigen::VectorXd::Constant(6, 2.0);
  const CspaceMetric dut(opt);
  EXPECT_EQ(dut.size(), 6);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(6), b = a;
  b[2] = 1.0;
  const CspaceCost cost = dut.Evaluate(a, b);
  EXPECT_FALSE(cost.base_moves);
  EXPECT_NEAR(cost.total_s, 0.5, 1e-12);
}

TEST(CspaceMetricTest, OptionsAreValidatedByName) {
  auto expect_field = [](CspaceMetricOptions opt, const std::string& field) {
    try {
      CspaceMetric dut(opt);
      FAIL() << "accepted bad " << field;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  CspaceMetricOptions opt = TiagoOptions();
  opt.joint_velocity_limits[3] = 0.0;
  expect_field(opt, "metric.joint_velocity_limits[3]");
  opt = TiagoOptions();
  opt.fold.resize(3);
  expect_field(opt, "metric.fold");
  opt = TiagoOptions();
  opt.base_dofs = 2;
  expect_field(opt, "metric.base_dofs");
  opt = TiagoOptions();
  opt.k_config = -1;
  expect_field(opt, "metric.k_config");
  opt = TiagoOptions();
  opt.base_limits.v_lin_mps = 0;
  expect_field(opt, "metric.base_limits.v_lin_mps");
  opt = TrapezoidOptions();
  opt.joint_acceleration_limits.resize(0);
  expect_field(opt, "metric.joint_acceleration_limits");
  opt = TrapezoidOptions();
  opt.joint_acceleration_limits[2] = -1;
  expect_field(opt, "metric.joint_acceleration_limits[2]");
  opt = TrapezoidOptions();
  opt.base_limits.alpha_radps2 = 0;
  expect_field(opt, "metric.base_limits.alpha_radps2");
  EXPECT_EQ(TimeProfileFromString("trapezoid"), TimeProfile::kTrapezoid);
  EXPECT_THROW(TimeProfileFromString("jerk"), InputError);
  EXPECT_EQ(ArmMetricFromString("l2"), ArmMetric::kL2);
  EXPECT_EQ(BaseMetricFromString(ToString(BaseMetric::kRotateDriveRotate)),
            BaseMetric::kRotateDriveRotate);
  EXPECT_THROW(ArmMetricFromString("l1"), InputError);
}

}  // namespace
}  // namespace manitour::plan
