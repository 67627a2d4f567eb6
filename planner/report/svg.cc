#include "planner/report/svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace manitour::report {

namespace {

const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#393b79", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// "Nice" tick spacing for a range.
double TickStep(double span) {
  if (!(span > 0)) return 1.0;
  const double raw = span / 6.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return mag * (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10);
}

std::string TickLabel(double v, double step) {
  char buf[32];
  const int digits = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::snprintf(buf, sizeof buf, "%.*f", digits, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buf;
}

}  // namespace

const char* StopColor(int stop) { return stop < 0 ? "#e00000" : kPalette[stop % 10]; }

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string ScatterSvg(const std::vector<ScatterSeries>& series, const ScatterOptions& o) {
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  for (const auto& s : series) {
    for (double v : s.x) lo_x = std::min(lo_x, v), hi_x = std::max(hi_x, v);
    for (double v : s.y) lo_y = std::min(lo_y, v), hi_y = std::max(hi_y, v);
  }
  if (!std::isfinite(lo_x)) lo_x = 0, hi_x = 1, lo_y = 0, hi_y = 1;
  if (o.diagonal) {
    lo_x = lo_y = std::min(lo_x, lo_y);
    hi_x = hi_y = std::max(hi_x, hi_y);
  }
  lo_x = std::min(lo_x, 0.0);
  lo_y = std::min(lo_y, 0.0);
  if (hi_x <= lo_x) hi_x = lo_x + 1;
  if (hi_y <= lo_y) hi_y = lo_y + 1;
  hi_x += 0.05 * (hi_x - lo_x);
  hi_y += 0.05 * (hi_y - lo_y);
  const double left = 70, right = 20, top = 40, bottom = 55;
  const double pw = o.width - left - right, ph = o.height - top - bottom;
  auto X = [&](double v) { return left + (v - lo_x) / (hi_x - lo_x) * pw; };
  auto Y = [&](double v) { return top + ph - (v - lo_y) / (hi_y - lo_y) * ph; };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << o.width << "\" height=\""
      << o.height << "\" viewBox=\"0 0 " << o.width << " " << o.height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << o.width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">"
      << XmlEscape(o.title) << "</text>\n";
  // Axes, grid and ticks.
  const double sx = TickStep(hi_x - lo_x), sy = TickStep(hi_y - lo_y);
  for (double v = std::ceil(lo_x / sx) * sx; v <= hi_x + 1e-12; v += sx) {
    svg << "<line x1=\"" << Num(X(v)) << "\" y1=\"" << top << "\" x2=\"" << Num(X(v)) << "\" y2=\""
        << top + ph << "\" stroke=\"#eee\"/><text x=\"" << Num(X(v)) << "\" y=\"" << top + ph + 16
        << "\" text-anchor=\"middle\">" << TickLabel(v, sx) << "</text>\n";
  }
  for (double v = std::ceil(lo_y / sy) * sy; v <= hi_y + 1e-12; v += sy) {
    svg << "<line x1=\"" << left << "\" y1=\"" << Num(Y(v)) << "\" x2=\"" << left + pw << "\" y2=\""
        << Num(Y(v)) << "\" stroke=\"#eee\"/><text x=\"" << left - 6 << "\" y=\"" << Num(Y(v) + 4)
        << "\" text-anchor=\"end\">" << TickLabel(v, sy) << "</text>\n";
  }
  svg << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"#333\"/>\n"
      << "<text x=\"" << left + pw / 2 << "\" y=\"" << o.height - 12 << "\" text-anchor=\"middle\">"
      << XmlEscape(o.x_label) << "</text>\n"
      << "<text transform=\"translate(18," << top + ph / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << XmlEscape(o.y_label) << "</text>\n";
  if (o.diagonal) {
    const double a = std::max(lo_x, lo_y), b = std::min(hi_x, hi_y);
    svg << "<line x1=\"" << Num(X(a)) << "\" y1=\"" << Num(Y(a)) << "\" x2=\"" << Num(X(b))
        << "\" y2=\"" << Num(Y(b)) << "\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n";
  }
  if (o.fit_line && std::isfinite(o.slope) && std::isfinite(o.intercept)) {
    svg << "<line x1=\"" << Num(X(lo_x)) << "\" y1=\"" << Num(Y(o.slope * lo_x + o.intercept))
        << "\" x2=\"" << Num(X(hi_x)) << "\" y2=\"" << Num(Y(o.slope * hi_x + o.intercept))
        << "\" stroke=\"#d62728\"/>\n";
  }
  svg << "<clipPath id=\"" << XmlEscape(o.clip_id) << "\"><rect x=\"" << left << "\" y=\"" << top
      << "\" width=\"" << pw << "\" height=\"" << ph << "\"/></clipPath>\n<g clip-path=\"url(#"
      << XmlEscape(o.clip_id) << ")\">\n";
  for (const auto& s : series) {
    for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      svg << "<circle cx=\"" << Num(X(s.x[i])) << "\" cy=\"" << Num(Y(s.y[i]))
          << "\" r=\"3\" fill=\"" << s.color << "\" fill-opacity=\"0.7\"/>";
    }
    svg << "\n";
  }
  svg << "</g>\n";
  for (size_t k = 0; k < series.size(); ++k) {
    const double ly = top + 14 + 16.0 * k;
    svg << "<circle cx=\"" << left + 12 << "\" cy=\"" << ly - 4 << "\" r=\"4\" fill=\""
        << series[k].color << "\"/><text x=\"" << left + 22 << "\" y=\"" << ly << "\">"
        << XmlEscape(series[k].label) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string TopViewSvg(const TopView& v, int width, int height) {
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  auto grow = [&](double x, double y) {
    lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
    lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
  };
  for (const auto& p : v.part_points) grow(p.x(), p.y());
  for (const auto* outlines : {&v.part_outlines, &v.obstacle_outlines}) {
    for (const auto& poly : *outlines) {
      for (const auto& p : poly) grow(p.x(), p.y());
    }
  }
  for (const auto& p : v.base_path) grow(p.x() - 0.3, p.y() - 0.3), grow(p.x() + 0.3, p.y() + 0.3);
  for (const auto& p : v.tasks) grow(p.x(), p.y());
  for (const auto& s : v.stops) grow(s.x() - 0.3, s.y() - 0.3), grow(s.x() + 0.3, s.y() + 0.3);
  if (!std::isfinite(lo_x)) lo_x = -1, hi_x = 1, lo_y = -1, hi_y = 1;
  const double margin = 30, title_h = 30;
  const double scale = std::min((width - 2 * margin) / std::max(hi_x - lo_x, 1e-6),
                                (height - 2 * margin - title_h) / std::max(hi_y - lo_y, 1e-6));
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y);
  auto X = [&](double x) { return width / 2.0 + (x - cx) * scale; };
  auto Y = [&](double y) { return title_h + (height - title_h) / 2.0 - (y - cy) * scale; };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << width / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"15\">"
      << XmlEscape(v.title) << "</text>\n<g fill=\"#bbb\">";
  for (const auto& p : v.part_points) {
    svg << "<circle cx=\"" << Num(X(p.x())) << "\" cy=\"" << Num(Y(p.y())) << "\" r=\"1\"/>";
  }
  svg << "</g>\n";
  auto polygon = [&](const std::vector<Eigen::Vector2d>& poly, const char* style) {
    svg << "<polygon " << style << " points=\"";
    for (const auto& p : poly) svg << Num(X(p.x())) << "," << Num(Y(p.y())) << " ";
    svg << "\"/>";
  };
  for (const auto& poly : v.part_outlines) {
    polygon(poly, "class=\"part\" fill=\"#c9d3dd\" stroke=\"#5a6b7b\" stroke-width=\"1.5\"");
  }
  for (size_t i = 0; i < v.obstacle_outlines.size(); ++i) {
    svg << "<g class=\"obstacle\"><title>"
        << XmlEscape(i < v.obstacle_names.size() ? v.obstacle_names[i] : "obstacle") << "</title>";
    polygon(v.obstacle_outlines[i], "fill=\"#8a6d3b\" fill-opacity=\"0.6\" stroke=\"#5c4423\"");
    svg << "</g>";
  }
  svg << "\n";
  if (v.base_path.size() > 1) {
    svg << "<polyline class=\"base-path\" fill=\"none\" stroke=\"#444\" stroke-width=\"2\" "
           "stroke-dasharray=\"6 4\" points=\"";
    for (const auto& p : v.base_path) svg << Num(X(p.x())) << "," << Num(Y(p.y())) << " ";
    svg << "\"/>\n";
  }
  // Visiting order as a polyline.
  if (v.order.size() > 1) {
    svg << "<polyline fill=\"none\" stroke=\"#333\" stroke-width=\"1\" points=\"";
    for (int t : v.order) svg << Num(X(v.tasks[t].x())) << "," << Num(Y(v.tasks[t].y())) << " ";
    svg << "\"/>\n";
  }
  for (size_t i = 0; i < v.tasks.size(); ++i) {
    const int stop = i < v.task_stop.size() ? v.task_stop[i] : 0;
    const char* color = stop < 0 ? "#e00000" : kPalette[stop % 10];
    if (stop < 0) {  // unreached: a red cross
      const double x = X(v.tasks[i].x()), y = Y(v.tasks[i].y());
      svg << "<path class=\"unreached\" d=\"M" << Num(x - 4) << " " << Num(y - 4) << "L"
          << Num(x + 4) << " " << Num(y + 4) << "M" << Num(x - 4) << " " << Num(y + 4) << "L"
          << Num(x + 4) << " " << Num(y - 4) << "\" stroke=\"" << color
          << "\" stroke-width=\"2\"/>";
      continue;
    }
    svg << "<circle class=\"task\" cx=\"" << Num(X(v.tasks[i].x())) << "\" cy=\""
        << Num(Y(v.tasks[i].y())) << "\" r=\"3\" fill=\"" << color << "\" stroke=\"" << color
        << "\"/>";
  }
  svg << "\n";
  for (size_t s = 0; s < v.stops.size(); ++s) {
    const auto& b = v.stops[s];
    const double r = 0.27 * scale;
    svg << "<circle cx=\"" << Num(X(b.x())) << "\" cy=\"" << Num(Y(b.y())) << "\" r=\"" << Num(r)
        << "\" fill=\"" << kPalette[s % 10] << "\" fill-opacity=\"0.25\" stroke=\""
        << kPalette[s % 10] << "\"/><line x1=\"" << Num(X(b.x())) << "\" y1=\"" << Num(Y(b.y()))
        << "\" x2=\"" << Num(X(b.x() + 0.35 * std::cos(b.z()))) << "\" y2=\""
        << Num(Y(b.y() + 0.35 * std::sin(b.z()))) << "\" stroke=\"" << kPalette[s % 10]
        << "\" stroke-width=\"2\"/><text x=\"" << Num(X(b.x())) << "\" y=\"" << Num(Y(b.y()) + 4)
        << "\" text-anchor=\"middle\">" << s + 1 << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace manitour::report
