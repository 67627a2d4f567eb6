#include "planner/ik/solver.h"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "planner/common/demand.h"
#include "planner/common/parallel.h"
#include "planner/common/random.h"

namespace manitour::ik {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMax = robot::kMaxDof;
using MatJ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, kMax>;
using VecE = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
using MatE = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using VecU = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1>;

// Task-space error e (position rows first) and its Jacobian rows, from the tool pose and the 6 × n
// world Jacobian [v; ω]. For an axis target only the two rotation components normal to the tool X
// axis are constrained.
void TaskError(const Target& target, const Eigen::Isometry3d& goal, const Eigen::Isometry3d& X_WT,
               const robot::Jacobian& J, VecE* e, MatJ* Jt, double* pos_err, double* rot_err) {
  const int n = static_cast<int>(J.cols());
  const Eigen::Vector3d dp = goal.translation() - X_WT.translation();
  *pos_err = dp.norm();
  if (target.kind == TargetKind::kPose) {
    e->resize(6);
    Jt->resize(6, n);
    const Eigen::AngleAxisd aa(goal.linear() * X_WT.linear().transpose());
    *rot_err = std::abs(aa.angle());
    e->head<3>() = dp;
    e->tail<3>() = aa.axis() * aa.angle();
    *Jt = J;
    return;
  }
  e->resize(5);
  Jt->resize(5, n);
  const Eigen::Vector3d x_t = X_WT.linear().col(0);
  const Eigen::Vector3d y_t = X_WT.linear().col(1);
  const Eigen::Vector3d z_t = X_WT.linear().col(2);
  const Eigen::Vector3d x_g = goal.linear().col(0);
  const Eigen::Vector3d c = x_t.cross(x_g);
  const double s = c.norm();
  const double angle = std::atan2(s, x_t.dot(x_g));
  *rot_err = angle;
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  if (s > 1e-12) {
    w = c * (angle / s);
  } else if (x_t.dot(x_g) < 0) {
    w = y_t * M_PI;
  }
  e->head<3>() = dp;
  (*e)[3] = y_t.dot(w);
  (*e)[4] = z_t.dot(w);
  Jt->topRows<3>() = J.topRows<3>();
  Jt->row(3) = y_t.transpose() * J.bottomRows<3>();
  Jt->row(4) = z_t.transpose() * J.bottomRows<3>();
}

// Damped least-squares step dq = Jᵀ(JJᵀ + λI)⁻¹ e, plus z projected on the damped null space of J.
VecU DampedStep(const MatJ& Ju, const VecE& e, const VecU& z, double lambda) {
  MatE A = Ju * Ju.transpose();
  A.diagonal().array() += lambda;
  const Eigen::LLT<MatE> llt(A);
  VecU dq = Ju.transpose() * llt.solve(e);
  if (z.squaredNorm() > 0) {
    const VecE Jz = Ju * z;
    dq += z - Ju.transpose() * llt.solve(Jz);
  }
  return dq;
}

double RandomIn(double lo, double hi, std::mt19937_64& rng) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = -M_PI;
    hi = M_PI;
  }
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Adds one rejection of `pair` to the counts (either order of the two bodies is the same pair).
void CountRejected(const CollisionPair& pair, std::vector<std::pair<CollisionPair, int>>* counts) {
  for (auto& [p, n] : *counts) {
    if ((p.body_a == pair.body_a && p.body_b == pair.body_b) ||
        (p.body_a == pair.body_b && p.body_b == pair.body_a)) {
      ++n;
      return;
    }
  }
  counts->emplace_back(pair, 1);
}

}  // namespace

struct Solver::Attempt {
  int iterations = 0;
  double pos_err = kInf;
  double rot_err = kInf;
  bool converged = false;
  bool pinned = false;
  int pinned_joint = -1;  // first chain joint (not the base) at a limit
};

