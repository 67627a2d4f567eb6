#include "tools/run_helpers.h"

#include <cstdio>
#include <filesystem>

namespace manitour::tools {

std::string DefaultOutDir(const std::string& scene_file) {
  const auto dir = std::filesystem::absolute(scene_file).parent_path();
  return "renders/" + dir.filename().string();
}

void PrintCompareTable(const nlohmann::json& rows) {
  std::printf("%-10s %8s %6s %6s %9s %9s %12s %12s %12s\n", "method", "configs", "bases", "stops",
              "unreached", "time_s", "tour_cost_s", "motion_s", "measured_s");
  for (const auto& r : rows) {
    std::printf("%-10s %8d %6d %6d %9d %9.2f %12.2f %12.2f %12.2f\n",
                r["method"].get<std::string>().c_str(), r["configurations"].get<int>(),
                r["base_candidates"].get<int>(), r["base_stops"].get<int>(),
                r["unreached_tasks"].get<int>(), r["time_s"].get<double>(),
                r["tour_cost_s"].get<double>(), r["motion_time_s"].get<double>(),
                r["measured_time_s"].get<double>());
  }
}

}  // namespace manitour::tools
