#include "planner/motion/time_parametrization.h"

#include <algorithm>
#include <cmath>

#include "planner/common/demand.h"

namespace manitour::motion {

namespace {

// Acceleration-phase duration of a profile of `duration` limited by (v, a) for unit distance,
// chosen so that the unit distance is covered in exactly `duration` with acceleration ≤ a.
// For a synchronised segment each joint's own limits are satisfied because the slowest joint's
// profile is used for all, scaled to their distances.
double AccelPhase(double duration, double v_max, double a_max, double distance) {
  if (distance <= 0) return duration / 2;
  // Trapezoid with cruise speed v over `duration`: distance = v (duration - t_acc), t_acc = v / a.
  // Solve for the smallest cruise speed v ≤ v_max that covers `distance`, acceleration a_max:
  // a t_acc^2 - a duration t_acc + distance = 0.
  const double disc = duration * duration - 4.0 * distance / a_max;
  double t_acc = disc > 0 ? 0.5 * (duration - std::sqrt(disc)) : duration / 2;
  (void)v_max;
  return std::clamp(t_acc, 1e-9, duration / 2);
}

}  // namespace

void ProfileAt(double t, double duration, double t_acc, double* s, double* s_dot) {
  if (duration <= 0) {
    *s = 1.0;
    *s_dot = 0.0;
    return;
  }
  t = std::clamp(t, 0.0, duration);
  // Unit distance: peak normalised speed v = 1 / (duration - t_acc), acceleration v / t_acc.
  const double v = 1.0 / (duration - t_acc);
  const double a = v / t_acc;
  if (t < t_acc) {
    *s = 0.5 * a * t * t;
    *s_dot = a * t;
  } else if (t <= duration - t_acc) {
    *s = 0.5 * a * t_acc * t_acc + v * (t - t_acc);
    *s_dot = v;
  } else {
    const double r = duration - t;
    *s = 1.0 - 0.5 * a * r * r;
    *s_dot = a * r;
  }
}

void AppendSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double t0, double duration,
                   double t_acc, double dt_s, std::vector<TrajectoryPoint>* out) {
  const Eigen::VectorXd delta = b - a;
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / dt_s - 1e-9)));
  for (int j = 1; j <= steps; ++j) {
    const double t = (j == steps) ? duration : j * dt_s;
    double s, s_dot;
    ProfileAt(t, duration, t_acc, &s, &s_dot);
    if (j == steps) s = 1.0, s_dot = 0.0;
    out->push_back({t0 + t, a + s * delta, s_dot * delta});
  }
  out->back().q = b;
}

double SegmentDuration(const Eigen::Ref<const Eigen::VectorXd>& a,
                       const Eigen::Ref<const Eigen::VectorXd>& b,
                       const Eigen::Ref<const Eigen::VectorXd>& v_max,
                       const Eigen::Ref<const Eigen::VectorXd>& a_max) {
  MANITOUR_DEMAND(a.size() == b.size() && a.size() == v_max.size() && a.size() == a_max.size());
  double duration = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double d = std::abs(b[i] - a[i]);
    if (d == 0) continue;
    MANITOUR_DEMAND_MSG(v_max[i] > 0 && a_max[i] > 0, "a coordinate without limits must not move");
    duration = std::max(duration, RestToRestTime(d, v_max[i], a_max[i]));
  }
  return duration;
}

std::vector<TrajectoryPoint> TimeParametrize(const std::vector<Eigen::VectorXd>& waypoints,
                                             const Eigen::Ref<const Eigen::VectorXd>& v_max,
                                             const Eigen::Ref<const Eigen::VectorXd>& a_max,
                                             const TimingOptions& options) {
  MANITOUR_DEMAND(!waypoints.empty());
  MANITOUR_DEMAND(options.dt_s > 0 && options.dt_s <= 0.1);
  const Eigen::Index n = waypoints.front().size();
  std::vector<TrajectoryPoint> out;
  out.push_back({0.0, waypoints.front(), Eigen::VectorXd::Zero(n)});
  double t0 = 0;
  for (size_t k = 1; k < waypoints.size(); ++k) {
    const Eigen::VectorXd& a = waypoints[k - 1];
    const Eigen::VectorXd& b = waypoints[k];
    MANITOUR_DEMAND(b.size() == n);
    // One shared normalised profile for all coordinates. Its acceleration phase is the longest any
    // coordinate needs to stay within its acceleration limit in this duration; if that makes a
    // coordinate exceed its speed limit (limits of different shapes), lengthen the segment a
    // little.
    double duration = SegmentDuration(a, b, v_max, a_max);
    if (duration <= 0) continue;
    double t_acc = 0;
    for (int attempt = 0;; ++attempt) {
      t_acc = 1e-9;
      for (Eigen::Index i = 0; i < n; ++i) {
        const double d = std::abs(b[i] - a[i]);
        if (d > 0) t_acc = std::max(t_acc, AccelPhase(duration, v_max[i], a_max[i], d));
      }
      bool speed_ok = true;
      for (Eigen::Index i = 0; i < n; ++i) {
        const double d = std::abs(b[i] - a[i]);
        if (d > 0 && d / (duration - t_acc) > v_max[i] * (1 + 1e-9)) speed_ok = false;
      }
      if (speed_ok || attempt > 60) break;
      duration *= 1.02;
    }
    AppendSegment(a, b, t0, duration, t_acc, options.dt_s, &out);
    t0 += duration;
  }
  return out;
}

}  // namespace manitour::motion
