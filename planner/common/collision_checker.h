#pragma once
/// @file
/// The planner's view of geometry. The planner never links MuJoCo: it asks this interface whether a
/// configuration is free. sim/ implements it on the compiled MuJoCo scene the replay uses, so the
/// planner and the replay see one geometry.

#include <Eigen/Core>
#include <string>

namespace manitour {

/// The two bodies in contact (MuJoCo body names, or link names of the URDF).
struct CollisionPair {
  std::string body_a;
  std::string body_b;
};

class CollisionChecker {
 public:
  virtual ~CollisionChecker() = default;

  /// True if configuration `q` (the robot's full configuration vector, e.g. the TIAGo's
  /// [x, y, yaw, torso, arm_1 … arm_7]) is free of collisions with the world and with itself
  /// (honouring the disabled pairs). When not free and `pair` is not null, it receives one
  /// colliding pair. Implementations are safe to call concurrently from several threads.
  virtual bool IsFree(const Eigen::Ref<const Eigen::VectorXd>& q,
                      CollisionPair* pair = nullptr) const = 0;

  /// Same as IsFree but with an extra safety margin (m) added to every geom: a configuration is
  /// free only if every distance is at least `margin_m`. Used for motion planning, since paths
  /// tracked by a PD servo cut corners. Default: ignores the margin.
  virtual bool IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin_m,
                                CollisionPair* pair = nullptr) const {
    (void)margin_m;
    return IsFree(q, pair);
  }

  /// A cover of q's neighbourhood: true only if every configuration in which each point of the
  /// robot lies within `extra_m` (≥ 0) of where it is at q is free with `margin_m`
  /// (IsFreeWithMargin). The swept checks use it to pass over the configurations of a motion that
  /// stay that close (planner/motion/swept_check.h). False says nothing (check each
  /// configuration); the default, a checker that cannot tell, always answers false.
  virtual bool IsClearWithin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin_m,
                             double extra_m) const {
    (void)q, (void)margin_m, (void)extra_m;
    return false;
  }
};

}  // namespace manitour
