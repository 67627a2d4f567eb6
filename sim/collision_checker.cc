#include "sim/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "planner/common/demand.h"
#include "planner/common/error.h"

namespace manitour::sim {

MujocoCollisionChecker::MujocoCollisionChecker(std::shared_ptr<const Scene> scene,
                                               std::vector<std::string> joint_names)
    : scene_(std::move(scene)), joint_names_(std::move(joint_names)) {
  MANITOUR_DEMAND(scene_ != nullptr);
  qpos_address_ = scene_->QposAddresses(joint_names_);
  ListGeomPairs();
}

void MujocoCollisionChecker::ListGeomPairs() {
  const mjModel& m = scene_->model();
  // What the list does not follow: predefined pairs (their own margins), height fields (their
  // narrow phase needs mj_collision's), overridden or disabled contacts.
  pair_list_ = m.npair == 0 && !(m.opt.enableflags & mjENBL_OVERRIDE) &&
               !(m.opt.disableflags & (mjDSBL_CONSTRAINT | mjDSBL_CONTACT)) && m.nbody >= 2;
  for (int g = 0; g < m.ngeom; ++g) pair_list_ = pair_list_ && m.geom_type[g] != mjGEOM_HFIELD;
  if (!pair_list_) return;
  const bool filter_parent = !(m.opt.disableflags & mjDSBL_FILTERPARENT);
  // Which pairs keep their distance in every configuration: no planned joint (those q sets)
  // moves one body of the pair and not the other or, for the floor, those that do slide
  // horizontally or turn about the vertical (a mobile base under the whole robot; axes at qpos0).
  std::vector<char> planned(static_cast<size_t>(m.njnt), 0), planar(static_cast<size_t>(m.njnt), 0);
  {
    DataPtr d = MakeData(m);
    mj_kinematics(&m, d.get());
    for (int j = 0; j < m.njnt; ++j) {
      planned[static_cast<size_t>(j)] = std::find(qpos_address_.begin(), qpos_address_.end(),
                                                  m.jnt_qposadr[j]) != qpos_address_.end();
      const double z = d->xaxis[3 * j + 2];
      planar[static_cast<size_t>(j)] =
          (m.jnt_type[j] == mjJNT_SLIDE && std::abs(z) < 1e-9) ||
          (m.jnt_type[j] == mjJNT_HINGE && std::abs(std::abs(z) - 1) < 1e-9);
    }
  }
  // body → its planned joints and its ancestors' (sorted joint ids)
  std::vector<std::vector<int>> moved_by(static_cast<size_t>(m.nbody));
  for (int b = 1; b < m.nbody; ++b) {
    std::vector<int>& mine = moved_by[static_cast<size_t>(b)];
    mine = moved_by[static_cast<size_t>(m.body_parentid[b])];
    for (int j = m.body_jntadr[b]; j >= 0 && j < m.body_jntadr[b] + m.body_jntnum[b]; ++j)
      if (planned[static_cast<size_t>(j)]) mine.push_back(j);
    std::sort(mine.begin(), mine.end());
  }
  const auto keeps_distance = [&](int b1, int b2, bool floor) {
    std::vector<int> apart;  // the planned joints that move one of the two bodies only
    const std::vector<int>&x = moved_by[static_cast<size_t>(b1)],
          &y = moved_by[static_cast<size_t>(b2)];
    std::set_symmetric_difference(x.begin(), x.end(), y.begin(), y.end(),
                                  std::back_inserter(apart));
    for (const int j : apart)
      if (!floor || !planar[static_cast<size_t>(j)]) return false;
    return true;
  };
  const auto excluded = [&m](int b1, int b2) {
    for (int i = 0; i < m.nexclude; ++i) {
      const int s = m.exclude_signature[i];
      if (s == ((b1 + 1) << 16) + b2 + 1 || s == ((b2 + 1) << 16) + b1 + 1) return true;
    }
    return false;
  };
  for (int g1 = 0; g1 < m.ngeom; ++g1) {
    for (int g2 = g1 + 1; g2 < m.ngeom; ++g2) {
      if (!((m.geom_contype[g1] & m.geom_conaffinity[g2]) ||
            (m.geom_contype[g2] & m.geom_conaffinity[g1])))
        continue;
      const int b1 = m.geom_bodyid[g1], b2 = m.geom_bodyid[g2];
      const int w1 = m.body_weldid[b1], w2 = m.body_weldid[b2];
      if (w1 == w2) continue;  // welded together (static bodies with the world)
      if (filter_parent && w1 != 0 && w2 != 0 &&
          (w1 == m.body_weldid[m.body_parentid[w2]] || w2 == m.body_weldid[m.body_parentid[w1]]))
        continue;
      if (excluded(b1, b2)) continue;
      const bool floor = g1 == scene_->floor_geom() || g2 == scene_->floor_geom();
      GeomPair p{g1, g2, floor, keeps_distance(b1, b2, floor)};
      if (m.geom_type[p.g1] > m.geom_type[p.g2]) std::swap(p.g1, p.g2);
      if (!mjCOLLISIONFUNC[m.geom_type[p.g1]][m.geom_type[p.g2]]) continue;
      pairs_.push_back(p);
    }
  }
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

void MujocoCollisionChecker::Report(const mjModel& m, int g1, int g2, CollisionPair* pair) const {
  if (pair) *pair = {scene_->BodyName(m.geom_bodyid[g1]), scene_->BodyName(m.geom_bodyid[g2])};
}

bool MujocoCollisionChecker::IsFreeByMjCollision(const Eigen::Ref<const Eigen::VectorXd>& q,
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
    Report(m, c.geom1, c.geom2, pair);
  }
  Return(std::move(d));
  return free;
}

bool MujocoCollisionChecker::IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q,
                                              double margin_m, CollisionPair* pair) const {
  if (!pair_list_ || !q.allFinite()) return IsFreeByMjCollision(q, margin_m, pair);
  return PairListFree(q, margin_m, 0.0, pair);
}

