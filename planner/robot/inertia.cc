#include "planner/robot/inertia.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace manitour::robot {
namespace {

constexpr double kTriangleTolerance = 1e-9;  // relative, for the check
constexpr double kTriangleMargin = 1e-6;     // relative, for the repair

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

// Eigenvalues ascending and eigenvectors as a proper rotation.
void Principal(const Eigen::Matrix3d& I, Eigen::Vector3d* moments, Eigen::Matrix3d* axes) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (I + I.transpose()));
  *moments = eig.eigenvalues();
  *axes = eig.eigenvectors();
  if (axes->determinant() < 0) axes->col(2) *= -1.0;
}

}  // namespace

const char* ToString(InertiaPolicy policy) {
  return policy == InertiaPolicy::kError ? "error" : "repair";
}

std::string InertiaProblem(double mass_kg, const Eigen::Matrix3d& I) {
  if (!std::isfinite(mass_kg)) return "mass is not a finite number";
  if (!I.allFinite()) return "inertia tensor has a value that is not a finite number";
  if (!(mass_kg > 0)) return "mass " + Num(mass_kg) + " kg is not > 0";
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * std::max(1.0, I.cwiseAbs().maxCoeff())) {
    return "inertia tensor is not symmetric";
  }
  for (int k = 0; k < 3; ++k) {
    if (!(I(k, k) > 0)) {
      return std::string("diagonal moment ") + "i" + "xyz"[k] + "xyz"[k] + " = " + Num(I(k, k)) +
             " is not > 0";
    }
  }
  Eigen::Vector3d d;
  Eigen::Matrix3d axes;
  Principal(I, &d, &axes);
  const std::string moments = Num(d[0]) + ", " + Num(d[1]) + ", " + Num(d[2]);
  if (!(d[0] > 0)) return "principal moments " + moments + " are not all > 0";
  if (d[0] + d[1] < d[2] * (1 - kTriangleTolerance)) {
    return "principal moments " + moments + " violate A + B >= C";
  }
  return "";
}

PrincipalInertia PrincipalInertiaOf(double mass_kg, const Eigen::Matrix3d& I_in) {
  PrincipalInertia out;
  const bool valid = InertiaProblem(mass_kg, I_in).empty();
  out.mass_kg = std::isfinite(mass_kg) && mass_kg > 0 ? std::max(mass_kg, kMinMass) : kMinMass;
  const Eigen::Matrix3d I = I_in.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
  Principal(I, &out.moments, &out.axes);
  Eigen::Vector3d& d = out.moments;
  d = d.cwiseMax(kMinMoment);
  // d stays ascending: clamping keeps the order.
  if (valid) {
    // Within rounding of the boundary (a thin rod or ring): onto it, so the engine's exact check
    // holds.
    d[2] = std::min(d[2], d[0] + d[1]);
    return out;
  }
  if (d[0] + d[1] < d[2] * (1 + kTriangleMargin)) {
    // Nearest point of the half-space d0 + d1 >= d2 (with the margin): move along its normal.
    // The order stays ascending: d2' - d1' = (d2 - d1 + 2 d0) / 3 >= 0 (up to the margin).
    const double excess = d[2] * (1 + kTriangleMargin) - d[0] - d[1];
    const double shift = excess / (3 + kTriangleMargin);
    d[0] += shift;
    d[1] += shift;
    d[2] -= shift;
  }
  return out;
}

std::string DescribeInvalidInertias(const std::vector<InvalidInertia>& invalid) {
  std::string s = "invalid inertia on " + std::to_string(invalid.size()) +
                  (invalid.size() == 1 ? " link (" : " links (");
  for (size_t i = 0; i < invalid.size(); ++i) {
    s += (i ? "; " : "") + invalid[i].link + ": " + invalid[i].problem;
  }
  return s + ")";
}

}  // namespace manitour::robot
