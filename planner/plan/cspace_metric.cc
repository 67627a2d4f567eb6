#include "planner/plan/cspace_metric.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "planner/common/demand.h"
#include "planner/common/error.h"
#include "planner/common/motion_time.h"

namespace manitour::plan {

double WrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // in [−π, π]
  return a;
}

void CspaceMetricOptions::Validate() const {
  auto fail = [](const std::string& field, const std::string& expected, const std::string& found) {
    throw InputError(field + ": expected " + expected + ", found " + found);
  };
  auto positive = [&](const char* field, double v) {
    if (!std::isfinite(v) || v <= 0.0) fail(field, "a number > 0", std::to_string(v));
  };
  auto non_negative = [&](const char* field, double v) {
    if (!std::isfinite(v) || v < 0.0) fail(field, "a number >= 0", std::to_string(v));
  };
  if (base_dofs != 0 && base_dofs != 3) {
    fail("metric.base_dofs", "0 (fixed base) or 3 (x, y, yaw)", std::to_string(base_dofs));
  }
  if (joint_velocity_limits.size() == 0)
    fail("metric.joint_velocity_limits", "one limit per joint", "none");
  for (int i = 0; i < joint_velocity_limits.size(); ++i) {
    const double v = joint_velocity_limits[i];
    if (!std::isfinite(v) || v <= 0.0) {
      fail("metric.joint_velocity_limits[" + std::to_string(i) + "]", "a number > 0",
           std::to_string(v));
    }
  }
  if (profile == TimeProfile::kTrapezoid) {
    if (joint_acceleration_limits.size() != joint_velocity_limits.size()) {
      fail("metric.joint_acceleration_limits",
           std::to_string(joint_velocity_limits.size()) + " limits",
           std::to_string(joint_acceleration_limits.size()));
    }
    for (int i = 0; i < joint_acceleration_limits.size(); ++i) {
      const double a = joint_acceleration_limits[i];
      if (!std::isfinite(a) || a <= 0.0) {
        fail("metric.joint_acceleration_limits[" + std::to_string(i) + "]", "a number > 0",
             std::to_string(a));
      }
    }
    positive("metric.base_limits.a_lin_mps2", base_limits.a_lin_mps2);
    positive("metric.base_limits.alpha_radps2", base_limits.alpha_radps2);
  }
  if (base_dofs == 3 && fold.size() != joint_velocity_limits.size()) {
    fail("metric.fold", std::to_string(joint_velocity_limits.size()) + " joint values",
         std::to_string(fold.size()));
  }
  if (fold.size() > 0 && !fold.allFinite())
    fail("metric.fold", "finite joint values", "a non-finite value");
  non_negative("metric.k_config", k_config);
  non_negative("metric.k_base", k_base);
  positive("metric.base_limits.v_lin_mps", base_limits.v_lin_mps);
  positive("metric.base_limits.w_radps", base_limits.w_radps);
  non_negative("metric.base_tolerance_m", base_tolerance_m);
  non_negative("metric.base_tolerance_rad", base_tolerance_rad);
}

CspaceMetric::CspaceMetric(CspaceMetricOptions options)
    : options_(std::move(options)), base_dofs_(options_.base_dofs) {
  options_.Validate();
  inv_limits_ = options_.joint_velocity_limits.cwiseInverse();
  accel_limits_ =
      options_.profile == TimeProfile::kTrapezoid
          ? options_.joint_acceleration_limits
          : Eigen::VectorXd::Constant(inv_limits_.size(), std::numeric_limits<double>::infinity());
}

double CspaceMetric::Arm(const Eigen::Ref<const Eigen::VectorXd>& j1,
                         const Eigen::Ref<const Eigen::VectorXd>& j2) const {
  MANITOUR_DEMAND(j1.size() == inv_limits_.size() && j2.size() == inv_limits_.size());
  if (options_.profile == TimeProfile::kVelocity) {
    if (options_.arm == ArmMetric::kMax) {
      return ((j2 - j1).cwiseAbs().cwiseProduct(inv_limits_)).maxCoeff();
    }
    return (j2 - j1).cwiseProduct(inv_limits_).norm();
  }
  if (options_.arm == ArmMetric::kMax) {
    // The synchronised straight move the time parametrisation executes (not merely the slowest
    // joint's own time: one shared profile must respect every joint's speed and acceleration).
    const Eigen::VectorXd d = (j2 - j1).cwiseAbs();
    return SynchronizedTime(d.data(), options_.joint_velocity_limits.data(), accel_limits_.data(),
                            d.size());
  }
  double max_t = 0.0, sum_t2 = 0.0;
  for (Eigen::Index i = 0; i < j1.size(); ++i) {
    const double t = RestToRestTime(std::abs(j2[i] - j1[i]), options_.joint_velocity_limits[i],
                                    accel_limits_[i]);
    max_t = std::max(max_t, t);
    sum_t2 += t * t;
  }
  return options_.arm == ArmMetric::kMax ? max_t : std::sqrt(sum_t2);
}

