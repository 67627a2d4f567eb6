#include "planner/motion/time_parametrization.h"

#include <algorithm>
#include <cmath>

#include "planner/common/demand.h"
#include "planner/common/motion_time.h"

namespace manitour::motion {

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
  const Eigen::VectorXd d = (b - a).cwiseAbs();
  const Eigen::VectorXd v = v_max, acc = a_max;
  return SynchronizedTime(d.data(), v.data(), acc.data(), d.size());
}

double PathDuration(const std::vector<Eigen::VectorXd>& waypoints,
                    const Eigen::Ref<const Eigen::VectorXd>& v_max,
                    const Eigen::Ref<const Eigen::VectorXd>& a_max) {
  double t = 0;
  for (size_t i = 1; i < waypoints.size(); ++i)
    t += SegmentDuration(waypoints[i - 1], waypoints[i], v_max, a_max);
  return t;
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
    // One shared normalised profile for all coordinates, as fast as the tightest speed and
    // acceleration allow (SynchronizedTime).
    const Eigen::VectorXd d = (b - a).cwiseAbs();
    const Eigen::VectorXd v = v_max, acc = a_max;
    double t_acc = 0;
    const double duration = SynchronizedTime(d.data(), v.data(), acc.data(), n, &t_acc);
    if (duration <= 0) continue;
    t_acc = std::clamp(t_acc, 1e-9, duration / 2);
    AppendSegment(a, b, t0, duration, t_acc, options.dt_s, &out);
    t0 += duration;
  }
  return out;
}

}  // namespace manitour::motion
