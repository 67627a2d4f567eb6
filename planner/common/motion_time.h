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

/// Speed and acceleration limits of a differential-drive base: the one description of them, used
/// by the tour's motions (motion::MotionOptions::base, plan.json's `motion.base`), the C-space
/// metric (CspaceMetricOptions::base_limits, which the planner fills from the motions') and the
/// robot model's virtual base joints (robot::RobotModelOptions::base_limits). Defaults: PMB2's
/// controller configuration (tiago_facts.md §5). An acceleration of +∞ gives velocity-only times.
struct DiffDriveLimits {
  double v_lin_mps = 1.0;      ///< linear speed (m/s), > 0
  double a_lin_mps2 = 0.5;     ///< linear acceleration (m/s²), > 0 or +∞
  double w_radps = 1.05;       ///< angular speed (rad/s), > 0
  double alpha_radps2 = 1.05;  ///< angular acceleration (rad/s²), > 0 or +∞
  /// The base drives backwards (at v_lin_mps) when turning to face the goal would take longer (a
  /// differential drive can). Without it the rotate–drive–rotate time is not symmetric.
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
/// The candidates PlanRotateDriveRotate chooses from: driving forward and, with `reverse`,
/// backward, the faster first (forward on a tie; PlanRotateDriveRotate's choice), for a caller
/// that falls back on the other when the first is blocked. One (a pure rotation) below
/// `min_drive_m`.
struct RotateDriveRotateMoves {
  RotateDriveRotateMove moves[2];
  int count = 0;
};
RotateDriveRotateMoves RotateDriveRotateCandidates(double yaw1, double dx, double dy, double yaw2,
                                                   const DiffDriveLimits& limits,
                                                   double min_drive_m);

}  // namespace manitour
