#include "planner/plan/part_aware_cost.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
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

PartAwareCost::~PartAwareCost() = default;

PartAwareCost::PartAwareCost(const IndexedCspaceMetric& indexed,
                             const std::vector<Configuration>& configurations,
                             const CollisionChecker& checker, const Eigen::VectorXd& fold,
                             const motion::MotionOptions& motion, const motion::RobotLimits& limits,
                             PartAwareCostOptions options)
    : indexed_(&indexed) {
  MANITOUR_DEMAND(options.sweep_step_m > 0 && options.arm_neighbours >= 0 &&
                  options.fold_join_tries >= 0 && options.fold_time_cap_s > 0);
  const CspaceMetric& metric = indexed.metric();
  k_config_ = metric.options().k_config;
  const int nb = metric.options().base_dofs;
  const size_t n = configurations.size();
  for (size_t v = 0; v < n; ++v) fold_s_.push_back(indexed.fold_s(static_cast<int>(v)));
  const Eigen::Index dofs = metric.size();
  MANITOUR_DEMAND(fold.size() == dofs && limits.lower.size() == dofs);
  std::vector<int> joints;
  for (int j = nb; j < dofs; ++j) joints.push_back(j);
  // Joint moves' limits: the base entries never move in them.
  Eigen::VectorXd v_joint = limits.v_max, a_joint = limits.a_max;
  v_joint.head(nb).setOnes();
  a_joint.head(nb).setOnes();
  auto path_time = [&](const std::vector<Eigen::VectorXd>& w) {
    double t = 0;
    for (size_t i = 1; i < w.size(); ++i)
      t += motion::SegmentDuration(w[i - 1], w[i], v_joint, a_joint);
    return t;
  };
  motion::SweepResolution coarse = motion.path.resolution();
  coarse.sweep_step_m = std::max(coarse.sweep_step_m, options.sweep_step_m);
  coarse.check_step = std::max(coarse.check_step, 0.05);
  const double margin = motion.path.margin_m;
  auto free_move = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return motion::SweptSegmentIsFree(checker, a, b, coarse, margin);
  };
  auto q = [&](int v) -> const Eigen::VectorXd& {
    return configurations[static_cast<size_t>(v)].q;
  };

  // Worker threads for the independent checks below (results do not depend on their number).
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  auto parallel = [&arena](size_t count, const std::function<void(size_t)>& body) {
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, count),
                        [&](const tbb::blocked_range<size_t>& r) {
                          for (size_t i = r.begin(); i != r.end(); ++i) body(i);
                        });
    });
  };

  // Base stops: vertices whose bases agree within the metric's tolerances share one.
  if (nb == 3) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
    for (size_t v = 0; v < n; ++v) {
      const Eigen::VectorXd& qv = q(static_cast<int>(v));
      int id = -1;
      for (size_t b = 0; b < bases_.size() && id < 0; ++b) {
        Eigen::VectorXd qb = qv;
        qb.head<3>() = bases_[b];
        if (metric.SameBase(qv, qb)) id = static_cast<int>(b);
      }
      if (id < 0) {
        id = static_cast<int>(bases_.size());
        bases_.push_back(qv.head<3>());
      }
      base_of_.push_back(id);
      lo = lo.cwiseMin(qv.head<2>());
      hi = hi.cwiseMax(qv.head<2>());
    }
    base_time_.assign(bases_.size() * bases_.size(), -1.0);
    if (options.floor_paths && bases_.size() > 1) {
      lo.array() -= options.workspace_pad_m;
      hi.array() += options.workspace_pad_m;
      floor_ = std::make_unique<motion::FloorPaths>(checker, fold, lo, hi, motion.base.diff_drive(),
                                                    options.floor);
    }
  } else {
    base_of_.assign(n, 0);
  }
  const int stops = nb == 3 ? static_cast<int>(bases_.size()) : 1;
  std::vector<std::vector<int>> stop_vertices(static_cast<size_t>(stops));
  for (size_t v = 0; v < n; ++v)
    stop_vertices[static_cast<size_t>(base_of_[v])].push_back(static_cast<int>(v));

  // Fold moves: a blocked straight one costs its planned path (the tour motion's problem, planned
  // here at the coarser resolution and with a smaller budget: an estimate). On one stop the arm
  // folds from nearby configurations along nearly the same way: a blocked vertex first tries to
  // join a path already planned on its stop (the straight move to that path's first waypoint after
  // its start, from the nearest starts first), and plans its own only when none joins. The straight
  // checks run in parallel; each stop's paths in vertex order (the same on every run).
  motion::PathPlannerOptions fold_planning = motion.path;
  fold_planning.sweep_step_m = coarse.sweep_step_m;
  fold_planning.check_step = coarse.check_step;
  fold_planning.max_iterations = std::min(fold_planning.max_iterations, options.fold_iterations);
  fold_planning.simplify_steps = std::min(fold_planning.simplify_steps, 20);
  fold_planning.max_time_s = options.fold_time_cap_s;
  if (options.fold_paths && nb == 3) {
    auto folded_of = [&](int v) {
      Eigen::VectorXd folded = q(v);
      folded.tail(dofs - nb) = fold.tail(dofs - nb);
      return folded;
    };
    std::vector<char> blocked(n, 0);
    parallel(n, [&](size_t v) {
      blocked[v] = !free_move(q(static_cast<int>(v)), folded_of(static_cast<int>(v)));
    });
    std::vector<int> blocked_count(static_cast<size_t>(stops), 0),
        planned_count(static_cast<size_t>(stops), 0);
    const bool join = static_cast<int>(n) > options.fold_join_above;
    parallel(static_cast<size_t>(stops), [&](size_t b) {
      std::vector<motion::PathResult> library;  // paths planned on this stop
      for (int v : stop_vertices[b]) {
        if (!blocked[static_cast<size_t>(v)]) continue;
        ++blocked_count[b];
        std::vector<std::pair<double, size_t>> nearest;
        for (size_t k = 0; k < library.size() && join; ++k) {
          if (library[k].waypoints.size() < 3) continue;
          nearest.emplace_back((library[k].waypoints.front() - q(v)).tail(dofs - nb).norm(), k);
        }
        const size_t tries =
            std::min<size_t>(nearest.size(), static_cast<size_t>(options.fold_join_tries));
        std::partial_sort(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(tries),
                          nearest.end());
        std::vector<Eigen::VectorXd> path;
        for (size_t t = 0; t < tries && path.empty(); ++t) {
          const std::vector<Eigen::VectorXd>& w = library[nearest[t].second].waypoints;
          Eigen::VectorXd entry = w[1];
          entry.head(nb) = q(v).head(nb);
          if (!free_move(q(v), entry)) continue;
          path.push_back(q(v));
          for (size_t i = 1; i < w.size(); ++i) {
            path.push_back(w[i]);
            path.back().head(nb) = q(v).head(nb);
          }
        }
        if (path.empty()) {
          motion::PathResult planned = motion::PlanPath(checker, q(v), folded_of(v), joints,
                                                        limits.lower, limits.upper, fold_planning);
          if (!planned.ok()) continue;
          path = planned.waypoints;
          library.push_back(std::move(planned));
        }
        ++planned_count[b];
        fold_s_[static_cast<size_t>(v)] =
            std::max(fold_s_[static_cast<size_t>(v)], path_time(path));
      }
    });
    for (int b = 0; b < stops; ++b) {
      stats_.blocked_folds += blocked_count[static_cast<size_t>(b)];
      stats_.planned_folds += planned_count[static_cast<size_t>(b)];
    }
  }

  // Arm moves on one stop: each vertex's nearest vertices of other tasks, checked straight (the
  // neighbour lists and the checks in parallel, the roadmaps built in vertex order).
  if (options.arm_neighbours > 0) {
    roadmaps_.resize(static_cast<size_t>(stops));
    for (int b = 0; b < stops; ++b) {
      auto rm = std::make_unique<Roadmap>();
      rm->vertices = stop_vertices[static_cast<size_t>(b)];
      for (size_t i = 0; i < rm->vertices.size(); ++i)
        rm->node_of[rm->vertices[i]] = static_cast<int>(i);
      const int m = static_cast<int>(rm->vertices.size());
      rm->adj.resize(static_cast<size_t>(m) + (nb == 3 ? 1 : 0));
      // Per node: its nearest nodes of other tasks (metric value, node), nearest first.
      std::vector<std::vector<std::pair<double, int>>> near(static_cast<size_t>(m));
      parallel(static_cast<size_t>(m), [&](size_t i) {
        const int u = rm->vertices[i];
        std::vector<std::pair<double, int>> all;
        for (int j = 0; j < m; ++j) {
          const int w = rm->vertices[static_cast<size_t>(j)];
          if (configurations[static_cast<size_t>(w)].task ==
              configurations[static_cast<size_t>(u)].task)
            continue;
          all.emplace_back(indexed(u, w), j);
        }
        const size_t k = std::min(all.size(), static_cast<size_t>(options.arm_neighbours));
        std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k), all.end());
        all.resize(k);
        near[i] = std::move(all);
      });
      // The distinct pairs in the order the loop below meets them, checked in parallel.
      std::vector<std::pair<int, int>> pairs;
      std::unordered_map<int64_t, size_t> pair_index;
      auto key_of = [n](int u, int w) {
        return static_cast<int64_t>(std::min(u, w)) * static_cast<int64_t>(n) + std::max(u, w);
      };
      for (int i = 0; i < m; ++i) {
        const int u = rm->vertices[static_cast<size_t>(i)];
        for (const auto& [d, j] : near[static_cast<size_t>(i)]) {
          const int w = rm->vertices[static_cast<size_t>(j)];
          if (pair_index.emplace(key_of(u, w), pairs.size()).second) pairs.emplace_back(u, w);
        }
      }
      std::vector<char> pair_blocked(pairs.size(), 0);
      parallel(pairs.size(), [&](size_t k) {
        pair_blocked[k] = !free_move(q(pairs[k].first), q(pairs[k].second));
      });
      bool any_blocked = false;
      for (int i = 0; i < m; ++i) {
        const int u = rm->vertices[static_cast<size_t>(i)];
        for (const auto& [d, j] : near[static_cast<size_t>(i)]) {
          const int w = rm->vertices[static_cast<size_t>(j)];
          const int64_t key = key_of(u, w);
          if (arm_blocked_.count(key)) continue;
          const bool blocked = pair_blocked[pair_index.at(key)] != 0;
          arm_blocked_[key] = blocked;
          ++stats_.checked_arm_moves;
          if (blocked) {
            ++stats_.blocked_arm_moves;
            any_blocked = true;
            continue;
          }
          rm->adj[static_cast<size_t>(i)].push_back({j, d});
          rm->adj[static_cast<size_t>(j)].push_back({i, d});
        }
        if (nb == 3) {  // the fold pose joins every configuration of the stop
          rm->adj[static_cast<size_t>(i)].push_back({m, fold_s_[static_cast<size_t>(u)]});
          rm->adj[static_cast<size_t>(m)].push_back({i, fold_s_[static_cast<size_t>(u)]});
        }
      }
      if (!any_blocked) rm.reset();  // nothing to go around on this stop
      roadmaps_[static_cast<size_t>(b)] = std::move(rm);
    }
  }
}

