#pragma once
/// @file
/// Durations of rest-to-rest moves, shared by the time parametrisation (planner/motion) and the
/// C-space metric (planner/plan), so that the metric predicts the time of the motion the planner
/// will execute rather than a velocity-only bound.

namespace manitour {

/// Duration (s) of a rest-to-rest move of `distance` (≥ 0) with speed limit `v_max` (> 0) and
/// acceleration limit `a_max` (> 0, or +∞ for a velocity-only time distance / v_max): trapezoidal
/// when the cruise speed is reached, else triangular.
double RestToRestTime(double distance, double v_max, double a_max);

/// Speed and acceleration limits of a differential-drive base (m/s, m/s², rad/s, rad/s²); an
/// acceleration of +∞ gives velocity-only times.
struct DiffDriveLimits {
  double v_lin = 1.0;
  double a_lin = 0.5;
  double w = 1.05;
  double alpha = 1.05;
  /// The base may drive backwards (at v_lin) when turning towards the goal costs more.
  bool reverse = true;
};

/// A rotate–drive–rotate move from (0, 0, yaw1) by (dx, dy) to the final heading yaw2: turn on the
/// spot to `heading`, drive straight, turn to yaw2; each phase rest to rest. `heading` faces the
/// goal (atan2(dy, dx)) or, with `reverse`, away from it, whichever is faster (forward on a tie).
/// A move shorter than `min_drive_m` is a pure rotation (heading = yaw1).
struct RotateDriveRotateMove {
  double heading = 0.0;   ///< heading while driving (rad, yaw1 + a wrapped turn)
  double turn1 = 0.0;     ///< signed first turn (rad, in [−π, π])
  double turn2 = 0.0;     ///< signed final turn (rad, in [−π, π])
  double distance = 0.0;  ///< driven distance (m)
  double time_s = 0.0;    ///< total duration
};
RotateDriveRotateMove PlanRotateDriveRotate(double yaw1, double dx, double dy, double yaw2,
                                            const DiffDriveLimits& limits, double min_drive_m);

}  // namespace manitour
