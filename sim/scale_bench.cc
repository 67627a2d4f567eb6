#include "sim/scale_bench.h"

#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/plan/plan_io.h"
#include "planner/plan/planner.h"
#include "planner/report/svg.h"
#include "planner/scene/generate_scale.h"
#include "sim/scene_setup.h"

namespace manitour::sim {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The process's peak resident set (VmHWM of /proc/self/status), MiB; 0 when unknown.
double PeakRssMb() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  char line[256];
  double kb = 0;
  while (std::fgets(line, sizeof(line), f)) {
    if (std::sscanf(line, "VmHWM: %lf kB", &kb) == 1) break;
  }
  std::fclose(f);
  return kb / 1024.0;
}

double Seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; }

fs::path SizeDir(const ScaleBenchOptions& options, int tasks) {
  return options.out_dir / ("n" + std::to_string(tasks));
}

double Stage(const ScaleRow& r, const std::vector<const char*>& names) {
  double t = 0;
  for (const char* n : names) {
    const auto it = r.time_s.find(n);
    if (it != r.time_s.end()) t += it->second;
  }
  return t;
}

// The stages the table and the curve show: name, the plan stats' stages it sums.
struct StageGroup {
  const char* label;
  std::vector<const char*> names;
  const char* color;
};
const std::vector<StageGroup>& Groups() {
  static const std::vector<StageGroup> kGroups = {
      {"configurations", {"clustering", "fictitious", "bases", "reachability"}, "#2ca02c"},
      {"gtsp_model", {"gtsp_model"}, "#ff7f0e"},
      {"gtsp_solve", {"gtsp_solve"}, "#1f77b4"},
      {"motions", {"motions"}, "#d62728"}};
  return kGroups;
}

}  // namespace

GrowthFit FitGrowth(const std::vector<double>& tasks, const std::vector<double>& times, double lo,
                    double hi) {
  std::vector<std::pair<double, double>> all;
  for (size_t i = 0; i < tasks.size() && i < times.size(); ++i) {
    if (tasks[i] > 0 && times[i] > 0) all.emplace_back(tasks[i], times[i]);
  }
  auto distinct = [](const std::vector<std::pair<double, double>>& p) {
    std::set<double> x;
    for (const auto& [n, t] : p) x.insert(n);
    return x.size();
  };
  std::vector<std::pair<double, double>> in_range;
  for (const auto& p : all) {
    if (p.first >= lo && p.first <= hi) in_range.push_back(p);
  }
  const std::vector<std::pair<double, double>>& pts = distinct(in_range) >= 2 ? in_range : all;
  GrowthFit fit;
  if (distinct(pts) < 2) return fit;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double k = static_cast<double>(pts.size());
  fit.lo_tasks = static_cast<int>(pts.front().first);
  fit.hi_tasks = fit.lo_tasks;
  for (const auto& [n, t] : pts) {
    const double x = std::log(n), y = std::log(t);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    fit.lo_tasks = std::min(fit.lo_tasks, static_cast<int>(n));
    fit.hi_tasks = std::max(fit.hi_tasks, static_cast<int>(n));
  }
  fit.exponent = (k * sxy - sx * sy) / (k * sxx - sx * sx);
  fit.log_constant = (sy - fit.exponent * sx) / k;
  fit.points = static_cast<int>(pts.size());
  return fit;
}

std::string TourHash(const std::vector<int>& vertices) {
  uint64_t h = 1469598103934665603ull;
  for (int v : vertices) {
    for (int b = 0; b < 4; ++b) {
      h ^= static_cast<uint64_t>((static_cast<uint32_t>(v) >> (8 * b)) & 0xffu);
      h *= 1099511628211ull;
    }
  }
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(h));
  return text;
}

