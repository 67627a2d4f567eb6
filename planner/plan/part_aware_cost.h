#pragma once
/// @file
/// The GTSP's arc cost with the way around the part and the obstacles (issue 11, part 4): the base
/// moves before the solve, the fold and arm moves of each base stop when a tour first uses the
/// stop (lazy_stops; until then they cost the metric, a lower bound, and the planner re-solves
/// once they are costed). It is the C-space metric (cspace_metric.h) except where a straight move
/// is blocked — checked in the CollisionChecker, the geometry the motions are planned in:
///  - fold and unfold moves: every vertex's move to the fold pose is checked; a blocked one costs
///    the duration of its fold path (planned both ways, or joined onto a path planned for another
///    configuration of its stop, then tightened), which the tour motion then drives both ways, so
///    a base change costs fold(u) + k_config · base(u, v) + fold(v) with the folds the robot makes;
///  - base moves: a blocked straight drive costs the floor path around the blocking geometry
///    (planner/motion/floor_paths.h), which the tour motion then drives;
///  - arm moves on one base stop: the straight moves from every vertex to its nearest vertices on
///    the same stop are checked; a blocked one goes round through a via configuration or costs the
///    shortest route through the stop's roadmap (the stop's configurations and its fold pose,
///    joined by the checked free moves and the vias), which the tour motion drives when it beats
///    its own planned path.
/// Where nothing is blocked the cost is the metric's, exactly (the pylon's optimality proof holds
/// for the same costs). Motion feedback then corrects what is left.

#include <Eigen/Core>
#include <memory>
#include <unordered_map>
#include <vector>

#include "planner/common/collision_checker.h"
#include "planner/motion/floor_paths.h"
#include "planner/motion/tour_motion.h"
#include "planner/plan/cspace_metric.h"
#include "planner/plan/plan.h"

