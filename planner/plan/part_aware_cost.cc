#include "planner/plan/part_aware_cost.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <queue>
#include <tuple>
#include <utility>

#include "planner/common/demand.h"
#include "planner/common/parallel.h"
#include "planner/common/random.h"
#include "planner/motion/shortcut.h"
#include "planner/motion/time_parametrization.h"

namespace manitour::plan {

// The configurations of one base stop and its fold pose (the last node), joined by the straight
// arm moves found free, the blocked ones gone round through a via, and every configuration's fold
// move. Its shortest routes are computed on demand (from any thread) and kept.
struct PartAwareCost::Roadmap {
  struct Edge {
    int to;
    double s;
    std::vector<Eigen::VectorXd> mid;  // configurations passed between the two nodes, in order
  };
  struct Tree {
    std::vector<double> dist;    // node → shortest time from the source
    std::vector<int> prev;       // node → the node it is reached from, -1: none
    std::vector<int> prev_edge;  // node → the index of that edge in adj[prev]
  };
  std::vector<int> vertices;       // node → vertex
  std::vector<Eigen::VectorXd> q;  // node → configuration (the last: the fold pose, if any)
  std::map<int, int> node_of;      // vertex → node
  std::vector<std::vector<Edge>> adj;
  mutable std::mutex mutex;
  mutable std::map<int, Tree> trees;  // source node → its tree (entries never change once made)

  void Join(int a, int b, double t, std::vector<Eigen::VectorXd> mid_ab) {
    std::vector<Eigen::VectorXd> mid_ba(mid_ab.rbegin(), mid_ab.rend());
    adj[static_cast<size_t>(a)].push_back({b, t, std::move(mid_ab)});
    adj[static_cast<size_t>(b)].push_back({a, t, std::move(mid_ba)});
  }

