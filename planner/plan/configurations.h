#pragma once
/// @file
/// Configuration generation (thesis §5.4, DESIGN.md steps 2–6): ISODATA on the tasks, fictitious
/// tasks projected on the part's surface, base candidates from whole-body IK in front of each
/// fictitious task, then fixed-base IK of every real task from every base candidate (the GTSP
/// vertices). Tasks still unreached are clustered again (round 2), then served by the naive method
/// (round 3). The naive method alone (§5.1) generates base candidates on every real task.

#include <map>
#include <string>
#include <vector>

#include "planner/common/collision_checker.h"
#include "planner/ik/ik_types.h"
#include "planner/plan/plan.h"
#include "planner/robot/robot_model.h"
#include "planner/surface/bvh.h"
#include "planner/surface/projection.h"
#include "planner/tasks/isodata.h"

namespace manitour::plan {

struct ConfigGenOptions {
  Method method = Method::kClustered;  ///< kClustered (and kTwoStage) or kNaive
  uint64_t seed = 1;
  int threads = 0;   ///< IK workers, 0 = all cores
  int n_config = 2;  ///< base candidates kept per fictitious (or, naive, real) task, ≥ 1
  /// Clustered rounds draw n_config × oversample whole-body solutions per fictitious task and keep
  /// the n_config whose base reaches the most real tasks (whole-body IK does not know that the base
  /// should serve the whole cluster, §7.2.3). 1 keeps the first n_config found. Default 4.
  int oversample = 8;
  int ik_branches = 1;  ///< fixed-base solutions kept per (base candidate, task), ≥ 1
  ik::TargetKind target_kind = ik::TargetKind::kAxis;
  double standoff_m = 0.05;
  /// When set (num_q values), a full configuration whose non-base part is the fold (tuck) pose:
  /// the robot drives with its arm folded, so a base candidate whose folded configuration is not
  /// clear of everything is dropped (it could be reached only through a collision).
  Eigen::VectorXd fold;
  /// Clearance (m) a configuration must keep from everything (the motion planner's margin, so that
  /// every task configuration is a valid start and goal of a motion), ≥ 0.
  double clearance_m = 0.01;
  tasks::IsodataOptions isodata;  ///< its seed is replaced by one derived from `seed`
  surface::ProjectionOptions projection;
  /// Whole-body IK (base candidates): options; its collision checker is set by the generator.
  ik::IkOptions whole_body_ik;
  /// Fixed-base IK (reachability); fewer restarts, since most far (base, task) pairs fail.
  ik::IkOptions fixed_base_ik;
  /// Base region radii (m) around the floor projection of the tool goal, and its sector half-angle.
  double base_r_min_m = 0.35;
  double base_r_max_m = 0.8;
  double base_sector_rad = 0.8;
  /// (base, task) pairs whose tool goal is farther than the chain's reach bound plus this (m) from
  /// the first arm joint are not tried (they cannot succeed).
  double reach_slack_m = 0.05;
};

struct ConfigGenResult {
  std::vector<tasks::Task> fictitious;  ///< world frame
  std::vector<BaseCandidate> bases;
  std::vector<Configuration> configurations;  ///< the GTSP vertices (no start)
  std::vector<UnreachedTask> unreached;
  int ik_solves = 0;
  int unfoldable_bases = 0;  ///< whole-body solutions dropped: their folded configuration collides
  int rounds = 0;            ///< rounds that generated bases (1–3)
  std::map<std::string, double> time_s;  ///< "clustering", "fictitious", "bases", "reachability"
};

/// Runs the generation. `part` may be null (fictitious tasks are then the raw centroids).
ConfigGenResult GenerateConfigurations(const robot::RobotModel& model,
                                       const CollisionChecker& checker,
                                       const std::vector<tasks::Task>& tasks,
                                       const surface::Bvh* part, const ConfigGenOptions& options);

/// An upper bound (m) on the distance from the first non-base joint's origin to the tool frame over
/// all configurations: the sum of the chain's link offsets, prismatic travels and the tool offset.
double ReachBound(const robot::RobotModel& model);

}  // namespace manitour::plan