namespace manitour::plan {

struct PartAwareCostOptions {
  /// Floor paths around blocked straight drives (false: the metric's straight base term).
  bool floor_paths = true;
  /// Plan the fold moves whose straight line is blocked (false: the metric's fold term).
  bool fold_paths = true;
  /// RRTConnect iterations per planned fold move, > 0. Default 2000.
  int fold_iterations = 2000;
  /// A planned fold move is planned both ways (to the fold pose and from it, two seeded problems)
  /// and the faster path kept: the tour motion folds along it and unfolds along it reversed, so
  /// both legs cost what they take. Default true.
  bool fold_both_ways = true;
  /// A blocked fold move first tries straight moves onto this many nearest waypoints of the fold
  /// paths already planned on its base stop, ≥ 0 (0: plan every blocked fold). Default 4.
  int fold_anchor_tries = 4;
  /// Worker threads of the straight fold-move checks; 0 = all cores (the costs do not depend on
  /// it).
  int threads = 0;
  /// Straight arm moves checked per vertex, to its nearest vertices of other tasks on the same
  /// base stop (by the metric), ≥ 0; 0: the metric's arm term everywhere. Default 24.
  int arm_neighbours = 24;
  /// A blocked arm move is tried round through via configurations: its ends' midpoint, or each
  /// end, drawn toward the fold pose by 1/k, 2/k, …, 1 of the way for k = this, ≥ 0 (0: no via,
  /// only the roadmap). Default 4.
  int arm_via_steps = 4;
  /// Where both via families fail, this many more vias are tried, ≥ 0: the midpoint with a seeded
  /// random subset of the joints drawn toward the fold pose (by 1/k … 1 of the way, k =
  /// arm_via_steps). Default 24.
  int arm_via_random = 24;
  /// Via configurations are sought for the blocked moves to each vertex's this many nearest
  /// vertices (of its arm_neighbours), ≥ 0; farther blocked moves go round through the roadmap,
  /// which holds the vias found. Default 8.
  int arm_via_neighbours = 8;
  /// Largest motion (m) of a robot point between two checks of the cost's straight-move checks,
  /// > 0 (coarser than the tour motion's: these only estimate). Default 0.02.
  double sweep_step_m = 0.02;
  /// The floor grid covers the base stops' bounding box grown by this (m), ≥ 0. Default 2.
  double workspace_pad_m = 2.0;
  motion::FloorPathOptions floor;
  /// The fold and arm moves of a base stop are costed when the planner first asks for the stop
  /// (ExpandStops: a tour that uses it), not up front: a tour uses a few of the base candidates,
  /// and the other stops' arcs cost the C-space metric meanwhile (their straight moves, a lower
  /// bound), so that a tour moving onto one makes it costed in turn. A stop's costs are the same
  /// whenever it is costed. False (and for a single stop: a fixed base): every stop costed by the
  /// constructor. Default true.
  bool lazy_stops = true;
};

/// The resolution of the part-aware cost's straight-move checks: the tour motion's, coarsened to
/// `sweep_step_m` and a joint step of 0.05 (these only estimate; motion feedback uses the same).
motion::SweepResolution EstimateResolution(const motion::MotionOptions& motion,
                                           double sweep_step_m = 0.02);

/// What a fold move costs on top of its straight duration when no path to the fold pose is found
/// (s): more than any tour, so that no base change is made at that configuration.
constexpr double kNoFoldPathPenaltyS = 3600.0;

/// What the part-aware cost found blocked.
struct PartAwareCostStats {
  int blocked_folds = 0;      ///< vertices whose straight fold move is blocked
  int anchored_folds = 0;     ///< ... of which joined a path planned for another vertex
  int planned_folds = 0;      ///< ... of which a planned path was found
  int unfolded_vertices = 0;  ///< ... of which none was: fold term + kNoFoldPathPenaltyS
  int checked_arm_moves = 0;  ///< straight arm moves checked
  int blocked_arm_moves = 0;  ///< ... blocked
  int via_arm_moves = 0;      ///< ... of which go round through a via configuration
  int expanded_vertices = 0;  ///< vertices whose every arm move was checked later (motion feedback)
  int expanded_arm_moves = 0;  ///< straight arm moves checked later (CheckArmMove, CheckArmMovesOf)
  int expanded_blocked = 0;    ///< ... blocked
  int detoured_base_pairs = 0;  ///< pairs of base stops whose straight drive is blocked
  int expanded_stops = 0;       ///< base stops whose fold and arm moves were costed
  double folds_s = 0.0;         ///< time spent checking and planning the fold moves
  double arm_moves_s = 0.0;     ///< time spent checking the arm moves on each stop
};

class PartAwareCost : public motion::FoldPathSource {
 public:
  /// `indexed` must index the q of `configurations` (whose tasks tell the clusters); it and
  /// `checker` must outlive this object. `fold` is a full configuration whose joint part is the
  /// tuck pose; `motion` the tour motion's options (planning margin, seed, base limits) and
  /// `limits` its joint limits, speeds and accelerations.
  PartAwareCost(const IndexedCspaceMetric& indexed,
                const std::vector<Configuration>& configurations, const CollisionChecker& checker,
                const Eigen::VectorXd& fold, motion::MotionOptions motion,
                const motion::RobotLimits& limits, PartAwareCostOptions options = {});
  ~PartAwareCost() override;

  /// The arc cost (s) from vertex u to vertex v (symmetric).
  double operator()(int u, int v) const;
  /// Costs the fold and arm moves of those of `stops` not costed yet (all of them when
  /// `lazy_stops` is false, by the constructor), in parallel; returns those newly costed,
  /// ascending. Their vertices' arcs changed (TakeRecosted). Not safe to call while another
  /// thread reads the costs.
  std::vector<int> ExpandStops(const std::vector<int>& stops);
  /// ExpandStops for the stops of `vertices` (a tour).
  std::vector<int> ExpandStopsOf(const std::vector<int>& vertices);
  /// The stop's fold and arm moves are costed.
  bool StopExpanded(int stop) const;

