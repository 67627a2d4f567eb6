#include "planner/ik/ik_types.h"

#include <cmath>
#include <string>

#include "planner/common/error.h"

namespace manitour::ik {
namespace {

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

void Require(bool ok, const std::string& field, const std::string& expected, double found) {
  if (!ok) {
    throw InputError("IK option '" + field + "': expected " + expected + ", found " +
                     std::to_string(found));
  }
}

}  // namespace

Eigen::Isometry3d Target::Goal() const {
  Eigen::Isometry3d goal = X_WTask;
  goal.translation() -= standoff_m * X_WTask.linear().col(0);
  return goal;
}

Target Target::Axis(const Eigen::Isometry3d& X_WTask, double standoff_m) {
  Target t;
  t.X_WTask = X_WTask;
  t.kind = TargetKind::kAxis;
  t.standoff_m = standoff_m;
  return t;
}

Target Target::Pose(const Eigen::Isometry3d& X_WTask, double standoff_m) {
  Target t = Axis(X_WTask, standoff_m);
  t.kind = TargetKind::kPose;
  return t;
}

BaseRegion BaseRegion::InFrontOf(const Target& target, double r_min_m, double r_max_m,
                                 double sector_half_angle_rad, double yaw_tolerance_rad) {
  const Eigen::Isometry3d goal = target.Goal();
  const Eigen::Vector3d a = goal.linear().col(0);
  BaseRegion region;
  region.center_xy = goal.translation().head<2>();
  region.r_min_m = r_min_m;
  region.r_max_m = r_max_m;
  const double a_xy = a.head<2>().norm();
  if (a_xy < 0.2) {
    region.sector_center_rad = 0.0;
    region.sector_half_angle_rad = M_PI;
    region.yaw_nominal_rad = 0.0;
    region.yaw_tolerance_rad = M_PI;
  } else {
    const double heading = std::atan2(a.y(), a.x());
    region.sector_center_rad = WrapAngle(heading + M_PI);
    region.sector_half_angle_rad = sector_half_angle_rad;
    region.yaw_nominal_rad = heading;
    region.yaw_tolerance_rad = yaw_tolerance_rad;
  }
  return region;
}

bool BaseRegion::Contains(double x, double y, double yaw, double tol) const {
  const Eigen::Vector2d d = Eigen::Vector2d(x, y) - center_xy;
  const double r = d.norm();
  if (r < r_min_m - tol || r > r_max_m + tol) return false;
  if (sector_half_angle_rad < M_PI && r > 1e-12) {
    const double phi = std::atan2(d.y(), d.x());
    if (std::abs(WrapAngle(phi - sector_center_rad)) > sector_half_angle_rad + tol) return false;
  }
  if (yaw_tolerance_rad < M_PI &&
      std::abs(WrapAngle(yaw - yaw_nominal_rad)) > yaw_tolerance_rad + tol) {
    return false;
  }
  return true;
}

void IkOptions::Validate() const {
  Require(max_iterations >= 1, "max_iterations", ">= 1", max_iterations);
  Require(max_attempts >= 1, "max_attempts", ">= 1", max_attempts);
  Require(time_budget_s >= 0, "time_budget_s", ">= 0", time_budget_s);
  Require(position_tolerance_m > 0, "position_tolerance_m", "> 0", position_tolerance_m);
  Require(rotation_tolerance_rad > 0, "rotation_tolerance_rad", "> 0", rotation_tolerance_rad);
  Require(damping_error >= 0, "damping_error", ">= 0", damping_error);
  Require(damping_min > 0, "damping_min", "> 0", damping_min);
  Require(max_step_rad > 0, "max_step_rad", "> 0", max_step_rad);
  Require(posture_gain >= 0 && posture_gain < 1, "posture_gain", "in [0, 1)", posture_gain);
  Require(distinct_threshold > 0, "distinct_threshold", "> 0", distinct_threshold);
  for (int i = 0; i < preferred.size(); ++i) {
    Require(std::isfinite(preferred[i]), "preferred[" + std::to_string(i) + "]", "a finite value",
            preferred[i]);
  }
}

const char* ToString(IkStatus status) {
  switch (status) {
    case IkStatus::kConverged:
      return "converged";
    case IkStatus::kNotConverged:
      return "not_converged";
    case IkStatus::kAtLimits:
      return "at_limits";
    case IkStatus::kInCollision:
      return "in_collision";
  }
  return "unknown";
}

}  // namespace manitour::ik
