#include "planner/motion/tour_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "planner/common/demand.h"
#include "planner/common/random.h"

namespace manitour::motion {

namespace {

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

// Coordinates of a full configuration that are joints (everything after the base).
std::vector<int> JointIndices(Eigen::Index n, int num_base) {
  std::vector<int> idx(static_cast<size_t>(n - num_base));
  std::iota(idx.begin(), idx.end(), num_base);
  return idx;
}

Leg MakeLeg(LegKind kind, std::vector<Eigen::VectorXd> waypoints,
            std::vector<TrajectoryPoint> points, const TourStop* to, int from_vertex) {
  Leg leg;
  leg.kind = kind;
  leg.waypoints = std::move(waypoints);
  leg.from_vertex = from_vertex;
  leg.to_vertex = to ? to->vertex : -1;
  leg.to_task = to ? to->task : "";
  leg.points = std::move(points);
  leg.predicted_s = leg.points.empty() ? 0.0 : leg.points.back().t_s;
  return leg;
}

}  // namespace

bool SameBase(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int num_base_dofs,
              const MotionOptions& options) {
  if (num_base_dofs == 0) return true;
  MANITOUR_DEMAND(num_base_dofs == 3);
  return std::hypot(a[0] - b[0], a[1] - b[1]) < options.base_tol_m &&
         std::abs(WrapAngle(a[2] - b[2])) < options.base_tol_rad;
}

namespace {
// The waypoints of the rotate–drive–rotate move m from a to b (full configurations).
std::vector<Eigen::VectorXd> MoveWaypoints(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                           const RotateDriveRotateMove& m) {
  std::vector<Eigen::VectorXd> w{a};
  Eigen::VectorXd q = a;
  if (m.distance > 0) {
    q[2] = a[2] + m.turn1;
    if (std::abs(m.turn1) > 1e-9) w.push_back(q);
    q[0] = b[0];
    q[1] = b[1];
    w.push_back(q);
  }
  Eigen::VectorXd end = q;
  end[2] = q[2] + m.turn2;
  if (std::abs(m.turn2) > 1e-9 || w.size() == 1) w.push_back(end);
  return w;
}

// The rotate–drive–rotate candidates from a to b (RotateDriveRotateCandidates), the faster first.
RotateDriveRotateMoves Candidates(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                  const DiffDriveLimits& limits) {
  return RotateDriveRotateCandidates(a[2], b[0] - a[0], b[1] - a[1], b[2], limits, 1e-4);
}
}  // namespace

std::vector<Eigen::VectorXd> RotateDriveRotate(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                               const DiffDriveLimits& limits) {
  // Turn towards the goal position (or away from it, driving backwards, when that is faster),
  // drive straight, turn to the goal yaw: the move whose time the C-space metric predicts.
  return MoveWaypoints(a, b, Candidates(a, b, limits).moves[0]);
}

namespace {
// The duration of the base segment a → b as BaseReference drives it (s), and in *t_lin, *t_rot
// its translation's and rotation's rest-to-rest times. A segment is a pure translation or a pure
// rotation (rotate–drive–rotate); a mixed one (from a planner) is timed by the slower of the two
// so that neither limit is exceeded.
double BaseSegmentDuration(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                           const DiffDriveLimits& limits, double* t_lin, double* t_rot) {
  const double lin = std::hypot(b[0] - a[0], b[1] - a[1]);
  const double rot = std::abs(b[2] - a[2]);
  *t_lin = lin > 0 ? RestToRestTime(lin, limits.v_lin_mps, limits.a_lin_mps2) : 0;
  *t_rot = rot > 0 ? RestToRestTime(rot, limits.w_radps, limits.alpha_radps2) : 0;
  return std::max(*t_lin, *t_rot);
}
}  // namespace

std::vector<TrajectoryPoint> BaseReference(const std::vector<Eigen::VectorXd>& waypoints,
                                           const DiffDriveLimits& limits, double dt_s) {
  MANITOUR_DEMAND(!waypoints.empty());
  const Eigen::Index n = waypoints.front().size();
  std::vector<TrajectoryPoint> out{{0.0, waypoints.front(), Eigen::VectorXd::Zero(n)}};
  double t0 = 0;
  for (size_t k = 1; k < waypoints.size(); ++k) {
    const Eigen::VectorXd& a = waypoints[k - 1];
    const Eigen::VectorXd& b = waypoints[k];
    double t_lin = 0, t_rot = 0;
    const double duration = BaseSegmentDuration(a, b, limits, &t_lin, &t_rot);
    if (duration <= 0) continue;
    const bool lin_sets = t_lin >= t_rot;
    const double d = lin_sets ? std::hypot(b[0] - a[0], b[1] - a[1]) : std::abs(b[2] - a[2]);
    const double v = lin_sets ? limits.v_lin_mps : limits.w_radps;
    const double acc = lin_sets ? limits.a_lin_mps2 : limits.alpha_radps2;
    const double t_acc = (d >= v * v / acc) ? v / acc : duration / 2;
    AppendSegment(a, b, t0, duration, t_acc, dt_s, &out);
    t0 += duration;
  }
  return out;
}

double BaseMoveTime(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                    const DiffDriveLimits& limits) {
  const auto w = RotateDriveRotate(a, b, limits);
  const auto ref = BaseReference(w, limits, 0.1);
  return ref.back().t_s;
}

namespace {
// Joint-move limits: base coordinates never move in those, so their entries only need to be valid.
void JointMoveLimits(const RobotLimits& limits, Eigen::VectorXd* v, Eigen::VectorXd* a) {
  *v = limits.v_max;
  *a = limits.a_max;
  v->head(limits.num_base_dofs).setOnes();
  a->head(limits.num_base_dofs).setOnes();
}
}  // namespace

std::vector<TrajectoryPoint> LegReference(const Leg& leg, const RobotLimits& limits,
                                          const MotionOptions& options) {
  if (leg.kind == LegKind::kBase)
    return BaseReference(leg.waypoints, options.base, options.timing.dt_s);
  Eigen::VectorXd v, a;
  JointMoveLimits(limits, &v, &a);
  return TimeParametrize(leg.waypoints, v, a, options.timing);
}

TrajectoryCheck VerifyLeg(const CollisionChecker& checker, const Leg& leg,
                          const MotionOptions& options) {
  SweepResolution r = options.path.resolution();
  r.sweep_step_m = std::max(options.verify_margin_m, 1e-3) / 2;
  return CheckTrajectory(checker, leg.points, r, options.verify_margin_m);
}

bool StraightBaseMoveIsFree(const CollisionChecker& checker, const Eigen::VectorXd& from,
                            const Eigen::VectorXd& to, const MotionOptions& options,
                            CollisionPair* blocking) {
  const std::vector<Eigen::VectorXd> w = RotateDriveRotate(from, to, options.base);
  for (size_t i = 1; i < w.size(); ++i) {
    if (!SegmentIsFree(checker, w[i - 1], w[i], options.path, blocking)) return false;
  }
  return true;
}

namespace {

// Halvings of a planned base segment DiffDriveAlong tries (up to 16 rotate–drive–rotate moves).
constexpr int kDiffDriveHalvings = 4;
// Intermediate poses DiffDriveVia draws.
constexpr int kDiffDriveDraws = 64;

// A diff-drive way along the planned base segment a → b (its ends and the straight (x, y, yaw)
// interpolation between them pass the planning checks, but a diff-drive base cannot drive it when
// it turns while translating or translates sideways): rotate–drive–rotate, forward or backward
// (the faster first), every part passing the planning checks; else the same to the segment's
// midpoint (a pose on the checked segment) and on from there, down to `halvings` halvings. Empty
// when none is free.
std::vector<Eigen::VectorXd> DiffDriveAlong(const CollisionChecker& checker,
                                            const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                            const MotionOptions& options, int halvings) {
  const RotateDriveRotateMoves moves = Candidates(a, b, options.base);
  for (int k = 0; k < moves.count; ++k) {
    std::vector<Eigen::VectorXd> w = MoveWaypoints(a, b, moves.moves[k]);
    bool free = true;
    for (size_t i = 1; i < w.size() && free; ++i)
      free = SegmentIsFree(checker, w[i - 1], w[i], options.path);
    if (free) return w;
  }
  if (halvings <= 0) return {};
  const Eigen::VectorXd mid = 0.5 * (a + b);
  std::vector<Eigen::VectorXd> first = DiffDriveAlong(checker, a, mid, options, halvings - 1);
  if (first.empty()) return {};
  const std::vector<Eigen::VectorXd> second =
      DiffDriveAlong(checker, first.back(), b, options, halvings - 1);
  if (second.empty()) return {};
  first.insert(first.end(), second.begin() + 1, second.end());
  return first;
}

// The duration of the base waypoints `w` driven as BaseReference drives them (s): the sum of its
// segments' (BaseSegmentDuration).
double BaseWaypointsDuration(const std::vector<Eigen::VectorXd>& w, const DiffDriveLimits& base) {
  double t = 0, t_lin = 0, t_rot = 0;
  for (size_t k = 1; k < w.size(); ++k)
    t += BaseSegmentDuration(w[k - 1], w[k], base, &t_lin, &t_rot);
  return t;
}

// When no diff-drive way along the planned segment a → b is free (DiffDriveAlong): rotate–drive–
// rotate moves through one intermediate pose, drawn (seeded by the planner's seed and the segment)
// in the box of the two ends grown by 0.5 m (within the joint limits), at any yaw; the fastest way
// of those found in kDiffDriveDraws draws. Empty when none is.
std::vector<Eigen::VectorXd> DiffDriveVia(const CollisionChecker& checker,
                                          const RobotLimits& limits, const Eigen::VectorXd& a,
                                          const Eigen::VectorXd& b, const MotionOptions& options) {
  uint64_t seed = DeriveSeed(options.path.seed, "diff-drive via");
  for (int i = 0; i < 3; ++i) {
    seed = DeriveSeed(seed, static_cast<uint64_t>(std::llround(a[i] * 1e6)));
    seed = DeriveSeed(seed, static_cast<uint64_t>(std::llround(b[i] * 1e6)));
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::VectorXd> best;
  double best_s = std::numeric_limits<double>::infinity();
  for (int draw = 0; draw < kDiffDriveDraws; ++draw) {
    Eigen::VectorXd m = a;
    for (int i = 0; i < 2; ++i) {
      const double lo = std::max(std::min(a[i], b[i]) - 0.5, limits.lower[i]);
      const double hi = std::min(std::max(a[i], b[i]) + 0.5, limits.upper[i]);
      m[i] = lo + (hi - lo) * unit(rng);
    }
    m[2] = a[2] + M_PI * (2.0 * unit(rng) - 1.0);
    // No faster than the best so far even if free, or not free where it stands: the next draw.
    if (BaseMoveTime(a, m, options.base) + BaseMoveTime(m, b, options.base) >= best_s ||
        !checker.IsFreeWithMargin(m, options.path.margin_m))
      continue;
    std::vector<Eigen::VectorXd> w = DiffDriveAlong(checker, a, m, options, 1);
    if (w.empty()) continue;
    const std::vector<Eigen::VectorXd> rest = DiffDriveAlong(checker, w.back(), b, options, 1);
    if (rest.empty()) continue;
    w.insert(w.end(), rest.begin() + 1, rest.end());
    const double t = BaseWaypointsDuration(w, options.base);
    if (t < best_s) {
      best_s = t;
      best = std::move(w);
    }
  }
  return best;
}

}  // namespace

std::vector<Eigen::VectorXd> DiffDriveWaypoints(const CollisionChecker& checker,
                                                const RobotLimits& limits, const Eigen::VectorXd& a,
                                                const Eigen::VectorXd& b,
                                                const MotionOptions& options) {
  std::vector<Eigen::VectorXd> w = DiffDriveAlong(checker, a, b, options, kDiffDriveHalvings);
  return w.empty() ? DiffDriveVia(checker, limits, a, b, options) : w;
}

namespace {

// The base leg from `from` to `to` (arm folded): rotate–drive–rotate when its segments are free,
// else a planned detour in (x, y, yaw) driven segment by segment as rotate–drive–rotate.
std::vector<Eigen::VectorXd> BaseWaypoints(const CollisionChecker& checker,
                                           const RobotLimits& limits, const Eigen::VectorXd& from,
                                           const Eigen::VectorXd& to, const MotionOptions& options,
                                           PathResult* status) {
  std::vector<Eigen::VectorXd> waypoints = RotateDriveRotate(from, to, options.base);
  status->status = PathStatus::kStraight;
  if (StraightBaseMoveIsFree(checker, from, to, options, &status->blocking)) return waypoints;
  const CollisionPair blocking = status->blocking;
  if (options.floor) {
    // The floor path around the blocking geometry, if every segment passes the planning checks.
    const FloorPath fp = options.floor->Path(from.head<3>(), to.head<3>());
    if (fp.found && !fp.straight) {
      std::vector<Eigen::VectorXd> w;
      bool ok = true;
      for (const Eigen::Vector3d& b : fp.waypoints) {
        Eigen::VectorXd q = from;
        q.head<3>() = b;
        if (!w.empty() && !SegmentIsFree(checker, w.back(), q, options.path)) {
          ok = false;
          break;
        }
        w.push_back(q);
      }
      if (ok) {
        status->status = PathStatus::kPlanned;
        return w;
      }
    }
  }
  PathResult path =
      PlanPath(checker, from, to, {0, 1, 2}, limits.lower, limits.upper, options.path);
  status->status = path.status;
  status->blocking = path.ok() ? blocking : path.blocking;
  if (!path.ok()) return waypoints;
  // Each planned segment driven as a diff-drive base drives (DiffDriveAlong: rotate–drive–rotate
  // moves, through points of the segment where the direct one is blocked). Where none is free the
  // planned path itself is kept (turning while driving, which only a holonomic base can do) and
  // reported (kNotDrivable).
  std::vector<Eigen::VectorXd> rdr{path.waypoints.front()};
  for (size_t i = 1; i < path.waypoints.size(); ++i) {
    const std::vector<Eigen::VectorXd> seg =
        DiffDriveWaypoints(checker, limits, rdr.back(), path.waypoints[i], options);
    if (seg.empty()) {
      status->status = PathStatus::kNotDrivable;
      return path.waypoints;
    }
    rdr.insert(rdr.end(), seg.begin() + 1, seg.end());
  }
  return rdr;
}

}  // namespace

double BaseLegDuration(const CollisionChecker& checker, const RobotLimits& limits,
                       const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                       const MotionOptions& options) {
  PathResult status;
  const std::vector<Eigen::VectorXd> w = BaseWaypoints(checker, limits, from, to, options, &status);
  const std::vector<TrajectoryPoint> ref = BaseReference(w, options.base, options.timing.dt_s);
  return ref.empty() ? 0.0 : ref.back().t_s;
}

TourMotion PlanTourMotion(const CollisionChecker& checker, const RobotLimits& limits,
                          const Eigen::VectorXd& fold, const std::vector<TourStop>& stops,
                          const MotionOptions& options) {
  TourMotion tour;
  if (stops.size() < 2) return tour;
  const Eigen::Index n = stops.front().q.size();
  const int nb = limits.num_base_dofs;
  MANITOUR_DEMAND(limits.lower.size() == n && limits.upper.size() == n &&
                  limits.v_max.size() == n && limits.a_max.size() == n && fold.size() == n);
  const std::vector<int> joints = JointIndices(n, nb);
  Eigen::VectorXd v_joint, a_joint;
  JointMoveLimits(limits, &v_joint, &a_joint);
  const bool verify = options.verify_margin_m >= 0;

  // The fold path the costs assumed for a fold (from `vertex`) or unfold (into `vertex`) leg, at
  // the leg's base, ending exactly at its ends; empty when there is none.
  auto assumed_fold_path = [&](LegKind kind, int vertex, const Eigen::VectorXd& from,
                               const Eigen::VectorXd& to) {
    std::vector<Eigen::VectorXd> w;
    if (!options.fold_paths || vertex < 0 || (kind != LegKind::kFold && kind != LegKind::kUnfold))
      return w;
    const std::vector<Eigen::VectorXd>* stored = options.fold_paths->FoldPath(vertex);
    if (!stored || stored->size() < 3) return w;
    w = *stored;
    if (kind == LegKind::kUnfold) std::reverse(w.begin(), w.end());
    for (Eigen::VectorXd& q : w) q.head(nb) = from.head(nb);
    w.front() = from;
    w.back() = to;
    return w;
  };
  // The arm move the costs assumed from vertex u to v (a blocked straight move gone round through
  // via configurations), at the leg's base, ending exactly at its ends; empty when there is none.
  auto assumed_arm_path = [&](int u, int v, const Eigen::VectorXd& from,
                              const Eigen::VectorXd& to) {
    std::vector<Eigen::VectorXd> w;
    if (!options.fold_paths || u < 0 || v < 0) return w;
    std::vector<Eigen::VectorXd> via = options.fold_paths->ArmVia(u, v);
    if (via.empty()) return w;
    w.push_back(from);
    for (Eigen::VectorXd& q : via) {
      if (q.size() != from.size()) return std::vector<Eigen::VectorXd>{};
      q.head(nb) = from.head(nb);
      w.push_back(std::move(q));
    }
    w.push_back(to);
    return w;
  };
  // Plans one leg with `o`, re-planning with a doubled margin while its reference fails the
  // dense check; a leg still not clean (or without a path) is kept and reported.
  auto add_leg = [&](LegKind kind, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                     const TourStop* target, int from_vertex, int fold_vertex) {
    MotionOptions o = options;
    Leg kept;  // the last leg with a path that failed the check
    CollisionPair kept_pair;
    for (int attempt = 0;; ++attempt) {
      PathResult path;
      if (kind == LegKind::kBase) {
        path.waypoints = BaseWaypoints(checker, limits, from, to, o, &path);
      } else {
        // A blocked fold or unfold move drives the fold path it was costed with (first attempt;
        // without one, PlanPath below checks the straight move itself).
        if (attempt == 0 && kind != LegKind::kArm) {
          std::vector<Eigen::VectorXd> costed = assumed_fold_path(kind, fold_vertex, from, to);
          if (!costed.empty() && !SegmentIsFree(checker, from, to, o.path)) {
            path.status = PathStatus::kPlanned;
            path.waypoints = std::move(costed);
          }
        }
        if (path.waypoints.empty()) {
          path = PlanPath(checker, from, to, joints, limits.lower, limits.upper, o.path);
          if (!path.ok()) path.waypoints = {from, to};
          // A blocked arm move: the route the costs assumed when it is the faster one (the dense
          // check below decides whether it is clean).
          std::vector<Eigen::VectorXd> assumed;
          if (attempt == 0 && kind == LegKind::kArm && target &&
              path.status != PathStatus::kStraight)
            assumed = assumed_arm_path(from_vertex, target->vertex, from, to);
          if (!assumed.empty() &&
              (!path.ok() || PathDuration(assumed, v_joint, a_joint) <
                                 PathDuration(path.waypoints, v_joint, a_joint))) {
            path.status = PathStatus::kPlanned;
            path.waypoints = std::move(assumed);
          }
        }
      }
      auto points = kind == LegKind::kBase
                        ? BaseReference(path.waypoints, o.base, o.timing.dt_s)
                        : TimeParametrize(path.waypoints, v_joint, a_joint, o.timing);
      Leg leg = MakeLeg(kind, std::move(path.waypoints), std::move(points), target, from_vertex);
      const int index = static_cast<int>(tour.legs.size());
      // A base path a diff-drive base cannot drive is checked like the others, then reported.
      const bool not_drivable = path.status == PathStatus::kNotDrivable;
      if (!path.ok() && !not_drivable) {
        if (attempt == 0) {
          tour.failures.push_back({index, kind, from, to, path.status, path.blocking});
          tour.legs.push_back(std::move(leg));
        } else {  // no path with the larger margin: the previous one, reported
          tour.failures.push_back({index, kind, from, to, PathStatus::kNotClean, kept_pair});
          tour.legs.push_back(std::move(kept));
        }
        return;
      }
      const TrajectoryCheck check = verify ? VerifyLeg(checker, leg, options) : TrajectoryCheck{};
      if (check.clean || attempt >= options.replan_attempts) {
        if (!check.clean)
          tour.failures.push_back({index, kind, from, to, PathStatus::kNotClean, check.pair});
        else if (not_drivable)
          tour.failures.push_back({index, kind, from, to, PathStatus::kNotDrivable, {}});
        tour.replanned_legs += attempt > 0;
        tour.legs.push_back(std::move(leg));
        return;
      }
      kept = std::move(leg);
      kept_pair = check.pair;
      o.path.margin_m = 2 * std::max(o.path.margin_m, 0.005);
    }
  };

  Eigen::VectorXd current = stops.front().q;
  for (size_t k = 1; k < stops.size(); ++k) {
    const TourStop& next = stops[k];
    MANITOUR_DEMAND(next.q.size() == n);
    Eigen::VectorXd goal = next.q;
    const int from_vertex = stops[k - 1].vertex;
    if (nb > 0) goal[2] = current[2] + WrapAngle(goal[2] - current[2]);  // unwrap the yaw
    if (SameBase(current, goal, nb, options)) {
      goal.head(nb) = current.head(nb);
      add_leg(LegKind::kArm, current, goal, &next, from_vertex, -1);
    } else {
      // Fold at the current base, drive with the arm folded, unfold at the next base.
      Eigen::VectorXd folded_here = current;
      folded_here.tail(n - nb) = fold.tail(n - nb);
      Eigen::VectorXd folded_there = folded_here;
      folded_there.head(nb) = goal.head(nb);
      add_leg(LegKind::kFold, current, folded_here, nullptr, from_vertex, from_vertex);
      add_leg(LegKind::kBase, folded_here, folded_there, nullptr, from_vertex, -1);
      const Eigen::VectorXd arrived = tour.legs.back().points.back().q;
      goal.head(nb) = arrived.head(nb);
      add_leg(LegKind::kUnfold, arrived, goal, &next, from_vertex, next.vertex);
    }
    current = tour.legs.back().points.back().q;
  }
  for (const Leg& leg : tour.legs) tour.predicted_s += leg.predicted_s;
  return tour;
}

}  // namespace manitour::motion