ScaleRow RunScaleSize(int tasks, const ScaleBenchOptions& options) {
  if (options.urdf.empty()) throw InputError("scale bench: no robot URDF given");
  scene::ScaleOptions so;
  so.tasks = tasks;
  const scene::GeneratedScene generated = scene::GenerateScale(so);
  const fs::path dir = SizeDir(options, tasks);
  scene::WriteScaleScene(generated, dir, options.urdf, options.seed);

  const SceneSetup setup = LoadSceneSetup(dir / "scene.yaml");
  plan::PlannerOptions po = setup.options;
  po.configs.threads = options.threads;
  po.plan_motions = options.motions;
  const plan::Plan p = PlanScene(setup, po);
  ScaleRow row;
  row.plan_file = (dir / "plan.json").string();
  plan::WritePlan(row.plan_file, p);
  row.tasks = p.stats.tasks;
  row.reached = p.stats.tasks - static_cast<int>(p.unreached.size());
  row.configurations = p.stats.configurations;
  row.base_stops = p.stats.base_stops;
  row.time_s = p.stats.time_s;
  row.plan_s = p.stats.time_s.count("total") ? p.stats.time_s.at("total") : 0.0;
  row.gtsp_hit_time_limit = p.stats.gtsp_hit_time_limit;
  row.tour_optimal = p.stats.tour_optimal;
  row.tour_cost_s = p.stats.tour_cost_s;
  row.motion_time_s = p.stats.motion_time_s;
  row.motion_failures = static_cast<int>(p.motion_failures.size());
  std::vector<int> vertices;
  for (const plan::TourStep& s : p.tour) vertices.push_back(s.vertex);
  row.tour_hash = TourHash(vertices);
  return row;
}

std::vector<ScaleRow> RunScaleBench(const ScaleBenchOptions& options,
                                    const std::function<void(const ScaleRow&)>& on_row) {
  if (options.urdf.empty()) throw InputError("scale bench: no robot URDF given");
  if (options.tasks.empty()) throw InputError("--tasks: expected at least one size");
  for (int n : options.tasks) {
    if (n < 1 || n > 100000)
      throw InputError("--tasks: expected sizes in [1, 100000], found " + std::to_string(n));
  }
  std::vector<ScaleRow> rows;
  for (int n : options.tasks) {
    ScaleRow row;
    const auto t0 = Clock::now();
    if (!options.fork) {
      rusage before{}, after{};
      getrusage(RUSAGE_SELF, &before);
      try {
        row = RunScaleSize(n, options);
      } catch (const std::exception& e) {
        row.tasks = n;
        row.error = e.what();
      }
      getrusage(RUSAGE_SELF, &after);
      row.cpu_s = Seconds(after.ru_utime) + Seconds(after.ru_stime) - Seconds(before.ru_utime) -
                  Seconds(before.ru_stime);
      row.peak_rss_mb = static_cast<double>(after.ru_maxrss) / 1024.0;
    } else {
      const fs::path dir = SizeDir(options, n);
      std::error_code ec;
      fs::create_directories(dir, ec);
      const fs::path row_file = dir / "row.json";
      fs::remove(row_file, ec);
      std::fflush(stdout);
      std::fflush(stderr);
      const pid_t pid = ::fork();
      if (pid < 0) throw InputError("scale bench: fork failed");
      if (pid == 0) {
        // The child: plan the size, leave its row in DIR/n<N>/row.json, exit without unwinding
        // the parent's state.
        int code = 0;
        try {
          ScaleRow r;
          try {
            r = RunScaleSize(n, options);
          } catch (const std::exception& e) {
            r.tasks = n;
            r.error = e.what();
          }
          r.peak_rss_mb = PeakRssMb();
          WriteFileAtomic(row_file, ScaleRowJson(r).dump(1) + "\n");
        } catch (...) {
          code = 1;
        }
        std::fflush(stdout);
        std::fflush(stderr);
        ::_exit(code);
      }
      int status = 0;
      rusage ru{};
      while (::wait4(pid, &status, 0, &ru) < 0 && errno == EINTR) {
      }
      row.tasks = n;
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(row_file)) {
        row = ScaleRowFromJson(nlohmann::json::parse(ReadFile(row_file)));
      } else {
        row.error =
            WIFSIGNALED(status)
                ? "the size's process was killed by signal " + std::to_string(WTERMSIG(status))
                : "the size's process failed (exit status " +
                      std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
      }
      row.cpu_s = Seconds(ru.ru_utime) + Seconds(ru.ru_stime);
      row.peak_rss_mb = std::max(row.peak_rss_mb, static_cast<double>(ru.ru_maxrss) / 1024.0);
    }
    row.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    rows.push_back(row);
    if (on_row) on_row(rows.back());
  }
  return rows;
}

