#pragma once
/// @file
/// plan.json: the plan as one JSON object (schema version 1).
///
/// ```
/// { "format": "manitour-plan", "version": 1,
///   "scene": "<scene file>", "seed": 1, "method": "clustered|naive|two-stage",
///   "options": { … resolved options … },
///   "joint_names": ["base_x", …],
///   "standoff_m": 0.05,
///   "tasks": [ {"name", "xyz": [3], "quat": [w,x,y,z]} ],            // world frame
///   "fictitious_tasks": [ {"name", "xyz", "quat"} ],
///   "base_candidates": [ {"pose": [x,y,yaw], "round", "fictitious", "task", "q": [n]} ],
///   "configurations": [ {"q": [n], "task", "base"} ],               // vertex 0 = start
///   "tour": [ {"vertex", "task", "base_stop", "predicted_cost_s"} ], // start … start
///   "unreached_tasks": [ {"task": "<name>", "reason", "cause": "part_collision", "count", "total",
///                         "link"?, "other"?, "distance_m"?, "reach_m"?, "standoff_needed_m"?} ],
///     (plan.h UnreachedTask; fields marked ? only when they apply)
///   "limits": {"num_base_dofs", "lower", "upper", "v_max", "a_max"},
///   "motion": {"dt_s", "margin_m", "base": {"v_lin_mps", "a_lin_mps2", "w_radps",
///   "alpha_radps2"}}, "fold": [n], "legs": [ {"kind": "arm|fold|base|unfold", "from_vertex",
///   "to_vertex", "task",
///              "predicted_s", "waypoints": [[n], …]} ],
///   "motion_failures": [ {"leg", "kind", "status", "bodies": [a, b]} ],
///   "stats": {"tasks", "fictitious_tasks", "base_candidates", "configurations", "base_stops",
///             "ik_solves", "tour_cost_s" (C-space metric), "tour_optimal", "motion_time_s",
///             "motion_feedback_rounds", "motion_feedback_arcs",
///             "time_s": {"<stage>": s, "total": s}} }
/// ```
/// Legs store their geometric path; the time-parametrised reference is recomputed on reading
/// (motion::LegReference), so plan.json stays small and the replay sees exactly the planned
/// profile. Infinite limits are written as ±1e300.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "planner/plan/plan.h"

namespace manitour::plan {

nlohmann::json PlanToJson(const Plan& plan);
/// @throws InputError naming `source` and the field when the JSON is not a manitour plan.
Plan PlanFromJson(const nlohmann::json& json, const std::string& source = "plan.json");

/// Writes plan.json atomically. @throws InputError if it cannot be written.
void WritePlan(const std::filesystem::path& path, const Plan& plan);
/// @throws InputError naming the file when it cannot be read or parsed.
Plan ReadPlan(const std::filesystem::path& path);

/// The `--json` summary of DESIGN.md: tasks, fictitious_tasks, base_candidates, configurations,
/// base_stops, unreached_tasks, tour_cost_s, time_s.
nlohmann::json PlanSummaryJson(const Plan& plan);

}  // namespace manitour::plan