bool MujocoCollisionChecker::IsClearWithin(const Eigen::Ref<const Eigen::VectorXd>& q,
                                           double margin_m, double extra_m) const {
  MANITOUR_DEMAND(extra_m >= 0);
  if (!pair_list_ || !q.allFinite()) return false;
  return PairListFree(q, margin_m, extra_m, nullptr);
}

bool MujocoCollisionChecker::PairListFree(const Eigen::Ref<const Eigen::VectorXd>& q,
                                          double margin_m, double extra_m,
                                          CollisionPair* pair) const {
  const mjModel& m = ModelForMargin(margin_m);
  MANITOUR_DEMAND(q.size() == static_cast<Eigen::Index>(qpos_address_.size()));
  DataPtr d = Borrow();
  for (size_t i = 0; i < qpos_address_.size(); ++i) d->qpos[qpos_address_[i]] = q[i];
  mj_kinematics(&m, d.get());
  // mj_collideGeoms's tests, pair by pair: the bounding spheres (a plane: the other's sphere
  // above it), then the narrow phase at the larger of the two margins (plus extra_m). The culls
  // only skip pairs whose narrow phase finds nothing.
  mjContact con[mjMAXCONPAIR];
  bool free = true;
  for (const GeomPair& p : pairs_) {
    // With a margin, the robot's floor contacts count only on penetration (Counts); the cover
    // (extra_m > 0) wants the robot extra_m above the floor where a joint can lower it.
    const bool floor_depth = p.floor && (margin_m > 0 || extra_m > 0);
    // A pair that keeps its distance needs no more than its margin.
    const mjtNum extra = p.keeps_distance ? 0.0 : extra_m;  // the floor: count dist < extra
    const mjtNum margin = std::max(m.geom_margin[p.g1], m.geom_margin[p.g2]) + extra;
    const mjtNum r1 = m.geom_rbound[p.g1], r2 = m.geom_rbound[p.g2];
    if (r1 > 0 && r2 > 0 &&
        mju_dist3(d->geom_xpos + 3 * p.g1, d->geom_xpos + 3 * p.g2) > r1 + r2 + margin)
      continue;
    if (m.geom_type[p.g1] == mjGEOM_PLANE && r2 > 0) {
      // An infinite plane (its normal: the frame's z axis) below the other's bounding sphere.
      const mjtNum* n = d->geom_xmat + 9 * p.g1;
      const mjtNum* a = d->geom_xpos + 3 * p.g1;
      const mjtNum* b = d->geom_xpos + 3 * p.g2;
      const mjtNum above = (b[0] - a[0]) * n[2] + (b[1] - a[1]) * n[5] + (b[2] - a[2]) * n[8];
      if (above > r2 + margin) continue;
    }
    const int num =
        mjCOLLISIONFUNC[m.geom_type[p.g1]][m.geom_type[p.g2]](&m, d.get(), con, p.g1, p.g2, margin);
    for (int i = 0; i < num && free; ++i) {
      if (floor_depth && !(con[i].dist < extra)) continue;
      free = false;
      Report(m, p.g1, p.g2, pair);
    }
    if (!free) break;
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