nlohmann::json ScaleRowJson(const ScaleRow& r) {
  return {{"tasks", r.tasks},
          {"reached", r.reached},
          {"configurations", r.configurations},
          {"base_stops", r.base_stops},
          {"time_s", r.time_s},
          {"plan_s", r.plan_s},
          {"wall_s", r.wall_s},
          {"cpu_s", r.cpu_s},
          {"peak_rss_mb", r.peak_rss_mb},
          {"gtsp_hit_time_limit", r.gtsp_hit_time_limit},
          {"tour_optimal", r.tour_optimal},
          {"tour_cost_s", r.tour_cost_s},
          {"motion_time_s", r.motion_time_s},
          {"motion_failures", r.motion_failures},
          {"tour_hash", r.tour_hash},
          {"plan_file", r.plan_file},
          {"error", r.error}};
}

ScaleRow ScaleRowFromJson(const nlohmann::json& j) {
  ScaleRow r;
  r.tasks = j.value("tasks", 0);
  r.reached = j.value("reached", 0);
  r.configurations = j.value("configurations", 0);
  r.base_stops = j.value("base_stops", 0);
  r.time_s = j.value("time_s", std::map<std::string, double>{});
  r.plan_s = j.value("plan_s", 0.0);
  r.wall_s = j.value("wall_s", 0.0);
  r.cpu_s = j.value("cpu_s", 0.0);
  r.peak_rss_mb = j.value("peak_rss_mb", 0.0);
  r.gtsp_hit_time_limit = j.value("gtsp_hit_time_limit", false);
  r.tour_optimal = j.value("tour_optimal", false);
  r.tour_cost_s = j.value("tour_cost_s", 0.0);
  r.motion_time_s = j.value("motion_time_s", 0.0);
  r.motion_failures = j.value("motion_failures", 0);
  r.tour_hash = j.value("tour_hash", std::string());
  r.plan_file = j.value("plan_file", std::string());
  r.error = j.value("error", std::string());
  return r;
}

nlohmann::json GrowthFitJson(const GrowthFit& f) {
  return {{"exponent", f.exponent},
          {"log_constant", f.log_constant},
          {"points", f.points},
          {"lo_tasks", f.lo_tasks},
          {"hi_tasks", f.hi_tasks}};
}

GrowthFit FitPlanTime(const std::vector<ScaleRow>& rows) {
  std::vector<double> n, t;
  for (const ScaleRow& r : rows) {
    if (!r.error.empty()) continue;
    n.push_back(r.tasks);
    t.push_back(r.plan_s);
  }
  return FitGrowth(n, t);
}

GrowthFit FitCpuTime(const std::vector<ScaleRow>& rows) {
  std::vector<double> n, t;
  for (const ScaleRow& r : rows) {
    if (!r.error.empty()) continue;
    n.push_back(r.tasks);
    t.push_back(r.cpu_s);
  }
  return FitGrowth(n, t);
}

