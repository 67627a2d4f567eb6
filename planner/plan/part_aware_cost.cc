#include "planner/plan/part_aware_cost.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <tuple>
#include <utility>

#include "planner/common/demand.h"
#include "planner/motion/time_parametrization.h"

namespace manitour::plan {

// The configurations of one base stop and its fold pose (the last node), joined by the straight
// arm moves found free and by every configuration's fold move.
struct PartAwareCost::Roadmap {
  std::vector<int> vertices;                             // node → vertex
  std::map<int, int> node_of;                            // vertex → node
  std::vector<std::vector<std::pair<int, double>>> adj;  // node → (node, s)
  mutable std::map<int, std::vector<double>> dist;       // source node → shortest times

  const std::vector<double>& From(int source) const {
    auto it = dist.find(source);
    if (it != dist.end()) return it->second;
    std::vector<double> d(adj.size(), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    d[static_cast<size_t>(source)] = 0;
    open.push({0, source});
    while (!open.empty()) {
      const auto [t, x] = open.top();
      open.pop();
      if (t > d[static_cast<size_t>(x)]) continue;
      for (const auto& [y, w] : adj[static_cast<size_t>(x)]) {
        if (t + w < d[static_cast<size_t>(y)]) {
          d[static_cast<size_t>(y)] = t + w;
          open.push({t + w, y});
        }
      }
    }
    return dist.emplace(source, std::move(d)).first->second;
  }
};

motion::SweepResolution EstimateResolution(const motion::MotionOptions& motion,
                                           double sweep_step_m) {
  motion::SweepResolution coarse = motion.path.resolution();
  coarse.sweep_step_m = std::max(coarse.sweep_step_m, sweep_step_m);
  coarse.check_step = std::max(coarse.check_step, 0.05);
  return coarse;
}

PartAwareCost::~PartAwareCost() = default;

PartAwareCost::PartAwareCost(const IndexedCspaceMetric& indexed,
                             const std::vector<Configuration>& configurations,
                             const CollisionChecker& checker, const Eigen::VectorXd& fold,
                             const motion::MotionOptions& motion, const motion::RobotLimits& limits,
                             PartAwareCostOptions options)
    : indexed_(&indexed), checker_(&checker), fold_(fold), motion_(motion) {
  MANITOUR_DEMAND(options.sweep_step_m > 0 && options.arm_neighbours >= 0 &&
                  options.fold_anchor_tries >= 0);
  const CspaceMetric& metric = indexed.metric();
  k_config_ = metric.options().k_config;
  const int nb = metric.options().base_dofs;
  const size_t n = configurations.size();
  for (size_t v = 0; v < n; ++v) fold_s_.push_back(indexed.fold_s(static_cast<int>(v)));
  fold_paths_.resize(n);
  const Eigen::Index dofs = metric.size();
  MANITOUR_DEMAND(fold.size() == dofs && limits.lower.size() == dofs);
  std::vector<int> joints;
  for (int j = nb; j < dofs; ++j) joints.push_back(j);
  // Joint moves' limits: the base entries never move in them.
  Eigen::VectorXd v_joint = limits.v_max, a_joint = limits.a_max;
  v_joint.head(nb).setOnes();
  a_joint.head(nb).setOnes();
  auto path_time = [&](const std::vector<Eigen::VectorXd>& w) {
    return motion::PathDuration(w, v_joint, a_joint);
  };
  const motion::SweepResolution coarse = EstimateResolution(motion, options.sweep_step_m);
  const double margin = motion.path.margin_m;
  auto free_move = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return motion::SweptSegmentIsFree(checker, a, b, coarse, margin);
  };
  auto q = [&](int v) -> const Eigen::VectorXd& {
    return configurations[static_cast<size_t>(v)].q;
  };

