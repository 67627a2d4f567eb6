#include "sim/collision_checker.h"

#include <cmath>

#include "planner/common/demand.h"
#include "planner/common/error.h"

namespace manitour::sim {

MujocoCollisionChecker::MujocoCollisionChecker(std::shared_ptr<const Scene> scene,
                                               std::vector<std::string> joint_names)
    : scene_(std::move(scene)), joint_names_(std::move(joint_names)) {
  MANITOUR_DEMAND(scene_ != nullptr);
  qpos_address_ = scene_->QposAddresses(joint_names_);
}

DataPtr MujocoCollisionChecker::Borrow() const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!pool_.empty()) {
      DataPtr d = std::move(pool_.back());
      pool_.pop_back();
      return d;
    }
  }
  return MakeData(scene_->model());
}

void MujocoCollisionChecker::Return(DataPtr data) const {
  std::lock_guard<std::mutex> lock(mutex_);
  pool_.push_back(std::move(data));
}

const mjModel& MujocoCollisionChecker::ModelForMargin(double margin_m) const {
  MANITOUR_DEMAND_MSG(margin_m >= 0 && std::isfinite(margin_m), "margin must be finite and >= 0");
  if (margin_m == 0.0) return scene_->model();
  const long long key = std::llround(margin_m * 1e6);
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = margin_models_.find(key);
  if (it == margin_models_.end()) {
    // Copies share sizes with the scene's model, so the pooled mjData fit every copy.
    ModelPtr copy = CopyModel(scene_->model());
    for (int g = 0; g < copy->ngeom; ++g) copy->geom_margin[g] = key * 1e-6;
    it = margin_models_.emplace(key, std::move(copy)).first;
  }
  return *it->second;
}

DataPtr MujocoCollisionChecker::Collide(const mjModel& m,
                                        const Eigen::Ref<const Eigen::VectorXd>& q) const {
  MANITOUR_DEMAND(q.size() == static_cast<Eigen::Index>(qpos_address_.size()));
  DataPtr d = Borrow();
  for (size_t i = 0; i < qpos_address_.size(); ++i) d->qpos[qpos_address_[i]] = q[i];
  mj_kinematics(&m, d.get());
  mj_collision(&m, d.get());
  return d;
}

bool MujocoCollisionChecker::Counts(const mjContact& c, bool with_margin) const {
  // With a margin, the robot's floor contacts count only on penetration: the base stands on it.
  if (!with_margin) return true;
  const int floor = scene_->floor_geom();
  return (c.geom1 != floor && c.geom2 != floor) || c.dist < 0;
}

bool MujocoCollisionChecker::IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q,
                                              double margin_m, CollisionPair* pair) const {
  if (!q.allFinite()) {
    if (pair) *pair = {"(non-finite configuration)", ""};
    return false;
  }
  const mjModel& m = ModelForMargin(margin_m);
  DataPtr d = Collide(m, q);
  bool free = true;
  for (int i = 0; i < d->ncon && free; ++i) {
    const mjContact& c = d->contact[i];
    if (!Counts(c, margin_m > 0)) continue;
    free = false;
    if (pair) {
      *pair = {scene_->BodyName(m.geom_bodyid[c.geom1]), scene_->BodyName(m.geom_bodyid[c.geom2])};
    }
  }
  Return(std::move(d));
  return free;
}

bool MujocoCollisionChecker::IsFree(const Eigen::Ref<const Eigen::VectorXd>& q,
                                    CollisionPair* pair) const {
  return IsFreeWithMargin(q, 0.0, pair);
}

std::vector<SceneContact> MujocoCollisionChecker::Contacts(
    const Eigen::Ref<const Eigen::VectorXd>& q, double margin_m) const {
  std::vector<SceneContact> out;
  if (!q.allFinite()) return out;
  const mjModel& m = ModelForMargin(margin_m);
  DataPtr d = Collide(m, q);
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (!Counts(c, margin_m > 0)) continue;
    const int b1 = m.geom_bodyid[c.geom1], b2 = m.geom_bodyid[c.geom2];
    out.push_back({scene_->BodyName(b1), scene_->BodyName(b2), scene_->Kind(b1), scene_->Kind(b2),
                   c.dist, Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2])});
  }
  Return(std::move(d));
  return out;
}

}  // namespace manitour::sim
