#pragma once
/// @file
/// Collision-free joint-space paths for a subset of the configuration (the torso + arm at a fixed
/// base stop, or the base with the arm folded), with OMPL 1.5's RRTConnect and path simplification.
/// The straight segment is used when it is free (the common case for neighbouring tasks).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/common/collision_checker.h"
#include "planner/motion/swept_check.h"

namespace manitour::motion {

struct PathPlannerOptions {
  /// Clearance (m) every configuration on the path must keep, ≥ 0; default 0.01. Paths tracked by a
  /// PD servo cut corners, so plan with a margin (DESIGN.md).
  double margin_m = 0.01;
  /// Largest joint step (rad or m) between two checked configurations on a segment, > 0; default
  /// 0.02.
  double check_step = 0.02;
  /// Per coordinate of q, how far (m) a robot point moves per unit of that coordinate at most
  /// (LeverArms of the model). When set, segments are also checked so that no point of the robot
  /// moves more than sweep_step_m between two checked configurations. Empty: check_step alone.
  Eigen::VectorXd lever_arm_m;
  /// Largest motion (m) of any robot point between two checks, ≥ 0; 0 means margin_m / 2, so that
  /// a checked path keeps at least margin_m / 2 + margin_m / 4 everywhere. Default 0.
  double sweep_step_m = 0.0;
  /// RRTConnect iterations before giving up, > 0; default 20000. Reproducible runs stop on counts.
  int max_iterations = 20000;
  /// Safety cap on the planning thread's CPU time (s), > 0; default 5. Only hit in pathological
  /// cases; counted in CPU time so that a loaded machine plans the same paths.
  double max_time_s = 5.0;
  /// Shortcutting and vertex-reduction steps after planning, ≥ 0; default 200.
  int simplify_steps = 200;
  /// When nonzero, every planning problem is seeded from this seed, its start, goal and moving
  /// coordinates: the same problem gives the same path whatever was planned before in the
  /// process or concurrently (the sampler, planner and simplifier get their own generators, seeded
  /// from the problem; no global state, so seeded calls run in parallel).
  /// 0: OMPL's process-wide sequence (SeedMotionPlanning). Default 0.
  uint64_t seed = 0;

  /// The resolution of segment checks these options ask for.
  SweepResolution resolution() const;
};

enum class PathStatus {
  kStraight,          ///< the straight segment is free
  kPlanned,           ///< RRTConnect found a path (simplified)
  kStartInCollision,  ///< the start configuration is not free
  kGoalInCollision,   ///< the goal configuration is not free
  kNoPath,            ///< no path within the iteration budget
  kNotClean,          ///< a path, but its time-parametrised reference fails the dense check
  kNotDrivable,       ///< a base path a diff-drive base cannot drive (it turns while driving)
};
const char* ToString(PathStatus status);

struct PathResult {
  PathStatus status = PathStatus::kNoPath;
  std::vector<Eigen::VectorXd> waypoints;  ///< full configurations, first = start, last = goal
  CollisionPair blocking;                  ///< the colliding pair for the collision statuses
  int iterations = 0;
  bool ok() const { return status == PathStatus::kStraight || status == PathStatus::kPlanned; }
};

/// True if every configuration on the straight segment a→b, sampled with `check_step`, is free with
/// `margin_m`. On failure `pair` (if not null) receives the first colliding pair.
bool SegmentIsFree(const CollisionChecker& checker, const Eigen::VectorXd& a,
                   const Eigen::VectorXd& b, double check_step, double margin_m,
                   CollisionPair* pair = nullptr);

/// The same at the options' resolution (joint step and, with lever arms, sweep step) and margin.
bool SegmentIsFree(const CollisionChecker& checker, const Eigen::VectorXd& a,
                   const Eigen::VectorXd& b, const PathPlannerOptions& options,
                   CollisionPair* pair = nullptr);

/// Plans from `q_start` to `q_goal` moving only the coordinates in `moving` (indices into q) within
/// [lower, upper]; the other coordinates stay at their value in q_start (they must equal q_goal's).
/// Reproducible: set options.seed (each problem seeded by itself; safe to call from several
/// threads at once), or call SeedMotionPlanning() once before the first call (one sequence for the
/// process, which then depends on the order of the calls).
PathResult PlanPath(const CollisionChecker& checker, const Eigen::VectorXd& q_start,
                    const Eigen::VectorXd& q_goal, const std::vector<int>& moving,
                    const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                    const PathPlannerOptions& options = {});

/// Seeds OMPL's global random generator (ompl::RNG::setSeed) and silences its console output. OMPL
/// accepts one seed per process: later calls with another seed are ignored (and return false).
bool SeedMotionPlanning(uint64_t seed);

}  // namespace manitour::motion
