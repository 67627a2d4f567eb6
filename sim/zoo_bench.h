#pragma once
/// @file
/// The zoo benchmark (issue 11, part 5 and its goals): every zoo family (planner/scene/
/// generate_zoo.h) × seed is generated into a folder, loaded as a user's scene file, planned with
/// the scene's (that is, the library's default) options and replayed in MuJoCo. One row per scene:
/// tasks reached, the reasons of the unreached ones, contacts in the replay, motion time ÷ tour
/// cost, whether motion feedback converged, plan and replay times. `Summarize` gives the goals'
/// figures (median and worst motion ÷ tour, total contacts).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace manitour::sim {

struct ZooBenchOptions {
  std::vector<std::string> families;  ///< zoo families; empty = all (scene::ZooFamilies())
  int seeds = 2;  ///< seeds first_seed … first_seed + seeds − 1 per family, ≥ 1
  uint64_t first_seed = 1;
  std::filesystem::path out_dir =
      "renders/zoo";           ///< DIR/<family>-s<seed>/{scene.yaml, …, plan.json, replay.json}
  std::filesystem::path urdf;  ///< robot URDF the scene files reference (required)
  int threads = 0;     ///< planner worker threads; 0 = all cores (results do not depend on it)
  bool replay = true;  ///< replay every plan in MuJoCo (false: plan only; contacts stay 0)
};

/// One zoo scene planned and replayed.
struct ZooRow {
  std::string scene;  ///< "<family>-s<seed>"
  std::string family;
  uint64_t seed = 0;
  std::string scene_file;
  int tasks = 0;
  int reached = 0;                       ///< tasks in the tour (tasks − unreached)
  std::map<std::string, int> unreached;  ///< reason → number of tasks
  int motion_failures = 0;               ///< legs without a path
  int base_stops = 0;
  int configurations = 0;
  double tour_cost_s = 0;          ///< GTSP tour cost (C-space metric)
  double motion_time_s = 0;        ///< planned, time-parametrised motions
  double motion_over_tour = 0;     ///< motion_time_s ÷ tour_cost_s (0 without a tour)
  int feedback_rounds = 0;         ///< GTSP re-solves with planned durations
  int feedback_arcs = 0;           ///< arcs costed by their planned duration
  int feedback_last_new_arcs = 0;  ///< re-costed in the last round (0 = converged)
  bool replayed = false;
  int contacts = 0;                        ///< colliding body pairs over all replayed legs
  std::vector<std::string> contact_pairs;  ///< "leg 12 arm_3_link/part 0.5 mm", the first ten
  int replay_tasks_reached = 0;            ///< tasks the replayed tool reached within tolerance
  double measured_time_s = 0;              ///< replayed execution time
  double plan_s = 0;                       ///< planning wall time
  double plan_cpu_s = 0;                   ///< planning CPU time of the process (all threads)
  double replay_s = 0;                     ///< replay wall time
};

struct ZooSummary {
  int scenes = 0;
  int tasks = 0, reached = 0, unreached = 0;
  int contacts = 0;  ///< over all replays
  int scenes_with_contacts = 0;
  int converged = 0;  ///< scenes whose motion feedback converged
  double median_motion_over_tour = 0, worst_motion_over_tour = 0;  ///< over scenes with a tour
  double max_plan_s = 0;
  double max_plan_cpu_s = 0;
};

/// Generates, writes, plans and replays one zoo scene. @throws InputError for an unknown family.
ZooRow RunZooScene(const std::string& family, uint64_t seed, const ZooBenchOptions& options);

/// RunZooScene for every family × seed, in order; `on_row` (if given) is called after each.
std::vector<ZooRow> RunZooBench(const ZooBenchOptions& options,
                                const std::function<void(const ZooRow&)>& on_row = {});

ZooSummary Summarize(const std::vector<ZooRow>& rows);

nlohmann::json ZooRowJson(const ZooRow& row);
nlohmann::json ZooSummaryJson(const ZooSummary& summary);

/// The table (one line per row, a header) and the summary line, as printed by `manitour bench zoo`.
std::string FormatZooTable(const std::vector<ZooRow>& rows);
std::string FormatZooSummary(const ZooSummary& summary);

}  // namespace manitour::sim