double CspaceMetric::Base(const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) const {
  const double dx = b2.x() - b1.x();
  const double dy = b2.y() - b1.y();
  const double dyaw = WrapAngle(b2.z() - b1.z());
  if (options_.base == BaseMetric::kManhattan) {
    return (std::abs(dx) + std::abs(dy)) / options_.base_limits.v_lin_mps *
           (1.0 + options_.k_base * std::abs(dyaw));
  }
  // Velocity only: the accelerations are +∞.
  DiffDriveLimits limits = options_.base_limits;
  if (options_.profile != TimeProfile::kTrapezoid)
    limits.a_lin_mps2 = limits.alpha_radps2 = std::numeric_limits<double>::infinity();
  return PlanRotateDriveRotate(b1.z(), dx, dy, b2.z(), limits, options_.base_tolerance_m).time_s;
}

bool CspaceMetric::SameBase(const Eigen::Ref<const Eigen::VectorXd>& c1,
                            const Eigen::Ref<const Eigen::VectorXd>& c2) const {
  if (base_dofs_ == 0) return true;
  return std::abs(c2[0] - c1[0]) <= options_.base_tolerance_m &&
         std::abs(c2[1] - c1[1]) <= options_.base_tolerance_m &&
         std::abs(WrapAngle(c2[2] - c1[2])) <= options_.base_tolerance_rad;
}

CspaceCost CspaceMetric::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& c1,
                                  const Eigen::Ref<const Eigen::VectorXd>& c2) const {
  MANITOUR_DEMAND_MSG(c1.size() == size() && c2.size() == size(),
                      "configuration size differs from the metric's");
  const int n = static_cast<int>(inv_limits_.size());
  CspaceCost cost;
  if (SameBase(c1, c2)) {
    cost.arm_s = Arm(c1.tail(n), c2.tail(n));
    cost.total_s = cost.arm_s;
    return cost;
  }
  cost.base_moves = true;
  cost.fold_s = Arm(c1.tail(n), options_.fold);
  cost.base_s = Base(c1.head<3>(), c2.head<3>());
  cost.unfold_s = Arm(options_.fold, c2.tail(n));
  cost.total_s = cost.fold_s + options_.k_config * cost.base_s + cost.unfold_s;
  return cost;
}

IndexedCspaceMetric::IndexedCspaceMetric(const CspaceMetric& metric,
                                         const std::vector<Eigen::VectorXd>* configurations)
    : metric_(&metric), q_(configurations) {
  const int nb = metric.options().base_dofs;
  const int n = metric.size() - nb;
  fold_s_.reserve(q_->size());
  for (const Eigen::VectorXd& q : *q_) {
    MANITOUR_DEMAND_MSG(q.size() == metric.size(), "configuration size differs from the metric's");
    fold_s_.push_back(nb > 0 ? metric.Arm(q.tail(n), metric.options().fold) : 0.0);
    int id = -1;
    if (nb == 0) {
      id = 0;
    } else {
      Eigen::VectorXd qs = q;
      for (size_t s = 0; s < stop_base_.size() && id < 0; ++s) {
        qs.head<3>() = stop_base_[s];
        if (metric.SameBase(q, qs)) id = static_cast<int>(s);
      }
    }
    if (id < 0 || stop_base_.empty()) {
      id = static_cast<int>(stop_base_.size());
      stop_base_.push_back(nb > 0 ? Eigen::Vector3d(q.head<3>()) : Eigen::Vector3d::Zero());
    }
    stop_of_.push_back(id);
  }
}

double IndexedCspaceMetric::operator()(int u, int v) const {
  const Eigen::VectorXd& a = (*q_)[static_cast<size_t>(u)];
  const Eigen::VectorXd& b = (*q_)[static_cast<size_t>(v)];
  const CspaceMetricOptions& o = metric_->options();
  if (metric_->SameBase(a, b)) {
    const int n = metric_->size() - o.base_dofs;
    return metric_->Arm(a.tail(n), b.tail(n));
  }
  return fold_s_[static_cast<size_t>(u)] + o.k_config * metric_->Base(a.head<3>(), b.head<3>()) +
         fold_s_[static_cast<size_t>(v)];
}

}  // namespace manitour::plan