Solver::Solver(const robot::RobotModel& model, IkOptions options)
    : model_(&model), options_(std::move(options)), data_(model) {
  options_.Validate();
  const int n = model.num_q();
  lower_ = model.lower_limits();
  upper_ = model.upper_limits();
  if (options_.preferred.size() == n) {
    preferred_ = options_.preferred;
  } else {
    MANITOUR_DEMAND_MSG(options_.preferred.size() == 0,
                        "IkOptions::preferred must have num_q values");
    preferred_ = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) {
      if (std::isfinite(lower_[i]) && std::isfinite(upper_[i]))
        preferred_[i] = 0.5 * (lower_[i] + upper_[i]);
    }
  }
  for (int i = model.num_base_joints(); i < n; ++i) {
    preferred_[i] = std::clamp(preferred_[i], lower_[i], upper_[i]);
  }
}

// Variables u: for a fixed base, u = q (base entries held); for the whole body, u[0..2] are the
// base's polar coordinates (r, φ) around the region centre and its yaw, so that the region is a box
// in u and clamping enforces it exactly.
namespace {

void MapToQ(const Eigen::Ref<const Eigen::VectorXd>& u, const BaseRegion* region,
            Eigen::Ref<Eigen::VectorXd> q) {
  q = u;
  if (region != nullptr) {
    q[0] = region->center_xy.x() + u[0] * std::cos(u[1]);
    q[1] = region->center_xy.y() + u[0] * std::sin(u[1]);
  }
}

}  // namespace

bool Solver::Iterate(const Target& target, const BaseRegion* region, Eigen::Ref<Eigen::VectorXd> u,
                     const Eigen::Vector3d& /*base*/, Attempt* attempt) {
  const robot::RobotModel& model = *model_;
  const int n = model.num_q();
  const int nb = model.num_base_joints();
  const int first = region != nullptr ? 0 : nb;
  const int k = n - first;
  const Eigen::Isometry3d goal = target.Goal();

  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1> q(n);
  robot::Jacobian J;
  VecE e;
  MatJ Jt, Ju;
  double best = kInf;
  int stall = 0;
  for (int it = 0; it < options_.max_iterations; ++it) {
    MapToQ(u, region, q);
    robot::ToolJacobian(model, q, &data_, &J);
    TaskError(target, goal, data_.X_WT, J, &e, &Jt, &attempt->pos_err, &attempt->rot_err);
    ++attempt->iterations;
    if (attempt->pos_err < options_.position_tolerance_m &&
        attempt->rot_err < options_.rotation_tolerance_rad) {
      attempt->converged = true;
      return true;
    }
    const double err2 = e.squaredNorm();
    if (err2 < 0.98 * best) {
      best = err2;
      stall = 0;
    } else if (++stall >= 8) {
      break;
    }
    // Jacobian with respect to the active variables.
    Ju = Jt.rightCols(k);
    if (region != nullptr) {
      const double r = u[0], c = std::cos(u[1]), s = std::sin(u[1]);
      const auto jx = Jt.col(0), jy = Jt.col(1);
      Ju.col(0) = jx * c + jy * s;
      Ju.col(1) = r * (jy * c - jx * s);
    }
    const double lambda = options_.damping_error * err2 + options_.damping_min;
    // Preferred posture in the (damped) null space of the task. It fades out near the solution,
    // where the damped projector would leak into the task.
    VecU z = VecU::Zero(k);
    if (options_.posture_gain > 0 && err2 > 1e-6) {
      for (int i = 0; i < k; ++i) {
        const int j = first + i;
        if (j >= nb) z[i] = options_.posture_gain * (preferred_[j] - u[j]);
      }
    }
    VecU dq = DampedStep(Ju, e, z, lambda);
    // Joint limits: variables the step would push through a bound stop there; the rest of the step
    // is solved again without them (one active-set pass), so pinned joints do not stall the others.
    bool clamped = false;
    for (int i = 0; i < k; ++i) {
      const int j = first + i;
      const double next = u[j] + dq[i];
      if (next < lo_u_[j] || next > hi_u_[j]) {
        const double d = std::clamp(next, lo_u_[j], hi_u_[j]) - u[j];
        e -= Ju.col(i) * d;
        Ju.col(i).setZero();
        z[i] = 0;
        u[j] += d;
        clamped = true;
      }
    }
    if (clamped) {
      dq = DampedStep(Ju, e, z, lambda);
      for (int i = 0; i < k; ++i) {
        if (Ju.col(i).squaredNorm() == 0.0) dq[i] = 0.0;
      }
    }
    const double step = dq.cwiseAbs().maxCoeff();
    if (step > options_.max_step_rad) dq *= options_.max_step_rad / step;
    for (int i = 0; i < k; ++i) {
      const int j = first + i;
      u[j] = std::clamp(u[j] + dq[i], lo_u_[j], hi_u_[j]);
    }
  }
  attempt->pinned = false;
  for (int j = first; j < n; ++j) {
    if (u[j] <= lo_u_[j] + 1e-9 || u[j] >= hi_u_[j] - 1e-9) {
      attempt->pinned = true;
      if (j >= nb && attempt->pinned_joint < 0) attempt->pinned_joint = j;
    }
  }
  return false;
}

