#include "planner/common/motion_time.h"

#include <cmath>

#include "planner/common/demand.h"

namespace manitour {

double RestToRestTime(double distance, double v_max, double a_max) {
  MANITOUR_DEMAND(distance >= 0 && v_max > 0 && a_max > 0);
  if (std::isinf(a_max)) return distance / v_max;
  const double d_acc = v_max * v_max / a_max;  // distance covered by accelerating and braking fully
  if (distance >= d_acc) return distance / v_max + v_max / a_max;
  return 2.0 * std::sqrt(distance / a_max);
}

RotateDriveRotateMove PlanRotateDriveRotate(double yaw1, double dx, double dy, double yaw2,
                                            const DiffDriveLimits& limits, double min_drive_m) {
  auto wrap = [](double a) { return std::remainder(a, 2.0 * M_PI); };
  auto turn_time = [&](double angle) {
    return RestToRestTime(std::abs(angle), limits.w, limits.alpha);
  };
  RotateDriveRotateMove best;
  const double distance = std::hypot(dx, dy);
  if (distance <= min_drive_m) {
    best.heading = yaw1;
    best.turn2 = wrap(yaw2 - yaw1);
    best.time_s = turn_time(best.turn2);
    return best;
  }
  const double drive_s = RestToRestTime(distance, limits.v_lin, limits.a_lin);
  const double forward = std::atan2(dy, dx);
  for (int k = 0; k < (limits.reverse ? 2 : 1); ++k) {
    RotateDriveRotateMove m;
    m.turn1 = wrap(forward + k * M_PI - yaw1);
    m.heading = yaw1 + m.turn1;
    m.turn2 = wrap(yaw2 - m.heading);
    m.distance = distance;
    m.time_s = turn_time(m.turn1) + drive_s + turn_time(m.turn2);
    if (k == 0 || m.time_s < best.time_s) best = m;
  }
  return best;
}

}  // namespace manitour
