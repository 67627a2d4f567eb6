#include "sim/zoo_bench.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/plan/plan_io.h"
#include "planner/plan/planner.h"
#include "planner/scene/generate_zoo.h"
#include "sim/replay_io.h"
#include "sim/scene_setup.h"

namespace manitour::sim {

namespace {

namespace fs = std::filesystem;

std::string ContactText(int leg, const ReplayContact& c) {
  char text[160];
  std::snprintf(text, sizeof(text), "leg %d t=%.1fs %s/%s %.1f mm", leg, c.t_s, c.body_a.c_str(),
                c.body_b.c_str(), c.depth_m * 1000);
  return text;
}

}  // namespace

ZooRow RunZooScene(const std::string& family, uint64_t seed, const ZooBenchOptions& options) {
  const scene::GeneratedScene generated = scene::GenerateZooScene(family, seed);
  if (options.urdf.empty()) throw InputError("zoo bench: no robot URDF given");
  const fs::path dir = options.out_dir / generated.kind;
  scene::WriteZooScene(generated, dir, options.urdf);
  const std::string scene_file = (dir / "scene.yaml").string();

  ZooRow row;
  row.scene = generated.kind;
  row.family = family;
  row.seed = seed;
  row.scene_file = scene_file;

  SceneSetup setup = LoadSceneSetup(scene_file);
  plan::PlannerOptions po = setup.options;
  po.configs.threads = options.threads;
  const std::clock_t cpu0 = std::clock();
  const plan::Plan p = PlanScene(setup, po);
  row.plan_cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  plan::WritePlan(dir / "plan.json", p);

  row.tasks = p.stats.tasks;
  row.reached = p.stats.tasks - static_cast<int>(p.unreached.size());
  for (const plan::UnreachedTask& u : p.unreached) ++row.unreached[u.reason];
  row.motion_failures = static_cast<int>(p.motion_failures.size());
  row.base_stops = p.stats.base_stops;
  row.configurations = p.stats.configurations;
  row.tour_cost_s = p.stats.tour_cost_s;
  row.motion_time_s = p.stats.motion_time_s;
  row.motion_over_tour = p.stats.tour_cost_s > 0 ? p.stats.motion_time_s / p.stats.tour_cost_s : 0;
  row.feedback_rounds = p.stats.motion_feedback_rounds;
  row.feedback_arcs = p.stats.motion_feedback_arcs;
  row.feedback_last_new_arcs = p.stats.motion_feedback_last_new_arcs;
  row.plan_s = p.stats.time_s.count("total") ? p.stats.time_s.at("total") : 0.0;

  if (options.replay && !p.legs.empty()) {
    const PlanReplayOptions ro;
    const PlanReplay replay = ReplayPlan(setup, p, ro);
    WriteFileAtomic(dir / "replay.json", ReplayJson(replay, ro).dump(1) + "\n");
    row.replayed = true;
    row.contacts = replay.result.collisions;
    for (size_t leg = 0; leg < replay.result.legs.size(); ++leg) {
      for (const ReplayContact& c : replay.result.legs[leg].contacts) {
        if (row.contact_pairs.size() < 10)
          row.contact_pairs.push_back(ContactText(static_cast<int>(leg), c));
      }
    }
    row.replay_tasks_reached = replay.result.tasks_reached;
    row.measured_time_s = replay.result.measured_time_s;
    row.replay_s = replay.wall_s;
  }
  return row;
}

std::vector<ZooRow> RunZooBench(const ZooBenchOptions& options,
                                const std::function<void(const ZooRow&)>& on_row) {
  const std::vector<std::string> families =
      options.families.empty() ? scene::ZooFamilies() : options.families;
  if (options.seeds < 1)
    throw InputError("--seeds: expected at least 1, found " + std::to_string(options.seeds));
  for (const std::string& f : families) {
    if (!scene::IsZooFamily(f)) scene::GenerateZooScene(f, 1);  // throws, naming the families
  }
  std::vector<ZooRow> rows;
  for (int k = 0; k < options.seeds; ++k) {
    for (const std::string& f : families) {
      rows.push_back(RunZooScene(f, options.first_seed + static_cast<uint64_t>(k), options));
      if (on_row) on_row(rows.back());
    }
  }
  return rows;
}

ZooSummary Summarize(const std::vector<ZooRow>& rows) {
  ZooSummary s;
  std::vector<double> ratios;
  for (const ZooRow& r : rows) {
    ++s.scenes;
    s.tasks += r.tasks;
    s.reached += r.reached;
    s.unreached += r.tasks - r.reached;
    s.contacts += r.contacts;
    s.scenes_with_contacts += r.contacts > 0;
    s.converged += r.feedback_last_new_arcs == 0;
    if (r.motion_over_tour > 0) ratios.push_back(r.motion_over_tour);
    s.max_plan_s = std::max(s.max_plan_s, r.plan_s);
    s.max_plan_cpu_s = std::max(s.max_plan_cpu_s, r.plan_cpu_s);
  }
  if (!ratios.empty()) {
    std::sort(ratios.begin(), ratios.end());
    const size_t n = ratios.size();
    s.median_motion_over_tour = n % 2 ? ratios[n / 2] : (ratios[n / 2 - 1] + ratios[n / 2]) / 2;
    s.worst_motion_over_tour = ratios.back();
  }
  return s;
}

nlohmann::json ZooRowJson(const ZooRow& r) {
  return {{"scene", r.scene},
          {"family", r.family},
          {"seed", r.seed},
          {"scene_file", r.scene_file},
          {"tasks", r.tasks},
          {"reached", r.reached},
          {"unreached", r.unreached},
          {"motion_failures", r.motion_failures},
          {"base_stops", r.base_stops},
          {"configurations", r.configurations},
          {"tour_cost_s", r.tour_cost_s},
          {"motion_time_s", r.motion_time_s},
          {"motion_over_tour", r.motion_over_tour},
          {"feedback_rounds", r.feedback_rounds},
          {"feedback_arcs", r.feedback_arcs},
          {"feedback_last_new_arcs", r.feedback_last_new_arcs},
          {"feedback_converged", r.feedback_last_new_arcs == 0},
          {"replayed", r.replayed},
          {"contacts", r.contacts},
          {"contact_pairs", r.contact_pairs},
          {"replay_tasks_reached", r.replay_tasks_reached},
          {"measured_time_s", r.measured_time_s},
          {"plan_s", r.plan_s},
          {"plan_cpu_s", r.plan_cpu_s},
          {"replay_s", r.replay_s}};
}

nlohmann::json ZooSummaryJson(const ZooSummary& s) {
  return {{"scenes", s.scenes},
          {"tasks", s.tasks},
          {"reached", s.reached},
          {"unreached", s.unreached},
          {"contacts", s.contacts},
          {"scenes_with_contacts", s.scenes_with_contacts},
          {"converged", s.converged},
          {"median_motion_over_tour", s.median_motion_over_tour},
          {"worst_motion_over_tour", s.worst_motion_over_tour},
          {"max_plan_s", s.max_plan_s},
          {"max_plan_cpu_s", s.max_plan_cpu_s}};
}

std::string FormatZooTable(const std::vector<ZooRow>& rows) {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof(line), "%-18s %9s %5s %8s %9s %10s %7s %7s %8s %5s  %s\n", "scene",
                "reached", "stops", "contacts", "motion/T", "converged", "plan_s", "cpu_s",
                "replay_s", "fails", "unreached reasons");
  out << line;
  for (const ZooRow& r : rows) {
    std::string reasons;
    for (const auto& [why, n] : r.unreached) {
      reasons += (reasons.empty() ? "" : "; ") + std::to_string(n) + " " + why;
    }
    char reached[32], converged[32];
    std::snprintf(reached, sizeof(reached), "%d/%d", r.reached, r.tasks);
    std::snprintf(converged, sizeof(converged), "%s(%d,%d)",
                  r.feedback_last_new_arcs == 0 ? "yes" : "no", r.feedback_rounds,
                  r.feedback_last_new_arcs);
    // The reasons after the fixed columns (they can be longer than any line buffer).
    std::snprintf(line, sizeof(line), "%-18s %9s %5d %8s %9.3f %10s %7.1f %7.1f %8.1f %5d  ",
                  r.scene.c_str(), reached, r.base_stops,
                  r.replayed ? std::to_string(r.contacts).c_str() : "-", r.motion_over_tour,
                  converged, r.plan_s, r.plan_cpu_s, r.replay_s, r.motion_failures);
    out << line << reasons << "\n";
  }
  return out.str();
}

std::string FormatZooSummary(const ZooSummary& s) {
  char line[512];
  std::snprintf(
      line, sizeof(line),
      "zoo: %d scenes, %d/%d tasks reached; contacts %d (in %d scenes; goal 0); motion/tour "
      "median %.3f (goal <= 1.10), worst %.3f (goal <= 1.25); feedback converged in %d/%d; "
      "max plan %.1f s wall, %.1f s CPU (goal <= 30 s on 2 cores)\n",
      s.scenes, s.reached, s.tasks, s.contacts, s.scenes_with_contacts, s.median_motion_over_tour,
      s.worst_motion_over_tour, s.converged, s.scenes, s.max_plan_s, s.max_plan_cpu_s);
  return line;
}

}  // namespace manitour::sim
