#pragma once
// Internal to the part-aware cost (part_aware_cost.cc, part_aware_stages.cc): the roadmap of a
// base stop and what the constructor's stages share. Not part of the public API.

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
#include "planner/plan/part_aware_cost.h"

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
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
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

}  // namespace manitour::plan
