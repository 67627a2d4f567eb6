#pragma once
/// @file
/// Inverse kinematics of a RobotModel (issue 4; thesis §5.4): fixed-base (the chain joints after
/// the virtual base, e.g. the TIAGo's torso + arm, 8 DOF) and whole-body (base x, y, yaw + the
/// rest, 11 DOF, with the base kept inside a BaseRegion). Damped least squares /
/// Levenberg–Marquardt on the analytic Jacobian with the preferred posture in the task's null
/// space, exact joint limits (the step is clamped), seeded random restarts, collision-aware
/// acceptance.
///
/// A Solver holds scratch memory: use one per thread (SolveBatch does). Results depend only on the
/// inputs and the rng state, never on timing (unless time_budget_s is set).

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "planner/ik/ik_types.h"
#include "planner/robot/kinematics.h"
#include "planner/robot/robot_model.h"

namespace manitour::ik {

class Solver {
 public:
  /// `model` must outlive the solver. @throws InputError if the options are invalid.
  explicit Solver(const robot::RobotModel& model, IkOptions options = {});

  const IkOptions& options() const { return options_; }
  const robot::RobotModel& model() const { return *model_; }

  /// Fixed base at (x, y, yaw) = `base` (ignored for a fixed_base model). The first attempt starts
  /// from the preferred posture, the others from random configurations drawn with `rng`.
  IkResult SolveFixedBase(const Eigen::Vector3d& base, const Target& target, std::mt19937_64& rng);
  /// Fixed base at q_start's base entries; the first attempt starts from q_start (num_q values).
  IkResult SolveFixedBase(const Target& target, const Eigen::Ref<const Eigen::VectorXd>& q_start,
                          std::mt19937_64& rng);

  /// Whole body: the base moves inside `region` (enforced exactly). The first attempt starts from
  /// the region's middle with the preferred posture, the others from random bases and postures.
  /// Requires a model with the virtual base.
  IkResult SolveWholeBody(const Target& target, const BaseRegion& region, std::mt19937_64& rng);

  /// Up to `count` converged (and collision-free when checking) solutions that are distinct
  /// (options.distinct_threshold), spending at most options.max_attempts attempts in total. Empty
  /// when none; then `failure`, when not null, receives the failed result (status, best attempt,
  /// rejected collisions). `region` null = fixed base at `base`.
  std::vector<IkResult> SolveMany(const Target& target, const Eigen::Vector3d& base,
                                  const BaseRegion* region, int count, std::mt19937_64& rng,
                                  IkResult* failure = nullptr);

 private:
  struct Attempt;
  IkResult Run(const Target& target, const Eigen::Vector3d& base, const BaseRegion* region,
               const Eigen::VectorXd* q_first, int count, std::vector<IkResult>* many,
               std::mt19937_64& rng);
  bool Iterate(const Target& target, const BaseRegion* region, Eigen::Ref<Eigen::VectorXd> u,
               const Eigen::Vector3d& base, Attempt* attempt);

  const robot::RobotModel* model_;
  IkOptions options_;
  Eigen::VectorXd preferred_;
  Eigen::VectorXd lower_, upper_;
  Eigen::VectorXd lo_u_, hi_u_;  // bounds of the IK variables of the current solve
  robot::KinematicsData data_;
};

/// One (base, task) query of a batch.
struct IkQuery {
  Target target;
  /// Fixed base: (x, y, yaw). Ignored when `region` is set.
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  bool whole_body = false;  ///< true: use `region`
  BaseRegion region;
  int num_solutions = 1;  ///< > 1: SolveMany
};

/// Solves every query in parallel (TBB, `num_threads` workers, 0 = all cores). Query i uses an
/// std::mt19937_64 seeded with DeriveSeed(seed, i), so the results do not depend on the thread
/// count. Returns, per query, the solutions found: for num_solutions == 1 exactly one IkResult
/// (check its status); for more, the distinct converged solutions, or, when there is none, one
/// IkResult with the failure (check ok()).
std::vector<std::vector<IkResult>> SolveBatch(const robot::RobotModel& model,
                                              const IkOptions& options,
                                              const std::vector<IkQuery>& queries, uint64_t seed,
                                              int num_threads = 0);

/// Tool-pose residual of configuration `q` against `target`: position error (m) and rotation error
/// (rad; the angle between tool X and the approach for kAxis).
void Residual(const robot::RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
              const Target& target, robot::KinematicsData* data, double* position_error_m,
              double* rotation_error_rad);

}  // namespace manitour::ik
