#include "planner/report/html_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/report/footprint.h"
#include "planner/report/svg.h"
#include "planner/report/timeline.h"
#include "planner/report/viewer.h"

namespace manitour::report {

std::string Base64(const std::string& bytes) {
  static const char* const kTable =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kTable[(n >> 18) & 63];
    out += kTable[(n >> 12) & 63];
    out += kTable[(n >> 6) & 63];
    out += kTable[n & 63];
  }
  if (i < bytes.size()) {
    unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kTable[(n >> 18) & 63];
    out += kTable[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kTable[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

std::string Fixed(double v, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string Percent(double value, double reference) {
  if (!(std::abs(reference) > 1e-12)) return "–";
  const double p = 100.0 * (value - reference) / reference;
  return (p >= 0 ? "+" : "") + Fixed(p, 1) + " %";
}

const char* const kStyle =
    "body{font-family:system-ui,sans-serif;max-width:1100px;margin:1.5em auto;color:#222;padding:0 "
    "1em}"
    "table{border-collapse:collapse;margin:0.5em 0}th,td{border:1px solid #ccc;padding:3px 8px;"
    "text-align:left}th{background:#f4f4f4;font-weight:600}td.num{text-align:right}"
    ".bad{color:#b00;font-weight:bold}.ok{color:#070;font-weight:bold}"
    ".cards{display:flex;flex-wrap:wrap;gap:10px;margin:1em 0}.card{border:1px solid #ccc;"
    "border-radius:6px;padding:8px 14px;min-width:180px}.card .v{font-size:26px;font-weight:600}"
    ".card .l{font-size:13px;color:#555}.card.bad{border-color:#b00}.card.ok{border-color:#070}"
    "figure{display:inline-block;margin:4px;position:relative}figure img{width:320px;display:block}"
    "figure .mark{position:absolute;width:34px;height:34px;margin:-17px 0 0 -17px;border:3px solid "
    "#ff9f1c;border-radius:50%;box-shadow:0 0 0 2px #0008}figcaption{font-size:12px}"
    "details{margin:1em 0}summary{cursor:pointer;font-weight:600}"
    ".warning{background:#fde8e8;border:2px solid #b00;border-radius:6px;padding:8px 12px;"
    "color:#800;font-weight:600}";

int WarningTotal(const ReplayFacts& r) {
  int n = 0;
  for (const auto& [kind, count] : r.mujoco_warnings) n += std::max(count, 0);
  return n;
}

// The facts at the top of the page.
std::string Summary(const ReportInputs& in) {
  const plan::Plan& p = in.plan;
  std::ostringstream h;
  auto card = [&h](const std::string& value, const std::string& label, const char* cls = "") {
    h << "<div class=\"card " << cls << "\"><div class=\"v\">" << value << "</div><div class=\"l\">"
      << label << "</div></div>";
  };
  h << "<div class=\"cards\" id=\"summary\">";
  const int planned = static_cast<int>(p.tasks.size() - p.unreached.size());
  if (in.replay) {
    const ReplayFacts& r = *in.replay;
    const bool all = r.tasks_reached == static_cast<int>(p.tasks.size());
    card(std::to_string(r.tasks_reached) + " / " + std::to_string(p.tasks.size()),
         "tasks reached in the simulation (tool within tolerance)", all ? "ok" : "bad");
  } else {
    card(std::to_string(planned) + " / " + std::to_string(p.tasks.size()),
         "tasks in the plan (not simulated)",
         planned == static_cast<int>(p.tasks.size()) ? "ok" : "bad");
  }
  card(std::to_string(p.stats.base_stops), "base stops");
  if (in.replay) {
    const ReplayFacts& r = *in.replay;
    card(Fixed(r.measured_time_s, 1) + " s",
         "execution time measured (predicted " + Fixed(r.predicted_time_s, 1) + " s, " +
             Percent(r.measured_time_s, r.predicted_time_s) + ")");
    card(std::to_string(r.collisions), "collisions in the simulation",
         r.collisions == 0 ? "ok" : "bad");
    const int warnings = WarningTotal(r);
    card(std::to_string(warnings), "MuJoCo warnings (simulation instabilities)",
         warnings == 0 ? "ok" : "bad");
    card(Fixed(1000 * r.max_pose_error_m, 2) + " mm",
         "largest tool position error (" + Fixed(r.max_pose_error_rad * 180 / M_PI, 2) +
             "° of angle)");
  } else {
    card(Fixed(p.stats.motion_time_s, 1) + " s", "execution time predicted");
  }
  const auto total = p.stats.time_s.find("total");
  if (total != p.stats.time_s.end()) card(Fixed(total->second, 1) + " s", "planning time");
  h << "</div>\n";
  if (in.replay && WarningTotal(*in.replay) > 0) {
    h << "<p class=\"warning\" id=\"mujoco-warnings\">Warning: MuJoCo reported "
      << WarningTotal(*in.replay)
      << " problems during the replay, so its measured times and tool errors may be wrong: ";
    const char* sep = "";
    for (const auto& [kind, n] : in.replay->mujoco_warnings) {
      if (n <= 0) continue;
      h << sep << XmlEscape(MujocoWarningLabel(kind)) << " (" << n << " ×)";
      sep = "; ";
    }
    h << ".</p>\n";
  }
  h << "<p>Scene <code>" << XmlEscape(p.scene_file) << "</code>, method <b>"
    << plan::ToString(p.method) << "</b>, seed " << p.seed << ", " << p.tasks.size()
    << " tasks.</p>\n";
  return h.str();
}

std::string TopViewSection(const ReportInputs& in) {
  const plan::Plan& p = in.plan;
  TopView v;
  v.title = "Top view: the part, obstacles, base stops in visiting order and the tasks by stop";
  for (const auto& s : in.geometry.statics) {
    auto outline = Footprint(s, in.geometry.meshes);
    if (outline.size() < 3) continue;
    if (s.is_part) {
      v.part_outlines.push_back(std::move(outline));
    } else {
      v.obstacle_outlines.push_back(std::move(outline));
      v.obstacle_names.push_back(s.name);
    }
  }
  for (const auto& t : p.tasks) v.tasks.emplace_back(t.p.x(), t.p.y());
  v.task_stop = TaskStops(p);
  v.stops = StopPoses(p);
  for (const auto& s : p.tour) {
    if (s.task >= 0) v.order.push_back(s.task);
  }
  if (!p.configurations.empty() && p.configurations[0].q.size() >= 2) {
    const Eigen::Vector2d start(p.configurations[0].q[0], p.configurations[0].q[1]);
    v.base_path.push_back(start);
    for (const auto& s : v.stops) v.base_path.emplace_back(s.head<2>());
    v.base_path.push_back(start);
  }
  return "<h2>Top view</h2>\n" + TopViewSvg(v, 900, 560) +
         "<p>Grey: the part's footprint; brown: obstacles; dashed: the base's path from the start "
         "through the stops (numbered) and back; dots: tasks, coloured by the stop that works "
         "them; "
         "red crosses: unreached tasks.</p>\n";
}

// Legs as the report shows them: the replay's, or the plan's predicted times when not replayed.
std::vector<LegFacts> LegsOf(const ReportInputs& in) {
  if (in.replay) {
    if (in.replay->legs.size() != in.plan.legs.size()) {
      throw InputError("report: the replay has " + std::to_string(in.replay->legs.size()) +
                       " legs, the plan " + std::to_string(in.plan.legs.size()));
    }
    return in.replay->legs;
  }
  std::vector<LegFacts> legs;
  for (const auto& l : in.plan.legs) {
    LegFacts f;
    f.kind = ToString(l.kind);
    f.task = l.to_task;
    f.predicted_s = l.predicted_s;
    legs.push_back(f);
  }
  return legs;
}

std::string TimelineSection(const ReportInputs& in, const std::vector<LegFacts>& legs) {
  std::ostringstream h;
  TimelineOptions o;
  o.measured = in.replay.has_value();
  h << "<h2>Timeline of the execution</h2>\n" << TimelineSvg(legs, o);
  const std::vector<int> marked = MostDifferentLegs(legs, o.most_different, o.min_difference_s);
  if (o.measured && !legs.empty() && marked.empty()) {
    h << "<p>Measured and predicted times agree within " << Fixed(1000 * o.min_difference_s, 0)
      << " ms on every leg.</p>\n";
  } else if (o.measured && !legs.empty()) {
    h << "<table><tr><th>leg</th><th>kind</th><th>to task</th><th>predicted (s)</th><th>measured "
         "(s)</th><th>difference</th></tr>";
    for (int i : marked) {
      const LegFacts& l = legs[static_cast<size_t>(i)];
      h << "<tr><td>" << i + 1 << "</td><td>" << XmlEscape(l.kind) << " move</td><td>"
        << XmlEscape(l.task.empty() ? "–" : l.task) << "</td><td class=\"num\">"
        << Fixed(l.predicted_s) << "</td><td class=\"num\">" << Fixed(l.measured_s)
        << "</td><td class=\"num\">" << Fixed(l.measured_s - l.predicted_s, 3) << " s ("
        << Percent(l.measured_s, l.predicted_s) << ")</td></tr>";
    }
    h << "</table><p>The legs whose measured and predicted times differ most.</p>\n";
  }
  return h.str();
}

std::string UnreachedSection(const ReportInputs& in, const std::vector<LegFacts>& legs) {
  const plan::Plan& p = in.plan;
  std::ostringstream h;
  h << "<h2>Unreached tasks</h2>";
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto& u : p.unreached) {
    if (u.task < 0 || u.task >= static_cast<int>(p.tasks.size())) {
      throw InputError("plan: unreached task " + std::to_string(u.task) + " is not a task");
    }
    rows.emplace_back(p.tasks[static_cast<size_t>(u.task)].name, "planning: " + u.reason);
  }
  if (in.replay) {
    for (const auto& l : legs) {
      if (l.task.empty() || l.reached) continue;
      std::string why = !l.settled
                            ? "simulation: the arm did not settle in time"
                            : "simulation: tool " + Fixed(1000 * l.pose_error_m, 2) + " mm, " +
                                  Fixed(l.pose_error_rad * 180 / M_PI, 2) + "° off the target";
      rows.emplace_back(l.task, why);
    }
  }
  if (rows.empty()) {
    h << "<p class=\"ok\">All " << p.tasks.size() << " tasks are reached"
      << (in.replay ? " in the plan and in the simulation." : " in the plan (not simulated).")
      << "</p>\n";
    return h.str();
  }
  h << "<table><tr><th>task</th><th>reason</th></tr>";
  for (const auto& [task, why] : rows) {
    h << "<tr><td class=\"bad\">" << XmlEscape(task) << "</td><td>" << XmlEscape(why)
      << "</td></tr>";
  }
  h << "</table>\n";
  return h.str();
}

std::string CompareSection(const ReportInputs& in) {
  if (in.compare.empty()) return "";
  std::vector<MethodRow> rows = in.compare;
  std::stable_sort(rows.begin(), rows.end(), [](const MethodRow& a, const MethodRow& b) {
    return a.measured_time_s < b.measured_time_s;
  });
  const MethodRow& best = rows.front();
  std::ostringstream h;
  h << "<h2>Comparison of methods</h2><p>Sorted by measured execution time; differences against "
       "the fastest (<b>"
    << XmlEscape(best.method) << "</b>).</p>"
    << "<table id=\"compare\"><tr><th>method</th><th>execution measured (s)</th><th>vs fastest</th>"
       "<th>execution predicted (s)</th><th>tour cost, metric (s)</th><th>base stops</th>"
       "<th>configurations</th><th>base candidates</th><th>unreached tasks</th><th>collisions</th>"
       "<th>planning time (s)</th><th>vs fastest</th></tr>";
  for (const auto& r : rows) {
    h << "<tr><td>" << XmlEscape(r.method) << "</td><td class=\"num\">" << Fixed(r.measured_time_s)
      << "</td><td class=\"num\">" << Percent(r.measured_time_s, best.measured_time_s)
      << "</td><td class=\"num\">" << Fixed(r.motion_time_s) << "</td><td class=\"num\">"
      << Fixed(r.tour_cost_s) << "</td><td class=\"num\">" << r.base_stops
      << "</td><td class=\"num\">" << r.configurations << "</td><td class=\"num\">"
      << r.base_candidates << "</td><td class=\"num" << (r.unreached_tasks ? " bad" : "") << "\">"
      << r.unreached_tasks << "</td><td class=\"num" << (r.collisions ? " bad" : "") << "\">"
      << r.collisions << "</td><td class=\"num\">" << Fixed(r.planning_s)
      << "</td><td class=\"num\">" << Percent(r.planning_s, best.planning_s) << "</td></tr>";
  }
  h << "</table>\n";
  return h.str();
}

std::string MetricValidationSection(const ReportInputs& in) {
  if (!in.metric_validation) return "";
  const MetricValidationFacts& v = *in.metric_validation;
  ScatterSeries same{"same base (arm moves)", "#1f77b4", {}, {}},
      change{"base change (fold, drive, unfold)", "#d62728", {}, {}};
  for (const auto& p : v.pairs) {
    (p.base_change ? change : same).x.push_back(p.predicted_s);
    (p.base_change ? change : same).y.push_back(p.measured_s);
  }
  ScatterOptions o;
  o.title = "The planner's predicted time against the measured time, per pair of configurations";
  o.x_label = "predicted by the planner's costs (s)";
  o.y_label = "measured in MuJoCo (s)";
  o.clip_id = "plot-metric";
  // validate-metric gives 0 for a kind with fewer than 3 pairs: no figure then.
  auto rho = [](double value, size_t n) { return n < 3 ? std::string("–") : Fixed(value, 3); };
  std::ostringstream h;
  h << "<h2>Metric validation</h2>\n<div id=\"metric-validation\">" << ScatterSvg({same, change}, o)
    << "<p>" << v.pairs.size() << " pairs of the scene's robot configurations (" << same.x.size()
    << " on the same base, " << change.x.size() << " with a base change; "
    << XmlEscape(v.sampling == "neighbours"
                     ? "drawn among near clusters, the moves a tour is made of"
                     : "drawn at random")
    << (v.skipped > 0
            ? "; " + std::to_string(v.skipped) + " skipped without a collision-free motion"
            : std::string())
    << "), each planned and replayed in MuJoCo. Dashed: predicted = measured. Spearman rank "
       "correlation of predicted against measured: <b>"
    << rho(v.spearman_same_base, same.x.size()) << "</b> within the same-base pairs, <b>"
    << rho(v.spearman_base_change, change.x.size()) << "</b> within the base-change pairs, "
    << Fixed(v.spearman, 3)
    << " over all; the C-space metric alone, its constants fitted to "
       "these pairs: "
    << Fixed(v.fitted_spearman, 3) << ". From <code>manitour validate-metric " << XmlEscape(v.scene)
    << "</code>.</p></div>\n";
  return h.str();
}

std::string KeyFramesSection(const ReportInputs& in) {
  if (in.key_frames.empty() && in.video.empty()) return "";
  std::ostringstream h;
  h << "<h2>Key frames and video</h2>\n";
  if (!in.video.empty()) {
    h << "<p>The whole execution: <a href=\"" << XmlEscape(in.video) << "\">" << XmlEscape(in.video)
      << "</a> (beside this file).</p>\n";
  }
  int shown = 0;
  for (const auto& k : in.key_frames) {
    if (shown >= in.max_embedded_frames) break;
    std::string bytes;
    try {
      bytes = ReadFile(k.file);
    } catch (const std::exception&) {
      continue;
    }
    const std::string ext = k.file.extension().string();
    const char* mime = ext == ".png" ? "image/png" : "image/jpeg";
    h << "<figure data-task=\"" << XmlEscape(k.task) << "\"><img alt=\"" << XmlEscape(k.caption)
      << "\" src=\"data:" << mime << ";base64," << Base64(bytes)
      << "\"><div class=\"mark\" style=\"left:" << Fixed(100 * k.tool_u, 1)
      << "%;top:" << Fixed(100 * k.tool_v, 1) << "%\"></div><figcaption>" << XmlEscape(k.caption)
      << "</figcaption></figure>\n";
    ++shown;
  }
  if (shown > 0) h << "<p>The orange ring marks the tool at the task being worked.</p>\n";
  return h.str();
}

std::string DetailsSection(const ReportInputs& in, const std::vector<LegFacts>& legs) {
  const plan::Plan& p = in.plan;
  const plan::PlanStats& s = p.stats;
  std::ostringstream h;
  h << "<h2>Details</h2>\n<details open><summary>Planning</summary><table>";
  auto row = [&h](const std::string& label, const std::string& value) {
    h << "<tr><th>" << label << "</th><td class=\"num\">" << value << "</td></tr>";
  };
  row("tasks", std::to_string(s.tasks));
  row("fictitious tasks (cluster centres)", std::to_string(s.fictitious_tasks));
  row("base positions tried", std::to_string(s.base_candidates));
  row("robot configurations (GTSP vertices)", std::to_string(s.configurations));
  row("inverse-kinematics solves", std::to_string(s.ik_solves));
  row("tour cost, C-space metric (s)", Fixed(s.tour_cost_s));
  row("tour proved optimal", s.tour_optimal ? "yes" : "no");
  row("execution time predicted (s)", Fixed(s.motion_time_s));
  row("motion-feedback rounds", std::to_string(s.motion_feedback_rounds));
  row("tour arcs set to planned motion times", std::to_string(s.motion_feedback_arcs));
  row("motions that failed to plan", std::to_string(p.motion_failures.size()));
  h << "</table></details>\n<details><summary>Planning time per stage</summary><table>";
  for (const auto& [stage, t] : s.time_s)
    row(stage == "total" ? "<b>total</b>" : XmlEscape(stage), Fixed(t, 3) + " s");
  h << "</table></details>\n";
  if (in.replay) {
    const ReplayFacts& r = *in.replay;
    ScatterSeries arm{"arm moves", LegColor("arm"), {}, {}},
        base{"base moves", LegColor("base"), {}, {}},
        fold{"fold / unfold", LegColor("fold"), {}, {}};
    for (const auto& l : legs) {
      ScatterSeries& ser = l.kind == "base" ? base : (l.kind == "arm" ? arm : fold);
      ser.x.push_back(l.predicted_s);
      ser.y.push_back(l.measured_s);
    }
    ScatterOptions o;
    o.title = "Predicted against measured time per leg";
    o.x_label = "predicted (s)";
    o.y_label = "measured in MuJoCo (s)";
    o.clip_id = "plot-legs";
    h << "<details open><summary>Legs: predicted against measured</summary>"
      << ScatterSvg({arm, fold, base}, o) << "<p>Simulated " << Fixed(r.simulated_s, 1)
      << " s in all.</p></details>\n";
    h << "<details" << (WarningTotal(r) > 0 ? " open" : "")
      << " id=\"mujoco-warning-counts\"><summary" << (WarningTotal(r) > 0 ? " class=\"bad\"" : "")
      << ">MuJoCo warnings</summary>";
    if (WarningTotal(r) == 0) {
      h << "<p class=\"ok\">None: the simulation stayed stable.</p>";
    } else {
      h << "<table><tr><th>problem</th><th>count</th></tr>";
      for (const auto& [kind, n] : r.mujoco_warnings) {
        h << "<tr><td>" << XmlEscape(MujocoWarningLabel(kind)) << "</td><td class=\"num bad\">" << n
          << "</td></tr>";
      }
      h << "</table>";
    }
    h << "</details>\n";
    if (!r.contacts.empty()) {
      h << "<details open><summary class=\"bad\">Contacts</summary><table><tr><th>leg</th><th>time "
           "(s)"
           "</th><th>bodies</th><th>depth (mm)</th></tr>";
      for (const auto& c : r.contacts) {
        h << "<tr><td>" << c.leg + 1 << "</td><td class=\"num\">" << Fixed(c.time_s) << "</td><td>"
          << XmlEscape(c.body_a) << " – " << XmlEscape(c.body_b) << "</td><td class=\"num\">"
          << Fixed(1000 * c.depth_m, 2) << "</td></tr>";
      }
      h << "</table></details>\n";
    }
  }
  return h.str();
}

}  // namespace

std::string RenderReportHtml(const ReportInputs& in) {
  const std::vector<LegFacts> legs = LegsOf(in);
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
    << XmlEscape(in.title) << "</title>\n<style>" << kStyle << ViewerCss()
    << "</style></head><body>\n<h1>" << XmlEscape(in.title) << "</h1>\n"
    << Summary(in) << ViewerHtml(in, legs) << TopViewSection(in) << TimelineSection(in, legs)
    << UnreachedSection(in, legs) << CompareSection(in) << MetricValidationSection(in)
    << KeyFramesSection(in) << DetailsSection(in, legs) << "</body></html>\n";
  return h.str();
}

void WriteReport(const std::filesystem::path& path, const ReportInputs& inputs) {
  WriteFileAtomic(path, RenderReportHtml(inputs));
}

}  // namespace manitour::report
