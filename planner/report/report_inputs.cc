#include "planner/report/report_inputs.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/plan/json_fields.h"

namespace manitour::report {

using nlohmann::json;
using plan::internal::Field;

namespace {

constexpr int64_t kMaxCount = std::numeric_limits<int>::max();

int Count(const Field& f) { return static_cast<int>(f.Int(0, kMaxCount)); }

}  // namespace

ReplayFacts ReplayFactsFromJson(const json& j, const std::string& source) {
  const Field root(j, source, "");
  ReplayFacts r;
  r.collisions = Count(root.At("collisions"));
  r.tasks = Count(root.At("tasks"));
  r.tasks_reached = Count(root.At("tasks_reached"));
  r.max_pose_error_m = root.At("max_pose_error_m").Number();
  r.max_pose_error_rad = root.At("max_pose_error_rad").Number();
  r.predicted_time_s = root.At("predicted_time_s").Number();
  r.measured_time_s = root.At("measured_time_s").Number();
  r.simulated_s = root.At("simulated_s").Number();
  const Field legs = root.At("legs");
  const size_t num_legs = legs.ListSize();
  for (size_t i = 0; i < num_legs; ++i) {
    const Field l = legs.Item(i);
    LegFacts f;
    f.kind = l.At("kind").String();
    f.task = l.At("task").String();
    f.predicted_s = l.At("predicted_s").Number();
    f.measured_s = l.At("measured_s").Number();
    f.settled = l.At("settled").Bool();
    f.pose_error_m = l.At("pose_error_m").Number();
    f.pose_error_rad = l.At("pose_error_rad").Number();
    f.reached = l.At("reached").Bool();
    f.has_target = !f.task.empty();
    f.contacts = static_cast<int>(l.At("contacts").ListSize());
    r.legs.push_back(f);
  }
  const Field contacts = root.At("contacts");
  const size_t num_contacts = contacts.ListSize();
  for (size_t i = 0; i < num_contacts; ++i) {
    const Field c = contacts.Item(i);
    ContactFacts f;
    f.leg = static_cast<int>(c.At("leg").Int(0, static_cast<int64_t>(num_legs) - 1));
    f.time_s = c.At("time_s").Number();
    f.body_a = c.At("body_a").String();
    f.body_b = c.At("body_b").String();
    f.depth_m = c.At("depth_m").Number();
    r.contacts.push_back(f);
  }
  const Field warnings = root.At("mujoco_warnings");
  if (!warnings.value().is_object()) {
    warnings.Fail("expected an object of counts by kind, found " +
                  plan::internal::DescribeJson(warnings.value()));
  }
  for (const auto& item : warnings.value().items()) {
    r.mujoco_warnings[item.key()] = Count(warnings.At(item.key()));
  }
  return r;
}

std::string MujocoWarningLabel(const std::string& kind) {
  static const std::map<std::string, std::string> kLabels = {
      {"inertia", "a body's inertia is singular or too small"},
      {"contact_full", "the contact buffer was full (contacts were dropped)"},
      {"constraint_full", "the constraint buffer was full (constraints were dropped)"},
      {"vgeom_full", "the visual geom buffer was full (drawing only)"},
      {"bad_qpos", "unstable simulation: bad joint positions (NaN or huge)"},
      {"bad_qvel", "unstable simulation: bad joint velocities (NaN or huge)"},
      {"bad_qacc", "unstable simulation: bad accelerations (NaN or huge)"},
      {"bad_ctrl", "bad actuator controls (NaN or huge)"}};
  const auto it = kLabels.find(kind);
  return it == kLabels.end() ? kind : it->second;
}

MethodRow MethodRowFromJson(const json& j, const std::string& source, const std::string& path) {
  const Field row(j, source, path);
  MethodRow r;
  r.method = row.At("method").String();
  r.configurations = Count(row.At("configurations"));
  r.base_candidates = Count(row.At("base_candidates"));
  r.base_stops = Count(row.At("base_stops"));
  r.unreached_tasks = Count(row.At("unreached_tasks"));
  r.planning_s = row.At("time_s").Number();
  r.tour_cost_s = row.At("tour_cost_s").Number();
  r.motion_time_s = row.At("motion_time_s").Number();
  r.measured_time_s = row.At("measured_time_s").Number();
  r.collisions = Count(row.At("collisions"));
  return r;
}

MetricValidationFacts MetricValidationFromJson(const json& j, const std::string& source) {
  const Field root(j, source, "");
  MetricValidationFacts v;
  v.scene = root.At("scene").String();
  v.sampling = root.At("sampling").String();
  v.skipped = Count(root.At("skipped"));
  v.spearman = root.At("spearman").Number();
  v.spearman_same_base = root.At("spearman_same_base").Number();
  v.spearman_base_change = root.At("spearman_base_change").Number();
  v.fitted_spearman = root.At("fitted").At("spearman").Number();
  const Field pairs = root.At("pair_detail");
  const size_t n = pairs.ListSize();
  for (size_t i = 0; i < n; ++i) {
    const Field pair = pairs.Item(i);
    MetricPairFacts p;
    p.base_change = pair.At("base_change").Bool();
    p.predicted_s = pair.At("predicted_s").Number();
    p.measured_s = pair.At("measured_s").Number();
    v.pairs.push_back(p);
  }
  return v;
}

std::optional<MetricValidationFacts> FindMetricValidation(const std::string& scene_file,
                                                          const std::vector<std::string>& dirs,
                                                          std::string* note) {
  namespace fs = std::filesystem;
  for (const std::string& dir : dirs) {
    const fs::path path = fs::path(dir.empty() ? "." : dir) / "metric_validation.json";
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) continue;
    MetricValidationFacts v = MetricValidationFromJson(
        plan::internal::ParseJson(ReadFile(path), path.string()), path.string());
    const fs::path a = fs::weakly_canonical(v.scene, ec), b = fs::weakly_canonical(scene_file, ec);
    if (a != b) {
      if (note) {
        *note = path.string() + " validates " + v.scene + ", not " + scene_file +
                ": the report shows no metric validation";
      }
      return std::nullopt;
    }
    return v;
  }
  return std::nullopt;
}

std::vector<int> TaskStops(const plan::Plan& plan) {
  std::vector<int> stop(plan.tasks.size(), -1);
  int last = -1, index = -1;
  for (const auto& s : plan.tour) {
    if (s.task < 0) continue;
    if (s.task >= static_cast<int>(plan.tasks.size())) {
      throw InputError("plan: tour names task " + std::to_string(s.task) + " of " +
                       std::to_string(plan.tasks.size()));
    }
    if (s.base_stop != last) ++index, last = s.base_stop;
    stop[static_cast<size_t>(s.task)] = index;
  }
  return stop;
}

std::vector<Eigen::Vector3d> StopPoses(const plan::Plan& plan) {
  std::vector<Eigen::Vector3d> out;
  int last = -1;
  for (const auto& s : plan.tour) {
    if (s.task < 0) continue;
    if (s.vertex < 0 || s.vertex >= static_cast<int>(plan.configurations.size())) {
      throw InputError("plan: tour names configuration " + std::to_string(s.vertex) + " of " +
                       std::to_string(plan.configurations.size()));
    }
    if (s.base_stop == last) continue;
    last = s.base_stop;
    const Eigen::VectorXd& q = plan.configurations[static_cast<size_t>(s.vertex)].q;
    if (q.size() < 3) throw InputError("plan: a configuration has fewer than 3 values");
    out.emplace_back(q[0], q[1], q[2]);
  }
  return out;
}

}  // namespace manitour::report
