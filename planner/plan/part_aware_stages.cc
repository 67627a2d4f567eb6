// The part-aware cost's costing of a base stop (PartAwareCost::ExpandStops): its fold moves and
// its arm moves.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

#include "planner/common/demand.h"
#include "planner/common/parallel.h"
#include "planner/common/random.h"
#include "planner/plan/part_aware_build.h"

namespace manitour::plan {

void PartAwareCost::CostFolds(const Build& in, const std::vector<int>& stops) {
  const int nb = in.nb;
  const Eigen::Index dofs = in.dofs;
  const size_t num_stops = in.num_stops;
  const PartAwareCostOptions& options = in.options;
  const CollisionChecker& checker = in.checker;
  const motion::MotionOptions& motion = in.motion;
  const motion::RobotLimits& limits = in.limits;
  // Fold moves: a blocked straight one costs its planned path (the tour motion's problem, planned
  // here at the coarser resolution and with a smaller budget: an estimate). The planned paths of
  // one base stop are shared: a blocked vertex first tries a straight move onto the nearest
  // waypoints of the paths planned so far on its stop (then costing that move plus the rest of
  // the path), and is planned only when none is free. Configurations of one stop are alike, so
  // most fold moves are a check, not a plan.
  motion::PathPlannerOptions fold_planning = motion.path;
  fold_planning.sweep_step_m = in.coarse.sweep_step_m;
  fold_planning.check_step = in.coarse.check_step;
  fold_planning.max_iterations = std::min(fold_planning.max_iterations, options.fold_iterations);
  fold_planning.simplify_steps = std::min(fold_planning.simplify_steps, 100);
  fold_planning.max_time_s =
      std::min(fold_planning.max_time_s, 2.0);  // a safety net: iterations bound it
  struct Anchor {
    Eigen::VectorXd q;  // a waypoint of a planned fold path
    double rest_s;      // from it to the fold pose along the path
    size_t path;        // that path (index into `planned`)
    size_t index;       // the waypoint's index in it
  };
  // The straight fold moves of the stops' vertices, checked in parallel (independent checks: the
  // same on every run).
  std::vector<int> vertices;
  for (const int b : stops) {
    const std::vector<int>& mine = stop_members_[static_cast<size_t>(b)];
    vertices.insert(vertices.end(), mine.begin(), mine.end());
  }
  std::vector<char> straight_free(vertices.size(), 0);
  ParallelFor(options.threads, vertices.size(), [&](size_t i) {
    const int v = vertices[i];
    const Eigen::VectorXd folded = in.Folded(in.q(v));
    straight_free[i] =
        in.vertex_free[static_cast<size_t>(v)] && checker.IsFreeWithMargin(folded, in.margin) &&
        motion::SweptPathIsFree(checker, {in.q(v), folded}, in.coarse, in.margin, nullptr, true);
  });
  // The blocked ones, stop by stop (in parallel: a stop's anchors are its own, and each
  // planning problem is seeded by itself), in vertex order within a stop.
  std::vector<std::vector<int>> blocked_of(num_stops);
  for (size_t i = 0; i < vertices.size(); ++i) {
    if (!straight_free[i])
      blocked_of[static_cast<size_t>(indexed_->stop(vertices[i]))].push_back(vertices[i]);
  }
  std::vector<PartAwareCostStats> per_stop(num_stops);
  const auto fold_stop = [&](size_t stop) {
    PartAwareCostStats& st = per_stop[stop];
    std::vector<std::vector<Eigen::VectorXd>> planned;  // the fold paths planned on this stop
    std::vector<Anchor> mine;
    for (const int vi : blocked_of[stop]) {
      const size_t v = static_cast<size_t>(vi);
      const Eigen::VectorXd& qv = in.q(vi);
      const Eigen::VectorXd folded = in.Folded(qv);
      ++st.blocked_folds;
      std::vector<std::pair<double, size_t>> near;
      for (size_t a = 0; a < mine.size(); ++a) {
        near.emplace_back((mine[a].q.tail(dofs - nb) - qv.tail(dofs - nb)).norm(), a);
      }
      const size_t k = std::min(near.size(), static_cast<size_t>(options.fold_anchor_tries));
      std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(k), near.end());
      double best = std::numeric_limits<double>::infinity();
      const Anchor* best_anchor = nullptr;
      for (size_t i = 0; i < k; ++i) {
        const Anchor& anchor = mine[near[i].second];
        Eigen::VectorXd qa = anchor.q;
        qa.head(nb) = qv.head(nb);
        if (!in.FreeMove(qv, qa)) continue;
        const double t = in.PathTime({qv, qa}) + anchor.rest_s;
        if (t < best) best = t, best_anchor = &anchor;
      }
      if (best_anchor) {
        ++st.anchored_folds;
        std::vector<Eigen::VectorXd>& w = fold_paths_[v];
        w.push_back(qv);
        const std::vector<Eigen::VectorXd>& source = planned[best_anchor->path];
        for (size_t i = best_anchor->index; i < source.size(); ++i) {
          w.push_back(source[i]);
          w.back().head(nb) = qv.head(nb);
        }
        in.Tighten(&w);
        best = in.PathTime(w);
        fold_s_[v] = std::max(fold_s_[v], best);
        continue;
      }
      motion::PathResult path = motion::PlanPath(checker, qv, folded, in.joints, limits.lower,
                                                 limits.upper, fold_planning);
      if (options.fold_both_ways) {
        motion::PathResult back = motion::PlanPath(checker, folded, qv, in.joints, limits.lower,
                                                   limits.upper, fold_planning);
        if (back.ok() &&
            (!path.ok() || in.PathTime(back.waypoints) < in.PathTime(path.waypoints))) {
          std::reverse(back.waypoints.begin(), back.waypoints.end());
          path = std::move(back);
        }
      }
      if (!path.ok()) {
        // No way to the fold pose found: a base change at this vertex is priced out (the
        // stop is entered and left through its other configurations), as motion feedback
        // prices it out when the tour motion finds none either.
        ++st.unfolded_vertices;
        fold_s_[v] += kNoFoldPathPenaltyS;
        continue;
      }
      ++st.planned_folds;
      in.Tighten(&path.waypoints);
      fold_s_[v] = std::max(fold_s_[v], in.PathTime(path.waypoints));
      fold_paths_[v] = path.waypoints;
      double rest = 0;
      for (size_t w = path.waypoints.size() - 1; w-- > 1;) {
        rest += motion::SegmentDuration(path.waypoints[w], path.waypoints[w + 1], in.v_joint,
                                        in.a_joint);
        mine.push_back({path.waypoints[w], rest, planned.size(), w});
      }
      planned.push_back(path.waypoints);
    }
  };
  ParallelFor(options.threads, stops.size(),
              [&](size_t i) { fold_stop(static_cast<size_t>(stops[i])); });
  for (const PartAwareCostStats& st : per_stop) {
    stats_.blocked_folds += st.blocked_folds;
    stats_.anchored_folds += st.anchored_folds;
    stats_.planned_folds += st.planned_folds;
    stats_.unfolded_vertices += st.unfolded_vertices;
  }
}

