// `manitour plan SCENE.yaml`: DESIGN.md steps 1–9, written to DIR/plan.json.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "planner/common/error.h"
#include "planner/common/progress.h"
#include "planner/common/stop_condition.h"
#include "planner/plan/diagnosis.h"
#include "planner/plan/plan_io.h"
#include "planner/plan/planner.h"
#include "sim/pipeline.h"
#include "sim/scene_setup.h"
#include "tools/command.h"
#include "tools/run_helpers.h"

namespace manitour::tools {
namespace {

void PrintSummary(const plan::Plan& p, const std::string& out) {
  const auto& s = p.stats;
  std::printf("%s plan of %s (seed %llu)\n", plan::ToString(p.method), p.scene_file.c_str(),
              static_cast<unsigned long long>(p.seed));
  std::printf("  tasks            %d (%zu unreached)\n", s.tasks, p.unreached.size());
  std::printf("  fictitious tasks %d\n", s.fictitious_tasks);
  std::printf("  base candidates  %d\n", s.base_candidates);
  std::printf("  configurations   %d (GTSP vertices; %d IK solves)\n", s.configurations,
              s.ik_solves);
  std::printf("  base stops       %d\n", s.base_stops);
  std::printf("  tour cost        %.2f s (metric)%s\n", s.tour_cost_s,
              s.tour_optimal ? ", proved optimal" : "");
  std::printf("  motion time      %.2f s (time-parametrised, %zu legs, %zu without a path)\n",
              s.motion_time_s, p.legs.size(), p.motion_failures.size());
  if (s.motion_feedback_rounds > 0) {
    std::printf(
        "  motion feedback  %d GTSP re-solve(s), %d arc(s) costed by their planned detour\n",
        s.motion_feedback_rounds, s.motion_feedback_arcs);
  }
  std::printf("  time            ");
  for (const auto& [stage, t] : s.time_s) std::printf(" %s %.2f s;", stage.c_str(), t);
  std::printf("\n");
  for (const auto& u : p.unreached) {
    std::printf("  unreached: %s: %s\n", p.tasks[static_cast<size_t>(u.task)].name.c_str(),
                u.reason.c_str());
  }
  for (const auto& f : p.motion_failures) {
    if (f.status == motion::PathStatus::kNotDrivable) {
      std::printf(
          "  leg %d (%s): not drivable: no way a diff-drive base can drive was found (the "
          "planned path turns while it drives)\n",
          f.leg, ToString(f.kind));
      continue;
    }
    std::printf("  no path for leg %d (%s): %s (%s with %s)\n", f.leg, ToString(f.kind),
                motion::ToString(f.status), f.blocking.body_a.c_str(), f.blocking.body_b.c_str());
  }
  std::printf("  wrote %s\n", out.c_str());
}

// `plan --compare`: the clustered plan and the naive and two-stage baselines, each planned and
// replayed, into DIR/<method>/, DIR/compare.json and DIR/report.html.
int RunCompare(const sim::SceneSetup& setup, const plan::PlannerOptions& options,
               const std::string& out_dir, bool json) {
  plan::PlanControl control;
  control.stop = StopCondition::OnInterrupt();
  const plan::Plan p = [&] {
    const InterruptWatchdog watchdog("planning");
    return sim::PlanScene(setup, options, control);
  }();
  RequireNotInterrupted(p);
  plan::WritePlan(out_dir + "/clustered/plan.json", p);
  sim::ReplayOutputs main;
  main.stop = control.stop;
  main.replay_json = out_dir + "/clustered/replay.json";
  main.report_dir = out_dir;
  main.metric_validation = MetricValidationForReport(p.scene_file, {out_dir});
  const sim::Comparison c =
      sim::CompareMethods(setup, options, p, main, out_dir, out_dir + "/compare.json");
  if (json) {
    std::cout << nlohmann::json({{"compare", c.rows}, {"report", out_dir + "/report.html"}}).dump()
              << "\n";
  } else {
    PrintCompareTable(c.rows);
    std::printf("  wrote %s/compare.json and %s/report.html\n", out_dir.c_str(), out_dir.c_str());
  }
  return c.all_clean ? 0 : 1;
}

int RunPlan(int argc, char** argv) {
  CLI::App app(
      "Plans a scene: clusters the tasks, generates configurations, solves the GTSP for the "
      "order, base stops and arm configurations, and plans the motions.",
      argv[0]);
  std::string scene_file, out_dir, method = "clustered", export_gtsp;
  uint64_t seed = 0;
  int threads = -1, feedback = -1;
  bool json = false, no_motions = false, compare = false;
  app.add_option("SCENE", scene_file, "scene file (scene.yaml)")->required();
  app.add_option("--out", out_dir,
                 "output folder for plan.json (created when missing), or the file itself when the "
                 "name ends in .json (default: renders/<scene folder>)");
  app.add_option("--method", method, "clustered | naive | two-stage");
  app.add_option("--seed", seed, "top-level seed (default: the scene's)");
  app.add_option("--threads", threads, "worker threads (default: the scene's; 0 = all cores)");
  app.add_option("--motion-feedback", feedback,
                 "GTSP re-solves with planned arc durations (default: the scene's "
                 "planner.motion_feedback; 0 = none)")
      ->check(CLI::Range(0, 100));
  app.add_option("--export-gtsp", export_gtsp, "also write the GTSP instance (GTSP-LIB, ms)");
  app.add_flag("--no-motions", no_motions, "skip motion planning (step 9)");
  app.add_flag("--compare", compare, "plan with every method and replay each (comparison table)");
  app.add_flag("--json", json, "print one JSON object");
  ParseArgs(app, argc, argv);
  if (json) Progress::SetEnabled(false);
  // Ctrl-C (or SIGTERM) stops the plan early: the best tour so far is planned and written, or
  // nothing; the exit status is 128 + the signal (130, 143).
  InstallInterruptHandler();

  const sim::SceneSetup setup = sim::LoadSceneSetup(scene_file);
  if (out_dir.empty()) out_dir = DefaultOutDir(scene_file);

  plan::PlannerOptions options = setup.options;
  options.configs.method =
      compare ? plan::Method::kClustered : plan::MethodFromString(method, "--method");
  if (seed != 0) options.configs.seed = seed;
  if (threads >= 0) options.configs.threads = threads;
  if (feedback >= 0) options.motion_feedback_rounds = feedback;
  if (compare) {
    if (NamesJsonFile(out_dir)) {
      throw InputError(
          "--out: --compare writes a folder (one plan per method, compare.json, "
          "report.html), not the file '" +
          out_dir + "'");
    }
    return RunCompare(setup, options, out_dir, json);
  }
  // Before planning: a folder that cannot be made is said at once, not after the plan.
  const std::string out = JsonOutputPath(out_dir, "plan.json");
  options.plan_motions = !no_motions;
  options.export_gtsp_path = export_gtsp;
  plan::PlanControl control;
  control.stop = StopCondition::OnInterrupt();
  control.motions_after_stop = false;  // the tour at once, without the motions not yet planned
  const plan::Plan p = [&] {
    const InterruptWatchdog watchdog("planning",
                                     {export_gtsp + ".tmp." + std::to_string(::getpid())});
    return sim::PlanScene(setup, options, control);
  }();
  if (!p.complete()) {
    std::fprintf(stderr, "manitour: %s: interrupted during %s: no tour yet, nothing written\n",
                 InterruptName().c_str(), p.stats.interrupted_in.c_str());
    return InterruptExitCode();
  }
  plan::WritePlan(out, p);
  plan::PrintUnreachedSummary(p,
                              setup.scene.tool.standoff_m);  // issue 11: shared causes, on stderr
  if (p.stats.interrupted) {
    std::fprintf(stderr,
                 "manitour: %s: interrupted during %s: wrote the best plan so far to %s%s\n",
                 InterruptName().c_str(), p.stats.interrupted_in.c_str(), out.c_str(),
                 options.plan_motions && p.legs.empty()
                     ? " (its tour, without motions: plan again to replay it)"
                     : "");
    return InterruptExitCode();
  }
  if (json) {
    nlohmann::json j = plan::PlanSummaryJson(p);
    j["plan"] = out;
    j["peak_rss_mb"] = PeakRssMb();
    std::cout << j.dump() << "\n";
  } else {
    PrintSummary(p, out);
  }
  return p.unreached.empty() && p.motion_failures.empty() ? 0 : 1;
}

}  // namespace

MANITOUR_COMMAND("plan",
                 "plan a scene (tasks → configurations → GTSP tour → motions) into plan.json",
                 RunPlan);

}  // namespace manitour::tools