IkResult Solver::Run(const Target& target, const Eigen::Vector3d& base, const BaseRegion* region,
                     const Eigen::VectorXd* q_first, int count, std::vector<IkResult>* many,
                     std::mt19937_64& rng) {
  const robot::RobotModel& model = *model_;
  const int n = model.num_q();
  const int nb = model.num_base_joints();
  MANITOUR_DEMAND_MSG(region == nullptr || nb == 3,
                      "whole-body IK needs a model with a mobile base");
  lo_u_ = lower_;
  hi_u_ = upper_;
  Eigen::VectorXd u_start = preferred_;
  if (region != nullptr) {
    lo_u_[0] = region->r_min_m;
    hi_u_[0] = region->r_max_m;
    const bool full = region->sector_half_angle_rad >= M_PI;
    lo_u_[1] = full ? -kInf : region->sector_center_rad - region->sector_half_angle_rad;
    hi_u_[1] = full ? kInf : region->sector_center_rad + region->sector_half_angle_rad;
    const bool free_yaw = region->yaw_tolerance_rad >= M_PI;
    lo_u_[2] = free_yaw ? -kInf : region->yaw_nominal_rad - region->yaw_tolerance_rad;
    hi_u_[2] = free_yaw ? kInf : region->yaw_nominal_rad + region->yaw_tolerance_rad;
    u_start[0] = 0.5 * (region->r_min_m + region->r_max_m);
    u_start[1] = region->sector_center_rad;
    u_start[2] = region->yaw_nominal_rad;
  } else if (q_first != nullptr) {
    MANITOUR_DEMAND(q_first->size() == n);
    for (int i = 0; i < n; ++i) u_start[i] = std::clamp((*q_first)[i], lower_[i], upper_[i]);
  } else if (nb == 3) {
    u_start.head<3>() = base;
  }
  if (region == nullptr) {
    for (int i = 0; i < nb; ++i) lo_u_[i] = hi_u_[i] = u_start[i];
  }

  const auto start_time = std::chrono::steady_clock::now();
  IkResult result;
  result.q = Eigen::VectorXd::Zero(n);
  double best_score = kInf;
  bool best_pinned = false;
  bool any_collision = false;
  Eigen::VectorXd u(n), q(n);
  for (int a = 0; a < options_.max_attempts; ++a) {
    if (a > 0 && options_.time_budget_s > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count() >
            options_.time_budget_s) {
      break;
    }
    u = u_start;
    if (a > 0) {
      const int first = region != nullptr ? 0 : nb;
      for (int i = first; i < n; ++i) u[i] = RandomIn(lo_u_[i], hi_u_[i], rng);
    }
    Attempt attempt;
    const bool converged = Iterate(target, region, u, base, &attempt);
    result.iterations += attempt.iterations;
    result.attempts = a + 1;
    MapToQ(u, region, q);
    if (converged) {
      CollisionPair pair;
      if (options_.collision_checker != nullptr && !options_.collision_checker->IsFree(q, &pair)) {
        any_collision = true;
        result.collision = pair;
        CountRejected(pair, &result.rejected);
        result.q_rejected = q;
        continue;
      }
      IkResult found = result;
      found.status = IkStatus::kConverged;
      found.q = q;
      found.position_error_m = attempt.pos_err;
      found.rotation_error_rad = attempt.rot_err;
      if (many == nullptr) return found;
      bool distinct = true;
      for (const IkResult& other : *many) {
        double d = 0;
        for (int i = 0; i < n; ++i) d = std::max(d, std::abs(other.q[i] - q[i]));
        if (d <= options_.distinct_threshold) distinct = false;
      }
      if (distinct) many->push_back(found);
      result = found;
      best_score = 0;
      if (static_cast<int>(many->size()) >= count) break;
      continue;
    }
    const double score = attempt.pos_err + attempt.rot_err;
    if (score < best_score) {
      best_score = score;
      best_pinned = attempt.pinned;
      result.pinned_joint = attempt.pinned_joint;
      result.q = q;
      result.position_error_m = attempt.pos_err;
      result.rotation_error_rad = attempt.rot_err;
    }
  }
  if (many != nullptr && !many->empty()) return result;
  if (any_collision) {
    result.status = IkStatus::kInCollision;
  } else if (best_pinned && result.position_error_m < 0.01 && result.rotation_error_rad < 0.05) {
    result.status = IkStatus::kAtLimits;
  } else {
    result.status = IkStatus::kNotConverged;
  }
  return result;
}

