#include "sim/replay.h"

#include <cmath>
#include <set>
#include <utility>

#include "planner/common/demand.h"
#include "planner/common/error.h"
#include "sim/mujoco_warnings.h"

namespace manitour::sim {

namespace {

// Reference of one leg at time t: cubic Hermite between samples when velocities are given,
// linear otherwise; held at the last sample after the end.
struct Reference {
  Eigen::VectorXd q, qd, qdd;
};

void Sample(const Leg& leg, double t, size_t* segment, Reference* ref) {
  const auto& p = leg.points;
  const size_t n = p[0].q.size();
  if (t >= p.back().t_s || p.size() == 1) {
    ref->q = p.back().q;
    ref->qd.setZero(n);
    ref->qdd.setZero(n);
    return;
  }
  while (*segment + 2 < p.size() && p[*segment + 1].t_s <= t) ++*segment;
  const TrajectoryPoint& a = p[*segment];
  const TrajectoryPoint& b = p[*segment + 1];
  const double h = b.t_s - a.t_s;
  const double s = std::clamp((t - a.t_s) / h, 0.0, 1.0);
  if (a.qd.size() == static_cast<Eigen::Index>(n) && b.qd.size() == static_cast<Eigen::Index>(n)) {
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
                 h11 = s3 - s2;
    const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s,
                 d11 = 3 * s2 - 2 * s;
    const double e00 = 12 * s - 6, e10 = 6 * s - 4, e01 = -12 * s + 6, e11 = 6 * s - 2;
    ref->q = h00 * a.q + h10 * h * a.qd + h01 * b.q + h11 * h * b.qd;
    ref->qd = (d00 * a.q + d10 * h * a.qd + d01 * b.q + d11 * h * b.qd) / h;
    ref->qdd = (e00 * a.q + e10 * h * a.qd + e01 * b.q + e11 * h * b.qd) / (h * h);
  } else {
    ref->q = a.q + s * (b.q - a.q);
    ref->qd = (b.q - a.q) / h;
    ref->qdd.setZero(n);
  }
}

const std::string kNoTask;

void ValidateLeg(const Leg& leg, size_t index, size_t n) {
  const std::string where = "legs[" + std::to_string(index) + "]";
  if (leg.points.empty()) throw InputError(where + ": has no trajectory points");
  if (leg.points[0].t_s != 0.0) throw InputError(where + ": first point must have t_s = 0");
  for (size_t k = 0; k < leg.points.size(); ++k) {
    const TrajectoryPoint& p = leg.points[k];
    const std::string at = where + ".points[" + std::to_string(k) + "]";
    if (p.q.size() != static_cast<Eigen::Index>(n)) {
      throw InputError(at + ": expected " + std::to_string(n) + " joint values, found " +
                       std::to_string(p.q.size()));
    }
    if (!p.q.allFinite() || !std::isfinite(p.t_s)) throw InputError(at + ": not finite");
    if (p.qd.size() != 0 && p.qd.size() != static_cast<Eigen::Index>(n)) {
      throw InputError(at + ": qd has " + std::to_string(p.qd.size()) + " values, expected 0 or " +
                       std::to_string(n));
    }
    if (k > 0 && !(p.t_s > leg.points[k - 1].t_s)) {
      throw InputError(at + ": t_s must increase strictly");
    }
  }
}

double AxisAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

Replayer::Replayer(std::shared_ptr<const Scene> scene, std::vector<std::string> joint_names,
                   ReplayOptions options)
    : scene_(std::move(scene)),
      joint_names_(std::move(joint_names)),
      options_(std::move(std::move(options))) {
  MANITOUR_DEMAND(scene_ != nullptr);
  const mjModel& m = scene_->model();
  qpos_ = scene_->QposAddresses(joint_names_);
  actuator_ = scene_->ActuatorIds(joint_names_);
  for (const auto& name : joint_names_) dof_.push_back(m.jnt_dofadr[IdOf(m, mjOBJ_JOINT, name)]);
}

ReplayResult Replayer::Run(const Eigen::VectorXd& q_start, const std::vector<Leg>& legs,
                           const std::map<std::string, Eigen::Isometry3d>& task_poses,
                           const StepCallback& on_step) const {
  const size_t n = joint_names_.size();
  if (q_start.size() != static_cast<Eigen::Index>(n)) {
    throw InputError("replay start: expected " + std::to_string(n) + " joint values, found " +
                     std::to_string(q_start.size()));
  }
  for (size_t i = 0; i < legs.size(); ++i) ValidateLeg(legs[i], i, n);

  const mjModel& m = scene_->model();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  for (size_t i = 0; i < n; ++i) d->qpos[qpos_[i]] = q_start[i];
  // Joints outside the planner's q (head, fingers) hold qpos0.
  for (int a = 0; a < m.nu; ++a) {
    const int j = m.actuator_trnid[2 * a];
    d->ctrl[a] = d->qpos[m.jnt_qposadr[j]];
  }
  mj_forward(&m, d);

  const double dt = m.opt.timestep;
  std::vector<mjtNum> qdd_full(m.nv, 0.0), inertia_ff(m.nv, 0.0);
  ReplayResult result;
  Reference ref;
  for (size_t li = 0; li < legs.size(); ++li) {
    const Leg& leg = legs[li];
    LegReplay out;
    out.kind = leg.kind;
    out.to_task = leg.to_task;
    out.predicted_s = leg.points.back().t_s;
    const double t0 = d->time;
    const double t_end = leg.points.back().t_s;
    std::map<std::pair<int, int>, size_t> pair_index;
    size_t segment = 0;
    while (true) {
      if (options_.stop()) throw Interrupted("the replay");
      const double t = d->time - t0;
      Sample(leg, t + dt, &segment, &ref);  // reference at the end of this step
      mj_step1(&m, d);
      for (size_t i = 0; i < n; ++i) d->ctrl[actuator_[i]] = ref.q[i];
      std::fill(d->qfrc_applied, d->qfrc_applied + m.nv, 0.0);
      if (options_.feed_forward) {
        std::fill(qdd_full.begin(), qdd_full.end(), 0.0);
        for (size_t i = 0; i < n; ++i) qdd_full[dof_[i]] = ref.qdd[i];
        mj_mulM(&m, d, inertia_ff.data(), qdd_full.data());
        for (int v = 0; v < m.nv; ++v) d->qfrc_applied[v] = d->qfrc_bias[v];
        for (size_t i = 0; i < n; ++i) {
          d->qfrc_applied[dof_[i]] += inertia_ff[dof_[i]] + m.dof_damping[dof_[i]] * ref.qd[i];
        }
      }
      mj_step2(&m, d);
      const double t_now = d->time - t0;

      // Contacts from this step's collision detection (robot with anything: all contacts are).
      for (int c = 0; c < d->ncon; ++c) {
        const mjContact& con = d->contact[c];
        if (con.dist >= 0) continue;
        const int b1 = scene_->ReportedBody(m.geom_bodyid[con.geom1]),
                  b2 = scene_->ReportedBody(m.geom_bodyid[con.geom2]);
        const auto key = std::minmax(b1, b2);
        auto it = pair_index.find(key);
        if (it == pair_index.end()) {
          it = pair_index.emplace(key, out.contacts.size()).first;
          out.contacts.push_back({scene_->BodyName(b1), scene_->BodyName(b2), scene_->Kind(b1),
                                  scene_->Kind(b2), d->time, 0.0});
        }
        out.contacts[it->second].depth_m = std::max(out.contacts[it->second].depth_m, -con.dist);
      }

      double err = 0.0, speed = 0.0;
      for (size_t i = 0; i < n; ++i) {
        err = std::max(err, std::abs(d->qpos[qpos_[i]] - ref.q[i]));
        speed = std::max(speed, std::abs(d->qvel[dof_[i]]));
      }
      out.max_tracking_error = std::max(out.max_tracking_error, err);
      const bool done = t_now >= t_end && err <= options_.settle_position_tol &&
                        speed <= options_.settle_velocity_tol;
      const bool timeout = t_now >= t_end + options_.settle_timeout_s;
      if (done || timeout) {
        out.settled = done;
        out.measured_s = t_now;
        if (on_step) on_step(m, *d, static_cast<int>(li), d->time, leg.to_task);
        break;
      }
      if (on_step) on_step(m, *d, static_cast<int>(li), d->time, kNoTask);
    }

    if (!leg.to_task.empty()) {
      ++result.tasks;
      const auto target = task_poses.find(leg.to_task);
      const int s = scene_->tool_site();
      if (target != task_poses.end() && s >= 0) {
        const Eigen::Vector3d p(d->site_xpos[3 * s], d->site_xpos[3 * s + 1],
                                d->site_xpos[3 * s + 2]);
        const Eigen::Vector3d x(d->site_xmat[9 * s], d->site_xmat[9 * s + 3],
                                d->site_xmat[9 * s + 6]);
        out.has_target = true;
        out.pose_error_m = (p - target->second.translation()).norm();
        out.pose_error_rad = AxisAngle(x, target->second.linear().col(0));
        out.reached = out.settled && out.pose_error_m <= options_.task_position_tol_m &&
                      out.pose_error_rad <= options_.task_angle_tol_rad;
        result.max_pose_error_m = std::max(result.max_pose_error_m, out.pose_error_m);
        result.max_pose_error_rad = std::max(result.max_pose_error_rad, out.pose_error_rad);
      } else {
        out.reached = out.settled;
      }
      result.tasks_reached += out.reached;
    }
    result.collisions += static_cast<int>(out.contacts.size());
    result.predicted_time_s += out.predicted_s;
    result.measured_time_s += out.measured_s;
    result.legs.push_back(std::move(out));
  }
  result.simulated_s = d->time;
  result.mujoco_warnings = WarningCounts(*d);
  return result;
}

Leg SmoothLeg(LegKind kind, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
              const Eigen::VectorXd& velocity, double min_duration_s, double dt_s) {
  MANITOUR_DEMAND(q0.size() == q1.size() && velocity.size() == q0.size() && dt_s > 0);
  double duration = min_duration_s;
  for (Eigen::Index i = 0; i < q0.size(); ++i) {
    if (velocity[i] > 0)
      duration = std::max(duration, 1.875 * std::abs(q1[i] - q0[i]) / velocity[i]);
  }
  Leg leg;
  leg.kind = kind;
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / dt_s)));
  for (int k = 0; k <= steps; ++k) {
    const double t = duration * k / steps, s = t / duration;
    const double pos = s * s * s * (10 - 15 * s + 6 * s * s);
    const double vel = 30 * s * s * (1 - 2 * s + s * s) / duration;
    leg.points.push_back({t, q0 + pos * (q1 - q0), vel * (q1 - q0)});
  }
  leg.predicted_s = duration;
  return leg;
}

}  // namespace manitour::sim
