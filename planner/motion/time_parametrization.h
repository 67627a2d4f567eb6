#pragma once
/// @file
/// Time parametrisation of joint-space paths within velocity and acceleration limits.
///
/// Each segment between two consecutive waypoints is executed as a synchronised trapezoidal (or
/// triangular) velocity profile: every joint follows the same normalised profile s(t) ∈ [0, 1], so
/// the path stays on the straight segment in joint space, and the slowest joint sets the duration.
/// The robot comes to rest at every waypoint: after shortcutting a path has few waypoints, and a PD
/// servo tracks rest-to-rest segments closely (DESIGN.md: paths executed by a servo cut corners).

#include <Eigen/Core>
#include <vector>

#include "planner/common/motion_time.h"
#include "planner/common/trajectory.h"

namespace manitour::motion {

/// Duration of a rest-to-rest move (planner/common/motion_time.h), shared with the C-space metric.
using manitour::RestToRestTime;

/// Normalised position s(t) ∈ [0, 1] and its time derivative of the rest-to-rest profile of
/// duration `duration` whose acceleration phase lasts `t_acc` (t_acc = duration / 2 for a
/// triangle).
void ProfileAt(double t, double duration, double t_acc, double* s, double* s_dot);

/// Appends the samples of one straight rest-to-rest segment a→b of `duration` (acceleration phase
/// `t_acc`) starting at time `t0`, every `dt_s` and exactly at its end (position b, zero velocity).
void AppendSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double t0, double duration,
                   double t_acc, double dt_s, std::vector<TrajectoryPoint>* out);

struct TimingOptions {
  /// Sampling period of the returned reference (s), (0, 0.1]; default 0.01.
  double dt_s = 0.01;
};

/// The synchronised rest-to-rest duration of one segment from `a` to `b` (SynchronizedTime of
/// |b − a|): the duration TimeParametrize gives it. Coordinates with v_max_i ≤ 0 must not move.
double SegmentDuration(const Eigen::Ref<const Eigen::VectorXd>& a,
                       const Eigen::Ref<const Eigen::VectorXd>& b,
                       const Eigen::Ref<const Eigen::VectorXd>& v_max,
                       const Eigen::Ref<const Eigen::VectorXd>& a_max);

/// Σ SegmentDuration over the path's segments: the duration TimeParametrize gives the path.
double PathDuration(const std::vector<Eigen::VectorXd>& waypoints,
                    const Eigen::Ref<const Eigen::VectorXd>& v_max,
                    const Eigen::Ref<const Eigen::VectorXd>& a_max);

/// Time-parametrises the piecewise-linear path through `waypoints` (each of the size of v_max),
/// rest to rest at every waypoint. Returns samples every dt_s plus one exactly at each waypoint;
/// the first sample is at t = 0 and the last at the total duration, with zero velocity at both.
std::vector<TrajectoryPoint> TimeParametrize(const std::vector<Eigen::VectorXd>& waypoints,
                                             const Eigen::Ref<const Eigen::VectorXd>& v_max,
                                             const Eigen::Ref<const Eigen::VectorXd>& a_max,
                                             const TimingOptions& options = {});

}  // namespace manitour::motion
