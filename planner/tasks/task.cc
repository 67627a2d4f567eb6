#include "planner/tasks/task.h"

#include <cmath>

#include "planner/common/demand.h"
#include "planner/common/error.h"

namespace manitour::tasks {

const char* ToString(TaskKind kind) {
  switch (kind) {
    case TaskKind::kAxis:
      return "axis";
    case TaskKind::kPose:
      return "pose";
  }
  return "?";
}

TaskKind TaskKindFromString(const std::string& name) {
  if (name == "axis") return TaskKind::kAxis;
  if (name == "pose") return TaskKind::kPose;
  throw InputError("task kind: expected 'axis' or 'pose', found '" + name + "'");
}

Eigen::Isometry3d Task::Pose() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = p;
  return X;
}

Eigen::Quaterniond FrameFromAxis(const Eigen::Vector3d& d) {
  const double n = d.norm();
  MANITOUR_DEMAND_MSG(std::isfinite(n) && n > 0.0,
                      "FrameFromAxis needs a finite nonzero direction");
  const Eigen::Vector3d e1 = d / n;
  // Gram–Schmidt on {d, y, z}: e2 is y minus its component along e1. If d is (nearly) parallel to
  // y, that residual vanishes, and the next vector of the set, z, is used instead.
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitY() - e1.y() * e1;
  if (e2.norm() < 1e-6) e2 = Eigen::Vector3d::UnitZ() - e1.z() * e1;
  e2.normalize();
  Eigen::Matrix3d R;
  R.col(0) = e1;
  R.col(1) = e2;
  R.col(2) = e1.cross(e2);
  Eigen::Quaterniond q(R);
  q.normalize();
  return q;
}

Eigen::Quaterniond AlignAxis(const Eigen::Quaterniond& q, const Eigen::Vector3d& d) {
  const double n = d.norm();
  MANITOUR_DEMAND_MSG(std::isfinite(n) && n > 0.0, "AlignAxis needs a finite nonzero direction");
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d target = d / n;
  const Eigen::Vector3d c = x.cross(target);
  const double angle = std::atan2(c.norm(), x.dot(target));
  Eigen::Vector3d axis;
  if (c.norm() > 1e-12) {
    axis = c.normalized();
  } else if (x.dot(target) > 0.0) {
    return q.normalized();
  } else {
    // Opposite: turn by π about the task's own Z axis (keeps Z, flips X and Y).
    axis = q * Eigen::Vector3d::UnitZ();
  }
  Eigen::Quaterniond r = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)) * q;
  r.normalize();
  return r;
}

Task TransformTask(const Eigen::Isometry3d& X_WP, const Task& task_P) {
  Task t;
  t.name = task_P.name;
  t.p = X_WP * task_P.p;
  t.q = Eigen::Quaterniond(X_WP.linear()) * task_P.q;
  t.q.normalize();
  return t;
}

std::vector<Task> TransformTasks(const Eigen::Isometry3d& X_WP, const std::vector<Task>& tasks_P) {
  std::vector<Task> out;
  out.reserve(tasks_P.size());
  for (const Task& t : tasks_P) out.push_back(TransformTask(X_WP, t));
  return out;
}

Eigen::Isometry3d PoseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = xyz;
  return X;
}

}  // namespace manitour::tasks
