#pragma once
/// @file
/// The planner's CollisionChecker (planner/common/collision_checker.h) on the compiled MuJoCo scene
/// (sim/scene.h): one check is mj_kinematics on a pooled mjData, then MuJoCo's own narrow phase
/// (mjCOLLISIONFUNC) on the geom pairs mj_collision would test, listed once when the checker is
/// made (contype/conaffinity, weld and parent–child filters, MJCF excludes), each first culled by
/// its bounding spheres, stopping at the first contact that counts: the answer of mj_collision
/// without its broad phase and without the contacts after the first. A model this cannot follow
/// (predefined <pair>s, height fields, overridden contact parameters) is checked by mj_collision.
/// Self-collision honours the disabled pairs and the parent–child filter; wheels and casters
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

  /// @copydoc CollisionChecker::IsClearWithin
  /// On the pair list (else false): every pair at least margin_m + extra_m apart and the robot at
  /// least extra_m above the floor (whose margin is 0: the base stands on it), except the pairs
  /// whose distance no joint of q changes (the base's height, the head against the torso), which
  /// need only what IsFreeWithMargin asks.
  bool IsClearWithin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin_m,
                     double extra_m) const override;

  /// IsFreeWithMargin by a whole mj_collision pass (broad phase, every contact): the reference the
  /// pair list is measured and tested against (`manitour bench collision`).
  bool IsFreeByMjCollision(const Eigen::Ref<const Eigen::VectorXd>& q, double margin_m,
                           CollisionPair* pair = nullptr) const;

  /// Whether the checks run on the pair list (false: the model needs mj_collision).
  bool uses_pair_list() const { return pair_list_; }
  /// The geom pairs the pair list tests.
  size_t num_geom_pairs() const { return pairs_.size(); }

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
  // The geom pairs mj_collision would test, and whether the model allows checking only them.
  void ListGeomPairs();
  void Report(const mjModel& m, int g1, int g2, CollisionPair* pair) const;
  // The pair list at q (kinematics included) with every pair's margin grown by extra_m.
  bool PairListFree(const Eigen::Ref<const Eigen::VectorXd>& q, double margin_m, double extra_m,
                    CollisionPair* pair) const;

  struct GeomPair {
    int g1, g2;           // geom_type[g1] <= geom_type[g2] (the order of mjCOLLISIONFUNC's table)
    bool floor;           // one of them is the floor
    bool keeps_distance;  // the same in every configuration (no planned joint moves them apart)
  };

  std::shared_ptr<const Scene> scene_;
  std::vector<std::string> joint_names_;
  std::vector<int> qpos_address_;
  bool pair_list_ = false;
  std::vector<GeomPair> pairs_;
  mutable std::mutex mutex_;
  mutable std::vector<DataPtr> pool_;
  mutable std::map<long long, ModelPtr> margin_models_;  // key: margin in µm
};

}  // namespace manitour::sim
