#include "planner/report/report_inputs.h"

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
  return r;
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