IkResult Solver::SolveFixedBase(const Eigen::Vector3d& base, const Target& target,
                                std::mt19937_64& rng) {
  return Run(target, base, nullptr, nullptr, 1, nullptr, rng);
}

IkResult Solver::SolveFixedBase(const Target& target,
                                const Eigen::Ref<const Eigen::VectorXd>& q_start,
                                std::mt19937_64& rng) {
  const Eigen::VectorXd q0 = q_start;
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  if (model_->num_base_joints() == 3) base = q0.head<3>();
  return Run(target, base, nullptr, &q0, 1, nullptr, rng);
}

IkResult Solver::SolveWholeBody(const Target& target, const BaseRegion& region,
                                std::mt19937_64& rng) {
  return Run(target, Eigen::Vector3d::Zero(), &region, nullptr, 1, nullptr, rng);
}

std::vector<IkResult> Solver::SolveMany(const Target& target, const Eigen::Vector3d& base,
                                        const BaseRegion* region, int count, std::mt19937_64& rng,
                                        IkResult* failure) {
  std::vector<IkResult> many;
  if (count <= 0) return many;
  IkResult last = Run(target, base, region, nullptr, count, &many, rng);
  if (many.empty() && failure != nullptr) *failure = std::move(last);
  return many;
}

void Residual(const robot::RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
              const Target& target, robot::KinematicsData* data, double* position_error_m,
              double* rotation_error_rad) {
  const Eigen::Isometry3d& X = robot::ToolPose(model, q, data);
  const Eigen::Isometry3d goal = target.Goal();
  *position_error_m = (goal.translation() - X.translation()).norm();
  if (target.kind == TargetKind::kPose) {
    *rotation_error_rad =
        std::abs(Eigen::AngleAxisd(goal.linear() * X.linear().transpose()).angle());
  } else {
    const Eigen::Vector3d x_t = X.linear().col(0), x_g = goal.linear().col(0);
    *rotation_error_rad = std::atan2(x_t.cross(x_g).norm(), x_t.dot(x_g));
  }
}

std::vector<std::vector<IkResult>> SolveBatch(const robot::RobotModel& model,
                                              const IkOptions& options,
                                              const std::vector<IkQuery>& queries, uint64_t seed,
                                              int num_threads) {
  options.Validate();
  std::vector<std::vector<IkResult>> results(queries.size());
  tbb::enumerable_thread_specific<Solver> solvers([&] { return Solver(model, options); });
  ParallelFor(num_threads, queries.size(), [&](std::size_t i) {
    Solver& solver = solvers.local();
    const IkQuery& query = queries[i];
    std::mt19937_64 rng(DeriveSeed(seed, static_cast<uint64_t>(i)));
    const BaseRegion* region = query.whole_body ? &query.region : nullptr;
    if (query.num_solutions > 1) {
      IkResult failure;
      results[i] =
          solver.SolveMany(query.target, query.base, region, query.num_solutions, rng, &failure);
      if (results[i].empty()) results[i].push_back(std::move(failure));
    } else if (region != nullptr) {
      results[i] = {solver.SolveWholeBody(query.target, *region, rng)};
    } else {
      results[i] = {solver.SolveFixedBase(query.base, query.target, rng)};
    }
  });
  return results;
}

}  // namespace manitour::ik
