#pragma once
// Glue shared by the subcommands that run the pipeline (plan, replay, demo, validate-metric):
// output locations and tables on stdout. The pipeline itself is library code (sim/pipeline.h).
#include <nlohmann/json.hpp>
#include <string>

namespace manitour::tools {

/// renders/<name of the scene's folder>.
std::string DefaultOutDir(const std::string& scene_file);

/// The comparison table (sim::CompareMethods's rows) on stdout.
void PrintCompareTable(const nlohmann::json& rows);

}  // namespace manitour::tools
