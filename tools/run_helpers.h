#pragma once
// Glue shared by the subcommands that run the pipeline (plan, replay, demo, validate-metric):
// output locations and tables on stdout. The pipeline itself is library code (sim/pipeline.h).
#include <condition_variable>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "planner/plan/plan.h"
#include "planner/report/report_inputs.h"

namespace manitour::tools {

/// renders/<name of the scene's folder>.
std::string DefaultOutDir(const std::string& scene_file);

/// Whether `--out OUT` names a .json file rather than a folder: it ends in .json, not in '/', and
/// is not an existing folder.
bool NamesJsonFile(const std::string& out);

/// Where a command's `name` (plan.json, replay.json) goes for `--out OUT`: OUT itself when it
/// names a .json file (NamesJsonFile); else OUT/name, with OUT created when missing (and its
/// parents). @throws InputError naming --out when the folder cannot be created.
std::string JsonOutputPath(const std::string& out, const std::string& name);

/// The process's peak resident memory so far (MB = 2^20 bytes; getrusage's ru_maxrss), for the
/// `--json` outputs of plan and replay (issue 15: `peak_rss_mb`).
double PeakRssMb();

/// For the commands that cannot use a partial plan (demo, validate-metric, plan --compare):
/// @throws Interrupted when `p` was stopped by an interrupt.
void RequireNotInterrupted(const plan::Plan& p);

/// While alive, bounds how long a computation that writes nothing (a plan) may take to return
/// after SIGINT/SIGTERM (InterruptFlag()): not every stage checks its StopCondition (IK batches,
/// the GTSP model), so when it has not returned `grace_s` after the signal the process prints
/// "manitour: SIGINT: interrupted during WHAT: no tour yet, nothing written",
/// removes `temporaries` (files an atomic write of the computation may have started) and exits
/// at once with 128 + the signal.
class InterruptWatchdog {
 public:
  explicit InterruptWatchdog(std::string what, std::vector<std::string> temporaries = {},
                             double grace_s = 1.0);
  ~InterruptWatchdog();  ///< the computation returned: stops watching
  InterruptWatchdog(const InterruptWatchdog&) = delete;
  InterruptWatchdog& operator=(const InterruptWatchdog&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable returned_;
  bool done_ = false;
  std::thread thread_;
};

/// The metric validation a report written into one of `dirs` shows (report::FindMetricValidation:
/// the first metric_validation.json there, written by validate-metric); a note on stderr when it
/// is of another scene. @throws InputError when the file is broken.
std::optional<report::MetricValidationFacts> MetricValidationForReport(
    const std::string& scene_file, const std::vector<std::string>& dirs);

/// The comparison table (sim::CompareMethods's rows) on stdout.
void PrintCompareTable(const nlohmann::json& rows);

}  // namespace manitour::tools
