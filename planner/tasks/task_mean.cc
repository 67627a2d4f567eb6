#include "planner/tasks/task_mean.h"

#include <cmath>
#include <limits>

#include "planner/common/demand.h"

namespace manitour::tasks {

Eigen::Vector3d LogRotation(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in;
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // short way: angle in [0, π]
  const double s = q.vec().norm();
  if (s < 1e-300) return Eigen::Vector3d::Zero();
  const double angle = 2.0 * std::atan2(s, q.w());
  return q.vec() * (angle / s);
}

Eigen::Quaterniond ExpRotation(const Eigen::Vector3d& omega) {
  const double angle = omega.norm();
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega / angle));
}

Eigen::Vector3d MeanAxis(const std::vector<Eigen::Vector3d>& axes) {
  MANITOUR_DEMAND(!axes.empty());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& a : axes) sum += a.normalized();
  if (sum.norm() > 1e-6 * static_cast<double>(axes.size())) return sum.normalized();
  // The mean vanishes: fall back on the medoid (deterministic: the first best in order).
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_axis = axes.front().normalized();
  for (const auto& a : axes) {
    double total = 0.0;
    for (const auto& b : axes) total += AxisAngle(a, b);
    if (total < best - 1e-12) {
      best = total;
      best_axis = a.normalized();
    }
  }
  return best_axis;
}

Eigen::Quaterniond MeanRotation(const std::vector<Eigen::Quaterniond>& qs) {
  MANITOUR_DEMAND(!qs.empty());
  const Eigen::Vector4d ref = qs.front().normalized().coeffs();
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (const auto& q : qs) {
    Eigen::Vector4d c = q.normalized().coeffs();
    if (c.dot(ref) < 0.0) c = -c;
    sum += c;
  }
  Eigen::Quaterniond mean;
  if (sum.norm() > 1e-9) {
    mean.coeffs() = sum.normalized();
  } else {
    mean = qs.front().normalized();
  }
  // Karcher iterations: converge in a few steps for clustered rotations.
  for (int it = 0; it < 20; ++it) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    for (const auto& q : qs) step += LogRotation(q.normalized() * mean.conjugate());
    step /= static_cast<double>(qs.size());
    mean = ExpRotation(step) * mean;
    mean.normalize();
    if (step.norm() < 1e-13) break;
  }
  if (mean.w() < 0.0) mean.coeffs() = -mean.coeffs();  // canonical sign
  return mean;
}

Task MeanTask(const std::vector<Task>& tasks, const std::vector<int>& members, TaskKind kind) {
  MANITOUR_DEMAND(!members.empty());
  Task z;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i : members) p += tasks[i].p;
  z.p = p / static_cast<double>(members.size());
  if (kind == TaskKind::kAxis) {
    std::vector<Eigen::Vector3d> axes;
    axes.reserve(members.size());
    for (int i : members) axes.push_back(tasks[i].Axis());
    z.q = FrameFromAxis(MeanAxis(axes));
  } else {
    std::vector<Eigen::Quaterniond> qs;
    qs.reserve(members.size());
    for (int i : members) qs.push_back(tasks[i].q);
    z.q = MeanRotation(qs);
  }
  return z;
}

Vector6d LocalCoordinates(const Task& z, const Task& x, const TaskMetricOptions& metric) {
  Vector6d out;
  out.head<3>() = x.p - z.p;
  Eigen::Vector3d omega;
  if (metric.kind == TaskKind::kAxis) {
    const Eigen::Vector3d a = z.Axis();
    const Eigen::Vector3d b = x.Axis();
    const Eigen::Vector3d c = a.cross(b);
    const double angle = std::atan2(c.norm(), a.dot(b));
    if (c.norm() > 1e-300) {
      omega = c.normalized() * angle;
    } else if (a.dot(b) >= 0.0) {
      omega.setZero();
    } else {
      // Opposite axes: any axis ⟂ a; take z's own Y axis (deterministic).
      omega = (z.q * Eigen::Vector3d::UnitY()) * angle;
    }
  } else {
    omega = LogRotation(x.q * z.q.conjugate());
  }
  out.tail<3>() = std::sqrt(metric.k_tasks) * omega;
  return out;
}

Task Displace(const Task& z, const Vector6d& delta, const TaskMetricOptions& metric) {
  Task t = z;
  t.p = z.p + delta.head<3>();
  if (metric.k_tasks > 0.0) {
    const Eigen::Vector3d omega = delta.tail<3>() / std::sqrt(metric.k_tasks);
    t.q = ExpRotation(omega) * z.q;
    t.q.normalize();
  }
  return t;
}

}  // namespace manitour::tasks
