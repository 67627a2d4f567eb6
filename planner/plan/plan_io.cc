#include "planner/plan/plan_io.h"

#include <cmath>
#include <limits>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"

namespace manitour::plan {

using nlohmann::json;

const char* ToString(Method method) {
  switch (method) {
    case Method::kClustered: return "clustered";
    case Method::kNaive: return "naive";
    case Method::kTwoStage: return "two-stage";
  }
  return "clustered";
}

Method MethodFromString(const std::string& name, const std::string& field) {
  if (name == "clustered") return Method::kClustered;
  if (name == "naive") return Method::kNaive;
  if (name == "two-stage") return Method::kTwoStage;
  throw InputError(field + ": unknown method '" + name + "' (expected clustered, naive or two-stage)");
}

namespace {

constexpr double kBig = 1e300;

json Vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    a.push_back(std::isinf(v[i]) ? (v[i] > 0 ? kBig : -kBig) : v[i]);
  }
  return a;
}

json TaskJson(const tasks::Task& t) {
  return {{"name", t.name},
          {"xyz", {t.p.x(), t.p.y(), t.p.z()}},
          {"quat", {t.q.w(), t.q.x(), t.q.y(), t.q.z()}}};
}

// Field access that turns a schema mismatch into an InputError naming the field.
struct Reader {
  const std::string& source;
  const json& At(const json& j, const std::string& key, const std::string& where) const {
    if (!j.is_object() || !j.contains(key)) {
      throw InputError(source + ": missing field '" + where + key + "'");
    }
    return j.at(key);
  }
  template <typename T>
  T Get(const json& j, const std::string& key, const std::string& where) const {
    try {
      return At(j, key, where).get<T>();
    } catch (const json::exception& e) {
      throw InputError(source + ": field '" + where + key + "': " + e.what());
    }
  }
  Eigen::VectorXd GetVec(const json& j, const std::string& key, const std::string& where) const {
    const auto v = Get<std::vector<double>>(j, key, where);
    Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
    for (size_t i = 0; i < v.size(); ++i) {
      double x = v[i];
      if (x >= kBig) x = std::numeric_limits<double>::infinity();
      if (x <= -kBig) x = -std::numeric_limits<double>::infinity();
      out[static_cast<Eigen::Index>(i)] = x;
    }
    return out;
  }
  tasks::Task GetTask(const json& j, const std::string& where) const {
    tasks::Task t;
    t.name = Get<std::string>(j, "name", where);
    const auto p = Get<std::vector<double>>(j, "xyz", where);
    const auto q = Get<std::vector<double>>(j, "quat", where);
    if (p.size() != 3 || q.size() != 4) throw InputError(source + ": '" + where + "' needs xyz[3] and quat[4]");
    t.p = Eigen::Vector3d(p[0], p[1], p[2]);
    t.q = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    const double norm = t.q.norm();
    if (!(norm > 0) || !std::isfinite(norm)) {
      throw InputError(source + ": '" + where + "quat' of task '" + t.name + "' is not a rotation");
    }
    if (std::abs(norm - 1.0) > 1e-12) t.q.normalize();  // written unit: keep the exact bits
    return t;
  }
};

// An unreached task with its diagnosis (issue 11): NaN and empty evidence fields are left out.
json UnreachedJson(const Plan& plan, const UnreachedTask& u) {
  json j = {{"task", plan.tasks.at(static_cast<size_t>(u.task)).name},
            {"reason", u.reason},
            {"cause", ToString(u.cause)},
            {"count", u.count},
            {"total", u.total}};
  if (!u.link.empty()) j["link"] = u.link;
  if (!u.other.empty()) j["other"] = u.other;
  if (std::isfinite(u.distance_m)) j["distance_m"] = u.distance_m;
  if (std::isfinite(u.reach_m)) j["reach_m"] = u.reach_m;
  if (std::isfinite(u.standoff_needed_m)) j["standoff_needed_m"] = u.standoff_needed_m;
  return j;
}

}  // namespace

