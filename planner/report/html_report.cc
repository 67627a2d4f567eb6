#include "planner/report/html_report.h"

#include <cstdio>
#include <sstream>

#include "planner/common/atomic_file.h"
#include "planner/report/svg.h"

namespace manitour::report {

using nlohmann::json;

std::string Base64(const std::string& bytes) {
  static const char* kTable = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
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

std::string Cell(const json& v) {
  if (v.is_number_float()) return Fixed(v.get<double>(), 3);
  if (v.is_string()) return XmlEscape(v.get<std::string>());
  return XmlEscape(v.dump());
}

// A two-column table of the scalar fields of an object.
std::string KeyValueTable(const json& obj) {
  std::ostringstream h;
  h << "<table>";
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (it->is_structured()) continue;
    h << "<tr><th>" << XmlEscape(it.key()) << "</th><td>" << Cell(*it) << "</td></tr>";
  }
  h << "</table>";
  return h.str();
}

std::string TopViewFromPlan(const ReportInputs& in) {
  const json& p = in.plan;
  TopView v;
  v.title = "Tour over the part (top view): base stops numbered, tasks coloured by stop";
  v.part_points = in.part_points;
  for (const auto& t : p.at("tasks")) {
    v.tasks.emplace_back(t.at("xyz")[0].get<double>(), t.at("xyz")[1].get<double>());
  }
  v.task_stop.assign(v.tasks.size(), -1);
  int last_stop = -1;
  for (const auto& s : p.at("tour")) {
    const int task = s.at("task").get<int>();
    if (task < 0) continue;
    const int vertex = s.at("vertex").get<int>();
    const int stop = s.at("base_stop").get<int>();
    if (stop != last_stop) {
      const auto& q = p.at("configurations")[static_cast<size_t>(vertex)].at("q");
      v.stops.emplace_back(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
      last_stop = stop;
    }
    v.task_stop[static_cast<size_t>(task)] = static_cast<int>(v.stops.size()) - 1;
    v.order.push_back(task);
  }
  return TopViewSvg(v, 720, 520);
}

std::string LegPlot(const json& replay) {
  ScatterSeries arm{"arm moves", "#1f77b4", {}, {}}, base{"base moves", "#d62728", {}, {}},
      fold{"fold / unfold", "#2ca02c", {}, {}};
  for (const auto& leg : replay.at("legs")) {
    const std::string kind = leg.value("kind", "arm");
    ScatterSeries& s = kind == "base" ? base : (kind == "arm" ? arm : fold);
    s.x.push_back(leg.value("predicted_s", 0.0));
    s.y.push_back(leg.value("measured_s", 0.0));
  }
  ScatterOptions o;
  o.title = "Predicted against measured time per leg";
  o.x_label = "predicted (s)";
  o.y_label = "measured in MuJoCo (s)";
  return ScatterSvg({arm, fold, base}, o);
}

}  // namespace

std::string RenderReportHtml(const ReportInputs& in) {
  std::ostringstream h;
  const json& plan = in.plan;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
    << XmlEscape(in.title) << "</title>\n<style>"
    << "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
    << "table{border-collapse:collapse;margin:0.5em 0}th,td{border:1px solid #ccc;padding:3px 8px;"
    << "text-align:left}th{background:#f4f4f4}.bad{color:#b00;font-weight:bold}"
    << ".ok{color:#070;font-weight:bold}figure{display:inline-block;margin:4px}"
    << "figure img{width:320px}figcaption{font-size:12px}</style></head><body>\n";
  h << "<h1>" << XmlEscape(in.title) << "</h1>\n";
  h << "<h2>Scene</h2><table><tr><th>scene</th><td>" << Cell(plan.value("scene", json(""))) << "</td></tr>"
    << "<tr><th>method</th><td>" << Cell(plan.value("method", json(""))) << "</td></tr>"
    << "<tr><th>seed</th><td>" << Cell(plan.value("seed", json(0))) << "</td></tr>"
    << "<tr><th>joints</th><td>" << Cell(plan.value("joint_names", json::array())) << "</td></tr></table>\n";
  const json stats = plan.value("stats", json::object());
  h << "<h2>Counts per stage</h2>" << KeyValueTable(stats) << "\n";
  if (stats.contains("time_s")) {
    h << "<h2>Time per stage (s)</h2>" << KeyValueTable(stats.at("time_s")) << "\n";
  }
  const json unreached = plan.value("unreached_tasks", json::array());
  h << "<h2>Unreached tasks</h2>";
  if (unreached.empty()) {
    h << "<p class=\"ok\">Every task is reached.</p>";
  } else {
    h << "<table><tr><th>task</th><th>reason</th></tr>";
    for (const auto& u : unreached) {
      h << "<tr><td>" << Cell(u.at("task")) << "</td><td>" << Cell(u.at("reason")) << "</td></tr>";
    }
    h << "</table>";
  }
  h << "\n<h2>Tour</h2>\n" << TopViewFromPlan(in) << "\n";
  if (!in.replay.is_null()) {
    const json& r = in.replay;
    const int collisions = r.value("collisions", 0);
    h << "<h2>Replay in MuJoCo</h2><p class=\"" << (collisions == 0 ? "ok" : "bad") << "\">"
      << collisions << " collision(s); " << r.value("tasks_reached", 0) << " of "
      << r.value("tasks", 0) << " tasks reached within tolerance.</p>"
      << "<table><tr><th>predicted time (s)</th><td>" << Fixed(r.value("predicted_time_s", 0.0))
      << "</td></tr><tr><th>measured time (s)</th><td>" << Fixed(r.value("measured_time_s", 0.0))
      << "</td></tr><tr><th>max tool position error (mm)</th><td>"
      << Fixed(1000 * r.value("max_pose_error_m", 0.0), 3) << "</td></tr><tr><th>max tool angle error (deg)</th><td>"
      << Fixed(r.value("max_pose_error_rad", 0.0) * 180.0 / M_PI, 3) << "</td></tr></table>\n";
    if (r.contains("legs")) h << LegPlot(r) << "\n";
    if (r.contains("contacts") && !r.at("contacts").empty()) {
      h << "<h3>Contacts</h3><table><tr><th>leg</th><th>time (s)</th><th>bodies</th></tr>";
      for (const auto& c : r.at("contacts")) {
        h << "<tr><td>" << Cell(c.value("leg", json(-1))) << "</td><td>" << Cell(c.value("time_s", json(0.0)))
          << "</td><td>" << Cell(c.value("body_a", json(""))) << " – " << Cell(c.value("body_b", json("")))
          << "</td></tr>";
      }
      h << "</table>\n";
    }
  }
  if (!in.compare.is_null() && in.compare.contains("compare")) {
    h << "<h2>Comparison of methods</h2><table><tr>";
    std::vector<std::string> cols;
    for (auto it = in.compare.at("compare")[0].begin(); it != in.compare.at("compare")[0].end(); ++it) {
      if (!it->is_structured()) cols.push_back(it.key());
    }
    for (const auto& c : cols) h << "<th>" << XmlEscape(c) << "</th>";
    h << "</tr>";
    for (const auto& row : in.compare.at("compare")) {
      h << "<tr>";
      for (const auto& c : cols) h << "<td>" << (row.contains(c) ? Cell(row.at(c)) : "") << "</td>";
      h << "</tr>";
    }
    h << "</table>\n";
  }
  if (!in.video.empty()) {
    h << "<h2>Video</h2><video controls width=\"640\" src=\"" << XmlEscape(in.video)
      << "\"></video><p><a href=\"" << XmlEscape(in.video) << "\">" << XmlEscape(in.video)
      << "</a></p>\n";
  }
  if (!in.key_frames.empty()) {
    h << "<h2>Key frames</h2>\n";
    int shown = 0;
    for (const auto& [caption, file] : in.key_frames) {
      if (shown++ >= in.max_embedded_frames) break;
      std::string bytes;
      try {
        bytes = ReadFile(file);
      } catch (const std::exception&) {
        continue;
      }
      h << "<figure><img alt=\"" << XmlEscape(caption) << "\" src=\"data:image/png;base64,"
        << Base64(bytes) << "\"><figcaption>" << XmlEscape(caption) << "</figcaption></figure>\n";
    }
  }
  h << "</body></html>\n";
  return h.str();
}

void WriteReport(const std::filesystem::path& path, const ReportInputs& inputs) {
  WriteFileAtomic(path, RenderReportHtml(inputs));
}

}  // namespace manitour::report
