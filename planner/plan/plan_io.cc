#include "planner/plan/plan_io.h"

#include <cmath>
#include <limits>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/plan/json_fields.h"
#include "planner/plan/plan_check.h"

namespace manitour::plan {

using nlohmann::json;

const char* ToString(Method method) {
  switch (method) {
    case Method::kClustered:
      return "clustered";
    case Method::kNaive:
      return "naive";
    case Method::kTwoStage:
      return "two-stage";
  }
  return "clustered";
}

Method MethodFromString(const std::string& name, const std::string& field) {
  if (name == "clustered") return Method::kClustered;
  if (name == "naive") return Method::kNaive;
  if (name == "two-stage") return Method::kTwoStage;
  throw InputError(field + ": unknown method '" + name +
                   "' (expected clustered, naive or two-stage)");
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

// Limits on what a plan file may hold, so that reading it stays bounded.
constexpr size_t kMaxJoints = 64;
constexpr size_t kMaxItems = 10000000;

tasks::Task ReadTask(const internal::Field& f) {
  tasks::Task t;
  t.name = f.At("name").String();
  t.p = f.At("xyz").FiniteVector(3);
  const Eigen::VectorXd q = f.At("quat").FiniteVector(4);
  t.q = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  const double norm = t.q.norm();
  if (!(norm > 1e-12) || !std::isfinite(norm)) {
    f.At("quat").Fail("expected a non-zero quaternion [w, x, y, z]");
  }
  if (std::abs(norm - 1.0) > 1e-12) t.q.normalize();  // written unit: keep the exact bits
  return t;
}

// An index into a list of `size` entries, or -1 when `allow_none`.
int ReadIndex(const internal::Field& f, size_t size, bool allow_none) {
  return static_cast<int>(f.Int(allow_none ? -1 : 0, static_cast<int64_t>(size) - 1));
}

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
  json j = {{"method", ToString(plan.method)},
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
            {"gtsp_hit_time_limit", plan.stats.gtsp_hit_time_limit},
            {"time_s", plan.stats.time_s},
            {"part_aware", plan.stats.part_aware}};
  // Only a plan stopped early by its caller (PlanControl::stop) carries these.
  if (plan.stats.interrupted) {
    j["interrupted"] = true;
    j["interrupted_in"] = plan.stats.interrupted_in;
  }
  return j;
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

// base_candidates: poses, rounds and the tasks they were placed for.
void ReadBaseCandidates(const internal::Field& root, size_t n, Plan* p) {
  const internal::Field bases = root.At("base_candidates");
  for (size_t i = 0, m = bases.ListSize(kMaxItems); i < m; ++i) {
    const internal::Field b = bases.Item(i);
    BaseCandidate c;
    c.pose = b.At("pose").FiniteVector(3);
    c.round = static_cast<int>(b.At("round").Int(1, 3));
    c.fictitious = ReadIndex(b.At("fictitious"), p->fictitious_tasks.size(), true);
    c.task = ReadIndex(b.At("task"), p->tasks.size(), true);
    const internal::Field q = b.At("q");
    c.q = q.FiniteVector();
    if (c.q.size() != 0 && static_cast<size_t>(c.q.size()) != n) {
      q.Fail("expected " + std::to_string(n) + " values (one per joint name), found " +
             std::to_string(c.q.size()));
    }
    p->base_candidates.push_back(c);
  }
}

// configurations (the start first) and the tour over them.
void ReadConfigurationsAndTour(const internal::Field& root, size_t n, Plan* p) {
  const internal::Field configurations = root.At("configurations");
  const size_t num_configurations = configurations.ListSize(kMaxItems);
  if (num_configurations == 0)
    configurations.Fail("expected at least the start configuration, found none");
  for (size_t i = 0; i < num_configurations; ++i) {
    const internal::Field c = configurations.Item(i);
    Configuration cfg{c.At("q").FiniteVector(n), ReadIndex(c.At("task"), p->tasks.size(), true),
                      ReadIndex(c.At("base"), p->base_candidates.size(), true)};
    p->configurations.push_back(cfg);
  }
  const internal::Field tour = root.At("tour");
  const size_t tour_size = tour.ListSize(kMaxItems);
  for (size_t i = 0; i < tour_size; ++i) {
    const internal::Field s = tour.Item(i);
    p->tour.push_back({ReadIndex(s.At("vertex"), num_configurations, false),
                       ReadIndex(s.At("task"), p->tasks.size(), true),
                       static_cast<int>(s.At("base_stop").Int(0, static_cast<int64_t>(tour_size))),
                       s.At("predicted_cost_s").Number(0, 1e300)});
  }
}

// unreached_tasks with their diagnosis.
void ReadUnreached(const internal::Field& root, const std::string& source, Plan* p) {
  const internal::Field unreached = root.At("unreached_tasks");
  for (size_t i = 0, m = unreached.ListSize(kMaxItems); i < m; ++i) {
    const internal::Field u = unreached.Item(i);
    const std::string name = u.At("task").String();
    int index = -1;
    for (size_t t = 0; t < p->tasks.size(); ++t) {
      if (p->tasks[t].name == name) index = static_cast<int>(t);
    }
    if (index < 0) u.At("task").Fail("names unknown task '" + name + "'");
    UnreachedTask ut;
    ut.task = index;
    ut.reason = u.At("reason").String();
    // The diagnosis (issue 11); plans written before it have only the reason.
    if (u.Has("cause")) {
      ut.cause = UnreachedCauseFromString(u.At("cause").String(),
                                          source + ": field '" + u.At("cause").path() + "'");
    }
    if (u.Has("link")) ut.link = u.At("link").String();
    if (u.Has("other")) ut.other = u.At("other").String();
    if (u.Has("count")) ut.count = static_cast<int>(u.At("count").Int(0, INT32_MAX));
    if (u.Has("total")) ut.total = static_cast<int>(u.At("total").Int(0, INT32_MAX));
    for (auto [key, field] : {std::pair<const char*, double*>{"distance_m", &ut.distance_m},
                              {"reach_m", &ut.reach_m},
                              {"standoff_needed_m", &ut.standoff_needed_m}}) {
      if (u.Has(key)) *field = u.At(key).Number();
    }
    p->unreached.push_back(ut);
  }
}

// limits: the joints' bounds, speeds and accelerations (the base's are not used).
void ReadLimits(const internal::Field& root, size_t n, Plan* p) {
  const internal::Field lim = root.At("limits");
  const internal::Field num_base = lim.At("num_base_dofs");
  p->limits.num_base_dofs = static_cast<int>(num_base.Int(0, 3));
  if (p->limits.num_base_dofs != 0 && p->limits.num_base_dofs != 3) {
    num_base.Fail("expected 0 (fixed base) or 3 (x, y, yaw), found " +
                  std::to_string(p->limits.num_base_dofs));
  }
  if (static_cast<size_t>(p->limits.num_base_dofs) >= n) {
    num_base.Fail("expected fewer base coordinates than the " + std::to_string(n) + " joint names");
  }
  p->limits.lower = lim.At("lower").Vector(n);
  p->limits.upper = lim.At("upper").Vector(n);
  p->limits.v_max = lim.At("v_max").Vector(n);
  p->limits.a_max = lim.At("a_max").Vector(n);
  for (size_t i = 0; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double lo = p->limits.lower[k], hi = p->limits.upper[k];
    if (!(lo <= hi) || lo == HUGE_VAL || hi == -HUGE_VAL) {
      lim.At("upper").Item(i).Fail("expected an upper limit at or above the lower limit " +
                                   internal::DescribeJson(lim.At("lower").value()[i]));
    }
    if (k < p->limits.num_base_dofs) continue;  // base entries are not used
    for (const char* key : {"v_max", "a_max"}) {
      const double v = (key[0] == 'v' ? p->limits.v_max : p->limits.a_max)[k];
      if (!(v > 0) || !std::isfinite(v)) {
        lim.At(key).Item(i).Fail("expected a finite limit > 0 for joint '" + p->joint_names[i] +
                                 "', found " + internal::DescribeJson(lim.At(key).value()[i]));
      }
    }
  }
}

// motion: the sampling period, the margin and the base's limits.
void ReadMotion(const internal::Field& root, Plan* p) {
  const internal::Field mo = root.At("motion");
  p->motion.timing.dt_s = mo.At("dt_s").Number(0, 0.1);
  if (!(p->motion.timing.dt_s > 0))
    mo.At("dt_s").Fail("expected a sampling period in (0, 0.1] s, found 0");
  p->motion.path.margin_m = mo.At("margin_m").Number(0, 1e3);
  const internal::Field base = mo.At("base");
  const std::pair<const char*, double*> base_limits[] = {
      {"v_lin_mps", &p->motion.base.v_lin_mps},
      {"a_lin_mps2", &p->motion.base.a_lin_mps2},
      {"w_radps", &p->motion.base.w_radps},
      {"alpha_radps2", &p->motion.base.alpha_radps2}};
  for (const auto& [key, value] : base_limits) {
    *value = base.At(key).Number(0, 1e300);
    if (!(*value > 0)) base.At(key).Fail("expected a limit > 0, found 0");
  }
}

// legs: kind, ends, predicted time and waypoints (not yet sampled).
void ReadLegs(const internal::Field& root, size_t n, Plan* p) {
  const internal::Field legs = root.At("legs");
  for (size_t i = 0, m = legs.ListSize(kMaxItems); i < m; ++i) {
    const internal::Field l = legs.Item(i);
    Leg leg;
    const internal::Field kind = l.At("kind");
    const std::string kind_name = kind.String();
    if (kind_name != "arm" && kind_name != "fold" && kind_name != "base" && kind_name != "unfold") {
      kind.Fail("expected arm, fold, base or unfold, found '" + kind_name + "'");
    }
    leg.kind = LegKindFromString(kind_name);
    if (leg.kind == LegKind::kBase && p->limits.num_base_dofs == 0) {
      kind.Fail("a base leg in a plan without base coordinates (limits.num_base_dofs 0)");
    }
    leg.from_vertex = ReadIndex(l.At("from_vertex"), p->configurations.size(), true);
    leg.to_vertex = ReadIndex(l.At("to_vertex"), p->configurations.size(), true);
    leg.to_task = l.At("task").String();
    leg.predicted_s = l.At("predicted_s").Number(0, 1e300);
    const internal::Field waypoints = l.At("waypoints");
    const size_t num_waypoints = waypoints.ListSize(kMaxItems);
    if (num_waypoints == 0) waypoints.Fail("expected at least one waypoint, found none");
    for (size_t w = 0; w < num_waypoints; ++w)
      leg.waypoints.push_back(waypoints.Item(w).FiniteVector(n));
    p->legs.push_back(std::move(leg));
  }
}

// stats (optional, each field too).
void ReadStats(const internal::Field& root, Plan* p) {
  if (root.Has("stats")) {
    const internal::Field s = root.At("stats");
    auto count = [&](const char* key, int* out) {
      if (s.Has(key)) *out = static_cast<int>(s.At(key).Int(0, INT32_MAX));
    };
    auto number = [&](const char* key, double* out) {
      if (s.Has(key)) *out = s.At(key).Number();
    };
    count("tasks", &p->stats.tasks);
    count("fictitious_tasks", &p->stats.fictitious_tasks);
    count("base_candidates", &p->stats.base_candidates);
    count("configurations", &p->stats.configurations);
    count("base_stops", &p->stats.base_stops);
    count("ik_solves", &p->stats.ik_solves);
    number("tour_cost_s", &p->stats.tour_cost_s);
    if (s.Has("tour_optimal")) p->stats.tour_optimal = s.At("tour_optimal").Bool();
    number("motion_time_s", &p->stats.motion_time_s);
    count("motion_feedback_rounds", &p->stats.motion_feedback_rounds);
    count("motion_feedback_arcs", &p->stats.motion_feedback_arcs);
    if (s.Has("gtsp_hit_time_limit"))
      p->stats.gtsp_hit_time_limit = s.At("gtsp_hit_time_limit").Bool();
    if (s.Has("interrupted")) p->stats.interrupted = s.At("interrupted").Bool();
    if (s.Has("interrupted_in")) p->stats.interrupted_in = s.At("interrupted_in").String();
    if (s.Has("time_s")) {
      const internal::Field t = s.At("time_s");
      if (!t.value().is_object())
        t.Fail("expected an object of stage times, found " + internal::DescribeJson(t.value()));
      for (auto it = t.value().begin(); it != t.value().end(); ++it) {
        p->stats.time_s[it.key()] = t.At(it.key()).Number();
      }
    }
    if (s.Has("part_aware")) {
      const internal::Field t = s.At("part_aware");
      if (!t.value().is_object())
        t.Fail("expected an object of counts, found " + internal::DescribeJson(t.value()));
      for (auto it = t.value().begin(); it != t.value().end(); ++it) {
        p->stats.part_aware[it.key()] = static_cast<int>(t.At(it.key()).Int(0, INT32_MAX));
      }
    }
  }
}

Plan PlanFromJson(const json& j, const std::string& source) {
  const internal::Field root(j, source, "");
  if (!j.is_object() || !j.contains("format") || j.at("format") != "manitour-plan") {
    throw InputError(source + ": not a manitour plan (field 'format' is not \"manitour-plan\")");
  }
  if (root.At("version").Int(INT64_MIN, INT64_MAX) != 1) {
    throw InputError(source + ": unsupported plan version (expected 1)");
  }
  Plan p;
  p.scene_file = root.At("scene").String();
  p.seed = root.At("seed").Uint64();
  p.method = MethodFromString(root.At("method").String(), source + ": method");
  const internal::Field options = root.At("options");
  if (!options.value().is_object())
    options.Fail("expected an object, found " + internal::DescribeJson(options.value()));
  p.options_json = options.value().dump();
  const internal::Field names = root.At("joint_names");
  const size_t n = names.ListSize(kMaxJoints);
  if (n == 0) names.Fail("expected at least one joint name, found none");
  for (size_t i = 0; i < n; ++i) p.joint_names.push_back(names.Item(i).String());
  p.standoff_m = root.At("standoff_m").Number(0, 1e6);

  const internal::Field tasks = root.At("tasks");
  for (size_t i = 0, m = tasks.ListSize(kMaxItems); i < m; ++i)
    p.tasks.push_back(ReadTask(tasks.Item(i)));
  const internal::Field fictitious = root.At("fictitious_tasks");
  for (size_t i = 0, m = fictitious.ListSize(kMaxItems); i < m; ++i) {
    p.fictitious_tasks.push_back(ReadTask(fictitious.Item(i)));
  }
  ReadBaseCandidates(root, n, &p);
  ReadConfigurationsAndTour(root, n, &p);
  ReadUnreached(root, source, &p);
  ReadLimits(root, n, &p);
  ReadMotion(root, &p);
  p.fold = root.At("fold").FiniteVector(n);

  ReadLegs(root, n, &p);
  // Bound the references before sampling them (a tiny speed limit or dt_s would not end).
  CheckMotionBudget(p.legs, p.limits, p.motion, source);
  for (Leg& leg : p.legs) leg.points = motion::LegReference(leg, p.limits, p.motion);

  ReadStats(root, &p);
  return p;
}

void WritePlan(const std::filesystem::path& path, const Plan& plan) {
  WriteFileAtomic(path, PlanToJson(plan).dump(1) + "\n");
}

Plan ReadPlan(const std::filesystem::path& path) {
  return PlanFromJson(internal::ParseJson(ReadFile(path), path.string()), path.string());
}

}  // namespace manitour::plan
