#include "planner/plan/arc_costs.h"

#include <algorithm>

namespace manitour::plan {

ArcCosts::ArcCosts(const CspaceMetric& metric, const std::vector<Eigen::VectorXd>* configurations)
    : indexed_(metric, configurations),
      num_vertices_(static_cast<int64_t>(configurations->size())) {}

int64_t ArcCosts::Key(int u, int v) const {
  return static_cast<int64_t>(std::min(u, v)) * num_vertices_ + std::max(u, v);
}

double ArcCosts::operator()(int u, int v) const {
  if (!planned_.empty()) {
    const auto it = planned_.find(Key(u, v));
    if (it != planned_.end()) return it->second;
  }
  if (indexed_.SameBase(u, v)) {
    const double estimate =
        optimistic_ && !evaluated_.count(Key(u, v)) ? indexed_(u, v) : Metric(u, v);
    if (arm_excess_.empty() || optimistic_) return estimate;
    const auto it = arm_excess_.find(Key(u, v));
    return it == arm_excess_.end() ? estimate : estimate + it->second;
  }
  if (fold_excess_.empty() && base_excess_.empty()) return Metric(u, v);
  double excess = 0.0;
  if (!fold_excess_.empty())
    excess += fold_excess_[static_cast<size_t>(u)] + fold_excess_[static_cast<size_t>(v)];
  if (!base_excess_.empty()) {
    const auto it = base_excess_.find(StopKey(u, v));
    if (it != base_excess_.end()) excess += indexed_.metric().options().k_config * it->second;
  }
  return Metric(u, v) + excess;
}

int64_t ArcCosts::StopKey(int u, int v) const {
  const int a = indexed_.stop(u), b = indexed_.stop(v);
  return static_cast<int64_t>(std::min(a, b)) * indexed_.num_stops() + std::max(a, b);
}

int ArcCosts::RaiseAround(int u, int v, double excess_s, int near,
                          const std::function<bool(int, int)>& blocked) {
  if (!indexed_.SameBase(u, v) || excess_s <= 1e-9 || near <= 0) return 0;
  // The `near` vertices of the stop nearest to x by the metric, x first.
  auto nearest = [&](int x) {
    std::vector<std::pair<double, int>> by_cost;
    for (int w = 0; w < num_vertices_; ++w) {
      if (w != x && indexed_.stop(w) == indexed_.stop(x)) by_cost.emplace_back(indexed_(x, w), w);
    }
    const size_t k = std::min(by_cost.size(), static_cast<size_t>(near - 1));
    std::partial_sort(by_cost.begin(), by_cost.begin() + static_cast<std::ptrdiff_t>(k),
                      by_cost.end());
    std::vector<int> out{x};
    for (size_t i = 0; i < k; ++i) out.push_back(by_cost[i].second);
    return out;
  };
  int raised = 0;
  for (const int a : nearest(u)) {
    for (const int b : nearest(v)) {
      if (a == b || (a == u && b == v) || planned_.count(Key(a, b))) continue;
      const int known = part_aware_ ? part_aware_->StraightArmMove(a, b) : -1;
      if (known == 0 || (known < 0 && !blocked(a, b))) continue;
      double& current = arm_excess_[Key(a, b)];
      if (excess_s > current + 1e-9) {
        current = excess_s;
        ++raised;
      }
    }
  }
  return raised;
}

double ArcCosts::BaseTerm(int u, int v) const {
  if (part_aware_) return part_aware_->BaseTime(u, v);
  if (indexed_.stop(u) == indexed_.stop(v)) return 0.0;
  return indexed_.metric().Base(indexed_.stop_base(indexed_.stop(u)),
                                indexed_.stop_base(indexed_.stop(v)));
}

bool ArcCosts::RaiseBase(int u, int v, double base_s) {
  if (indexed_.stop(u) == indexed_.stop(v)) return false;
  const double excess = base_s - BaseTerm(u, v);
  if (excess <= 1e-9) return false;
  double& current = base_excess_[StopKey(u, v)];
  if (excess <= current + 1e-9) return false;
  current = excess;
  return true;
}

void ArcCosts::SetPlanned(int u, int v, double duration_s) { planned_[Key(u, v)] = duration_s; }

bool ArcCosts::RaiseFold(int v, double excess_s) {
  if (fold_excess_.empty()) fold_excess_.assign(static_cast<size_t>(num_vertices_), 0.0);
  double& current = fold_excess_[static_cast<size_t>(v)];
  if (excess_s <= current + 1e-9) return false;
  current = excess_s;
  return true;
}

}  // namespace manitour::plan