  const Tree& From(int source) const {
    {
      std::lock_guard<std::mutex> lock(mutex);
      auto it = trees.find(source);
      if (it != trees.end()) return it->second;
    }
    Tree tree;
    tree.dist.assign(adj.size(), std::numeric_limits<double>::infinity());
    tree.prev.assign(adj.size(), -1);
    tree.prev_edge.assign(adj.size(), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    tree.dist[static_cast<size_t>(source)] = 0;
    open.push({0, source});
    while (!open.empty()) {
      const auto [t, x] = open.top();
      open.pop();
      if (t > tree.dist[static_cast<size_t>(x)]) continue;
      const std::vector<Edge>& out = adj[static_cast<size_t>(x)];
      for (size_t e = 0; e < out.size(); ++e) {
        const int y = out[e].to;
        if (t + out[e].s < tree.dist[static_cast<size_t>(y)]) {
          tree.dist[static_cast<size_t>(y)] = t + out[e].s;
          tree.prev[static_cast<size_t>(y)] = x;
          tree.prev_edge[static_cast<size_t>(y)] = static_cast<int>(e);
          open.push({t + out[e].s, y});
        }
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    return trees.emplace(source, std::move(tree)).first->second;  // or the one made meanwhile
  }

  /// The configurations strictly between nodes a and b on the shortest route from a to b
  /// (empty when b is unreachable or adjacent by a straight move).
  std::vector<Eigen::VectorXd> Route(int a, int b) const {
    const Tree& tree = From(a);
    std::vector<Eigen::VectorXd> back;  // reversed
    if (!std::isfinite(tree.dist[static_cast<size_t>(b)])) return back;
    for (int y = b; y != a;) {
      const int x = tree.prev[static_cast<size_t>(y)];
      const Edge& e =
          adj[static_cast<size_t>(x)][static_cast<size_t>(tree.prev_edge[static_cast<size_t>(y)])];
      if (y != b) back.push_back(q[static_cast<size_t>(y)]);
      back.insert(back.end(), e.mid.rbegin(), e.mid.rend());
      y = x;
    }
    return {back.rbegin(), back.rend()};
  }
};

motion::SweepResolution EstimateResolution(const motion::MotionOptions& motion,
                                           double sweep_step_m) {
  motion::SweepResolution coarse = motion.path.resolution();
  coarse.sweep_step_m = std::max(coarse.sweep_step_m, sweep_step_m);
  coarse.check_step = std::max(coarse.check_step, 0.05);
  return coarse;
}

// What the stages of the constructor share: the inputs, the joint moves' limits and the costs'
// checks.
struct PartAwareCost::Build {
  const std::vector<Configuration>& configurations;
  const CollisionChecker& checker;
  const Eigen::VectorXd& fold;
  const motion::MotionOptions& motion;
  const motion::RobotLimits& limits;
  const PartAwareCostOptions& options;
  int nb;                            // base coordinates
  Eigen::Index dofs;                 // coordinates
  size_t n;                          // vertices
  size_t num_stops;                  // base stops (IndexedCspaceMetric::stop)
  std::vector<int> joints;           // what a fold or arm move moves
  Eigen::VectorXd v_joint, a_joint;  // joint moves' limits: the base entries never move in them
  motion::SweepResolution coarse;
  double margin;
  std::vector<char> vertex_free;  // each configuration free with the margin, checked once

  Build(const IndexedCspaceMetric& indexed, const std::vector<Configuration>& configurations_in,
        const CollisionChecker& checker_in, const Eigen::VectorXd& fold_in,
        const motion::MotionOptions& motion_in, const motion::RobotLimits& limits_in,
        const PartAwareCostOptions& options_in)
      : configurations(configurations_in),
        checker(checker_in),
        fold(fold_in),
        motion(motion_in),
        limits(limits_in),
        options(options_in),
        nb(indexed.metric().options().base_dofs),
        dofs(indexed.metric().size()),
        n(configurations_in.size()),
        num_stops(static_cast<size_t>(indexed.num_stops())),
        v_joint(limits_in.v_max),
        a_joint(limits_in.a_max),
        coarse(EstimateResolution(motion_in, options_in.sweep_step_m)),
        margin(motion_in.path.margin_m),
        vertex_free(n, 0) {
    for (int j = nb; j < dofs; ++j) joints.push_back(j);
    v_joint.head(nb).setOnes();
    a_joint.head(nb).setOnes();
    // The moves between configurations then check only what lies between (the same verdicts).
    ParallelFor(options.threads, n, [&](size_t v) {
      vertex_free[v] = checker.IsFreeWithMargin(q(static_cast<int>(v)), margin);
    });
  }
  const Eigen::VectorXd& q(int v) const { return configurations[static_cast<size_t>(v)].q; }
  // x with its joints at the fold pose.
  Eigen::VectorXd Folded(const Eigen::VectorXd& x) const {
    Eigen::VectorXd y = x;
    y.tail(dofs - nb) = fold.tail(dofs - nb);
    return y;
  }
  double PathTime(const std::vector<Eigen::VectorXd>& w) const {
    return motion::PathDuration(w, v_joint, a_joint);
  }
  bool FreeMove(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    return motion::SweptSegmentIsFree(checker, a, b, coarse, margin);
  }
  // The path through `w` (its ends: configurations u and v) passes the swept checks.
  bool FreeBetween(int u, int v, const std::vector<Eigen::VectorXd>& w) const {
    return vertex_free[static_cast<size_t>(u)] && vertex_free[static_cast<size_t>(v)] &&
           motion::SweptPathIsFree(checker, w, coarse, margin, nullptr, true);
  }
  // The straight move between configurations u and v passes the swept checks.
  bool FreeStraight(int u, int v) const { return FreeBetween(u, v, {q(u), q(v)}); }
  void Tighten(std::vector<Eigen::VectorXd>* path) const;
};

// A fold path made faster where the checks allow (the tour motion drives it as it is): waypoints
// skipped (from each, straight on to the farthest one reachable), then each inner waypoint
// pulled toward its neighbours' midpoint while that shortens the move.
void PartAwareCost::Build::Tighten(std::vector<Eigen::VectorXd>* path) const {
  std::vector<Eigen::VectorXd>& w = *path;
  w = motion::FarthestInSight(
      w, [this](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return FreeMove(a, b); });
  for (int pass = 0; pass < 3; ++pass) {
    bool moved = false;
    for (size_t k = 1; k + 1 < w.size(); ++k) {
      const double now = PathTime({w[k - 1], w[k], w[k + 1]});
      for (const double f : {0.5, 0.25}) {
        const Eigen::VectorXd c = w[k] + f * (0.5 * (w[k - 1] + w[k + 1]) - w[k]);
        if (PathTime({w[k - 1], c, w[k + 1]}) >= now - 1e-3) continue;
        if (!FreeMove(w[k - 1], c) || !FreeMove(c, w[k + 1])) continue;
        w[k] = c;
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
}

PartAwareCost::~PartAwareCost() = default;

PartAwareCost::PartAwareCost(const IndexedCspaceMetric& indexed,
                             const std::vector<Configuration>& configurations,
                             const CollisionChecker& checker, const Eigen::VectorXd& fold,
                             const motion::MotionOptions& motion, const motion::RobotLimits& limits,
                             PartAwareCostOptions options)
    : indexed_(&indexed),
      configurations_(configurations),
      limits_(limits),
      options_(options),
      checker_(&checker),
      fold_(fold),
      motion_(motion) {
  MANITOUR_DEMAND(options.sweep_step_m > 0 && options.arm_neighbours >= 0 &&
                  options.fold_anchor_tries >= 0 && options.arm_via_steps >= 0);
  k_config_ = indexed.metric().options().k_config;
  for (size_t v = 0; v < configurations.size(); ++v)
    fold_s_.push_back(indexed.fold_s(static_cast<int>(v)));
  fold_paths_.resize(configurations.size());
  MANITOUR_DEMAND(fold.size() == indexed.metric().size() &&
                  limits.lower.size() == indexed.metric().size());
  build_ =
      std::make_unique<Build>(indexed, configurations_, checker, fold_, motion_, limits_, options_);
  const Build& in = *build_;
  SetUpFloor(in);
  stop_members_.resize(in.num_stops);
  for (size_t v = 0; v < in.n; ++v)
    stop_members_[static_cast<size_t>(indexed.stop(static_cast<int>(v)))].push_back(
        static_cast<int>(v));
  stop_expanded_.assign(in.num_stops, 0);
  if (options.arm_neighbours > 0) roadmaps_.resize(in.num_stops);
  if (!base_time_.empty()) CostBaseMoves(in);
  expanded_.assign(configurations.size(), 0);
  recosted_.assign(configurations.size(), 0);
  if (!options.lazy_stops || in.num_stops == 1) {  // one stop (a fixed base): every tour uses it
    std::vector<int> all(in.num_stops);
    for (size_t b = 0; b < in.num_stops; ++b) all[b] = static_cast<int>(b);
    ExpandStops(all);
  }
  TakeRecosted();  // the costs as constructed: nothing changed yet
}

std::vector<int> PartAwareCost::ExpandStops(const std::vector<int>& stops) {
  std::vector<int> fresh;
  for (const int b : stops) {
    if (b < 0 || static_cast<size_t>(b) >= stop_expanded_.size() ||
        stop_expanded_[static_cast<size_t>(b)])
      continue;
    stop_expanded_[static_cast<size_t>(b)] = 1;
    fresh.push_back(b);
  }
  if (fresh.empty()) return fresh;
  std::sort(fresh.begin(), fresh.end());
  const Build& in = *build_;
  using Clock = std::chrono::steady_clock;
  const auto since = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  auto t0 = Clock::now();
  if (options_.fold_paths && in.nb == 3) CostFolds(in, fresh);
  stats_.folds_s += since(t0);
  t0 = Clock::now();
  if (options_.arm_neighbours > 0) CostArmMoves(in, fresh);
  stats_.arm_moves_s += since(t0);
  for (const int b : fresh) {
    for (const int v : stop_members_[static_cast<size_t>(b)]) recosted_[static_cast<size_t>(v)] = 1;
  }
  stats_.expanded_stops += static_cast<int>(fresh.size());
  return fresh;
}

std::vector<int> PartAwareCost::ExpandStopsOf(const std::vector<int>& vertices) {
  std::vector<int> stops;
  for (const int v : vertices) {
    if (v >= 0 && static_cast<size_t>(v) < configurations_.size())
      stops.push_back(indexed_->stop(v));
  }
  return ExpandStops(stops);
}

bool PartAwareCost::StopExpanded(int stop) const {
  return stop >= 0 && static_cast<size_t>(stop) < stop_expanded_.size() &&
         stop_expanded_[static_cast<size_t>(stop)];
}

std::vector<int> PartAwareCost::TakeRecosted() {
  std::vector<int> out;
  for (size_t v = 0; v < recosted_.size(); ++v) {
    if (recosted_[v]) out.push_back(static_cast<int>(v));
    recosted_[v] = 0;
  }
  return out;
}

int PartAwareCost::CheckArmMove(int u, int v) {
  if (u == v || !indexed_->SameBase(u, v)) return -1;
  ExpandStops({indexed_->stop(u)});
  const int known = StraightArmMove(u, v);
  if (known >= 0) return known;
  const bool blocked = !build_->FreeStraight(u, v);
  arm_blocked_[PairKey(u, v)] = blocked;
  if (blocked) recosted_[static_cast<size_t>(u)] = recosted_[static_cast<size_t>(v)] = 1;
  ++stats_.expanded_arm_moves;
  stats_.expanded_blocked += blocked;
  return blocked ? 1 : 0;
}

int PartAwareCost::CheckArmMovesOf(int u) {
  if (u < 0 || static_cast<size_t>(u) >= expanded_.size() || expanded_[static_cast<size_t>(u)])
    return 0;
  const int b = indexed_->stop(u);
  if (roadmaps_.empty()) return 0;  // no arm moves costed (arm_neighbours 0)
  ExpandStops({b});
  expanded_[static_cast<size_t>(u)] = 1;
  ++stats_.expanded_vertices;
  const std::vector<int>& members = stop_members_[static_cast<size_t>(b)];
  std::vector<int> others;
  for (const int w : members) {
    if (configurations_[static_cast<size_t>(w)].task !=
            configurations_[static_cast<size_t>(u)].task &&
        StraightArmMove(u, w) < 0)
      others.push_back(w);
  }
  if (!roadmaps_[static_cast<size_t>(b)]) {
    // A stop whose checked moves were all free: its roadmap now, with those moves.
    roadmaps_[static_cast<size_t>(b)] = NewRoadmap(members);
    Roadmap& rm = *roadmaps_[static_cast<size_t>(b)];
    for (const int x : members) {
      for (const int y : members) {
        if (x < y && StraightArmMove(x, y) == 0)
          rm.Join(rm.node_of.at(x), rm.node_of.at(y), (*indexed_)(x, y), {});
      }
    }
  }
  std::vector<char> blocked(others.size(), 0);
  ParallelFor(options_.threads, others.size(),
              [&](size_t i) { blocked[i] = !build_->FreeStraight(u, others[i]); });
  // The free moves join the roadmap (shorter ways round for every blocked move of the stop).
  Roadmap& rm = *roadmaps_[static_cast<size_t>(b)];
  for (size_t i = 0; i < others.size(); ++i) {
    if (!blocked[i])
      rm.Join(rm.node_of.at(u), rm.node_of.at(others[i]), (*indexed_)(u, others[i]), {});
  }
  rm.trees.clear();
  for (const int w : members) recosted_[static_cast<size_t>(w)] = 1;  // their ways round changed
  int found = 0;  // blocked moves that now cost more than the metric (their way round)
  for (size_t i = 0; i < others.size(); ++i) {
    arm_blocked_[PairKey(u, others[i])] = blocked[i];
    if (blocked[i]) {
      ++stats_.expanded_blocked;
      if ((*this)(u, others[i]) > (*indexed_)(u, others[i]) + 1e-9) ++found;
    }
  }
  stats_.expanded_arm_moves += static_cast<int>(others.size());
  return found;
}

void PartAwareCost::SetUpFloor(const Build& in) {
  const int nb = in.nb;
  const size_t n = in.n, num_stops = in.num_stops;
  const PartAwareCostOptions& options = in.options;
  const CollisionChecker& checker = in.checker;
  const Eigen::VectorXd& fold = in.fold;
  const motion::MotionOptions& motion = in.motion;
  const motion::RobotLimits& limits = in.limits;
  // The floor paths cover the area around the base stops.
  if (nb == 3) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
    for (size_t v = 0; v < n; ++v) {
      const Eigen::VectorXd& qv = in.q(static_cast<int>(v));
      lo = lo.cwiseMin(qv.head<2>());
      hi = hi.cwiseMax(qv.head<2>());
    }
    base_time_.assign(num_stops * num_stops, -1.0);
    if (options.floor_paths && num_stops > 1) {
      lo.array() -= options.workspace_pad_m;
      hi.array() += options.workspace_pad_m;
      floor_ =
          std::make_unique<motion::FloorPaths>(checker, fold, lo, hi, motion.base, options.floor);
      // The planned base detours stay on the floor grid's area.
      base_limits_ = limits;
      base_limits_.lower.head<2>() = lo;
      base_limits_.upper.head<2>() = hi;
    }
  }
}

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
            mask[static_cast<size_t>(j)] = (state >> (j % 60)) & 1u;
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

std::unique_ptr<PartAwareCost::Roadmap> PartAwareCost::NewRoadmap(
    const std::vector<int>& members) const {
  auto rm = std::make_unique<Roadmap>();
  rm->vertices = members;
  const int m = static_cast<int>(members.size());
  for (int i = 0; i < m; ++i) {
    rm->node_of[members[static_cast<size_t>(i)]] = i;
    rm->q.push_back(indexed_->q(members[static_cast<size_t>(i)]));
  }
  const int nb = indexed_->metric().options().base_dofs;
  rm->adj.resize(static_cast<size_t>(m) + (nb == 3 ? 1 : 0));
  if (nb == 3 && m > 0) {  // the fold pose joins every configuration of the stop
    Eigen::VectorXd folded = rm->q.front();
    folded.tail(folded.size() - nb) = fold_.tail(folded.size() - nb);
    rm->q.push_back(folded);
    for (int i = 0; i < m; ++i) {
      const size_t v = static_cast<size_t>(members[static_cast<size_t>(i)]);
      std::vector<Eigen::VectorXd> mid;
      if (fold_paths_[v].size() > 2)
        mid.assign(fold_paths_[v].begin() + 1, fold_paths_[v].end() - 1);
      rm->Join(i, m, fold_s_[v], std::move(mid));
    }
  }
  return rm;
}

void PartAwareCost::CostBaseMoves(const Build& in) {
  const size_t num_stops = in.num_stops;
  const PartAwareCostOptions& options = in.options;
  // The base term of every pair of stops (a floor path where the straight drive is blocked), in
  // parallel: independent checks and searches, the same on every run.
  if (!base_time_.empty()) {
    std::vector<std::pair<int, int>> stop_pairs;
    for (size_t a = 0; a < num_stops; ++a)
      for (size_t b = a + 1; b < num_stops; ++b)
        stop_pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
    std::vector<char> detoured(stop_pairs.size(), 0);
    ParallelFor(options.threads, stop_pairs.size(), [&](size_t i) {
      const auto [a, b] = stop_pairs[i];
      bool d = false;
      base_time_[static_cast<size_t>(a) * num_stops + static_cast<size_t>(b)] =
          StopsBaseTime(a, b, &d);
      detoured[i] = d;
    });
    for (const char d : detoured) stats_.detoured_base_pairs += d;
  }
}

double PartAwareCost::BaseTime(int u, int v) const {
  if (base_time_.empty()) return 0.0;  // a fixed base
  const int a = indexed_->stop(u), b = indexed_->stop(v);
  if (a == b) return 0.0;
  const size_t nb = static_cast<size_t>(indexed_->num_stops());
  return base_time_[static_cast<size_t>(std::min(a, b)) * nb + std::max(a, b)];
}

double PartAwareCost::StopsBaseTime(int a, int b, bool* detoured) const {
  const Eigen::Vector3d& pa = indexed_->stop_base(a);
  const Eigen::Vector3d& pb = indexed_->stop_base(b);
  const double t = indexed_->metric().Base(pa, pb);
  *detoured = false;
  if (!floor_) return t;
  // The tour motion drives rotate–drive–rotate when its segments pass its checks (then the
  // metric's term, exactly); else the floor path or, where that fails its checks, a planned
  // detour (turning while driving where a turn on the spot is blocked): the same leg here.
  Eigen::VectorXd qa = fold_, qb = fold_;
  qa.head<3>() = pa;
  qb.head<3>() = pb;
  if (motion::StraightBaseMoveIsFree(*checker_, qa, qb, motion_)) return t;
  *detoured = true;
  motion::MotionOptions o = motion_;
  o.floor = floor_.get();
  return motion::BaseLegDuration(*checker_, base_limits_, qa, qb, o);
}

const PartAwareCost::Roadmap* PartAwareCost::RoadmapOf(int u, int v, int* iu, int* iv) const {
  const Roadmap* rm =
      roadmaps_.empty() ? nullptr : roadmaps_[static_cast<size_t>(indexed_->stop(u))].get();
  if (!rm) return nullptr;
  const auto a = rm->node_of.find(u), b = rm->node_of.find(v);
  if (a == rm->node_of.end() || b == rm->node_of.end()) return nullptr;
  *iu = a->second;
  *iv = b->second;
  return rm;
}

double PartAwareCost::ArmDetour(int u, int v) const {
  int iu = 0, iv = 0;
  const Roadmap* rm = RoadmapOf(u, v, &iu, &iv);
  if (!rm) return 0.0;
  const double d = rm->From(std::min(iu, iv)).dist[static_cast<size_t>(std::max(iu, iv))];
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

int64_t PartAwareCost::PairKey(int u, int v) const {
  return static_cast<int64_t>(std::min(u, v)) * static_cast<int64_t>(fold_s_.size()) +
         std::max(u, v);
}

int PartAwareCost::StraightArmMove(int u, int v) const {
  const auto it = arm_blocked_.find(PairKey(u, v));
  return it == arm_blocked_.end() ? -1 : (it->second ? 1 : 0);
}

std::vector<Eigen::VectorXd> PartAwareCost::ArmVia(int u, int v) const {
  const int64_t n = static_cast<int64_t>(fold_s_.size());
  if (u < 0 || v < 0 || u >= n || v >= n || u == v) return {};
  if (StraightArmMove(u, v) != 1) return {};  // free, or not checked: no way round costed
  // The route the cost went round (ArmDetour: from the smaller node), in the leg's direction.
  int iu = 0, iv = 0;
  const Roadmap* rm = RoadmapOf(u, v, &iu, &iv);
  if (!rm) return {};
  std::vector<Eigen::VectorXd> via = rm->Route(std::min(iu, iv), std::max(iu, iv));
  if (iu > iv) std::reverse(via.begin(), via.end());
  return via;
}

const std::vector<Eigen::VectorXd>* PartAwareCost::FoldPath(int vertex) const {
  if (vertex < 0 || static_cast<size_t>(vertex) >= fold_paths_.size()) return nullptr;
  const std::vector<Eigen::VectorXd>& w = fold_paths_[static_cast<size_t>(vertex)];
  return w.empty() ? nullptr : &w;
}

PartAwareCostStats PartAwareCost::stats() const { return stats_; }

}  // namespace manitour::plan
