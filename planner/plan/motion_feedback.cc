#include "planner/plan/motion_feedback.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <utility>

#include "planner/common/parallel.h"
#include "planner/motion/swept_check.h"

namespace manitour::plan {

namespace {
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
/// What an arc without a path costs on top of its straight duration (s): more than any tour.
constexpr double kNoPathPenaltyS = 3600.0;
}  // namespace

double CycleCost(const gtsp::Tour& tour, const std::function<double(int, int)>& cost) {
  double total = 0.0;
  for (size_t i = 0; tour.size() > 1 && i < tour.size(); ++i)
    total += cost(tour[i], tour[(i + 1) % tour.size()]);
  return total;
}

MotionFeedback::MotionFeedback(
    const CollisionChecker& checker, const motion::RobotLimits& limits, const Eigen::VectorXd& fold,
    const motion::MotionOptions& motion,
    std::function<std::vector<motion::TourStop>(const gtsp::Tour&)> stops_of,
    MotionFeedbackOptions options)
    : checker_(checker),
      limits_(limits),
      fold_(fold),
      motion_(motion),
      stops_of_(std::move(stops_of)),
      options_(options) {}

int MotionFeedback::CheckTourArmMoves(const gtsp::Tour& tour, ArcCosts* costs) const {
  // The base stops the tour uses costed first (PartAwareCostOptions::lazy_stops).
  const int new_stops = static_cast<int>(costs->ExpandStopsOf(tour).size());
  const std::vector<motion::TourStop> stops = stops_of_(tour);
  std::vector<int> ends;
  for (size_t k = 1; k < stops.size(); ++k) {
    const int u = stops[k - 1].vertex, v = stops[k].vertex;
    if (u == v || !costs->SameBase(u, v) || costs->StraightArmMove(u, v) >= 0) continue;
    if (costs->CheckArmMove(u, v) == 1) ends.insert(ends.end(), {u, v});
  }
  int raised = new_stops;
  for (const int u : ends) raised += costs->CheckArmMovesOf(u);
  return raised;
}

int MotionFeedback::PlanNewArcs(const gtsp::Tour& tour, ArcCosts* costs, int* lowered,
                                int* fresh_arcs) {
  const std::vector<motion::TourStop> stops = stops_of_(tour);
  const double tol = options_.tolerance;
  // Costs only: the dense check of each leg waits until the leg is in the tour kept
  // (TourMotionOf), which plans it again exactly as the tour motion would if it fails.
  motion::MotionOptions unchecked = motion_;
  unchecked.verify_margin_m = -1;
  // The straight-move check of the part-aware cost (coarser than the tour motion's: an estimate).
  const motion::SweepResolution coarse = EstimateResolution(motion_);
  const auto blocked = [&](int a, int b) {
    return !motion::SweptSegmentIsFree(checker_, costs->q(a), costs->q(b), coarse,
                                       motion_.path.margin_m);
  };
  // The arcs not planned before, planned concurrently (each problem seeded by itself: the same
  // paths on any number of threads), then applied in tour order.
  std::vector<size_t> fresh;  // k: the arc stops[k - 1] → stops[k]
  for (size_t k = 1; k < stops.size(); ++k) {
    const int u = stops[k - 1].vertex, v = stops[k].vertex;
    if (u != v && costs->SetEvaluated(u, v)) fresh.push_back(k);
  }
  *fresh_arcs = static_cast<int>(fresh.size());
  std::vector<motion::TourMotion> planned(fresh.size());
  ParallelFor(options_.threads, fresh.size(), [&](size_t i) {
    const size_t k = fresh[i];
    planned[i] =
        motion::PlanTourMotion(checker_, limits_, fold_, {stops[k - 1], stops[k]}, unchecked);
  });
  int raised = 0;
  for (size_t i = 0; i < fresh.size(); ++i) {
    const int u = stops[fresh[i] - 1].vertex, v = stops[fresh[i]].vertex;
    motion::TourMotion arc = std::move(planned[i]);
    const double estimate = costs->Metric(u, v);
    if (!arc.failures.empty()) {
      // No path found for one of its legs (kept as a straight move through the part): the GTSP
      // must not take it while another way exists. A fold or unfold without a path is the
      // vertex's, whatever the other stop: every base change at it is priced out at once (each
      // would fail after the planner's whole budget).
      for (const motion::LegFailure& f : arc.failures) {
        if (f.status == motion::PathStatus::kNotClean) continue;
        if (f.kind == LegKind::kFold && costs->RaiseFold(u, kNoPathPenaltyS)) ++raised;
        if (f.kind == LegKind::kUnfold && costs->RaiseFold(v, kNoPathPenaltyS)) ++raised;
      }
      costs->SetPlanned(u, v, arc.predicted_s + kNoPathPenaltyS);
      ++raised;
    } else if (arc.predicted_s > tol * estimate + 0.01) {
      costs->SetPlanned(u, v, arc.predicted_s);
      ++raised;
      if (arc.legs.size() == 1 && arc.legs.front().kind == LegKind::kArm)
        raised += costs->RaiseAround(u, v, arc.predicted_s - estimate, options_.near, blocked);
    } else if (arc.predicted_s < estimate / tol - 0.01) {
      // A way around shorter than the part-aware estimate (its roadmap goes through the
      // configurations checked, the planner anywhere): the arc costs what it takes. Not counted
      // as raised: the tour just evaluated, which uses it, only gets cheaper.
      costs->SetPlanned(u, v, arc.predicted_s);
      ++*lowered;
    }
    if (limits_.num_base_dofs > 0 && arc.legs.size() == 3 &&
        arc.legs.front().kind == LegKind::kFold) {
      // A base change: its fold leg is u's fold move, its unfold leg v's (reversed).
      const std::pair<int, double> ends[2] = {{u, arc.legs.front().predicted_s},
                                              {v, arc.legs.back().predicted_s}};
      for (const auto& [w, fold_s] : ends) {
        const double excess = fold_s - costs->FoldTerm(w);
        if (excess > (tol - 1.0) * costs->FoldTerm(w) + 0.01 && costs->RaiseFold(w, excess))
          ++raised;
      }
      // Its base leg is the drive between the two stops that every arc between them makes.
      const double base_s = arc.legs[1].predicted_s;
      if (base_s > tol * costs->BaseTerm(u, v) + 0.01 && costs->RaiseBase(u, v, base_s)) ++raised;
    }
    for (Leg& leg : arc.legs) leg.points = {};
    arcs_[{u, v}] = std::move(arc);
  }
  return raised;
}

namespace {
/// Within rounding (PlanPath seeds its problems on values rounded to 1e-9): a leg's last
/// trajectory sample ends a few ulp off its goal.
bool SameQ(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && (a - b).cwiseAbs().maxCoeff() <= 1e-9;
}
}  // namespace

motion::TourMotion MotionFeedback::TourMotionOf(const std::vector<motion::TourStop>& stops) const {
  motion::TourMotion out;
  if (stops.empty()) return out;
  // Each arc's motion from its stop, concurrently: the one planned during Run once its legs pass
  // the tour motion's dense check (a leg that fails it is planned again, with a larger margin, as
  // the tour motion would), else planned now (an arc costed in the other direction, or not at
  // all). Each problem is seeded by itself: the same legs on any number of threads.
  const size_t m = stops.size() - 1;
  std::vector<motion::TourMotion> pieces(m);
  ParallelFor(options_.threads, m, [&](size_t i) {
    const motion::TourStop& from = stops[i];
    const motion::TourStop& to = stops[i + 1];
    const auto it = arcs_.find({from.vertex, to.vertex});
    if (it != arcs_.end() && !it->second.legs.empty() &&
        SameQ(it->second.legs.front().waypoints.front(), from.q)) {
      motion::TourMotion piece = it->second;
      piece.legs.front().waypoints.front() = from.q;
      bool clean = true;
      for (Leg& leg : piece.legs) {
        leg.points = motion::LegReference(leg, limits_, motion_);
        if (clean && motion_.verify_margin_m >= 0 &&
            !motion::VerifyLeg(checker_, leg, motion_).clean)
          clean = false;
      }
      if (clean) {
        pieces[i] = std::move(piece);
        return;
      }
    }
    pieces[i] = motion::PlanTourMotion(checker_, limits_, fold_, {from, to}, motion_);
  });
  // Joined in order; a piece that does not start where the robot is (a base kept within the
  // stop's tolerance, a leg that ended off its goal) is planned again from there.
  Eigen::VectorXd current = stops.front().q;
  for (size_t k = 1; k < stops.size(); ++k) {
    motion::TourMotion piece = std::move(pieces[k - 1]);
    if (piece.legs.empty() || !SameQ(piece.legs.front().waypoints.front(), current)) {
      motion::TourStop from = stops[k - 1];
      from.q = current;
      piece = motion::PlanTourMotion(checker_, limits_, fold_, {from, stops[k]}, motion_);
    }
    for (motion::LegFailure f : piece.failures) {
      f.leg += static_cast<int>(out.legs.size());
      out.failures.push_back(std::move(f));
    }
    for (Leg& leg : piece.legs) out.legs.push_back(std::move(leg));
    out.replanned_legs += piece.replanned_legs;
    if (!out.legs.empty()) current = out.legs.back().points.back().q;
  }
  for (const Leg& leg : out.legs) out.predicted_s += leg.predicted_s;
  return out;
}

MotionFeedbackResult MotionFeedback::Run(gtsp::Tour tour, bool tour_optimal, ArcCosts* costs,
                                         TourSolver* solver, const StopCondition& stop,
                                         const std::function<void(int)>& on_round) {
  MotionFeedbackResult r;
  r.tour = tour;
  double best_cost = std::numeric_limits<double>::infinity();
  bool optimistic = false;
  const auto cost = [costs](int u, int v) { return (*costs)(u, v); };
  const auto rebuild = [costs, solver] {
    costs->TakeRecosted();  // the whole instance is computed again
    solver->Rebuild();
  };
  for (int round = 0;; ++round) {
    if (on_round) on_round(round);
    if (stop()) {
      r.stopped = true;
      break;
    }
    auto t0 = Clock::now();
    // Lazy checks first: re-solved while the tour holds a blocked arm move the costs did not know
    // (not for the lower bounds, which price every unplanned arm move straight).
    for (int lazy = 0; lazy < options_.max_lazy_resolves && !optimistic; ++lazy) {
      if (CheckTourArmMoves(tour, costs) == 0) break;
      tour_optimal = false;
      r.motions_s += Since(t0);
      t0 = Clock::now();
      solver->Recost(costs->TakeRecosted());  // only the arcs at the vertices checked changed
      tour = solver->Solve(&tour, options_.resolve);
      ++r.resolves;
      ++r.lazy_resolves;
      r.solve_s += Since(t0);
      t0 = Clock::now();
    }
    int lowered = 0, fresh = 0;
    const int raised = PlanNewArcs(tour, costs, &lowered, &fresh);
    r.last_new_arcs = raised;
    r.motions_s += Since(t0);
    // Every arc of `tour` is planned now: its cost with the planned durations is its time.
    const double tour_cost = CycleCost(tour, cost);
    if (tour_cost < best_cost - 1e-9) {
      best_cost = tour_cost;
      r.tour = tour;
    }
    if (round >= options_.max_rounds || (raised == 0 && lowered == 0 && !solver->exact_allowed()))
      break;
    t0 = Clock::now();
    // (Optimistic costs also change for the arcs just planned at their estimate: SetEvaluated.)
    if (raised > 0 || lowered > 0 || (optimistic && fresh > 0)) rebuild();
    const gtsp::Tour previous = r.tour;
    // The metric's proved optimum with no detour: only the exact solver can say more.
    const bool proved = round == 0 && raised == 0 && lowered == 0 && tour_optimal;
    gtsp::Tour next;
    if (!proved) {
      next = solver->Solve(&previous, options_.resolve);
      ++r.resolves;
    }
    if (proved || gtsp::TourCost(solver->instance(), next) >= best_cost - 1e-9) {
      // The heuristic finds nothing better than the best tour: the exact solver decides.
      std::optional<gtsp::ExactResult> exact;
      if (solver->exact_allowed()) {
        if (!proved) exact = solver->SolveExact();
        if (!optimistic && (proved || (exact && exact->cost >= best_cost - 1e-9))) {
          // Proved for the part-aware estimates; the proof that counts is for lower bounds: the
          // same with every unplanned arm move at its straight-line cost (evaluated lazily).
          optimistic = true;
          costs->SetOptimistic(true);
          rebuild();
          best_cost = CycleCost(r.tour, cost);
          exact = solver->SolveExact();
        }
      }
      if (exact && exact->cost >= best_cost - 1e-9) r.proven = true;
      if (!exact || r.proven) {
        // Converged: the kept tour's arcs are all planned and the solver, on the corrected costs,
        // finds nothing better, so no further round can re-cost anything useful.
        r.last_new_arcs = 0;
        r.solve_s += Since(t0);
        break;
      }
      next = exact->tour;
    }
    r.solve_s += Since(t0);
    tour = std::move(next);
  }
  return r;
}

}  // namespace manitour::plan