json PlanSummaryJson(const Plan& plan) {
  json unreached = json::array();
  for (const auto& u : plan.unreached) unreached.push_back(UnreachedJson(plan, u));
  return {{"method", ToString(plan.method)},
          {"tasks", plan.stats.tasks},
          {"fictitious_tasks", plan.stats.fictitious_tasks},
          {"base_candidates", plan.stats.base_candidates},
          {"configurations", plan.stats.configurations},
          {"base_stops", plan.stats.base_stops},
          {"ik_solves", plan.stats.ik_solves},
          {"unreached_tasks", unreached},
          {"tour_cost_s", plan.stats.tour_cost_s},
          {"tour_optimal", plan.stats.tour_optimal},
          {"motion_time_s", plan.stats.motion_time_s},
          {"motion_feedback_rounds", plan.stats.motion_feedback_rounds},
          {"motion_feedback_arcs", plan.stats.motion_feedback_arcs},
          {"motion_failures", plan.motion_failures.size()},
          {"time_s", plan.stats.time_s}};
}

json PlanToJson(const Plan& plan) {
  json j;
  j["format"] = "manitour-plan";
  j["version"] = 1;
  j["scene"] = plan.scene_file;
  j["seed"] = plan.seed;
  j["method"] = ToString(plan.method);
  j["options"] = plan.options_json.empty() ? json::object() : json::parse(plan.options_json);
  j["joint_names"] = plan.joint_names;
  j["standoff_m"] = plan.standoff_m;
  for (const char* key : {"tasks", "fictitious_tasks", "base_candidates", "configurations", "tour",
                          "unreached_tasks", "legs", "motion_failures"}) {
    j[key] = json::array();
  }
  for (const auto& t : plan.tasks) j["tasks"].push_back(TaskJson(t));
  for (const auto& t : plan.fictitious_tasks) j["fictitious_tasks"].push_back(TaskJson(t));
  for (const auto& b : plan.base_candidates) {
    j["base_candidates"].push_back({{"pose", {b.pose.x(), b.pose.y(), b.pose.z()}},
                                    {"round", b.round},
                                    {"fictitious", b.fictitious},
                                    {"task", b.task},
                                    {"q", Vec(b.q)}});
  }
  for (const auto& c : plan.configurations) {
    j["configurations"].push_back({{"q", Vec(c.q)}, {"task", c.task}, {"base", c.base}});
  }
  for (const auto& s : plan.tour) {
    j["tour"].push_back({{"vertex", s.vertex},
                         {"task", s.task},
                         {"base_stop", s.base_stop},
                         {"predicted_cost_s", s.predicted_cost_s}});
  }
  for (const auto& u : plan.unreached) j["unreached_tasks"].push_back(UnreachedJson(plan, u));
  j["limits"] = {{"num_base_dofs", plan.limits.num_base_dofs},
                 {"lower", Vec(plan.limits.lower)},
                 {"upper", Vec(plan.limits.upper)},
                 {"v_max", Vec(plan.limits.v_max)},
                 {"a_max", Vec(plan.limits.a_max)}};
  j["motion"] = {{"dt_s", plan.motion.timing.dt_s},
                 {"margin_m", plan.motion.path.margin_m},
                 {"base",
                  {{"v_lin_mps", plan.motion.base.v_lin_mps},
                   {"a_lin_mps2", plan.motion.base.a_lin_mps2},
                   {"w_radps", plan.motion.base.w_radps},
                   {"alpha_radps2", plan.motion.base.alpha_radps2}}}};
  j["fold"] = Vec(plan.fold);
  for (const auto& leg : plan.legs) {
    json w = json::array();
    for (const auto& q : leg.waypoints) w.push_back(Vec(q));
    j["legs"].push_back({{"kind", ToString(leg.kind)},
                         {"from_vertex", leg.from_vertex},
                         {"to_vertex", leg.to_vertex},
                         {"task", leg.to_task},
                         {"predicted_s", leg.predicted_s},
                         {"waypoints", w}});
  }
  for (const auto& f : plan.motion_failures) {
    j["motion_failures"].push_back({{"leg", f.leg},
                                    {"kind", ToString(f.kind)},
                                    {"status", motion::ToString(f.status)},
                                    {"bodies", {f.blocking.body_a, f.blocking.body_b}}});
  }
  json stats = PlanSummaryJson(plan);
  stats.erase("unreached_tasks");
  j["stats"] = stats;
  return j;
}

