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

/// The synchronised straight move: every coordinate i covers `distance[i]` (≥ 0) along one shared
/// rest-to-rest profile s(t) ∈ [0, 1] that keeps each within its speed `v_max[i]` and acceleration
/// `a_max[i]` (> 0, or +∞) — the move the time parametrisation executes. Its duration (s), ≥ the
/// largest RestToRestTime of the coordinates (equal when one coordinate limits both speed and
/// acceleration); `t_acc` (if given) receives the profile's acceleration phase. Coordinates with
/// distance 0 are ignored (their limits may be anything). `n` values each.
double SynchronizedTime(const double* distance, const double* v_max, const double* a_max, long n,
                        double* t_acc = nullptr);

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