std::string FormatScaleTable(const std::vector<ScaleRow>& rows) {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof(line),
                "%6s %9s %7s %5s %8s %8s %8s %8s %8s %8s %8s %8s %4s %10s  %s\n", "tasks",
                "reached", "configs", "stops", "config_s", "model_s", "solve_s", "motion_s",
                "plan_s", "wall_s", "cpu_s", "rss_MB", "cap", "tour_s", "tour hash");
  out << line;
  for (const ScaleRow& r : rows) {
    if (!r.error.empty()) {
      std::snprintf(line, sizeof(line), "%6d  failed: %s\n", r.tasks, r.error.c_str());
      out << line;
      continue;
    }
    char reached[32];
    std::snprintf(reached, sizeof(reached), "%d/%d", r.reached, r.tasks);
    std::snprintf(
        line, sizeof(line),
        "%6d %9s %7d %5d %8.1f %8.1f %8.1f %8.1f %8.1f %8.1f %8.1f %8.0f %4s %10.1f  %s\n", r.tasks,
        reached, r.configurations, r.base_stops, Stage(r, Groups()[0].names),
        Stage(r, Groups()[1].names), Stage(r, Groups()[2].names), Stage(r, Groups()[3].names),
        r.plan_s, r.wall_s, r.cpu_s, r.peak_rss_mb, r.gtsp_hit_time_limit ? "hit" : "no",
        r.tour_cost_s, r.tour_hash.c_str());
    out << line;
  }
  return out.str();
}

std::string FormatGrowth(const GrowthFit& f) {
  char line[256];
  if (f.points < 2) return "growth exponent: fewer than two sizes, no fit\n";
  std::snprintf(line, sizeof(line),
                "growth exponent of plan time in tasks: %.2f (least squares on log-log, %d sizes "
                "from %d to %d tasks; goal <= 1.3 from 300 to 3000)\n",
                f.exponent, f.points, f.lo_tasks, f.hi_tasks);
  return line;
}

