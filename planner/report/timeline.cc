#include "planner/report/timeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "planner/report/svg.h"

namespace manitour::report {

namespace {
std::string Num(double v, int digits = 2) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
}  // namespace

const char* LegColor(const std::string& kind) {
  if (kind == "base") return "#d62728";
  if (kind == "fold" || kind == "unfold") return "#2ca02c";
  if (kind == "task") return "#ff9f1c";
  return "#1f77b4";
}

std::vector<int> MostDifferentLegs(const std::vector<LegFacts>& legs, int n,
                                   double min_difference_s) {
  std::vector<int> idx(legs.size());
  std::iota(idx.begin(), idx.end(), 0);
  auto diff = [&](int i) {
    return std::abs(legs[static_cast<size_t>(i)].measured_s -
                    legs[static_cast<size_t>(i)].predicted_s);
  };
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return diff(a) > diff(b); });
  idx.resize(std::min(idx.size(), static_cast<size_t>(std::max(n, 0))));
  while (!idx.empty() && diff(idx.back()) < min_difference_s) idx.pop_back();
  return idx;
}

std::string TimelineSvg(const std::vector<LegFacts>& legs, const TimelineOptions& o) {
  double total = 0;
  for (const auto& l : legs) total += std::max(o.measured ? l.measured_s : l.predicted_s, 0.0);
  total = std::max(total, 1e-6);
  const double left = 10, right = 10, bar_top = 40, bar_h = 40;
  const double scale = (o.width - left - right) / total;
  const std::vector<int> marked =
      o.measured ? MostDifferentLegs(legs, o.most_different, o.min_difference_s)
                 : std::vector<int>{};
  std::ostringstream s;
  s << "<svg class=\"timeline\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << o.width
    << "\" height=\"" << o.height << "\" viewBox=\"0 0 " << o.width << " " << o.height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  double t = 0;
  for (size_t i = 0; i < legs.size(); ++i) {
    const LegFacts& l = legs[i];
    const double d = std::max(o.measured ? l.measured_s : l.predicted_s, 0.0);
    const double x = left + t * scale, w = std::max(d * scale, 0.5);
    const bool mark = std::find(marked.begin(), marked.end(), static_cast<int>(i)) != marked.end();
    s << "<rect class=\"leg\" data-leg=\"" << i << "\" x=\"" << Num(x) << "\" y=\"" << bar_top
      << "\" width=\"" << Num(w) << "\" height=\"" << bar_h << "\" fill=\"" << LegColor(l.kind)
      << "\" stroke=\"white\" stroke-width=\"0.5\"><title>leg " << i + 1 << ": "
      << XmlEscape(l.kind) << " move" << (l.task.empty() ? "" : " to task " + XmlEscape(l.task))
      << ", predicted " << Num(l.predicted_s) << " s"
      << (o.measured ? ", measured " + Num(l.measured_s) + " s" : "") << "</title></rect>";
    if (o.measured) {  // the predicted duration as an outline from the same start
      s << "<rect x=\"" << Num(x) << "\" y=\"" << bar_top + 4 << "\" width=\""
        << Num(std::max(l.predicted_s, 0.0) * scale) << "\" height=\"" << bar_h - 8
        << "\" fill=\"none\" stroke=\"#000\" stroke-opacity=\"0.5\" stroke-dasharray=\"2 2\"/>";
    }
    if (!l.task.empty()) {
      s << "<rect class=\"task-mark\" x=\"" << Num(x + w - 3) << "\" y=\"" << bar_top - 8
        << "\" width=\"3\" height=\"8\" fill=\""
        << (l.reached || !o.measured ? LegColor("task") : "#e00000") << "\"/>";
    }
    if (mark) {
      const double diff = l.measured_s - l.predicted_s;
      s << "<g class=\"most-different\"><path d=\"M" << Num(x + w / 2) << " " << bar_top + bar_h + 2
        << "l-5 9h10z\" fill=\"#000\"/><text x=\"" << Num(x + w / 2) << "\" y=\""
        << bar_top + bar_h + 24 << "\" text-anchor=\"middle\">leg " << i + 1 << ": "
        << (diff >= 0 ? "+" : "") << Num(diff, 3) << " s</text></g>";
    }
    s << "\n";
    t += d;
  }
  // Time axis.
  const double step = total > 120 ? 30 : total > 60 ? 10 : total > 20 ? 5 : 1;
  for (double v = 0; v <= total + 1e-9; v += step) {
    s << "<text x=\"" << Num(left + v * scale) << "\" y=\"" << bar_top - 14
      << "\" text-anchor=\"middle\" fill=\"#555\">" << Num(v, 0) << " s</text>";
  }
  // Legend.
  const double ly = o.height - 12;
  double lx = left;
  for (const char* k : {"base", "fold", "arm", "task"}) {
    const std::string label = std::string(k) == "base"   ? "base move"
                              : std::string(k) == "fold" ? "fold / unfold"
                              : std::string(k) == "arm"  ? "arm move"
                                                         : "task reached";
    s << "<rect x=\"" << lx << "\" y=\"" << ly - 10 << "\" width=\"12\" height=\"12\" fill=\""
      << LegColor(k) << "\"/><text x=\"" << lx + 16 << "\" y=\"" << ly << "\">" << label
      << "</text>";
    lx += 130;
  }
  if (o.measured) {
    s << "<text x=\"" << lx << "\" y=\"" << ly
      << "\">dashed: predicted duration; ▲ most different legs</text>";
  }
  s << "\n</svg>\n";
  return s.str();
}

}  // namespace manitour::report
