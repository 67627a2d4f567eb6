#pragma once
/// @file
/// The arc costs of the plan's GTSP (DESIGN.md step 7): the C-space metric between two vertices,
/// corrected by what motion planning found out (step 9's feedback). An arc whose motion was planned
/// and took markedly longer than the metric (a detour around the part) costs its planned duration;
/// a vertex whose planned fold (or, reversed, unfold) move is longer than the metric's fold term
/// raises every base-change arc at that vertex by the excess, since they all make that move; a
/// planned base move longer than the base term raises every arc between its two stops, and an arm
/// move planned around something raises the blocked arm moves between the vertices near its ends.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "planner/plan/cspace_metric.h"
#include "planner/plan/part_aware_cost.h"

namespace manitour::plan {

class ArcCosts {
 public:
  /// `configurations` (the GTSP vertices' q, vertex 0 the start) must outlive this object.
  ArcCosts(const CspaceMetric& metric, const std::vector<Eigen::VectorXd>* configurations);

  /// The arc's cost (s): its planned duration when one was recorded, else the metric (plus the
  /// fold excesses of both ends for a base change). Symmetric.
  double operator()(int u, int v) const;
  /// The cost before motion feedback (s): the part-aware cost when one is set (SetPartAware), else
  /// the C-space metric.
  double Metric(int u, int v) const { return part_aware_ ? (*part_aware_)(u, v) : indexed_(u, v); }
  /// The fold term of vertex v (s) in that cost.
  double FoldTerm(int v) const { return part_aware_ ? part_aware_->fold_s(v) : indexed_.fold_s(v); }
  /// The C-space metric by index (what a part-aware cost starts from).
  const IndexedCspaceMetric& indexed() const { return indexed_; }
  /// From now on the costs start from `part_aware` (part_aware_cost.h: the ways around the part and
  /// the obstacles) instead of the metric; it must outlive this object.
  void SetPartAware(PartAwareCost* part_aware) { part_aware_ = part_aware; }
  /// The part-aware cost's straight arm move between u and v (PartAwareCost::StraightArmMove):
  /// 1 blocked, 0 free, -1 not checked or no part-aware cost.
  int StraightArmMove(int u, int v) const {
    return part_aware_ ? part_aware_->StraightArmMove(u, v) : -1;
  }
  /// PartAwareCost::CheckArmMovesOf(u) (0 without a part-aware cost).
  int CheckArmMovesOf(int u) { return part_aware_ ? part_aware_->CheckArmMovesOf(u) : 0; }
  /// PartAwareCost::CheckArmMove(u, v) (-1 without a part-aware cost).
  int CheckArmMove(int u, int v) { return part_aware_ ? part_aware_->CheckArmMove(u, v) : -1; }
  /// PartAwareCost::ExpandStopsOf(vertices): the stops newly costed (empty without a part-aware
  /// cost).
  std::vector<int> ExpandStopsOf(const std::vector<int>& vertices) {
    return part_aware_ ? part_aware_->ExpandStopsOf(vertices) : std::vector<int>{};
  }
  /// PartAwareCost::TakeRecosted() (empty without a part-aware cost).
  std::vector<int> TakeRecosted() {
    return part_aware_ ? part_aware_->TakeRecosted() : std::vector<int>{};
  }
  bool SameBase(int u, int v) const { return indexed_.SameBase(u, v); }

  /// Optimistic costs: every arm move on one stop not planned yet costs the C-space metric (its
  /// straight move, a lower bound) instead of the part-aware estimate (which goes around a blocked
  /// straight line through the stop's roadmap, often longer than the way the planner finds). What
  /// an exact proof needs: a tour optimal for these costs whose arcs are all planned is optimal.
  void SetOptimistic(bool optimistic) { optimistic_ = optimistic; }
  /// Records the planned duration of arc (u, v) (s); it replaces the metric from then on.
  void SetPlanned(int u, int v, double duration_s);
  /// Arc (u, v) was planned (motion feedback): unless SetPlanned gives it a duration, it took its
  /// estimate, which the optimistic costs keep for it instead of the lower bound (a proof counts
  /// planned arcs at what they take). Returns false if it was marked before.
  bool SetEvaluated(int u, int v) { return evaluated_.insert(Key(u, v)).second; }
  /// Raises every base-change arc at v by `excess_s` when that is more than its current excess;
  /// returns true if it did.
  bool RaiseFold(int v, double excess_s);
  /// The base term (s, before k_config) between the stops of u and v in the cost before motion
  /// feedback: the part-aware one when set (a floor path around what blocks the straight drive),
  /// else the metric's rotate–drive–rotate time; 0 on one stop.
  double BaseTerm(int u, int v) const;
  /// Raises every base-change arc between the stops of u and v so that its base term is at least
  /// `base_s` (a planned base move between them: every such arc drives it); returns true if it did.
  bool RaiseBase(int u, int v, double base_s);
  /// An arm move from u to v on one stop was planned around something and took `excess_s` more
  /// than its estimate: the arm moves between the `near` vertices of u's stop nearest to u
  /// (u among them) and those nearest to v likely go around the same thing. Each whose straight
  /// line is blocked (`blocked(a, b)`, asked only for moves PartAwareCost did not check) costs at
  /// least its estimate plus that excess from now on. Returns how many arcs it raised.
  int RaiseAround(int u, int v, double excess_s, int near,
                  const std::function<bool(int, int)>& blocked);
  /// Vertex v's configuration.
  const Eigen::VectorXd& q(int v) const { return indexed_.q(v); }
  /// Arcs whose cost is a planned duration.
  int planned_arcs() const { return static_cast<int>(planned_.size()); }

  /// A key for the unordered arc (u, v).
  int64_t Key(int u, int v) const;

 private:
  /// A key for the unordered pair of u's and v's base stops.
  int64_t StopKey(int u, int v) const;

  IndexedCspaceMetric indexed_;
  PartAwareCost* part_aware_ = nullptr;
  int64_t num_vertices_;
  std::unordered_map<int64_t, double> planned_;
  std::unordered_set<int64_t> evaluated_;  ///< arcs planned (SetEvaluated)
  std::vector<double> fold_excess_;        ///< empty until a fold is raised
  /// Base-term excess (s) by stop pair (min · stops + max).
  std::unordered_map<int64_t, double> base_excess_;
  bool optimistic_ = false;
  /// Arm-move excess (s) by arc key, from RaiseAround.
  std::unordered_map<int64_t, double> arm_excess_;
};

}  // namespace manitour::plan
