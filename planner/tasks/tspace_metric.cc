#include "planner/tasks/tspace_metric.h"

#include <cmath>
#include <string>

#include "planner/common/error.h"

namespace manitour::tasks {

void TaskMetricOptions::Validate() const {
  if (!std::isfinite(k_tasks) || k_tasks < 0.0) {
    throw InputError("metric.k_tasks: expected a finite number >= 0 (m^2/rad^2), found " +
                     std::to_string(k_tasks));
  }
}

double RotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond r = a * b.conjugate();
  return 2.0 * std::atan2(r.vec().norm(), std::abs(r.w()));
}

double AxisAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double DirectionDistance(const Task& u, const Task& v, TaskKind kind) {
  if (kind == TaskKind::kPose) return RotationAngle(u.q, v.q);
  return AxisAngle(u.Axis(), v.Axis());
}

double TaskDistance(const Task& u, const Task& v, const TaskMetricOptions& options) {
  const double d_origin = (v.p - u.p).norm();
  const double d_direction = DirectionDistance(u, v, options.kind);
  return std::sqrt(d_origin * d_origin + options.k_tasks * d_direction * d_direction);
}

}  // namespace manitour::tasks