  // Base stops (IndexedCspaceMetric::stop): the floor paths cover the area around them.
  const size_t num_stops = static_cast<size_t>(indexed.num_stops());
  if (nb == 3) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
    for (size_t v = 0; v < n; ++v) {
      const Eigen::VectorXd& qv = q(static_cast<int>(v));
      lo = lo.cwiseMin(qv.head<2>());
      hi = hi.cwiseMax(qv.head<2>());
    }
    base_time_.assign(num_stops * num_stops, -1.0);
    if (options.floor_paths && num_stops > 1) {
      lo.array() -= options.workspace_pad_m;
      hi.array() += options.workspace_pad_m;
      floor_ = std::make_unique<motion::FloorPaths>(checker, fold, lo, hi, motion.base.diff_drive(),
                                                    options.floor);
    }
  }

  // Fold moves: a blocked straight one costs its planned path (the tour motion's problem, planned
  // here at the coarser resolution and with a smaller budget: an estimate). The planned paths of
  // one base stop are shared: a blocked vertex first tries a straight move onto the nearest
  // waypoints of the paths planned so far on its stop (then costing that move plus the rest of
  // the path), and is planned only when none is free. Configurations of one stop are alike, so
  // most fold moves are a check, not a plan.
  motion::PathPlannerOptions fold_planning = motion.path;
  fold_planning.sweep_step_m = coarse.sweep_step_m;
  fold_planning.check_step = coarse.check_step;
  fold_planning.max_iterations = std::min(fold_planning.max_iterations, options.fold_iterations);
  fold_planning.simplify_steps = std::min(fold_planning.simplify_steps, 100);
  fold_planning.max_time_s =
      std::min(fold_planning.max_time_s, 2.0);  // a safety net: iterations bound it
  using Clock = std::chrono::steady_clock;
  const auto since = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  auto t0 = Clock::now();
  if (options.fold_paths && nb == 3) {
    struct Anchor {
      Eigen::VectorXd q;  // a waypoint of a planned fold path
      double rest_s;      // from it to the fold pose along the path
      size_t path;        // that path (index into `planned`)
      size_t index;       // the waypoint's index in it
    };
    std::vector<std::vector<Eigen::VectorXd>> planned;  // every fold path planned
    std::vector<std::vector<Anchor>> anchors(num_stops);
    // The straight fold moves, checked in parallel (independent checks: the same on every run).
    std::vector<char> straight_free(n, 0);
    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, n), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t v = r.begin(); v != r.end(); ++v) {
          Eigen::VectorXd folded = q(static_cast<int>(v));
          folded.tail(dofs - nb) = fold.tail(dofs - nb);
          straight_free[v] = free_move(q(static_cast<int>(v)), folded);
        }
      });
    });
    for (size_t v = 0; v < n; ++v) {
      const Eigen::VectorXd& qv = q(static_cast<int>(v));
      Eigen::VectorXd folded = qv;
      folded.tail(dofs - nb) = fold.tail(dofs - nb);
      if (straight_free[v]) continue;
      ++stats_.blocked_folds;
      std::vector<Anchor>& mine = anchors[static_cast<size_t>(indexed.stop(static_cast<int>(v)))];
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
        if (!free_move(qv, qa)) continue;
        const double t = path_time({qv, qa}) + anchor.rest_s;
        if (t < best) best = t, best_anchor = &anchor;
      }
      if (best_anchor) {
        ++stats_.anchored_folds;
        fold_s_[v] = std::max(fold_s_[v], best);
        std::vector<Eigen::VectorXd>& w = fold_paths_[v];
        w.push_back(qv);
        const std::vector<Eigen::VectorXd>& source = planned[best_anchor->path];
        for (size_t i = best_anchor->index; i < source.size(); ++i) {
          w.push_back(source[i]);
          w.back().head(nb) = qv.head(nb);
        }
        continue;
      }
      const motion::PathResult path =
          motion::PlanPath(checker, qv, folded, joints, limits.lower, limits.upper, fold_planning);
      if (!path.ok()) continue;
      ++stats_.planned_folds;
      fold_s_[v] = std::max(fold_s_[v], path_time(path.waypoints));
      fold_paths_[v] = path.waypoints;
      double rest = 0;
      for (size_t w = path.waypoints.size() - 1; w-- > 1;) {
        rest += motion::SegmentDuration(path.waypoints[w], path.waypoints[w + 1], v_joint, a_joint);
        mine.push_back({path.waypoints[w], rest, planned.size(), w});
      }
      planned.push_back(path.waypoints);
    }
  }
  stats_.folds_s = since(t0);

  // Arm moves on one stop: each vertex's nearest vertices of other tasks, checked straight (in
  // parallel: independent checks, the same on every run).
  t0 = Clock::now();
  if (options.arm_neighbours > 0) {
    const int stops = indexed.num_stops();  // 1 for a fixed base
    roadmaps_.resize(static_cast<size_t>(stops));
    std::vector<std::vector<int>> members(static_cast<size_t>(stops));
    for (size_t v = 0; v < n; ++v)
      members[static_cast<size_t>(indexed.stop(static_cast<int>(v)))].push_back(
          static_cast<int>(v));
    // The pairs to check, once each: (u, w, metric), u < w.
    std::vector<std::tuple<int, int, double>> pairs;
    for (int b = 0; b < stops; ++b) {
      const std::vector<int>& mine = members[static_cast<size_t>(b)];
      for (const int u : mine) {
        std::vector<std::pair<double, int>> near;
        for (const int w : mine) {
          if (configurations[static_cast<size_t>(w)].task ==
              configurations[static_cast<size_t>(u)].task)
            continue;
          near.emplace_back(indexed(u, w), w);
        }
        const size_t k = std::min(near.size(), static_cast<size_t>(options.arm_neighbours));
        std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(k), near.end());
        for (size_t t = 0; t < k; ++t) {
          const int w = near[t].second;
          const int64_t key =
              static_cast<int64_t>(std::min(u, w)) * static_cast<int64_t>(n) + std::max(u, w);
          if (arm_blocked_.emplace(key, false).second)
            pairs.emplace_back(std::min(u, w), std::max(u, w), near[t].first);
        }
      }
    }
    std::vector<char> blocked(pairs.size(), 0);
    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, pairs.size()),
                        [&](const tbb::blocked_range<size_t>& r) {
                          for (size_t i = r.begin(); i != r.end(); ++i) {
                            const auto& [u, w, t] = pairs[i];
                            blocked[i] = !free_move(q(u), q(w));
                          }
                        });
    });
    std::vector<bool> any_blocked(static_cast<size_t>(stops), false);
    for (size_t i = 0; i < pairs.size(); ++i) {
      const auto& [u, w, t] = pairs[i];
      ++stats_.checked_arm_moves;
      if (!blocked[i]) continue;
      arm_blocked_[static_cast<int64_t>(u) * static_cast<int64_t>(n) + w] = true;
      ++stats_.blocked_arm_moves;
      any_blocked[static_cast<size_t>(indexed_->stop(u))] = true;
    }
    // Each stop with a blocked move gets its roadmap: the free checked moves and the fold moves.
    for (int b = 0; b < stops; ++b) {
      if (!any_blocked[static_cast<size_t>(b)]) continue;  // nothing to go around on this stop
      auto rm = std::make_unique<Roadmap>();
      rm->vertices = members[static_cast<size_t>(b)];
      const int m = static_cast<int>(rm->vertices.size());
      for (int i = 0; i < m; ++i) rm->node_of[rm->vertices[static_cast<size_t>(i)]] = i;
      rm->adj.resize(static_cast<size_t>(m) + (nb == 3 ? 1 : 0));
      if (nb == 3) {  // the fold pose joins every configuration of the stop
        for (int i = 0; i < m; ++i) {
          const double f = fold_s_[static_cast<size_t>(rm->vertices[static_cast<size_t>(i)])];
          rm->adj[static_cast<size_t>(i)].push_back({m, f});
          rm->adj[static_cast<size_t>(m)].push_back({i, f});
        }
      }
      roadmaps_[static_cast<size_t>(b)] = std::move(rm);
    }
    for (size_t i = 0; i < pairs.size(); ++i) {
      const auto& [u, w, t] = pairs[i];
      Roadmap* rm = roadmaps_[static_cast<size_t>(indexed_->stop(u))].get();
      if (blocked[i] || !rm) continue;
      const int iu = rm->node_of.at(u), iw = rm->node_of.at(w);
      rm->adj[static_cast<size_t>(iu)].push_back({iw, t});
      rm->adj[static_cast<size_t>(iw)].push_back({iu, t});
    }
  }
  stats_.arm_moves_s = since(t0);
}