std::string ScaleSvg(const std::vector<ScaleRow>& rows, const GrowthFit& fit,
                     const std::string& title) {
  const int W = 720, H = 480, left = 70, right = 170, top = 40, bottom = 55;
  std::vector<const ScaleRow*> ok;
  for (const ScaleRow& r : rows) {
    if (r.error.empty() && r.tasks > 0 && r.plan_s > 0) ok.push_back(&r);
  }
  double x_lo = 1e300, x_hi = 0, y_lo = 1e300, y_hi = 0;
  for (const ScaleRow* r : ok) {
    x_lo = std::min(x_lo, static_cast<double>(r->tasks));
    x_hi = std::max(x_hi, static_cast<double>(r->tasks));
    y_hi = std::max(y_hi, r->plan_s);
    y_lo = std::min(y_lo, r->plan_s);
    for (const StageGroup& g : Groups()) {
      const double t = Stage(*r, g.names);
      if (t > 0) y_lo = std::min(y_lo, t);
    }
  }
  if (ok.empty()) x_lo = 10, x_hi = 1000, y_lo = 0.1, y_hi = 10;
  // Whole decades around the data.
  const double dx0 = std::floor(std::log10(x_lo)),
               dx1 = std::max(dx0 + 1, std::ceil(std::log10(x_hi)));
  const double dy0 = std::floor(std::log10(std::max(y_lo, 1e-3))),
               dy1 = std::max(dy0 + 1, std::ceil(std::log10(y_hi)));
  auto X = [&](double n) {
    return left + (std::log10(n) - dx0) / (dx1 - dx0) * (W - left - right);
  };
  auto Y = [&](double t) {
    return H - bottom - (std::log10(t) - dy0) / (dy1 - dy0) * (H - top - bottom);
  };
  std::ostringstream s;
  char buf[512];
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" viewBox=\"0 0 " << W << " " << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << W / 2 - right / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">"
    << report::XmlEscape(title) << "</text>\n";
  // Grid and ticks: every decade, with 2 and 5 between.
  for (double d = dx0; d <= dx1 + 1e-9; ++d) {
    for (int m : {1, 2, 5}) {
      const double v = m * std::pow(10.0, d);
      if (std::log10(v) > dx1 + 1e-9) break;
      std::snprintf(buf, sizeof(buf),
                    "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" stroke=\"%s\"/>\n"
                    "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">%g</text>\n",
                    X(v), top, X(v), H - bottom, m == 1 ? "#ccc" : "#eee", X(v), H - bottom + 16,
                    v);
      s << buf;
    }
  }
  for (double d = dy0; d <= dy1 + 1e-9; ++d) {
    for (int m : {1, 2, 5}) {
      const double v = m * std::pow(10.0, d);
      if (std::log10(v) > dy1 + 1e-9) break;
      std::snprintf(buf, sizeof(buf),
                    "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"%s\"/>\n"
                    "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">%g</text>\n",
                    left, Y(v), W - right, Y(v), m == 1 ? "#ccc" : "#eee", left - 6, Y(v) + 4, v);
      s << buf;
    }
  }
  std::snprintf(
      buf, sizeof(buf),
      "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"#444\"/>\n"
      "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">tasks (holes)</text>\n"
      "<text x=\"16\" y=\"%d\" text-anchor=\"middle\" transform=\"rotate(-90 16 %d)\">"
      "time (s)</text>\n",
      left, top, W - left - right, H - top - bottom, left + (W - left - right) / 2, H - 12,
      top + (H - top - bottom) / 2, top + (H - top - bottom) / 2);
  s << buf;
  // Series: plan total, then the stages.
  struct Series {
    std::string label, color;
    double width;
    std::vector<std::pair<double, double>> pts;
  };
  std::vector<Series> series = {{"plan (total)", "#000", 2.5, {}}};
  for (const StageGroup& g : Groups()) series.push_back({g.label, g.color, 1.5, {}});
  for (const ScaleRow* r : ok) {
    series[0].pts.emplace_back(r->tasks, r->plan_s);
    for (size_t k = 0; k < Groups().size(); ++k) {
      const double t = Stage(*r, Groups()[k].names);
      if (t > 0) series[k + 1].pts.emplace_back(r->tasks, t);
    }
  }
  int legend_y = top + 10;
  for (const Series& se : series) {
    if (se.pts.empty()) continue;
    s << "<polyline fill=\"none\" stroke=\"" << se.color << "\" stroke-width=\"" << se.width
      << "\" points=\"";
    for (const auto& [n, t] : se.pts) {
      std::snprintf(buf, sizeof(buf), "%.1f,%.1f ", X(n), Y(t));
      s << buf;
    }
    s << "\"/>\n";
    for (const auto& [n, t] : se.pts) {
      std::snprintf(buf, sizeof(buf), "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"%s\"/>\n",
                    X(n), Y(t), se.color.c_str());
      s << buf;
    }
    std::snprintf(
        buf, sizeof(buf),
        "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"%s\" stroke-width=\"%.1f\"/>"
        "<text x=\"%d\" y=\"%d\">%s</text>\n",
        W - right + 10, legend_y, W - right + 30, legend_y, se.color.c_str(), se.width,
        W - right + 35, legend_y + 4, se.label.c_str());
    s << buf;
    legend_y += 18;
  }
  if (fit.points >= 2) {
    auto fitted = [&](double n) { return std::exp(fit.log_constant) * std::pow(n, fit.exponent); };
    std::snprintf(buf, sizeof(buf),
                  "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#777\" "
                  "stroke-dasharray=\"6,4\"/>\n"
                  "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"#777\" "
                  "stroke-dasharray=\"6,4\"/><text x=\"%d\" y=\"%d\">fit: n^%.2f</text>\n",
                  X(fit.lo_tasks), Y(fitted(fit.lo_tasks)), X(fit.hi_tasks),
                  Y(fitted(fit.hi_tasks)), W - right + 10, legend_y, W - right + 30, legend_y,
                  W - right + 35, legend_y + 4, fit.exponent);
    s << buf;
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace manitour::sim
