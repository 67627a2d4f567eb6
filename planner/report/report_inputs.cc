#include "planner/report/report_inputs.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"

namespace manitour::report {

using nlohmann::json;

namespace {

// The field `key` of `obj` as T; InputError "source: where.key: missing" or "…: expected …".
template <typename T>
T Field(const json& obj, const char* key, const std::string& where) {
  if (!obj.is_object()) throw InputError(where + ": expected an object");
  const auto it = obj.find(key);
  if (it == obj.end()) throw InputError(where + "." + key + ": missing");
  try {
    if constexpr (std::is_same_v<T, bool>) {
      if (!it->is_boolean()) throw InputError("");
    } else if constexpr (std::is_arithmetic_v<T>) {
      if (!it->is_number()) throw InputError("");
    } else {
      if (!it->is_string()) throw InputError("");
    }
    return it->get<T>();
  } catch (const std::exception&) {
    throw InputError(where + "." + key + ": expected " +
                     (std::is_same_v<T, bool>   ? "true or false"
                      : std::is_arithmetic_v<T> ? "a number"
                                                : "a string") +
                     ", found " + it->dump());
  }
}

const json& Array(const json& obj, const char* key, const std::string& where) {
  if (!obj.is_object()) throw InputError(where + ": expected an object");
  const auto it = obj.find(key);
  if (it == obj.end()) throw InputError(where + "." + key + ": missing");
  if (!it->is_array()) throw InputError(where + "." + key + ": expected an array");
  return *it;
}

}  // namespace

ReplayFacts ReplayFactsFromJson(const json& j, const std::string& source) {
  ReplayFacts r;
  const std::string& w = source;
  r.collisions = Field<int>(j, "collisions", w);
  r.tasks = Field<int>(j, "tasks", w);
  r.tasks_reached = Field<int>(j, "tasks_reached", w);
  r.max_pose_error_m = Field<double>(j, "max_pose_error_m", w);
  r.max_pose_error_rad = Field<double>(j, "max_pose_error_rad", w);
  r.predicted_time_s = Field<double>(j, "predicted_time_s", w);
  r.measured_time_s = Field<double>(j, "measured_time_s", w);
  r.simulated_s = Field<double>(j, "simulated_s", w);
  const json& legs = Array(j, "legs", w);
  for (size_t i = 0; i < legs.size(); ++i) {
    const std::string at = w + ": legs[" + std::to_string(i) + "]";
    const json& l = legs[i];
    LegFacts f;
    f.kind = Field<std::string>(l, "kind", at);
    f.task = Field<std::string>(l, "task", at);
    f.predicted_s = Field<double>(l, "predicted_s", at);
    f.measured_s = Field<double>(l, "measured_s", at);
    f.settled = Field<bool>(l, "settled", at);
    f.pose_error_m = Field<double>(l, "pose_error_m", at);
    f.pose_error_rad = Field<double>(l, "pose_error_rad", at);
    f.reached = Field<bool>(l, "reached", at);
    f.has_target = !f.task.empty();
    f.contacts = static_cast<int>(Array(l, "contacts", at).size());
    r.legs.push_back(f);
  }
  const json& contacts = Array(j, "contacts", w);
  for (size_t i = 0; i < contacts.size(); ++i) {
    const std::string at = w + ": contacts[" + std::to_string(i) + "]";
    const json& c = contacts[i];
    ContactFacts f;
    f.leg = Field<int>(c, "leg", at);
    f.time_s = Field<double>(c, "time_s", at);
    f.body_a = Field<std::string>(c, "body_a", at);
    f.body_b = Field<std::string>(c, "body_b", at);
    f.depth_m = Field<double>(c, "depth_m", at);
    if (f.leg < 0 || f.leg >= static_cast<int>(r.legs.size())) {
      throw InputError(at + ".leg: " + std::to_string(f.leg) + " is not a leg");
    }
    r.contacts.push_back(f);
  }
  const auto warnings = j.find("mujoco_warnings");
  if (warnings == j.end()) throw InputError(w + ".mujoco_warnings: missing");
  if (!warnings->is_object()) {
    throw InputError(w + ".mujoco_warnings: expected an object of counts by kind, found " +
                     warnings->dump());
  }
  for (const auto& [kind, count] : warnings->items()) {
    if (!count.is_number_integer() || count.get<int64_t>() < 0 ||
        count.get<int64_t>() > std::numeric_limits<int>::max()) {
      throw InputError(w + ".mujoco_warnings." + kind + ": expected a count, found " +
                       count.dump());
    }
    r.mujoco_warnings[kind] = count.get<int>();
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

MethodRow MethodRowFromJson(const json& j, const std::string& source) {
  MethodRow r;
  r.method = Field<std::string>(j, "method", source);
  const std::string w = source + " (" + r.method + ")";
  r.configurations = Field<int>(j, "configurations", w);
  r.base_candidates = Field<int>(j, "base_candidates", w);
  r.base_stops = Field<int>(j, "base_stops", w);
  r.unreached_tasks = Field<int>(j, "unreached_tasks", w);
  r.planning_s = Field<double>(j, "time_s", w);
  r.tour_cost_s = Field<double>(j, "tour_cost_s", w);
  r.motion_time_s = Field<double>(j, "motion_time_s", w);
  r.measured_time_s = Field<double>(j, "measured_time_s", w);
  r.collisions = Field<int>(j, "collisions", w);
  return r;
}

MetricValidationFacts MetricValidationFromJson(const json& j, const std::string& source) {
  MetricValidationFacts v;
  const std::string& w = source;
  v.scene = Field<std::string>(j, "scene", w);
  v.sampling = Field<std::string>(j, "sampling", w);
  v.skipped = Field<int>(j, "skipped", w);
  v.spearman = Field<double>(j, "spearman", w);
  v.spearman_same_base = Field<double>(j, "spearman_same_base", w);
  v.spearman_base_change = Field<double>(j, "spearman_base_change", w);
  if (!j.contains("fitted")) throw InputError(w + ".fitted: missing");
  v.fitted_spearman = Field<double>(j["fitted"], "spearman", w + ".fitted");
  const json& pairs = Array(j, "pair_detail", w);
  for (size_t i = 0; i < pairs.size(); ++i) {
    const std::string at = w + ": pair_detail[" + std::to_string(i) + "]";
    MetricPairFacts p;
    p.base_change = Field<bool>(pairs[i], "base_change", at);
    p.predicted_s = Field<double>(pairs[i], "predicted_s", at);
    p.measured_s = Field<double>(pairs[i], "measured_s", at);
    if (!std::isfinite(p.predicted_s) || !std::isfinite(p.measured_s)) {
      throw InputError(at + ": times must be finite");
    }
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
    json j;
    try {
      j = json::parse(ReadFile(path));
    } catch (const json::exception& e) {
      throw InputError(path.string() + ": not JSON (" + e.what() + ")");
    }
    MetricValidationFacts v = MetricValidationFromJson(j, path.string());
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
