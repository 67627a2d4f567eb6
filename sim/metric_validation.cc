#include "sim/metric_validation.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/common/progress.h"
#include "planner/common/random.h"
#include "planner/common/yaml_fields.h"
#include "planner/motion/tour_motion.h"
#include "planner/plan/part_aware_cost.h"
#include "planner/plan/planner.h"
#include "planner/report/svg.h"
#include "sim/replay.h"

namespace manitour::sim {

namespace {

std::vector<double> Ranks(const std::vector<double>& v) {
  std::vector<size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (size_t i = 0; i < idx.size();) {
    size_t j = i;
    while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
    for (size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * static_cast<double>(i + j);
    i = j + 1;
  }
  return r;
}

// Features of a pair: [arm part, L1 / v_lin, L1 · |Δyaw| / v_lin] from the metric's parts.
Eigen::Vector3d Features(const plan::CspaceCost& c, const MetricPair& p, const plan::Plan& plan,
                         double v_lin) {
  if (!c.base_moves) return {c.arm_s, 0, 0};
  // Rotate–drive–rotate base term: already a time; only k_config applies.
  if (v_lin <= 0) return {c.fold_s + c.unfold_s, c.base_s, 0};
  const Eigen::VectorXd& qa = plan.configurations[static_cast<size_t>(p.a)].q;
  const Eigen::VectorXd& qb = plan.configurations[static_cast<size_t>(p.b)].q;
  const double l1 = std::abs(qa[0] - qb[0]) + std::abs(qa[1] - qb[1]);
  const double dyaw = std::abs(std::remainder(qa[2] - qb[2], 2 * M_PI));
  return {c.fold_s + c.unfold_s, l1 / v_lin, l1 * dyaw / v_lin};
}

MetricFit Fit(const MetricValidation& v, const plan::Plan& plan, size_t variant, double v_lin) {
  MetricFit f;
  f.variant = MetricVariants()[variant];
  const size_t n = v.pairs.size();
  if (n < 3) return f;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(n), 3);
  Eigen::VectorXd y(static_cast<Eigen::Index>(n));
  for (size_t i = 0; i < n; ++i) {
    const auto& p = v.pairs[i];
    A.row(static_cast<Eigen::Index>(i)) = Features(p.costs[variant], p, plan, v_lin).transpose();
    y[static_cast<Eigen::Index>(i)] = p.measured_s;
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(y);
  f.arm_scale = c[0] > 1e-9 ? c[0] : 1.0;
  f.k_config = std::max(0.0, c[1]) / f.arm_scale;
  f.k_base = c[1] > 1e-9 ? std::max(0.0, c[2]) / c[1] : 0.0;
  std::vector<double> pred(n), meas(n);
  double rel = 0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d x = A.row(static_cast<Eigen::Index>(i)).transpose();
    pred[i] = f.arm_scale * (x[0] + f.k_config * (x[1] + f.k_base * x[2]));
    meas[i] = y[static_cast<Eigen::Index>(i)];
    rel += std::abs(pred[i] - meas[i]) / std::max(meas[i], 1e-6);
  }
  f.spearman = Spearman(pred, meas);
  f.pearson = Pearson(pred, meas);
  f.mean_abs_rel_error = rel / static_cast<double>(n);
  return f;
}

}  // namespace

const char* ToString(PairSampling s) {
  return s == PairSampling::kNeighbours ? "neighbours" : "uniform";
}

PairSampling PairSamplingFromString(const std::string& name, const std::string& field) {
  if (name == "neighbours") return PairSampling::kNeighbours;
  if (name == "uniform") return PairSampling::kUniform;
  throw InputError(field + ": expected 'neighbours' or 'uniform', found '" + name + "'");
}

std::vector<MetricVariant> MetricVariants() {
  using plan::ArmMetric;
  using plan::TimeProfile;
  return {{ArmMetric::kMax, TimeProfile::kTrapezoid},
          {ArmMetric::kL2, TimeProfile::kTrapezoid},
          {ArmMetric::kMax, TimeProfile::kVelocity},
          {ArmMetric::kL2, TimeProfile::kVelocity}};
}

double Pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = std::min(x.size(), y.size());
  if (n < 2) return 0;
  const double mx = std::accumulate(x.begin(), x.begin() + n, 0.0) / n;
  const double my = std::accumulate(y.begin(), y.begin() + n, 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0;
}

double Spearman(const std::vector<double>& x, const std::vector<double>& y) {
  return Pearson(Ranks(x), Ranks(y));
}

double SpearmanOfKind(const std::vector<MetricPair>& pairs, bool base_change) {
  std::vector<double> predicted, measured;
  for (const auto& p : pairs) {
    if (p.base_change != base_change) continue;
    predicted.push_back(p.predicted_s);
    measured.push_back(p.measured_s);
  }
  return predicted.size() >= 3 ? Spearman(predicted, measured) : 0.0;
}

MetricValidation ValidateMetric(const SceneSetup& setup, const plan::Plan& plan,
                                const plan::PlannerOptions& options,
                                const MetricValidationOptions& vo) {
  MetricValidation v;
  const auto& cfg = plan.configurations;
  const plan::CspaceMetricOptions mo =
      plan::ResolveMetricOptions(*setup.model, options, setup.fold);
  const plan::CspaceMetric metric(mo);  // the scene's
  std::vector<plan::CspaceMetric> variants;
  for (const MetricVariant& var : MetricVariants()) {
    plan::CspaceMetricOptions o = mo;
    o.arm = var.arm;
    o.profile = var.profile;
    variants.emplace_back(o);
  }

  // Sample pairs among the task configurations (vertex 0 is the start).
  std::mt19937_64 rng(DeriveSeed(vo.seed, "validate-metric"));
  std::vector<int> vertices;
  for (size_t i = 1; i < cfg.size(); ++i) vertices.push_back(static_cast<int>(i));
  if (vertices.size() < 2)
    throw InputError(plan.scene_file + ": too few configurations to validate the metric");
  std::uniform_int_distribution<size_t> pick(0, vertices.size() - 1);
  ReplayOptions replay_options;
  replay_options.stop = vo.stop;
  Replayer replayer(setup.sim_scene, plan.joint_names, replay_options);
  // Motions as the planner plans them (each problem seeded by itself from the plan's seed), and
  // the cost the planner gives the GTSP: the part-aware metric.
  motion::MotionOptions motion_options = options.motion;
  if (motion_options.path.seed == 0)
    motion_options.path.seed = DeriveSeed(options.configs.seed, "motion");
  if (motion_options.path.lever_arm_m.size() == 0) {
    motion_options.path.lever_arm_m = motion::LeverArms(*setup.model);
  }
  std::vector<Eigen::VectorXd> vertex_q;
  vertex_q.reserve(cfg.size());
  for (const plan::Configuration& c : cfg) vertex_q.push_back(c.q);
  const plan::IndexedCspaceMetric indexed(metric, &vertex_q);
  const plan::PartAwareCost part_aware(indexed, cfg, *setup.checker, setup.fold, motion_options,
                                       plan.limits);
  motion_options.floor = part_aware.floor();
  motion_options.fold_paths = &part_aware;
  Progress progress("validate-metric", static_cast<size_t>(vo.pairs));
  for (int k = 0, tries = 0; k < vo.pairs && tries < 20 * vo.pairs; ++tries) {
    if (vo.stop()) throw Interrupted("the metric validation");
    const bool want_change = k % 2 == 1;
    const int a = vertices[pick(rng)];
    const Eigen::VectorXd& qa = cfg[static_cast<size_t>(a)].q;
    int b = -1;
    if (vo.sampling == PairSampling::kUniform) {
      for (int t = 0; t < 50 && b < 0; ++t) {
        const int c = vertices[pick(rng)];
        if (c == a) continue;
        if (metric.SameBase(qa, cfg[static_cast<size_t>(c)].q) != want_change) b = c;
      }
    } else {
      // The `neighbours` clusters (tasks) nearest to a among the eligible vertices, then a random
      // eligible vertex of a random one of them.
      std::map<int, double> nearest;  // task → smallest cost from a
      std::vector<int> eligible;
      for (int c : vertices) {
        const Eigen::VectorXd& qc = cfg[static_cast<size_t>(c)].q;
        const int task = cfg[static_cast<size_t>(c)].task;
        if (task == cfg[static_cast<size_t>(a)].task || metric.SameBase(qa, qc) == want_change)
          continue;
        eligible.push_back(c);
        const double d = metric(qa, qc);
        auto [it, fresh] = nearest.emplace(task, d);
        if (!fresh) it->second = std::min(it->second, d);
      }
      std::vector<std::pair<double, int>> by_cost;
      by_cost.reserve(nearest.size());
      for (const auto& [task, d] : nearest) by_cost.emplace_back(d, task);
      std::sort(by_cost.begin(), by_cost.end());
      if (by_cost.size() > static_cast<size_t>(vo.neighbours))
        by_cost.resize(static_cast<size_t>(vo.neighbours));
      if (!by_cost.empty()) {
        const int task =
            by_cost[std::uniform_int_distribution<size_t>(0, by_cost.size() - 1)(rng)].second;
        std::vector<int> in_task;
        for (int c : eligible) {
          if (cfg[static_cast<size_t>(c)].task == task) in_task.push_back(c);
        }
        b = in_task[std::uniform_int_distribution<size_t>(0, in_task.size() - 1)(rng)];
      }
    }
    if (b < 0) continue;
    std::vector<motion::TourStop> stops = {{cfg[static_cast<size_t>(a)].q, a, ""},
                                           {cfg[static_cast<size_t>(b)].q, b, ""}};
    const motion::TourMotion tm =
        motion::PlanTourMotion(*setup.checker, plan.limits, setup.fold, stops, motion_options);
    if (!tm.failures.empty()) {
      ++v.skipped;
      continue;
    }
    const ReplayResult r = replayer.Run(stops[0].q, tm.legs);
    if (r.collisions > 0) {
      ++v.skipped;
      continue;
    }
    MetricPair p;
    p.a = a;
    p.b = b;
    p.base_change = want_change;
    p.measured_s = r.measured_time_s;
    p.planned_s = tm.predicted_s;
    for (const auto& leg : tm.legs) {
      p.segments += static_cast<int>(leg.waypoints.size()) - 1;
      p.leg_planned_s.push_back(leg.predicted_s);
    }
    for (const auto& leg : r.legs) p.leg_measured_s.push_back(leg.measured_s);
    p.parts = metric.Evaluate(stops[0].q, stops[1].q);
    for (const plan::CspaceMetric& m : variants)
      p.costs.push_back(m.Evaluate(stops[0].q, stops[1].q));
    p.predicted_s = part_aware(a, b);
    if (p.base_change) {
      p.aware_fold_s = part_aware.fold_s(a);
      p.aware_base_s = part_aware.BaseTime(a, b);
      p.aware_unfold_s = part_aware.fold_s(b);
    }
    p.metric_s = metric(stops[0].q, stops[1].q);
    v.pairs.push_back(p);
    progress.Update(static_cast<size_t>(++k));
  }
  progress.Finish();
  std::vector<double> pred, meas;
  double rel = 0;
  for (const auto& p : v.pairs) {
    pred.push_back(p.predicted_s);
    meas.push_back(p.measured_s);
    rel += std::abs(pred.back() - meas.back()) / std::max(meas.back(), 1e-6);
  }
  v.spearman = Spearman(pred, meas);
  v.pearson = Pearson(pred, meas);
  v.mean_abs_rel_error = v.pairs.empty() ? 0 : rel / static_cast<double>(v.pairs.size());
  v.spearman_same_base = SpearmanOfKind(v.pairs, false);
  v.spearman_base_change = SpearmanOfKind(v.pairs, true);
  // v_lin ≤ 0 tells Features that the base term is rotate–drive–rotate (k_base unused).
  const double v_lin =
      options.metric.base == plan::BaseMetric::kRotateDriveRotate ? 0.0 : mo.base_limits.v_lin_mps;
  size_t best = 0;
  for (size_t i = 0; i < variants.size(); ++i) {
    v.fits.push_back(Fit(v, plan, i, v_lin));
    if (v.fits[i].spearman > v.fits[best].spearman) best = i;
  }
  v.best = v.fits[best];

  if (!vo.plot_path.empty()) {
    report::ScatterSeries same{"same base", "#1f77b4", {}, {}},
        change{"base change", "#d62728", {}, {}};
    for (const auto& p : v.pairs) {
      const plan::CspaceCost& c = p.costs[best];
      const Eigen::Vector3d x = Features(c, p, plan, v_lin);
      const double predicted =
          v.best.arm_scale * (x[0] + v.best.k_config * (x[1] + v.best.k_base * x[2]));
      (p.base_change ? change : same).x.push_back(predicted);
      (p.base_change ? change : same).y.push_back(p.measured_s);
    }
    report::ScatterOptions so;
    so.title = "C-space metric (calibrated, arm " +
               std::string(plan::ToString(v.best.variant.arm)) + ", " +
               plan::ToString(v.best.variant.profile) + " profile) against measured replay time";
    so.x_label = "predicted (s)";
    so.y_label = "measured in MuJoCo (s)";
    WriteFileAtomic(vo.plot_path, report::ScatterSvg({same, change}, so));
  }
  if (!vo.calibration_path.empty()) {
    char text[512];
    std::snprintf(text, sizeof text,
                  "# C-space metric constants fitted by `manitour validate-metric` on %d pairs\n"
                  "# (Spearman %.3f, Pearson %.3f after calibration). A scene names this file as\n"
                  "# metric: {calibration: FILE}.\n"
                  "metric: {k_config: %.6g, k_base: %.6g, arm: %s, profile: %s}\n",
                  static_cast<int>(v.pairs.size()), v.best.spearman, v.best.pearson,
                  v.best.k_config, v.best.k_base, plan::ToString(v.best.variant.arm),
                  plan::ToString(v.best.variant.profile));
    WriteFileAtomic(vo.calibration_path, std::string(text));
  }
  return v;
}

nlohmann::json MetricValidationJson(const MetricValidation& v, const MetricValidationOptions& vo) {
  auto fit = [](const MetricFit& f) {
    return nlohmann::json{{"arm", plan::ToString(f.variant.arm)},
                          {"profile", plan::ToString(f.variant.profile)},
                          {"arm_scale", f.arm_scale},
                          {"k_config", f.k_config},
                          {"k_base", f.k_base},
                          {"spearman", f.spearman},
                          {"pearson", f.pearson},
                          {"mean_abs_rel_error", f.mean_abs_rel_error}};
  };
  int changes = 0;
  for (const auto& p : v.pairs) changes += p.base_change;
  nlohmann::json fits = nlohmann::json::array(), detail = nlohmann::json::array();
  for (const MetricPair& p : v.pairs) {
    nlohmann::json d = {{"a", p.a},
                        {"b", p.b},
                        {"base_change", p.base_change},
                        {"measured_s", p.measured_s},
                        {"planned_s", p.planned_s},
                        {"segments", p.segments},
                        {"predicted_s", p.predicted_s},
                        {"metric_s", p.metric_s},
                        {"leg_measured_s", p.leg_measured_s},
                        {"leg_planned_s", p.leg_planned_s}};
    if (p.parts.base_moves) {
      d["fold_s"] = p.parts.fold_s;
      d["base_s"] = p.parts.base_s;
      d["unfold_s"] = p.parts.unfold_s;
      d["part_aware"] = {
          {"fold_s", p.aware_fold_s}, {"base_s", p.aware_base_s}, {"unfold_s", p.aware_unfold_s}};
    }
    detail.push_back(d);
  }
  for (const MetricFit& f : v.fits) fits.push_back(fit(f));
  return {{"pairs", v.pairs.size()},
          {"sampling", ToString(vo.sampling)},
          {"base_change_pairs", changes},
          {"skipped", v.skipped},
          {"spearman", v.spearman},
          {"spearman_same_base", v.spearman_same_base},
          {"spearman_base_change", v.spearman_base_change},
          {"pearson", v.pearson},
          {"mean_abs_rel_error", v.mean_abs_rel_error},
          {"fitted", fit(v.best)},
          {"fits", fits},
          {"pair_detail", detail},
          {"plot", vo.plot_path},
          {"calibration", vo.calibration_path}};
}

}  // namespace manitour::sim
