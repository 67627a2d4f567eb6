// Checks and repairs of link inertias (planner/robot/inertia.h).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "planner/robot/inertia.h"

namespace manitour::robot {
namespace {

Eigen::Matrix3d Diag(double a, double b, double c) { return Eigen::Vector3d(a, b, c).asDiagonal(); }

bool Valid(const PrincipalInertia& p) {
  const Eigen::Vector3d& d = p.moments;
  return p.mass_kg > 0 && d.minCoeff() > 0 && d[0] + d[1] >= d[2] && d[0] + d[2] >= d[1] &&
         d[1] + d[2] >= d[0] && std::abs(p.axes.determinant() - 1) < 1e-9;
}

TEST(InertiaTest, ARigidBodysTensorHasNoProblem) {
  EXPECT_EQ(InertiaProblem(2.0, Diag(0.3, 0.4, 0.5)), "");
  // A rotated box tensor: products of inertia, still valid.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_EQ(InertiaProblem(1.0, R * Diag(0.01, 0.02, 0.025) * R.transpose()), "");
  // A thin rod sits on the boundary A + B = C.
  EXPECT_EQ(InertiaProblem(1.0, Diag(0.0, 0.5, 0.5) + Diag(1e-9, 0, 0)), "");
}

TEST(InertiaTest, EachKindOfInvalidTensorIsNamed) {
  EXPECT_NE(InertiaProblem(1.0, Diag(0.001, 0.001, 0.005)).find("violate A + B >= C"),
            std::string::npos);
  EXPECT_NE(InertiaProblem(2.0, Diag(-0.01, 0.05, 0.002)).find("ixx = -0.01 is not > 0"),
            std::string::npos);
  EXPECT_NE(InertiaProblem(0.0, Diag(0.01, 0.01, 0.001)).find("mass 0 kg is not > 0"),
            std::string::npos);
  EXPECT_NE(InertiaProblem(NAN, Diag(1, 1, 1)).find("not a finite"), std::string::npos);
  Eigen::Matrix3d products = Diag(0.001, 0.001, 0.001);
  products(0, 1) = products(1, 0) = 0.0009;  // principal moments 0.0001, 0.001, 0.0019
  EXPECT_NE(InertiaProblem(0.5, products).find("violate A + B >= C"), std::string::npos);
}

TEST(InertiaTest, ValidTensorsKeepTheirPrincipalMoments) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  const Eigen::Matrix3d I = R * Diag(0.01, 0.02, 0.025) * R.transpose();
  const PrincipalInertia p = PrincipalInertiaOf(3.0, I);
  EXPECT_EQ(p.mass_kg, 3.0);
  EXPECT_LT((p.moments - Eigen::Vector3d(0.01, 0.02, 0.025)).norm(), 1e-12);
  EXPECT_LT((p.axes * p.moments.asDiagonal() * p.axes.transpose() - I).norm(), 1e-12);
}

TEST(InertiaTest, RepairIsValidAndTheNearestValidMomentsOfTheSameAxes) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const Eigen::Vector3d& bad :
       {Eigen::Vector3d(0.001, 0.001, 0.005), Eigen::Vector3d(0.1, 0.2, 0.9),
        Eigen::Vector3d(1e-6, 2e-6, 1.0)}) {
    const PrincipalInertia p = PrincipalInertiaOf(1.0, bad.asDiagonal());
    ASSERT_TRUE(Valid(p)) << p.moments.transpose();
    const double repaired_distance = (p.moments - bad).norm();
    // No valid set of moments (sampled around) is nearer to the input.
    for (int k = 0; k < 20000; ++k) {
      Eigen::Vector3d d =
          bad + 2 * repaired_distance * Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
      std::sort(d.data(), d.data() + 3);
      if (d[0] <= 0 || d[0] + d[1] < d[2]) continue;
      EXPECT_GE((d - bad).norm(), repaired_distance * (1 - 1e-4));
    }
  }
}

TEST(InertiaTest, RepairHandlesNegativeMomentsZeroMassAndNonFiniteValues) {
  EXPECT_TRUE(Valid(PrincipalInertiaOf(2.0, Diag(-0.01, 0.05, 0.002))));
  const PrincipalInertia zero_mass = PrincipalInertiaOf(0.0, Diag(0.01, 0.01, 0.001));
  EXPECT_TRUE(Valid(zero_mass));
  EXPECT_EQ(zero_mass.mass_kg, kMinMass);
  Eigen::Matrix3d nan = Diag(0.01, 0.02, 0.02);
  nan(0, 2) = nan(2, 0) = NAN;
  EXPECT_TRUE(Valid(PrincipalInertiaOf(NAN, nan)));
  EXPECT_TRUE(Valid(PrincipalInertiaOf(1.0, Eigen::Matrix3d::Zero())));
}

TEST(InertiaTest, OneMessageNamesEveryLink) {
  const std::string m =
      DescribeInvalidInertias({{"a_link", "mass 0 kg is not > 0"}, {"b_link", "x"}});
  EXPECT_EQ(m, "invalid inertia on 2 links (a_link: mass 0 kg is not > 0; b_link: x)");
}

}  // namespace
}  // namespace manitour::robot
