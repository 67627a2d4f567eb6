#pragma once
/// @file
/// The C-space metric d_config (thesis §6.1, eq. 8–11): an estimate, in seconds, of the time the
/// robot needs to go from configuration c1 to c2.
///
/// Configuration layout: [base…, joints…] with `base_dofs` leading base coordinates, either 3
/// ([x (m), y (m), yaw (rad)], a planar mobile base) or 0 (a fixed-base robot). The TIAGo's vector
/// is [x, y, yaw, torso, arm_1 … arm_7].
///
/// Arm term (joints only, Δ_i = c2_i − c1_i), over per-joint times t_i chosen by TimeProfile:
///   kVelocity (eq. 10–11 as published): t_i = |Δ_i| / v_i, v_i the joint velocity limit
///   kTrapezoid: t_i = the rest-to-rest time of |Δ_i| under v_i and the acceleration limit a_i
///       (trapezoidal, or triangular for short moves): the time the synchronised straight-line
///       motion of planner/motion takes, which the velocity-only term underestimates for short
///       moves
///   kMax (eq. 10): max_i t_i                 — the slowest joint sets the time; with kTrapezoid
///       exactly the synchronised straight move (SynchronizedTime: one shared profile within
///       every joint's speed and acceleration, ≥ max_i t_i, equal when one joint limits both),
///       the duration planner/motion gives it (issue 11: the max alone ranked fold moves wrong)
///   kL2  (eq. 11): sqrt(Σ_i t_i²)            — so kMax ≤ kL2 ≤ √n · max_i t_i
/// Same base (|Δx|, |Δy| ≤ base_tolerance_m and |wrap(Δyaw)| ≤ base_tolerance_rad):
///   d_config = arm(c1, c2).
/// Different bases (a base move is fold arm → drive → unfold arm, §2.5):
///   d_config = arm(c1 → fold) + k_config · base(c1, c2) + arm(fold → c2)
/// with the base term in seconds, chosen by BaseMetric:
///   kManhattan (eq. 9 over the speed limits):
///       (|Δx| + |Δy|) / v_lin · (1 + k_base · |wrap(Δyaw)|)  (base_limits' speeds: v_lin, ω)
///   kRotateDriveRotate: turn on the spot to face the goal, drive straight, turn to the final yaw:
///       T(|wrap(h − yaw1)|, ω) + T(‖Δxy‖, v_lin) + T(|wrap(yaw2 − h)|, ω),  h = atan2(Δy, Δx)
///       with T the rest-to-rest time of the profile (kVelocity: distance / speed; kTrapezoid: with
///       the base accelerations); a pure rotation when ‖Δxy‖ ≤ base_tolerance_m. With
///       base_limits.reverse, the base may also drive backwards (h + π), and the cheaper of the two
///       counts, which keeps the metric symmetric (the GTSP instance is symmetric) and is what
///       planner/motion executes.
///   (kManhattan is eq. 9 and always velocity-only.)
/// Yaw differences are wrapped to [−π, π]. The metric is symmetric and zero on (c, c).
///
/// Self-contained: depends only on Eigen and planner/common.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "planner/common/metric_kinds.h"
#include "planner/common/motion_time.h"

namespace manitour::plan {

// The metric kinds and their names (planner/common/metric_kinds.h).
using manitour::ArmMetric;
using manitour::ArmMetricFromString;
using manitour::BaseMetric;
using manitour::BaseMetricFromString;
using manitour::TimeProfile;
using manitour::TimeProfileFromString;
using manitour::ToString;

struct CspaceMetricOptions {
  /// Number of leading base coordinates: 3 ([x, y, yaw]) or 0 (fixed base).
  int base_dofs = 3;
  /// Velocity limit of every joint after the base (rad/s or m/s), all > 0. Required.
  Eigen::VectorXd joint_velocity_limits;
  /// Per-joint times: velocity only (the thesis's eq. 10–11) or rest-to-rest with accelerations.
  TimeProfile profile = TimeProfile::kVelocity;
  /// Acceleration limit of every joint after the base (rad/s² or m/s²), all > 0, same size as the
  /// velocity limits. Required with kTrapezoid, ignored otherwise.
  Eigen::VectorXd joint_acceleration_limits;
  /// Joint values of the fold (tuck) pose used while the base moves, same size as the limits.
  /// Required when base_dofs = 3.
  Eigen::VectorXd fold;
  /// Weight of the base term (dimensionless, ≥ 0); 1 when the base term is a faithful time.
  /// Calibrated against measured replay times (manitour validate-metric).
  double k_config = 1.0;
  /// Weight of the heading change in kManhattan (1/rad, ≥ 0): eq. 9's k_base.
  double k_base = 1.0;
  ArmMetric arm = ArmMetric::kMax;
  BaseMetric base = BaseMetric::kManhattan;
  /// The base's limits (planner/common/motion_time.h; default PMB2's): the speeds (> 0) in both
  /// base terms, the accelerations (> 0) in kRotateDriveRotate with kTrapezoid, `reverse` in
  /// kRotateDriveRotate. The planner sets them to its motions' (ResolveMetricOptions).
  DiffDriveLimits base_limits;
  /// Two bases closer than this are the same stop (m, rad), ≥ 0.
  double base_tolerance_m = 1e-6;
  double base_tolerance_rad = 1e-6;

