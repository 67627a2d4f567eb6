#pragma once
/// @file
/// A complete plan (DESIGN.md steps 1–9): what `manitour plan` computes and writes as plan.json,
/// and what `manitour replay` reads. Plain data; see plan_io.h for the JSON schema.

#include <Eigen/Core>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "planner/common/trajectory.h"
#include "planner/motion/tour_motion.h"
#include "planner/tasks/task.h"

namespace manitour::plan {

/// How the configurations were generated (§5.1, §5.4) or the tour chosen (two-stage baseline).
enum class Method {
  kClustered,  ///< ISODATA → fictitious tasks → base candidates (two rounds, then naive)
  kNaive,      ///< n_config base candidates per real task
  kTwoStage,   ///< RoboTSP-style: task order by a TSP in T-space, then configurations
};
const char* ToString(Method method);
/// @throws InputError naming `field` for an unknown name.
Method MethodFromString(const std::string& name, const std::string& field = "--method");

/// A base pose from which the arm tries every task (§5.4).
struct BaseCandidate {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  ///< x (m), y (m), yaw (rad)
  int round = 1;        ///< 1, 2: clustering rounds; 3: naive fallback (or the naive method)
  int fictitious = -1;  ///< index into Plan::fictitious_tasks, -1 if from a real task
  int task = -1;        ///< index into Plan::tasks when generated on a real task (naive)
  Eigen::VectorXd q;    ///< the whole-body IK solution that produced it
};

/// A GTSP vertex: one configuration reaching one task from one base candidate (§4.2).
struct Configuration {
  Eigen::VectorXd q;  ///< full configuration
  int task = -1;      ///< index into Plan::tasks; -1 for the start configuration
  int base = -1;      ///< index into Plan::base_candidates; -1 for the start configuration
};

/// The dominant reason why no configuration reaches a task, over every base candidate and IK
/// attempt (issue 11; planner/plan/diagnosis.h). Collisions dominate (an IK solution existed), then
/// joint limits (the best attempts came within 1 cm with a joint at its limit), then the reach.
enum class UnreachedCause {
  kOutOfReach,         ///< no IK solution: the goal is beyond the arm's reach (or its approach is)
  kJointLimits,        ///< the best attempts were stopped by a joint limit (`link` names the joint)
  kSelfCollision,      ///< every solution collides the robot with itself (`link` with `other`)
  kPartCollision,      ///< solutions put the robot link `link` into the part (`other` = "part")
  kObstacleCollision,  ///< solutions put `link` into an obstacle or the floor (`other`)
};
const char* ToString(UnreachedCause cause);
/// @throws InputError naming `field` for an unknown name.
UnreachedCause UnreachedCauseFromString(const std::string& name, const std::string& field);

/// A task the plan does not cover, why, and the evidence.
struct UnreachedTask {
  int task = -1;
  std::string reason;  ///< one line for people, with the evidence (e.g. the distances, the links)
  UnreachedCause cause = UnreachedCause::kOutOfReach;
  std::string link;   ///< collisions: the robot link; joint limits: the joint; else empty
  std::string other;  ///< collisions: the other body (a robot link, "part", an obstacle, "floor")
  int count = 0;      ///< collisions: rejected IK solutions with this pair; limits: solves pinned
  int total = 0;      ///< collisions: rejected IK solutions of the task, any pair; else IK solves
  /// Out of reach: distance (m) from the nearest base tried (its first arm joint) to the tool-frame
  /// goal, and the arm's reach bound (m, ReachBound). NaN when not applicable.
  double distance_m = std::numeric_limits<double>::quiet_NaN();
  double reach_m = std::numeric_limits<double>::quiet_NaN();
  /// A tool link in the part or an obstacle: the tool-frame standoff (m, as Plan::standoff_m) at
  /// which the rejected solution, backed off along the approach, was free; NaN if none up to +0.3
  /// m.
  double standoff_needed_m = std::numeric_limits<double>::quiet_NaN();
};

/// One step of the tour: the configuration performing a task (or the start, first and last).
struct TourStep {
  int vertex = -1;              ///< index into Plan::configurations
  int task = -1;                ///< index into Plan::tasks, -1 for the start
  int base_stop = 0;            ///< index of the base stop along the tour (0 = the start's base)
  double predicted_cost_s = 0;  ///< C-space metric from the previous step (0 for the first)
};

/// Counts and timings, the `--json` summary of `manitour plan`.
struct PlanStats {
  int tasks = 0;
  int fictitious_tasks = 0;
  int base_candidates = 0;
  int configurations = 0;  ///< GTSP vertices, without the start
  int base_stops = 0;      ///< distinct bases along the tour, without the start's
  int ik_solves = 0;
  double tour_cost_s = 0;     ///< GTSP tour cost (C-space metric)
  bool tour_optimal = false;  ///< proved optimal by the exact GTSP solver
  double motion_time_s = 0;   ///< predicted duration of the time-parametrised motions
  /// GTSP re-solves in motion feedback (PlannerOptions::motion_feedback_rounds; the lazy ones
  /// after unchecked blocked arm moves or stops costed on the way included), and the arcs whose
  /// cost became their planned duration. part_aware["lazy_resolves"] counts every re-solve after
  /// lazily costed arcs: those of motion feedback and those before it, when the first tours
  /// reached base stops not costed yet (PartAwareCostOptions::lazy_stops).
  int motion_feedback_rounds = 0;
  int motion_feedback_arcs = 0;
  /// Arcs (and fold moves) re-costed in the last feedback round; 0 = converged (nothing new was
  /// found on the last tour evaluated, or the re-solve found nothing better than the kept tour).
  /// 0 when feedback did not run.
  int motion_feedback_last_new_arcs = 0;
  std::map<std::string, double> time_s;  ///< per stage ("clustering", "bases", …) and "total"
  /// What the part-aware cost found (PartAwareCostStats's counts: "blocked_folds",
  /// "planned_folds", "checked_arm_moves", "blocked_arm_moves", "via_arm_moves", …).
  std::map<std::string, int> part_aware;
  /// A GTSP solve stopped on its time cap (PlannerOptions::gtsp.time_limit_s) instead of its
  /// iteration budget: the tour then depends on the machine's speed.
  bool gtsp_hit_time_limit = false;
  /// The caller's stop condition fired (PlanControl::stop) in stage `interrupted_in`.
  bool interrupted = false;
  std::string interrupted_in;
};

struct Plan {
  std::string scene_file;
  uint64_t seed = 1;
  Method method = Method::kClustered;
  std::string options_json;                   ///< resolved options, as a JSON object text
  std::vector<std::string> joint_names;       ///< q order
  std::vector<tasks::Task> tasks;             ///< in the world frame
  std::vector<tasks::Task> fictitious_tasks;  ///< in the world frame
  std::vector<BaseCandidate> base_candidates;
  std::vector<Configuration> configurations;  ///< vertex 0 is the start configuration
  std::vector<TourStep> tour;                 ///< start, every reached task once, start
  std::vector<UnreachedTask> unreached;
  motion::RobotLimits limits;
  motion::MotionOptions motion;
  Eigen::VectorXd fold;
  std::vector<Leg> legs;  ///< the motions, in tour order
  std::vector<motion::LegFailure> motion_failures;
  double standoff_m = 0.05;
  PlanStats stats;

  /// False when planning stopped before it had a tour (PlanControl::stop): nothing to replay.
  bool complete() const { return !tour.empty(); }
};

}  // namespace manitour::plan
