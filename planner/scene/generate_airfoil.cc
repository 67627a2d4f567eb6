// The airfoil scene (thesis §5.5, the layout of Nguyen et al. 2023): 288 holes on the inclined
// upper face and 48 on the vertical back face of a NACA 4-digit wing section.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "planner/common/demand.h"
#include "planner/common/error.h"
#include "planner/scene/generate.h"

namespace manitour::scene {

namespace {

constexpr int kUpperRows = 12;
constexpr double kFirstRow = 0.14, kLastRow = 0.58;  // chord fractions of the upper rows
constexpr int kBackRows = 2;
constexpr int kColumns = 24;
constexpr double kColumnStep = 0.08;  // m, spanwise
constexpr int kSamplesPerSide = 48;

// NACA 4-digit profile on a unit chord.
struct Naca {
  double m, p, t;

  Eigen::Vector2d Camber(double x) const {  // (z_c, dz_c/dx)
    if (m == 0) return {0, 0};
    if (x < p) return {m / (p * p) * (2 * p * x - x * x), 2 * m / (p * p) * (p - x)};
    const double q = (1 - p) * (1 - p);
    return {m / q * ((1 - 2 * p) + 2 * p * x - x * x), 2 * m / q * (p - x)};
  }
  double HalfThickness(double x) const {
    return 5 * t *
           (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
            0.1015 * x * x * x * x);
  }
  // Upper (side = +1) or lower (side = -1) surface point at camber station x.
  Eigen::Vector2d Surface(double x, int side) const {
    const Eigen::Vector2d c = Camber(x);
    const double theta = std::atan(c.y());
    const double yt = HalfThickness(x);
    return {x - side * yt * std::sin(theta), c.x() + side * yt * std::cos(theta)};
  }
};

Naca ParseNaca(const std::string& code) {
  const bool digits = code.size() == 4 && std::all_of(code.begin(), code.end(), [](char c) {
                        return std::isdigit(static_cast<unsigned char>(c));
                      });
  if (!digits)
    throw InputError("airfoil naca: expected 4 digits (e.g. 2412), found '" + code + "'");
  Naca n{(code[0] - '0') / 100.0, (code[1] - '0') / 10.0, std::stoi(code.substr(2)) / 100.0};
  if (n.t <= 0) throw InputError("airfoil naca '" + code + "': expected a thickness > 0");
  if (n.m > 0 && n.p == 0) {
    throw InputError("airfoil naca '" + code + "': a cambered profile needs a camber position > 0");
  }
  return n;
}

// Root of f on [lo, hi] with f(lo) < 0 < f(hi), by bisection to the last bit.
template <typename F>
double Bisect(F f, double lo, double hi) {
  MANITOUR_DEMAND(f(lo) < 0 && f(hi) > 0);
  for (int i = 0; i < 200 && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (f(mid) < 0 ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

GeneratedScene GenerateAirfoil(const AirfoilOptions& options) {
  const Naca naca = ParseNaca(options.naca);
  if (!(options.chord_m > 0) || !(options.span_m > 0)) {
    throw InputError("airfoil: expected chord and span > 0");
  }
  const double c = options.chord_m;
  const double cp = std::cos(options.pitch_rad), sp = std::sin(options.pitch_rad);

  // The part frame maps to the world by R = Rz(π)·Ry(pitch): world x = x0 - cp·x - sp·z, so the
  // vertical world plane of the cut is g(x, z) = cp·x + sp·z = D and the part is where g < D.
  auto g = [&](const Eigen::Vector2d& p) { return cp * p.x() + sp * p.y(); };
  const double D =
      g(Eigen::Vector2d(options.cut_at_chord, naca.Camber(options.cut_at_chord).x()) * c);
  auto surface = [&](double x, int side) -> Eigen::Vector2d { return naca.Surface(x, side) * c; };
  const double cut_x[2] = {Bisect([&](double x) { return g(surface(x, +1)) - D; }, 0.05, 0.99),
                           Bisect([&](double x) { return g(surface(x, -1)) - D; }, 0.05, 0.99)};
  const Eigen::Vector2d cut_top = surface(cut_x[0], +1), cut_bottom = surface(cut_x[1], -1);

  std::vector<double> rows;
  rows.reserve(kUpperRows);
  for (int r = 0; r < kUpperRows; ++r) {
    rows.push_back(kFirstRow + (kLastRow - kFirstRow) * r / (kUpperRows - 1));
  }
  MANITOUR_DEMAND_MSG(rows.back() < cut_x[0] - 0.02, "the last upper row must lie before the cut");
  // Stations per side: dense at the leading edge, plus the upper rows (so holes are vertices),
  // stopping short of the cut.
  std::vector<Eigen::Vector2d> section = {surface(0, +1)};
  for (int side : {+1, -1}) {
    std::vector<double> xs;
    const double x_end = (side > 0 ? cut_x[0] : cut_x[1]) - 0.01;
    for (int i = 1; i <= kSamplesPerSide; ++i) {
      const double x = x_end * (1 - std::cos(0.5 * M_PI * i / kSamplesPerSide));
      const bool near_row = std::any_of(
          rows.begin(), rows.end(), [&](double r) { return side > 0 && std::abs(r - x) < 0.004; });
      if (!near_row) xs.push_back(x);
    }
    if (side > 0) xs.insert(xs.end(), rows.begin(), rows.end());
    std::sort(xs.begin(), xs.end());
    if (side < 0) std::reverse(xs.begin(), xs.end());
    if (side < 0) section.push_back(cut_bottom);
    for (double x : xs) section.push_back(surface(x, side));
    if (side > 0) section.push_back(cut_top);
  }

  GeneratedScene scene;
  scene.kind = options.small ? "airfoil-small" : "airfoil";
  char text[256];
  std::snprintf(
      text, sizeof(text),
      "NACA %s wing section, chord %.2f m, span %.2f m, pitched %.0f deg, cut by a "
      "vertical back face; holes on the inclined upper face (12 x 24) and on the vertical "
      "face (2 x 24)%s",
      options.naca.c_str(), c, options.span_m, options.pitch_rad * 180 / M_PI,
      options.small ? ", reduced to a subset of 40 for CI." : ".");
  scene.description = text;
  const double half_span = options.span_m / 2;
  scene.part_P = LoftAlongY({section, section}, {-half_span, half_span});
  scene.part_xyz = options.leading_edge_W;
  scene.part_rpy = Eigen::Vector3d(0, options.pitch_rad, M_PI);

  // Columns in the world run from -0.92 to +0.92 m; the part's y axis is the world's -y.
  auto column_y_P = [&](int col) {
    return -(-(kColumns - 1) * kColumnStep / 2 + kColumnStep * col);
  };
  // The reduced set: upper rows 1, 4, 8, 12 × 8 columns (2, 5, …, 23) and both back rows × 4
  // columns (2, 8, 17, 23); both symmetric about the middle of the span.
  auto keep = [&](bool upper, int row, int col) {
    if (!options.small) return true;
    if (col % 3 != 1) return false;
    if (upper) return row == 0 || row == 3 || row == 7 || row == 11;
    return col == 1 || col == 7 || col == 16 || col == 22;
  };
  char name[32];
  for (int row = 0; row < kUpperRows; ++row) {
    const double x = rows[row];
    const Eigen::Vector2d p = surface(x, +1);
    const Eigen::Vector2d tangent = surface(x + 1e-6, +1) - surface(x - 1e-6, +1);
    const Eigen::Vector2d outward = Eigen::Vector2d(-tangent.y(), tangent.x()).normalized();
    for (int col = 0; col < kColumns; ++col) {
      if (!keep(true, row, col)) continue;
      std::snprintf(name, sizeof(name), "u%02d_%02d", row + 1, col + 1);
      tasks::Task task;
      task.name = name;
      task.p = Eigen::Vector3d(p.x(), column_y_P(col), p.y());
      task.q = tasks::FrameFromAxis(Eigen::Vector3d(-outward.x(), 0, -outward.y()));
      scene.tasks_P.push_back(task);
    }
  }
  for (int row = 0; row < kBackRows; ++row) {
    const Eigen::Vector2d p = cut_top + (cut_bottom - cut_top) * (row + 1.0) / (kBackRows + 1);
    for (int col = 0; col < kColumns; ++col) {
      if (!keep(false, row, col)) continue;
      std::snprintf(name, sizeof(name), "v%d_%02d", row + 1, col + 1);
      tasks::Task task;
      task.name = name;
      task.p = Eigen::Vector3d(p.x(), column_y_P(col), p.y());
      task.q = tasks::FrameFromAxis(Eigen::Vector3d(-cp, 0, -sp));  // world +x, into the cut face
      scene.tasks_P.push_back(task);
    }
  }

  // Two legs under the part, behind the vertical face, their tops just below the lower surface.
  const Eigen::Isometry3d X_WP = scene.X_WP();
  const double cut_world_x = (X_WP * Eigen::Vector3d(cut_bottom.x(), 0, cut_bottom.y())).x();
  const double leg_x0 = cut_world_x + 0.03, leg_x1 = cut_world_x + 0.13;
  double top = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 100; ++i) {  // the lower surface over the leg's x range, in the world
    const double x = cut_x[1] * i / 100.0;
    const Eigen::Vector3d p_W = X_WP * Eigen::Vector3d(surface(x, -1).x(), 0, surface(x, -1).y());
    if (p_W.x() >= leg_x0 - 0.01 && p_W.x() <= leg_x1 + 0.01) top = std::min(top, p_W.z());
  }
  MANITOUR_DEMAND(std::isfinite(top));
  // Millimetre values keep the scene file readable; the top stays ≥ 9 mm below the part.
  auto mm = [](double v) { return std::round(v * 1000) / 1000; };
  top = mm(top - 0.01);
  for (double y : {-0.6, 0.6}) {
    Obstacle leg;
    leg.name = y < 0 ? "stand_left" : "stand_right";
    leg.size_m = Eigen::Vector3d(0.1, 0.08, top);
    leg.X_WO = Eigen::Isometry3d::Identity();
    leg.X_WO.translation() = Eigen::Vector3d(mm(0.5 * (leg_x0 + leg_x1)), y, top / 2);
    scene.obstacles.push_back(leg);
  }

  scene.n_config = 2;
  scene.isodata.k_init = 4;
  scene.isodata.sigma_max_m = 0.25;
  scene.isodata.l_min_m = 0.3;
  return scene;
}

}  // namespace manitour::scene