double PartAwareCost::BaseTime(int u, int v) const {
  if (base_time_.empty()) return 0.0;  // a fixed base
  const int a = indexed_->stop(u), b = indexed_->stop(v);
  if (a == b) return 0.0;
  const size_t nb = static_cast<size_t>(indexed_->num_stops());
  double& t = base_time_[static_cast<size_t>(std::min(a, b)) * nb + std::max(a, b)];
  if (t < 0) {
    const Eigen::Vector3d& pa = indexed_->stop_base(std::min(a, b));
    const Eigen::Vector3d& pb = indexed_->stop_base(std::max(a, b));
    t = indexed_->metric().Base(pa, pb);
    bool straight = false;
    if (floor_) {
      // The tour motion drives rotate–drive–rotate when its segments pass its checks.
      Eigen::VectorXd qa = fold_, qb = fold_;
      qa.head<3>() = pa;
      qb.head<3>() = pb;
      straight = motion::StraightBaseMoveIsFree(*checker_, qa, qb, motion_);
    }
    if (floor_ && !straight) {
      const motion::FloorPath path = floor_->Path(pa, pb);
      if (!path.straight) {
        ++detoured_;
        if (path.found) t = std::max(t, path.time_s);
      }
    }
  }
  return t;
}

double PartAwareCost::ArmDetour(int u, int v) const {
  const Roadmap* rm =
      roadmaps_.empty() ? nullptr : roadmaps_[static_cast<size_t>(indexed_->stop(u))].get();
  if (!rm) return 0.0;
  const auto iu = rm->node_of.find(u), iv = rm->node_of.find(v);
  if (iu == rm->node_of.end() || iv == rm->node_of.end()) return 0.0;
  const double d = rm->From(
      std::min(iu->second, iv->second))[static_cast<size_t>(std::max(iu->second, iv->second))];
  return std::isfinite(d) ? d : 0.0;
}

