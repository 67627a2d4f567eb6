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
  if (!fold_excess_.empty() && !indexed_.SameBase(u, v)) {
    return Metric(u, v) + fold_excess_[static_cast<size_t>(u)] +
           fold_excess_[static_cast<size_t>(v)];
  }
  return Metric(u, v);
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
