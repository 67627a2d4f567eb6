#pragma once
/// @file
/// The planner's CollisionChecker (planner/common/collision_checker.h) on the compiled MuJoCo scene
/// (sim/scene.h): one check is mj_kinematics + mj_collision on a pooled mjData. Self-collision
/// honours the disabled pairs (MJCF excludes) and MuJoCo's parent–child filter; wheels and casters
/// resting on the floor never collide with it (sim/urdf_to_mjcf.h). Thread-safe: each call borrows
/// an mjData from a mutex-protected free list, so concurrent calls never share scratch.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "planner/common/collision_checker.h"
#include "sim/scene.h"

namespace manitour::sim {

/// One contact between two bodies of the scene.
struct SceneContact {
  std::string body_a, body_b;
  BodyKind kind_a = BodyKind::kWorld, kind_b = BodyKind::kWorld;
  double distance_m = 0.0;                        ///< signed distance (< 0: penetration)
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< contact point in the world
};

class MujocoCollisionChecker : public CollisionChecker {
 public:
  /// `joint_names` gives the meaning of q (the planner's order, e.g. RobotModel::joint_names()):
  /// q[i] sets the MuJoCo joint of that name; joints not named stay at 0 (qpos0).
  /// @throws InputError naming a joint that the scene does not have.
  MujocoCollisionChecker(std::shared_ptr<const Scene> scene, std::vector<std::string> joint_names);

  /// @copydoc CollisionChecker::IsFree
  /// q must have joint_names().size() values; a non-finite q is reported as not free.
  bool IsFree(const Eigen::Ref<const Eigen::VectorXd>& q,
              CollisionPair* pair = nullptr) const override;

  /// Free only if every pair of colliding geoms is at least `margin_m` apart (geom margins of a
  /// planning copy of the model, made once per distinct margin). Floor contacts of the robot
  /// count only on penetration, since the base stands on the floor. margin_m >= 0.
  bool IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin_m,
                        CollisionPair* pair = nullptr) const override;

  /// Every contact at q (with margin_m as above), for diagnostics.
  std::vector<SceneContact> Contacts(const Eigen::Ref<const Eigen::VectorXd>& q,
                                     double margin_m = 0.0) const;

  const Scene& scene() const { return *scene_; }
  const std::vector<std::string>& joint_names() const { return joint_names_; }

 private:
  const mjModel& ModelForMargin(double margin_m) const;
  DataPtr Borrow() const;
  void Return(DataPtr data) const;
  // Runs kinematics + collision at q; returns the data (to be returned to the pool).
  DataPtr Collide(const mjModel& m, const Eigen::Ref<const Eigen::VectorXd>& q) const;
  bool Counts(const mjContact& c, bool with_margin) const;

  std::shared_ptr<const Scene> scene_;
  std::vector<std::string> joint_names_;
  std::vector<int> qpos_address_;
  mutable std::mutex mutex_;
  mutable std::vector<DataPtr> pool_;
  mutable std::map<long long, ModelPtr> margin_models_;  // key: margin in µm
};

}  // namespace manitour::sim
