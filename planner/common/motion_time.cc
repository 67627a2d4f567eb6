#include "planner/common/motion_time.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "planner/common/demand.h"

namespace manitour {

double RestToRestTime(double distance, double v_max, double a_max) {
  MANITOUR_DEMAND(distance >= 0 && v_max > 0 && a_max > 0);
  if (std::isinf(a_max)) return distance / v_max;
  const double d_acc = v_max * v_max / a_max;  // distance covered by accelerating and braking fully
  if (distance >= d_acc) return distance / v_max + v_max / a_max;
  return 2.0 * std::sqrt(distance / a_max);
}

double SynchronizedTime(const double* distance, const double* v_max, const double* a_max, long n,
                        double* t_acc) {
  // In the path parameter s: speed ≤ min v_i / d_i, acceleration ≤ min a_i / d_i, distance 1.
  double v = std::numeric_limits<double>::infinity(), a = v;
  for (long i = 0; i < n; ++i) {
    if (!(distance[i] > 0)) continue;
    MANITOUR_DEMAND_MSG(v_max[i] > 0 && a_max[i] > 0, "a coordinate without limits must not move");
    v = std::min(v, v_max[i] / distance[i]);
    a = std::min(a, a_max[i] / distance[i]);
  }
  if (std::isinf(v)) {
    if (t_acc) *t_acc = 0.0;
    return 0.0;
  }
  const double duration = RestToRestTime(1.0, v, a);
  if (t_acc) *t_acc = std::isinf(a) ? 0.0 : std::min(v / a, duration / 2);
  return duration;
}

RotateDriveRotateMoves RotateDriveRotateCandidates(double yaw1, double dx, double dy, double yaw2,
                                                   const DiffDriveLimits& limits,
                                                   double min_drive_m) {
  auto wrap = [](double a) { return std::remainder(a, 2.0 * M_PI); };
  auto turn_time = [&](double angle) {
    return RestToRestTime(std::abs(angle), limits.w_radps, limits.alpha_radps2);
  };
  RotateDriveRotateMoves out;
  const double distance = std::hypot(dx, dy);
  if (distance <= min_drive_m) {
    RotateDriveRotateMove& m = out.moves[out.count++];
    m.heading = yaw1;
    m.turn2 = wrap(yaw2 - yaw1);
    m.time_s = turn_time(m.turn2);
    return out;
  }
  const double drive_s = RestToRestTime(distance, limits.v_lin_mps, limits.a_lin_mps2);
  const double forward = std::atan2(dy, dx);
  for (int k = 0; k < (limits.reverse ? 2 : 1); ++k) {
    RotateDriveRotateMove& m = out.moves[out.count++];
    m.turn1 = wrap(forward + k * M_PI - yaw1);
    m.heading = yaw1 + m.turn1;
    m.turn2 = wrap(yaw2 - m.heading);
    m.distance = distance;
    m.time_s = turn_time(m.turn1) + drive_s + turn_time(m.turn2);
  }
  if (out.count == 2 && out.moves[1].time_s < out.moves[0].time_s)
    std::swap(out.moves[0], out.moves[1]);
  return out;
}

RotateDriveRotateMove PlanRotateDriveRotate(double yaw1, double dx, double dy, double yaw2,
                                            const DiffDriveLimits& limits, double min_drive_m) {
  return RotateDriveRotateCandidates(yaw1, dx, dy, yaw2, limits, min_drive_m).moves[0];
}

}  // namespace manitour