double PartAwareCost::operator()(int u, int v) const {
  const double metric = (*indexed_)(u, v);
  if (u == v) return metric;
  if (indexed_->SameBase(u, v)) {
    if (arm_blocked_.empty() || StraightArmMove(u, v) != 1) return metric;
    return std::max(metric, ArmDetour(u, v));
  }
  // The metric's own value where nothing is blocked (exact as before), else the detour.
  const double detour = fold_s_[static_cast<size_t>(u)] + k_config_ * BaseTime(u, v) +
                        fold_s_[static_cast<size_t>(v)];
  return detour > metric + 1e-9 ? detour : metric;
}

int PartAwareCost::StraightArmMove(int u, int v) const {
  const int64_t n = static_cast<int64_t>(fold_s_.size());
  const auto it = arm_blocked_.find(static_cast<int64_t>(std::min(u, v)) * n + std::max(u, v));
  return it == arm_blocked_.end() ? -1 : (it->second ? 1 : 0);
}

const std::vector<Eigen::VectorXd>* PartAwareCost::FoldPath(int vertex) const {
  if (vertex < 0 || static_cast<size_t>(vertex) >= fold_paths_.size()) return nullptr;
  const std::vector<Eigen::VectorXd>& w = fold_paths_[static_cast<size_t>(vertex)];
  return w.empty() ? nullptr : &w;
}

PartAwareCostStats PartAwareCost::stats() const {
  PartAwareCostStats s = stats_;
  s.detoured_base_pairs = detoured_;
  return s;
}

}  // namespace manitour::plan
