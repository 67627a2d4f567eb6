// `manitour validate-metric SCENE.yaml [--pairs N]`: the C-space metric against measured replay
// times.
#include <cstdio>
#include <iostream>

#include "planner/common/atomic_file.h"
#include "planner/common/progress.h"
#include "planner/common/stop_condition.h"
#include "sim/metric_validation.h"
#include "tools/command.h"
#include "tools/run_helpers.h"

namespace manitour::tools {
namespace {

int RunValidateMetric(int argc, char** argv) {
  CLI::App app(
      "Samples pairs of the scene's configurations (same base and base change), plans and "
      "replays each motion in MuJoCo, compares the C-space metric with the measured time and "
      "fits k_config and k_base; writes a scatter plot (SVG), the pairs (metric_validation.json, "
      "shown by the report of a plan of the scene written into the same folder) and a "
      "calibration file.",
      argv[0]);
  std::string scene_file, out_dir;
  sim::MetricValidationOptions vo;
  bool json = false;
  app.add_option("SCENE", scene_file, "scene file")->required();
  app.add_option("--pairs", vo.pairs, "configuration pairs to replay")
      ->check(CLI::Range(4, 100000));
  app.add_option("--seed", vo.seed, "seed of the pair sampling");
  std::string sampling = "neighbours";
  app.add_option("--sampling", sampling,
                 "neighbours: pairs among each vertex's nearest clusters (the edges a tour is made "
                 "of); uniform: any two vertices (default neighbours)");
  app.add_option("--neighbours", vo.neighbours,
                 "nearest clusters per vertex with --sampling neighbours")
      ->check(CLI::Range(1, 100000));
  app.add_option("--out", out_dir, "output folder (default: renders/<scene folder>)");
  app.add_flag("--json", json, "print one JSON object");
  ParseArgs(app, argc, argv);
  vo.sampling = sim::PairSamplingFromString(sampling);
  if (json) Progress::SetEnabled(false);
  if (out_dir.empty()) out_dir = DefaultOutDir(scene_file);
  vo.plot_path = out_dir + "/metric_validation.svg";
  vo.calibration_path = out_dir + "/calibration.yaml";
  // SIGINT/SIGTERM stop the validation at once, before it writes anything; exit status 130/143.
  InstallInterruptHandler();
  vo.stop = StopCondition::OnInterrupt();
  plan::PlanControl control;
  control.stop = vo.stop;
  control.motions_after_stop = false;  // the plan is not used once interrupted

  const sim::SceneSetup setup = sim::LoadSceneSetup(scene_file);
  plan::PlannerOptions options = sim::PlannerOptionsFor(setup);
  options.plan_motions = false;
  const plan::Plan p = [&] {
    const InterruptWatchdog watchdog("planning");
    return sim::PlanScene(setup, options, control);
  }();
  RequireNotInterrupted(p);
  const sim::MetricValidation v = sim::ValidateMetric(setup, p, options, vo);
  nlohmann::json j = sim::MetricValidationJson(v, vo);
  // Beside the SVG, for the report of a plan of this scene written into the same folder.
  j["scene"] = scene_file;
  const std::string json_path = out_dir + "/metric_validation.json";
  j["json"] = json_path;
  WriteFileAtomic(json_path, j.dump(1) + "\n");
  if (json) {
    std::cout << j.dump() << "\n";
  } else {
    std::printf("metric validation on %s: %zu pairs (%s, %d base changes, %d skipped)\n",
                scene_file.c_str(), v.pairs.size(), sim::ToString(vo.sampling),
                j["base_change_pairs"].get<int>(), v.skipped);
    std::printf("  scene constants:  Spearman %.3f  Pearson %.3f  mean |rel. error| %.1f %%\n",
                v.spearman, v.pearson, 100 * v.mean_abs_rel_error);
    std::printf("  Spearman within same-base pairs %.3f, within base-change pairs %.3f\n",
                v.spearman_same_base, v.spearman_base_change);
    for (const sim::MetricFit& f : v.fits) {
      std::printf(
          "  fitted (arm %-3s, %-9s): Spearman %.3f  Pearson %.3f  mean |rel. error| %.1f %%  "
          "k_config %.3f  k_base %.3f  arm scale %.3f\n",
          plan::ToString(f.variant.arm), plan::ToString(f.variant.profile), f.spearman, f.pearson,
          100 * f.mean_abs_rel_error, f.k_config, f.k_base, f.arm_scale);
    }
    std::printf("  calibration: arm %s, %s profile\n", plan::ToString(v.best.variant.arm),
                plan::ToString(v.best.variant.profile));
    std::printf("  wrote %s, %s and %s\n", vo.plot_path.c_str(), json_path.c_str(),
                vo.calibration_path.c_str());
  }
  return 0;
}

}  // namespace

MANITOUR_COMMAND(
    "validate-metric",
    "compare the C-space metric with measured MuJoCo motion times and fit its constants",
    RunValidateMetric);

}  // namespace manitour::tools
