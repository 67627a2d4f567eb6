#include "tools/run_helpers.h"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "planner/common/error.h"
#include "planner/common/stop_condition.h"

namespace manitour::tools {

std::string DefaultOutDir(const std::string& scene_file) {
  const auto dir = std::filesystem::absolute(scene_file).parent_path();
  return "renders/" + dir.filename().string();
}

bool NamesJsonFile(const std::string& out) {
  const std::filesystem::path path(out);
  return !out.empty() && out.back() != '/' && path.extension() == ".json" &&
         !std::filesystem::is_directory(path);
}

std::string JsonOutputPath(const std::string& out, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path path(out);
  const bool is_file = NamesJsonFile(out);
  const fs::path dir = is_file ? path.parent_path() : path;
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);
  if (!dir.empty() && !fs::is_directory(dir)) {
    throw InputError("--out: cannot create the folder '" + dir.string() + "'" +
                     (ec ? ": " + ec.message() : std::string(" (a file of that name exists)")));
  }
  return is_file ? out : (path / name).string();
}

double PeakRssMb() {
  struct rusage usage {};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
}

void RequireNotInterrupted(const plan::Plan& p) {
  if (p.stats.interrupted) throw Interrupted("planning (" + p.stats.interrupted_in + ")");
}

InterruptWatchdog::InterruptWatchdog(std::string what, std::vector<std::string> temporaries,
                                     double grace_s) {
  thread_ = std::thread([this, what = std::move(what), temporaries = std::move(temporaries),
                         grace_s] {
    std::unique_lock<std::mutex> lock(mutex_);
    // Polls the flag (a signal handler cannot notify a condition variable).
    while (!done_ && !InterruptFlag().load()) {
      returned_.wait_for(lock, std::chrono::milliseconds(20));
    }
    if (done_) return;
    if (returned_.wait_for(lock, std::chrono::duration<double>(grace_s), [this] { return done_; }))
      return;
    for (const std::string& t : temporaries) ::unlink(t.c_str());
    std::fprintf(stderr, "\nmanitour: %s: interrupted during %s: no tour yet, nothing written\n",
                 InterruptName().c_str(), what.c_str());
    std::fflush(stderr);
    std::_Exit(InterruptExitCode());
  });
}

InterruptWatchdog::~InterruptWatchdog() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  returned_.notify_all();
  thread_.join();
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

namespace manitour::tools {

std::optional<report::MetricValidationFacts> MetricValidationForReport(
    const std::string& scene_file, const std::vector<std::string>& dirs) {
  std::string note;
  auto v = report::FindMetricValidation(scene_file, dirs, &note);
  if (!note.empty()) std::fprintf(stderr, "manitour: note: %s\n", note.c_str());
  return v;
}

}  // namespace manitour::tools
