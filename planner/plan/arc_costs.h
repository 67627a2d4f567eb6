#pragma once
/// @file
/// The arc costs of the plan's GTSP (DESIGN.md step 7): the C-space metric between two vertices,
/// corrected by what motion planning found out (step 9's feedback). An arc whose motion was planned
/// and took markedly longer than the metric (a detour around the part) costs its planned duration;
/// a vertex whose planned fold (or, reversed, unfold) move is longer than the metric's fold term
/// raises every base-change arc at that vertex by the excess, since they all make that move.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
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
  void SetPartAware(const PartAwareCost* part_aware) { part_aware_ = part_aware; }
  bool SameBase(int u, int v) const { return indexed_.SameBase(u, v); }

  /// Records the planned duration of arc (u, v) (s); it replaces the metric from then on.
  void SetPlanned(int u, int v, double duration_s);
  /// Raises every base-change arc at v by `excess_s` when that is more than its current excess;
  /// returns true if it did.
  bool RaiseFold(int v, double excess_s);
  /// Arcs whose cost is a planned duration.
  int planned_arcs() const { return static_cast<int>(planned_.size()); }

  /// A key for the unordered arc (u, v).
  int64_t Key(int u, int v) const;

 private:
  IndexedCspaceMetric indexed_;
  const PartAwareCost* part_aware_ = nullptr;
  int64_t num_vertices_;
  std::unordered_map<int64_t, double> planned_;
  std::vector<double> fold_excess_;  ///< empty until a fold is raised
};

}  // namespace manitour::plan