Plan PlanFromJson(const json& j, const std::string& source) {
  const Reader r{source};
  if (!j.is_object() || j.value("format", "") != "manitour-plan") {
    throw InputError(source + ": not a manitour plan (field 'format' is not \"manitour-plan\")");
  }
  if (r.Get<int>(j, "version", "") != 1) {
    throw InputError(source + ": unsupported plan version (expected 1)");
  }
  Plan p;
  p.scene_file = r.Get<std::string>(j, "scene", "");
  p.seed = r.Get<uint64_t>(j, "seed", "");
  p.method = MethodFromString(r.Get<std::string>(j, "method", ""), source + ": method");
  p.options_json = r.At(j, "options", "").dump();
  p.joint_names = r.Get<std::vector<std::string>>(j, "joint_names", "");
  p.standoff_m = r.Get<double>(j, "standoff_m", "");
  for (const auto& t : r.At(j, "tasks", "")) p.tasks.push_back(r.GetTask(t, "tasks[]."));
  for (const auto& t : r.At(j, "fictitious_tasks", "")) {
    p.fictitious_tasks.push_back(r.GetTask(t, "fictitious_tasks[]."));
  }
  for (const auto& b : r.At(j, "base_candidates", "")) {
    BaseCandidate c;
    const Eigen::VectorXd pose = r.GetVec(b, "pose", "base_candidates[].");
    if (pose.size() != 3) throw InputError(source + ": base_candidates[].pose needs 3 values");
    c.pose = pose;
    c.round = r.Get<int>(b, "round", "base_candidates[].");
    c.fictitious = r.Get<int>(b, "fictitious", "base_candidates[].");
    c.task = r.Get<int>(b, "task", "base_candidates[].");
    c.q = r.GetVec(b, "q", "base_candidates[].");
    p.base_candidates.push_back(c);
  }
  const size_t n = p.joint_names.size();
  for (const auto& c : r.At(j, "configurations", "")) {
    Configuration cfg{r.GetVec(c, "q", "configurations[]."), r.Get<int>(c, "task", "configurations[]."),
                      r.Get<int>(c, "base", "configurations[].")};
    if (static_cast<size_t>(cfg.q.size()) != n) {
      throw InputError(source + ": configurations[].q has " + std::to_string(cfg.q.size()) +
                       " values, expected " + std::to_string(n));
    }
    p.configurations.push_back(cfg);
  }
  for (const auto& s : r.At(j, "tour", "")) {
    p.tour.push_back({r.Get<int>(s, "vertex", "tour[]."), r.Get<int>(s, "task", "tour[]."),
                      r.Get<int>(s, "base_stop", "tour[]."),
                      r.Get<double>(s, "predicted_cost_s", "tour[].")});
  }
  for (const auto& u : r.At(j, "unreached_tasks", "")) {
    const std::string name = r.Get<std::string>(u, "task", "unreached_tasks[].");
    int index = -1;
    for (size_t i = 0; i < p.tasks.size(); ++i) {
      if (p.tasks[i].name == name) index = static_cast<int>(i);
    }
    if (index < 0) throw InputError(source + ": unreached_tasks names unknown task '" + name + "'");
    UnreachedTask ut;
    ut.task = index;
    ut.reason = r.Get<std::string>(u, "reason", "unreached_tasks[].");
    // The diagnosis (issue 11); plans written before it have only the reason.
    if (u.contains("cause")) {
      ut.cause = UnreachedCauseFromString(r.Get<std::string>(u, "cause", "unreached_tasks[]."),
                                          source + ": unreached_tasks[].cause");
    }
    if (u.contains("link")) ut.link = r.Get<std::string>(u, "link", "unreached_tasks[].");
    if (u.contains("other")) ut.other = r.Get<std::string>(u, "other", "unreached_tasks[].");
    if (u.contains("count")) ut.count = r.Get<int>(u, "count", "unreached_tasks[].");
    if (u.contains("total")) ut.total = r.Get<int>(u, "total", "unreached_tasks[].");
    for (auto [key, field] : {std::pair<const char*, double*>{"distance_m", &ut.distance_m},
                              {"reach_m", &ut.reach_m}, {"standoff_needed_m", &ut.standoff_needed_m}}) {
      if (u.contains(key)) *field = r.Get<double>(u, key, "unreached_tasks[].");
    }
    p.unreached.push_back(ut);
  }
  const json& lim = r.At(j, "limits", "");
  p.limits.num_base_dofs = r.Get<int>(lim, "num_base_dofs", "limits.");
  p.limits.lower = r.GetVec(lim, "lower", "limits.");
  p.limits.upper = r.GetVec(lim, "upper", "limits.");
  p.limits.v_max = r.GetVec(lim, "v_max", "limits.");
  p.limits.a_max = r.GetVec(lim, "a_max", "limits.");
  for (const Eigen::VectorXd* v : {&p.limits.lower, &p.limits.upper, &p.limits.v_max, &p.limits.a_max}) {
    if (static_cast<size_t>(v->size()) != n) throw InputError(source + ": limits have the wrong size");
  }
  const json& mo = r.At(j, "motion", "");
  p.motion.timing.dt_s = r.Get<double>(mo, "dt_s", "motion.");
  p.motion.path.margin_m = r.Get<double>(mo, "margin_m", "motion.");
  const json& base = r.At(mo, "base", "motion.");
  p.motion.base.v_lin_mps = r.Get<double>(base, "v_lin_mps", "motion.base.");
  p.motion.base.a_lin_mps2 = r.Get<double>(base, "a_lin_mps2", "motion.base.");
  p.motion.base.w_radps = r.Get<double>(base, "w_radps", "motion.base.");
  p.motion.base.alpha_radps2 = r.Get<double>(base, "alpha_radps2", "motion.base.");
  if (!(p.motion.timing.dt_s > 0 && p.motion.timing.dt_s <= 0.1)) {
    throw InputError(source + ": motion.dt_s must be in (0, 0.1]");
  }
  p.fold = r.GetVec(j, "fold", "");
  for (const auto& l : r.At(j, "legs", "")) {
    Leg leg;
    leg.kind = LegKindFromString(r.Get<std::string>(l, "kind", "legs[]."));
    leg.from_vertex = r.Get<int>(l, "from_vertex", "legs[].");
    leg.to_vertex = r.Get<int>(l, "to_vertex", "legs[].");
    leg.to_task = r.Get<std::string>(l, "task", "legs[].");
    leg.predicted_s = r.Get<double>(l, "predicted_s", "legs[].");
    for (const auto& w : r.At(l, "waypoints", "legs[].")) {
      std::vector<double> v;
      try {
        v = w.get<std::vector<double>>();
      } catch (const json::exception& e) {
        throw InputError(source + ": legs[].waypoints: " + e.what());
      }
      if (v.size() != n) throw InputError(source + ": legs[].waypoints entry has the wrong size");
      leg.waypoints.push_back(Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(n)));
    }
    if (leg.waypoints.empty()) throw InputError(source + ": legs[].waypoints is empty");
    leg.points = motion::LegReference(leg, p.limits, p.motion);
    p.legs.push_back(std::move(leg));
  }
  if (j.contains("stats")) {
    const json& s = j.at("stats");
    p.stats.tasks = s.value("tasks", 0);
    p.stats.fictitious_tasks = s.value("fictitious_tasks", 0);
    p.stats.base_candidates = s.value("base_candidates", 0);
    p.stats.configurations = s.value("configurations", 0);
    p.stats.base_stops = s.value("base_stops", 0);
    p.stats.ik_solves = s.value("ik_solves", 0);
    p.stats.tour_cost_s = s.value("tour_cost_s", 0.0);
    p.stats.tour_optimal = s.value("tour_optimal", false);
    p.stats.motion_time_s = s.value("motion_time_s", 0.0);
    p.stats.motion_feedback_rounds = s.value("motion_feedback_rounds", 0);
    p.stats.motion_feedback_arcs = s.value("motion_feedback_arcs", 0);
    if (s.contains("time_s")) p.stats.time_s = s.at("time_s").get<std::map<std::string, double>>();
  }
  return p;
}

void WritePlan(const std::filesystem::path& path, const Plan& plan) {
  WriteFileAtomic(path, PlanToJson(plan).dump(1) + "\n");
}

Plan ReadPlan(const std::filesystem::path& path) {
  const std::string text = ReadFile(path);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(path.string() + ": not valid JSON: " + e.what());
  }
  return PlanFromJson(j, path.string());
}

}  // namespace manitour::plan
