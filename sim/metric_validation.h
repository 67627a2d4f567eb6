#pragma once
/// @file
/// Validation and calibration of the C-space metric (issue 7, thesis §6.1; DESIGN.md: "its
/// constants are calibrated against measured replay times, not guessed"). Pairs of GTSP vertices of
/// a scene (same base and base change) are planned with the real motion planner and replayed in
/// MuJoCo; the metric's prediction is compared with the measured time, and k_config, k_base are
/// fitted by least squares: measured ≈ a·arm + b·L1/v + c·L1·|Δyaw|/v, so k_config = b/a and k_base
/// = c/b (the metric is in arm-seconds; `a` is the arm time scale, reported as `arm_scale`; with
/// the rotate–drive–rotate base term, measured ≈ a·arm + b·base). Every variant of the metric — arm
/// term max or l2, time profile velocity or trapezoid — is fitted; the best (highest Spearman) is
/// the calibration.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/plan/calibration.h"
#include "planner/plan/cspace_metric.h"
#include "planner/plan/plan.h"
#include "sim/scene_setup.h"

namespace manitour::sim {

/// How validation pairs are drawn from the GTSP vertices.
enum class PairSampling {
  /// A random vertex and a vertex of one of its `neighbours` nearest clusters (by the metric,
  /// among the vertices on the same base, or on another base for a base change): the edges the
  /// GTSP chooses among (its solver's candidate lists), hence the ones a tour is made of.
  kNeighbours,
  /// Two random vertices: mostly long moves that a tour never makes, many of which need a
  /// collision-avoiding detour that no C-space metric sees.
  kUniform,
};
const char* ToString(PairSampling s);
/// "neighbours" / "uniform". @throws InputError naming `field`.
PairSampling PairSamplingFromString(const std::string& name,
                                    const std::string& field = "--sampling");

struct MetricValidationOptions {
  int pairs = 200;  ///< pairs to sample (half same base, half base change), ≥ 4
  uint64_t seed = 1;
  PairSampling sampling = PairSampling::kNeighbours;
  int neighbours = 12;           ///< kNeighbours: nearest clusters to draw from, ≥ 1
  std::string plot_path;         ///< SVG scatter ("" = none)
  std::string calibration_path;  ///< calibration YAML to write ("" = none)
  /// Checked before every pair and during its replay; when it fires, ValidateMetric throws
  /// Interrupted before writing anything. Default: never.
  StopCondition stop;
};

/// One form of the metric: arm term and time profile.
struct MetricVariant {
  plan::ArmMetric arm = plan::ArmMetric::kMax;
  plan::TimeProfile profile = plan::TimeProfile::kTrapezoid;
};
/// The four variants, in the order of MetricPair::costs and MetricValidation::fits.
std::vector<MetricVariant> MetricVariants();

struct MetricPair {
  int a = -1, b = -1;  ///< vertices
  bool base_change = false;
  double measured_s = 0;   ///< replayed (settled) duration of all legs
  double planned_s = 0;    ///< the motion planner's predicted duration of the same legs
  double predicted_s = 0;  ///< the planner's arc cost (part-aware metric, plan/part_aware_cost.h)
  double metric_s = 0;     ///< the scene's C-space metric alone (its variant and constants)
  int segments = 0;        ///< straight segments of the planned legs (1 per leg when straight)
  /// Per leg (one for an arm move; fold, base, unfold for a base change): replayed (settled) and
  /// planned durations (s).
  std::vector<double> leg_measured_s, leg_planned_s;
  plan::CspaceCost parts;  ///< the scene metric's parts (straight moves)
  /// The part-aware cost's parts of predicted_s for a base change: fold from a, base term (before
  /// k_config), unfold into b (s).
  double aware_fold_s = 0, aware_base_s = 0, aware_unfold_s = 0;
  /// Metric parts with the scene's constants, one per MetricVariants() entry.
  std::vector<plan::CspaceCost> costs;
};

struct MetricFit {
  MetricVariant variant;
  double arm_scale = 1, k_config = 1, k_base = 0;
  double spearman = 0, pearson = 0, mean_abs_rel_error = 0;  ///< after calibration
};

struct MetricValidation {
  std::vector<MetricPair> pairs;
  int skipped = 0;  ///< pairs without a collision-free motion or that collided in replay
  double spearman = 0, pearson = 0, mean_abs_rel_error = 0;  ///< the scene's metric and constants
  /// Spearman of the scene's metric within the same-base pairs and within the base-change pairs
  /// (the overall figure mostly says that base changes take longer than arm moves; the GTSP also
  /// chooses within each kind). 0 with fewer than 3 pairs of the kind.
  double spearman_same_base = 0, spearman_base_change = 0;
  std::vector<MetricFit> fits;  ///< one per MetricVariants() entry
  MetricFit best;               ///< the fit with the highest Spearman (ties: the first)
};

/// Runs the validation on the configurations of `plan` (a plan of the scene; motions not needed).
MetricValidation ValidateMetric(const SceneSetup& setup, const plan::Plan& plan,
                                const plan::PlannerOptions& options,
                                const MetricValidationOptions& vo);

/// The `--json` object: pairs, spearman, pearson, mean_abs_rel_error, fitted {…}, fits […], plot.
nlohmann::json MetricValidationJson(const MetricValidation& v, const MetricValidationOptions& vo);

/// Spearman of predicted_s against measured_s over the pairs of one kind (base_change or same
/// base); 0 with fewer than 3 such pairs.
double SpearmanOfKind(const std::vector<MetricPair>& pairs, bool base_change);

/// Spearman rank correlation (average ranks for ties) and Pearson correlation.
double Spearman(const std::vector<double>& x, const std::vector<double>& y);
double Pearson(const std::vector<double>& x, const std::vector<double>& y);

/// Reads a calibration file into `options` (planner/plan/calibration.h).
using plan::ApplyCalibration;

}  // namespace manitour::sim
