#pragma once
/// @file
/// Motion feedback (DESIGN.md step 9; lazy arc evaluation): the motion of every arc of the tour is
/// planned; an arc whose planned duration differs markedly from its cost (a detour around the part,
/// a blocked drive; or a way around shorter than the part-aware estimate) costs its planned
/// duration from then on, and what it found out is spread to the arcs that make the same move: a
/// planned fold or unfold longer than the fold term raises every base-change arc of its vertex, a
/// planned base move longer than the base term every arc between its two stops, an arm detour the
/// blocked arm moves between the vertices near its ends; an arc with no path costs an hour more.
/// Before a tour's arcs are planned, its arm moves that the part-aware cost never checked (beyond
/// each vertex's checked neighbours) are checked straight; when one is blocked, every arm move of
/// its two ends is checked and priced round the stop's roadmap, and the GTSP re-solved, until the
/// tour holds no unchecked blocked move (lazy checking: without it each round found a few such
/// moves, and the barrel seen from inside never converged).
/// The GTSP is re-solved from the best tour. The tour kept is the one whose arcs, all planned, take
/// the least time; on small instances the exact solver proves it optimal for lower bounds (every
/// arm move not planned at its straight-line cost).

#include <Eigen/Core>
#include <functional>
#include <map>
#include <vector>

#include "planner/common/collision_checker.h"
#include "planner/common/stop_condition.h"
#include "planner/gtsp/instance.h"
#include "planner/motion/tour_motion.h"
#include "planner/plan/arc_costs.h"
#include "planner/plan/tour_solver.h"

namespace manitour::plan {

struct MotionFeedbackOptions {
  /// GTSP re-solves at most, ≥ 0 (0: plan the first tour's arcs and stop).
  int max_rounds = 8;
  /// An arc is re-costed when its planned duration exceeds tolerance × metric + 10 ms.
  double tolerance = 1.01;
  /// An arm move planned around something raises the blocked moves between the
  /// `near` vertices nearest to each of its ends (ArcCosts::RaiseAround), ≥ 0 (0: only itself).
  int near = 4;
  /// Worker threads planning a round's new arcs, ≥ 0 (0 = all cores). The arcs are planned
  /// concurrently (each seeded by itself) and their costs applied in tour order: the result does
  /// not depend on it.
  int threads = 0;
  /// The re-solves' GTSP options (the planner passes a single LNS walk).
  gtsp::SolverOptions resolve;
  /// Before a tour's arcs are planned: while it uses a base stop the part-aware cost has not
  /// costed (PartAwareCostOptions::lazy_stops) or holds an arm move outside its checked
  /// neighbours whose straight move is blocked, the stop is costed or the move's ends' moves are
  /// checked, and the GTSP re-solved, at most this many times per round, ≥ 0 (lazy checking: a
  /// few straight checks and a re-solve instead of a round of planning per vertex found).
  /// Default 16.
  int max_lazy_resolves = 16;
};

struct MotionFeedbackResult {
  gtsp::Tour tour;      ///< the best tour, every arc planned
  bool proven = false;  ///< optimal for the metric with the planned durations
  int resolves = 0;     ///< GTSP re-solves made
  int lazy_resolves =
      0;  ///< ... of which after lazy checks (MotionFeedbackOptions::max_lazy_resolves)
  /// Costs raised in the last round; 0: converged (the last tour evaluated showed nothing new, or
  /// the re-solve on the raised costs found nothing better than the kept tour, all of whose arcs
  /// are planned).
  int last_new_arcs = 0;
  double motions_s = 0.0;  ///< time spent planning arcs (s)
  double solve_s = 0.0;    ///< time spent in GTSP re-solves and exact proofs (s)
  bool stopped = false;    ///< the stop condition fired before the rounds ended
};

/// The state of one feedback run: which arcs were planned. Holds references to its inputs, which
/// must outlive it.
class MotionFeedback {
 public:
  /// `stop_of(step)` gives the motion stop of a tour step; `steps_of(tour)` the steps of a tour.
  MotionFeedback(const CollisionChecker& checker, const motion::RobotLimits& limits,
                 const Eigen::VectorXd& fold, const motion::MotionOptions& motion,
                 std::function<std::vector<motion::TourStop>(const gtsp::Tour&)> stops_of,
                 MotionFeedbackOptions options);

  /// Runs from `tour` (the metric's tour; `tour_optimal`: proved optimal by the exact solver),
  /// raising `costs` and rebuilding `solver`'s instance as arcs are planned. `on_round(round)` is
  /// called before each round.
  MotionFeedbackResult Run(gtsp::Tour tour, bool tour_optimal, ArcCosts* costs, TourSolver* solver,
                           const StopCondition& stop, const std::function<void(int)>& on_round);

  /// The motion of the tour through `stops`, reusing every arc planned during Run in the tour's
  /// direction (the same seeded problems: the same legs) once its legs pass the tour motion's
  /// dense check (Run plans arcs without it: they only give costs), planning the others; the arcs
  /// are taken concurrently (options' threads), each from its stop, and joined in order. Equal to
  /// motion::PlanTourMotion over `stops`, at a fraction of its cost.
  motion::TourMotion TourMotionOf(const std::vector<motion::TourStop>& stops) const;

 private:
  /// Plans every arc of `tour` not planned before; returns how many costs it raised and adds to
  /// `lowered` how many it lowered (an arc planned faster than its part-aware estimate);
  /// `fresh_arcs` receives how many arcs it planned.
  int PlanNewArcs(const gtsp::Tour& tour, ArcCosts* costs, int* lowered, int* fresh_arcs);
  /// Checks the straight arm moves of `tour` that the part-aware cost did not check; for each
  /// blocked one, every arm move of its two ends (PartAwareCost::CheckArmMovesOf). Returns how
  /// many costs rose.
  int CheckTourArmMoves(const gtsp::Tour& tour, ArcCosts* costs) const;

  const CollisionChecker& checker_;
  const motion::RobotLimits& limits_;
  const Eigen::VectorXd& fold_;
  const motion::MotionOptions& motion_;
  std::function<std::vector<motion::TourStop>(const gtsp::Tour&)> stops_of_;
  MotionFeedbackOptions options_;
  /// The arcs planned, by (from vertex, to vertex): legs without their dense reference points
  /// (recomputed from the waypoints on reuse), so that memory stays small.
  std::map<std::pair<int, int>, motion::TourMotion> arcs_;
};

/// Σ cost(t[i], t[i+1 mod m]) of the closed tour (0 for one vertex).
double CycleCost(const gtsp::Tour& tour, const std::function<double(int, int)>& cost);

}  // namespace manitour::plan