  /// The fold term of vertex v (s): its planned fold move's duration when the straight one is
  /// blocked, else the metric's.
  double fold_s(int v) const { return fold_s_[static_cast<size_t>(v)]; }
  /// The base term (s, before k_config) between the stops of u and v (0 on one base).
  double BaseTime(int u, int v) const;
  PartAwareCostStats stats() const;
  /// The straight arm move between u and v (on one stop) as checked: 1 blocked, 0 free, -1 not
  /// checked (not among either vertex's arm_neighbours).
  int StraightArmMove(int u, int v) const;
  /// Checks the straight arm moves from vertex u to every vertex of another task on its stop that
  /// the constructor did not check (beyond u's arm_neighbours nearest), at the same resolution:
  /// those blocked then cost their way round the stop's roadmap, as the checked ones do, and
  /// ArmVia gives that way. For motion feedback, when a tour arm move outside the checked
  /// neighbours turns out blocked: the costs of u's other moves are then known before the next
  /// solve, not found one round at a time. Returns the number of moves whose cost rose (blocked,
  /// and their way round takes longer than the metric; 0 when u was expanded before or no arm
  /// moves are costed). Not safe to call while another thread reads the costs.
  int CheckArmMovesOf(int u);
  /// The straight arm move between u and v (on one stop) checked now if it was not (at the same
  /// resolution, recorded): 1 blocked, 0 free, -1 not on one stop. Not safe to call while another
  /// thread reads the costs.
  int CheckArmMove(int u, int v);
  /// The vertices whose arcs CheckArmMove and CheckArmMovesOf may have changed since the last
  /// call (every vertex of a stop whose roadmap changed), ascending; the list is then cleared. A
  /// GTSP instance built from these costs before is brought up to date by recosting them.
  std::vector<int> TakeRecosted();
  /// The key of the vertex pair {u, v} in arm_blocked_: min · n + max.
  int64_t PairKey(int u, int v) const;
  /// The fold path whose duration is fold_s(vertex) when its straight fold move is blocked (from
  /// the vertex's configuration to its folded one), null otherwise: the tour motion folds along it
  /// (MotionOptions::fold_paths), so that the motions are the moves the costs assumed.
  const std::vector<Eigen::VectorXd>* FoldPath(int vertex) const override;
  /// The configurations a blocked arm move from u to v goes round through as the costs price it
  /// (its via, or its route through the stop's roadmap: other configurations, their vias, the
  /// fold pose; every step free at the costs' resolution), empty when the move is not blocked or
  /// no route was found.
  std::vector<Eigen::VectorXd> ArmVia(int u, int v) const override;
  /// The floor paths (null when disabled or for a fixed base): the tour motion drives the same.
  const motion::FloorPaths* floor() const { return floor_.get(); }

 private:
  struct Roadmap;
  struct Build;
  // The stages: the floor grid and the base term of each pair of stops (the constructor), the fold
  // moves and the arm moves of a stop (ExpandStops).
  void SetUpFloor(const Build& in);
  void CostFolds(const Build& in, const std::vector<int>& stops);
  void CostArmMoves(const Build& in, const std::vector<int>& stops);
  void CostBaseMoves(const Build& in);
  /// A roadmap over `members` (one stop's vertices) joined to the fold pose along their fold
  /// moves (for a mobile base), without arm moves yet.
  std::unique_ptr<Roadmap> NewRoadmap(const std::vector<int>& members) const;
  /// The roadmap of u's stop when u and v are both on it (their nodes in *iu, *iv), else null.
  const Roadmap* RoadmapOf(int u, int v, int* iu, int* iv) const;
  double ArmDetour(int u, int v) const;
  /// The base term between stops a and b; `detoured`: the straight drive is blocked.
  double StopsBaseTime(int a, int b, bool* detoured) const;

  const IndexedCspaceMetric* indexed_;
  // The constructor's inputs, kept for the stops costed later (ExpandStops).
  std::vector<Configuration> configurations_;
  motion::RobotLimits limits_;
  PartAwareCostOptions options_;
  std::unique_ptr<Build> build_;
  std::vector<std::vector<int>> stop_members_;  ///< per base stop: its vertices, ascending
  std::vector<char> stop_expanded_;             ///< per base stop: costed (ExpandStops)
  /// The straight drive between two stops is checked as the tour motion checks it (the floor
  /// grid's own check is conservative: cells, inflated footprints) before a floor path is costed.
  const CollisionChecker* checker_ = nullptr;
  Eigen::VectorXd fold_;
  motion::MotionOptions motion_;
  std::unique_ptr<motion::FloorPaths> floor_;
  motion::RobotLimits base_limits_;  ///< the joint limits, base x and y on the floor grid's area
  double k_config_ = 1.0;
  std::vector<double> fold_s_;
  std::vector<std::vector<Eigen::VectorXd>> fold_paths_;  ///< per vertex, empty: none
  std::vector<double> base_time_;                         ///< B × B, upper triangle
  std::unordered_map<int64_t, bool> arm_blocked_;         ///< checked straight arm moves (PairKey)
  std::vector<std::unique_ptr<Roadmap>> roadmaps_;        ///< per base stop
  std::vector<char> expanded_;  ///< per vertex: CheckArmMovesOf checked its every arm move
  std::vector<char> recosted_;  ///< per vertex: its arcs changed since TakeRecosted
  PartAwareCostStats stats_;
};

}  // namespace manitour::plan