  /// @throws InputError naming the field for an invalid value.
  void Validate() const;
};

/// The parts of one evaluation, in seconds (`total_s` = arm_s if !base_moves, else
/// fold_s + k_config · base_s + unfold_s).
struct CspaceCost {
  bool base_moves = false;
  double arm_s = 0.0;     ///< arm(c1, c2), set when the base does not move
  double fold_s = 0.0;    ///< arm(c1 → fold)
  double base_s = 0.0;    ///< base(c1, c2) before the k_config weight
  double unfold_s = 0.0;  ///< arm(fold → c2)
  double total_s = 0.0;
};

/// Wraps an angle to [−π, π].
double WrapAngle(double angle_rad);

class CspaceMetric {
 public:
  /// Validates the options. @throws InputError naming the field.
  explicit CspaceMetric(CspaceMetricOptions options);

  /// Size of the configuration vectors this metric takes (base_dofs + joints).
  int size() const { return base_dofs_ + static_cast<int>(options_.joint_velocity_limits.size()); }
  const CspaceMetricOptions& options() const { return options_; }

  /// d_config(c1, c2) in seconds. @pre both have size() entries (MANITOUR_DEMAND).
  double operator()(const Eigen::Ref<const Eigen::VectorXd>& c1,
                    const Eigen::Ref<const Eigen::VectorXd>& c2) const {
    return Evaluate(c1, c2).total_s;
  }
  /// The same with its parts.
  CspaceCost Evaluate(const Eigen::Ref<const Eigen::VectorXd>& c1,
                      const Eigen::Ref<const Eigen::VectorXd>& c2) const;

  /// Arm term between two joint vectors (no base coordinates), seconds.
  double Arm(const Eigen::Ref<const Eigen::VectorXd>& j1,
             const Eigen::Ref<const Eigen::VectorXd>& j2) const;
  /// Base term between two base poses [x, y, yaw], seconds, before k_config.
  double Base(const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) const;
  /// True when the base parts agree within the tolerances (always true for a fixed base).
  bool SameBase(const Eigen::Ref<const Eigen::VectorXd>& c1,
                const Eigen::Ref<const Eigen::VectorXd>& c2) const;

 private:
  CspaceMetricOptions options_;
  int base_dofs_;
  Eigen::VectorXd inv_limits_;
  Eigen::VectorXd accel_limits_;  ///< +∞ entries with kVelocity
};

/// d_config over a fixed list of configurations, by index: the same values as the metric, with the
/// fold and unfold terms of every configuration computed once (a base change between u and v costs
/// fold[u] + k_config · base(u, v) + fold[v], the metric being symmetric). Holds a pointer to
/// `configurations`, which must outlive it and not change.
class IndexedCspaceMetric {
 public:
  IndexedCspaceMetric(const CspaceMetric& metric,
                      const std::vector<Eigen::VectorXd>* configurations);
  double operator()(int u, int v) const;
  const CspaceMetric& metric() const { return *metric_; }
  /// The fold term of vertex v (s): the arm's move from it to the fold pose.
  double fold_s(int v) const { return fold_s_[static_cast<size_t>(v)]; }
  /// True if vertices u and v share a base stop (an arm move, no fold).
  bool SameBase(int u, int v) const {
    return metric_->SameBase((*q_)[static_cast<size_t>(u)], (*q_)[static_cast<size_t>(v)]);
  }
  /// The base stop of vertex v: vertices whose bases agree within the metric's tolerances (with
  /// the first vertex of the stop) share one, numbered in the order of their first vertex; 0 for
  /// every vertex of a fixed-base robot.
  int stop(int v) const { return stop_of_[static_cast<size_t>(v)]; }
  int num_stops() const { return static_cast<int>(stop_base_.size()); }
  /// Vertex v's configuration.
  const Eigen::VectorXd& q(int v) const { return (*q_)[static_cast<size_t>(v)]; }
  /// The base pose (x, y, yaw) of stop s (its first vertex's); zero for a fixed-base robot.
  const Eigen::Vector3d& stop_base(int s) const { return stop_base_[static_cast<size_t>(s)]; }

 private:
  const CspaceMetric* metric_;
  const std::vector<Eigen::VectorXd>* q_;
  std::vector<double> fold_s_;
  std::vector<int> stop_of_;
  std::vector<Eigen::Vector3d> stop_base_;
};

}  // namespace manitour::plan
