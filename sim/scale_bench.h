#pragma once
/// @file
/// The scale benchmark (issue 16): the scale part (planner/scene/generate_scale.h) with N holes,
/// for every N of a list, written as a user's scene, planned with the library's defaults (the path
/// `manitour plan` takes) and measured: configurations, base stops, the plan's stage times
/// (Plan::stats.time_s), wall and CPU time and peak memory of the size's run, whether a GTSP solve
/// hit its time cap, the tour's cost and a fingerprint of the tour (same seed → same tour). Every
/// size runs in a forked child process so that its peak RSS is its own (wait4's ru_maxrss).
/// `FitGrowth` gives the growth exponent of plan time in the number of tasks (least squares on
/// log–log), `ScaleSvg` the curve.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace manitour::sim {

struct ScaleBenchOptions {
  std::vector<int> tasks = {100, 300, 1000, 3000};  ///< sizes, each in [1, 100000]
  bool motions = true;                              ///< plan the motions (step 9)
  uint64_t seed = 1;                                ///< the scene's top-level seed
  std::filesystem::path out_dir = "renders/scale";  ///< DIR/n<N>/{scene.yaml, …, plan.json}
  std::filesystem::path urdf;                       ///< robot URDF (required)
  int threads = 0;   ///< planner worker threads; 0 = all cores (results do not depend on it)
  bool fork = true;  ///< each size in a child process (its own peak RSS); false: in-process
};

/// One size planned.
struct ScaleRow {
  int tasks = 0;
  int reached = 0;  ///< tasks in the tour
  int configurations = 0;
  int base_stops = 0;
  std::map<std::string, double> time_s;  ///< Plan::stats.time_s (bases, reachability, …, total)
  double plan_s = 0;                     ///< time_s["total"]
  double wall_s = 0;       ///< the size's whole run: generate, write, load, plan, write plan.json
  double cpu_s = 0;        ///< its CPU time (user + system, all threads)
  double peak_rss_mb = 0;  ///< its peak resident memory (MiB); in-process runs: the process's
  bool gtsp_hit_time_limit = false;
  bool tour_optimal = false;
  double tour_cost_s = 0;
  double motion_time_s = 0;
  int motion_failures = 0;
  std::string tour_hash;  ///< FNV-1a of the tour's vertex sequence (16 hex digits)
  std::string plan_file;
  std::string error;  ///< not empty when the size's run failed (the other fields are then 0)
};

/// Least squares fit of log(time) = exponent · log(tasks) + c.
struct GrowthFit {
  double exponent = 0;
  double log_constant = 0;         ///< c (natural log)
  int points = 0;                  ///< sizes used (0: fewer than two distinct sizes, no fit)
  int lo_tasks = 0, hi_tasks = 0;  ///< their range
};

/// The fit over the points with tasks in [lo, hi] when at least two distinct sizes lie there,
/// else over all points (sizes ≤ 0 and times ≤ 0 are skipped).
GrowthFit FitGrowth(const std::vector<double>& tasks, const std::vector<double>& times,
                    double lo = 300, double hi = 3000);

/// FNV-1a over the tour's vertex ids, as 16 hex digits.
std::string TourHash(const std::vector<int>& vertices);

/// Generates, writes and plans one size, in this process.
ScaleRow RunScaleSize(int tasks, const ScaleBenchOptions& options);

/// Every size in order (forked children unless options.fork is false); `on_row` after each.
/// @throws InputError for a size out of range or a missing URDF.
std::vector<ScaleRow> RunScaleBench(const ScaleBenchOptions& options,
                                    const std::function<void(const ScaleRow&)>& on_row = {});

nlohmann::json ScaleRowJson(const ScaleRow& row);
ScaleRow ScaleRowFromJson(const nlohmann::json& j);
nlohmann::json GrowthFitJson(const GrowthFit& fit);

/// The fit of plan time (time_s["total"]) over the rows without an error.
GrowthFit FitPlanTime(const std::vector<ScaleRow>& rows);
/// The same for the CPU time of the sizes' runs (less sensitive to a busy machine than wall time).
GrowthFit FitCpuTime(const std::vector<ScaleRow>& rows);

/// The table, as printed by `manitour bench scale`, and the fit's line.
std::string FormatScaleTable(const std::vector<ScaleRow>& rows);
std::string FormatGrowth(const GrowthFit& fit);

/// A log–log SVG of plan time and its main stages against the number of tasks, with the fit.
std::string ScaleSvg(const std::vector<ScaleRow>& rows, const GrowthFit& fit,
                     const std::string& title);

}  // namespace manitour::sim