void PartAwareCost::CostArmMoves(const Build& in, const std::vector<int>& stops) {
  const int nb = in.nb;
  const Eigen::Index dofs = in.dofs;
  const PartAwareCostOptions& options = in.options;
  const Eigen::VectorXd& fold = in.fold;
  const std::vector<Configuration>& configurations = in.configurations;
  // Arm moves on one stop: each vertex's nearest vertices of other tasks, checked straight (in
  // parallel: independent checks, the same on every run).
  const std::vector<std::vector<int>>& members = stop_members_;
  // The pairs to check, once each: (u, w, metric), u < w.
  std::vector<std::tuple<int, int, double>> pairs;
  std::unordered_map<int64_t, size_t> pair_index;  // key → index into pairs
  std::vector<char> via_wanted;  // among the arm_via_neighbours nearest of either end
  for (const int b : stops) {
    const std::vector<int>& mine = members[static_cast<size_t>(b)];
    for (const int u : mine) {
      std::vector<std::pair<double, int>> near;
      for (const int w : mine) {
        if (configurations[static_cast<size_t>(w)].task ==
            configurations[static_cast<size_t>(u)].task)
          continue;
        near.emplace_back((*indexed_)(u, w), w);
      }
      const size_t k = std::min(near.size(), static_cast<size_t>(options.arm_neighbours));
      std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(k), near.end());
      for (size_t t = 0; t < k; ++t) {
        const int w = near[t].second;
        const auto [it, fresh] = pair_index.emplace(PairKey(u, w), pairs.size());
        if (fresh) {
          pairs.emplace_back(std::min(u, w), std::max(u, w), near[t].first);
          via_wanted.push_back(0);
        }
        if (t < static_cast<size_t>(options.arm_via_neighbours)) via_wanted[it->second] = 1;
      }
    }
  }
  std::vector<char> blocked(pairs.size(), 0);
  ParallelFor(options.threads, pairs.size(), [&](size_t i) {
    const int u = std::get<0>(pairs[i]), w = std::get<1>(pairs[i]);
    blocked[i] = !in.FreeStraight(u, w);
  });
  // A blocked move's way round, drawn toward the fold pose (away from the part) by the smallest
  // of 1/k, 2/k, …, 1 that makes the path free at the coarse resolution (k = arm_via_steps):
  // first through the ends' midpoint so drawn, else back-across-in (each end so drawn), else
  // the midpoint with seeded random subsets of its joints so drawn (arm_via_random). The
  // planner's simplified detours are mostly two- or three-segment moves like these, found at
  // the price of a plan each; the tour motion drives this one when it beats the planned path
  // (ArmVia).
  std::vector<double> via_s(pairs.size(), std::numeric_limits<double>::infinity());
  std::vector<std::vector<Eigen::VectorXd>> via_q(pairs.size());
  if (options.arm_via_steps > 0) {
    // x with its joints (those set in `mask`, all when null) drawn toward the fold pose by f,
    // at the base of `at`.
    const auto toward_fold = [&](const Eigen::VectorXd& x, double f, const Eigen::VectorXd& at,
                                 const std::vector<char>* mask = nullptr) {
      Eigen::VectorXd y = x;
      for (Eigen::Index j = nb; j < dofs; ++j) {
        if (!mask || (*mask)[static_cast<size_t>(j)]) y[j] += f * (fold[j] - x[j]);
      }
      y.head(nb) = at.head(nb);
      return y;
    };
    ParallelFor(options.threads, pairs.size(), [&](size_t i) {
      if (!blocked[i] || !via_wanted[i]) return;
      const auto& [u, w, t] = pairs[i];
      const Eigen::VectorXd mid = 0.5 * (in.q(u) + in.q(w));
      const int families = 2 + options.arm_via_random;
      uint64_t state = DeriveSeed(in.motion.path.seed, static_cast<uint64_t>(PairKey(u, w)));
      std::vector<char> mask(static_cast<size_t>(dofs), 0);
      for (int family = 0; family < families && !std::isfinite(via_s[i]); ++family) {
        if (family >= 2) {
          // The midpoint with a seeded random subset of the joints drawn toward the fold pose.
          state = DeriveSeed(state, static_cast<uint64_t>(family));
          bool any = false;
          for (Eigen::Index j = nb; j < dofs; ++j) {
            mask[static_cast<size_t>(j)] = static_cast<char>((state >> (j % 60)) & 1u);
            any = any || mask[static_cast<size_t>(j)];
          }
          if (!any) continue;
        }
        for (int s = 1; s <= options.arm_via_steps; ++s) {
          const double f = static_cast<double>(s) / options.arm_via_steps;
          std::vector<Eigen::VectorXd> path = {in.q(u)};
          if (family == 0) {
            path.push_back(toward_fold(mid, f, in.q(u)));
          } else if (family == 1) {
            path.push_back(toward_fold(in.q(u), f, in.q(u)));
            path.push_back(toward_fold(in.q(w), f, in.q(u)));
          } else {
            path.push_back(toward_fold(mid, f, in.q(u), &mask));
          }
          path.push_back(in.q(w));
          if (!in.FreeBetween(u, w, path)) continue;
          via_s[i] = in.PathTime(path);
          via_q[i].assign(path.begin() + 1, path.end() - 1);
          break;
        }
      }
    });
  }
  std::vector<bool> any_blocked(members.size(), false);
  for (size_t i = 0; i < pairs.size(); ++i) {
    const auto& [u, w, t] = pairs[i];
    ++stats_.checked_arm_moves;
    arm_blocked_[PairKey(u, w)] = blocked[i];
    if (!blocked[i]) continue;
    ++stats_.blocked_arm_moves;
    any_blocked[static_cast<size_t>(indexed_->stop(u))] = true;
    if (std::isfinite(via_s[i])) ++stats_.via_arm_moves;
  }
  // Each stop with a blocked move gets its roadmap: the free checked moves, the blocked ones
  // through their vias, and the fold moves (along their fold paths).
  for (const int b : stops) {
    if (!any_blocked[static_cast<size_t>(b)]) continue;  // nothing to go around on this stop
    roadmaps_[static_cast<size_t>(b)] = NewRoadmap(members[static_cast<size_t>(b)]);
  }
  for (size_t i = 0; i < pairs.size(); ++i) {
    const auto& [u, w, t] = pairs[i];
    Roadmap* rm = roadmaps_[static_cast<size_t>(indexed_->stop(u))].get();
    if (!rm || (blocked[i] && !std::isfinite(via_s[i]))) continue;
    rm->Join(rm->node_of.at(u), rm->node_of.at(w), blocked[i] ? via_s[i] : t,
             blocked[i] ? std::move(via_q[i]) : std::vector<Eigen::VectorXd>{});
  }
}

}  // namespace manitour::plan
