#include "planner/plan/gtsp_export.h"

#include <cmath>
#include <vector>

#include "planner/gtsp/gtsplib.h"

namespace manitour::plan {

void WriteGtspMilliseconds(const gtsp::Instance& instance, const std::string& path) {
  const int n = instance.num_vertices();
  std::vector<double> ms(static_cast<size_t>(n) * n, 0.0);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      if (u != v) ms[static_cast<size_t>(u) * n + v] = std::round(1000.0 * instance.Cost(u, v));
    }
  }
  const gtsp::Instance rounded =
      gtsp::Instance::Dense(n, instance.cluster_of_vertex(), std::move(ms));
  gtsp::WriteGtspLib(rounded, "manitour_plan_ms", path);
}

}  // namespace manitour::plan
