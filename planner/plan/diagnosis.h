#pragma once
/// @file
/// Reasons that diagnose (issue 11): why a task is unreached, over every base candidate and IK
/// attempt, with the evidence (planner/plan/plan.h UnreachedTask), and the one-line summaries a
/// user reads on stderr with the fix they can make ("every solution puts gripper_left_finger_link
/// into the part: raise tool.standoff to ≥ 0.10 m").
///
/// The configuration generator (configurations.h) feeds a TaskEvidence per task with every failed
/// IK solve (fixed-base from each base candidate, whole-body around the task) and every pair it did
/// not try because it was out of reach; Diagnose picks the dominant cause. Collisions dominate: a
/// solution existed and something was in its way. Then joint limits: the best attempts came close
/// with a joint pinned at a limit. Otherwise the goal was out of reach, and the evidence compares
/// the nearest base tried with the arm's reach.

#include <Eigen/Core>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "planner/common/collision_checker.h"
#include "planner/ik/ik_types.h"
#include "planner/plan/plan.h"
#include "planner/robot/robot_model.h"

namespace manitour::plan {

/// What the IK of one task ran into.
struct TaskEvidence {
  struct Pair {
    int count = 0;           ///< converged IK attempts rejected with this pair
    Eigen::VectorXd q_last;  ///< the last such configuration (for the standoff probe)
  };
  int solves = 0;             ///< failed IK solves counted (fixed-base and whole-body)
  int skipped = 0;            ///< (base, task) pairs not tried: beyond the reach bound
  int not_converged = 0;      ///< failed solves that missed the goal without a collision
  std::map<int, int> pinned;  ///< q index of a joint at its limit in a near miss → solves
  double nearest_m = std::numeric_limits<double>::infinity();  ///< first arm joint → goal, min
  /// Rejections by pair, the two body names in alphabetical order.
  std::map<std::pair<std::string, std::string>, Pair> collisions;

  /// A failed solve (`r` not ok) from a base whose first arm joint is `distance_m` from the goal.
  void AddFailure(const ik::IkResult& r, double distance_m);
  /// A (base, task) pair not tried: its goal is `distance_m` from the base's first arm joint.
  void AddSkipped(double distance_m);
};

/// The dominant cause of an unreached task, with its evidence and one-line reason
/// (`standoff_needed_m` is left NaN: see ProbeStandoff). `reach_m` is the arm's reach bound,
/// `clearance_m` the clearance the IK solutions were checked with (for the wording). Robot links
/// are told from the world's bodies by the names of `model`'s links.
UnreachedTask Diagnose(int task, const TaskEvidence& evidence, const robot::RobotModel& model,
                       double reach_m, double clearance_m);

/// Backs the rejected configuration `q_rejected` off along the approach: re-solves `target` with
/// its standoff raised by `step_m`, 2·`step_m`, … up to `max_extra_m` (one IK attempt each,
/// warm-started from the previous solution), and returns the first standoff (m, tool frame) at
/// which the solution is free by `checker`; NaN if none. `ik_options` (its checker is ignored)
/// bounds each attempt.
double ProbeStandoff(const robot::RobotModel& model, const CollisionChecker& checker,
                     const ik::IkOptions& ik_options, const ik::Target& target,
                     const Eigen::VectorXd& q_rejected, double step_m = 0.01,
                     double max_extra_m = 0.3);

/// Summary lines (no newline) for the causes that `min_tasks` or more unreached tasks share, each
/// with the fix a user can make. `scene_standoff_m` is the scene's tool.standoff (of the working
/// point), so that a suggested standoff is in the scene's terms. Empty when no cause is shared.
std::vector<std::string> UnreachedSummary(const Plan& plan, double scene_standoff_m,
                                          int min_tasks = 3);

/// Prints UnreachedSummary to `out`, one line each, prefixed "manitour: ".
void PrintUnreachedSummary(const Plan& plan, double scene_standoff_m, std::FILE* out = stderr);

}  // namespace manitour::plan