double PartAwareCost::BaseTime(int u, int v) const {
  if (bases_.empty()) return 0.0;
  const int a = base_of_[static_cast<size_t>(u)], b = base_of_[static_cast<size_t>(v)];
  if (a == b) return 0.0;
  const size_t nb = bases_.size();
  double& t = base_time_[static_cast<size_t>(std::min(a, b)) * nb + std::max(a, b)];
  if (t < 0) {
    const Eigen::Vector3d& pa = bases_[static_cast<size_t>(std::min(a, b))];
    const Eigen::Vector3d& pb = bases_[static_cast<size_t>(std::max(a, b))];
    t = indexed_->metric().Base(pa, pb);
    if (floor_) {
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
  const Roadmap* rm = roadmaps_.empty()
                          ? nullptr
                          : roadmaps_[static_cast<size_t>(base_of_[static_cast<size_t>(u)])].get();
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
    if (arm_blocked_.empty()) return metric;
    const int64_t n = static_cast<int64_t>(fold_s_.size());
    const auto it = arm_blocked_.find(static_cast<int64_t>(std::min(u, v)) * n + std::max(u, v));
    if (it == arm_blocked_.end() || !it->second) return metric;
    return std::max(metric, ArmDetour(u, v));
  }
  // The metric's own value where nothing is blocked (exact as before), else the detour.
  const double detour = fold_s_[static_cast<size_t>(u)] + k_config_ * BaseTime(u, v) +
                        fold_s_[static_cast<size_t>(v)];
  return detour > metric + 1e-9 ? detour : metric;
}

PartAwareCostStats PartAwareCost::stats() const {
  PartAwareCostStats s = stats_;
  s.detoured_base_pairs = detoured_;
  return s;
}

}  // namespace manitour::plan
