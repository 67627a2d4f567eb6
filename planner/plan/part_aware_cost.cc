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
#include "planner/plan/part_aware_build.h"

namespace manitour::plan {

motion::SweepResolution EstimateResolution(const motion::MotionOptions& motion,
                                           double sweep_step_m) {
  motion::SweepResolution coarse = motion.path.resolution();
  coarse.sweep_step_m = std::max(coarse.sweep_step_m, sweep_step_m);
  coarse.check_step = std::max(coarse.check_step, 0.05);
  return coarse;
}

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
                             motion::MotionOptions motion, const motion::RobotLimits& limits,
                             PartAwareCostOptions options)
    : indexed_(&indexed),
      configurations_(configurations),
      limits_(limits),
      options_(options),
      checker_(&checker),
      fold_(fold),
      motion_(std::move(motion)) {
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
