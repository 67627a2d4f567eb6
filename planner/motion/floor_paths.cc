#include "planner/motion/floor_paths.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

#include "planner/common/demand.h"
#include "planner/motion/shortcut.h"

namespace manitour::motion {

namespace {
double Wrap(double a) { return std::remainder(a, 2.0 * M_PI); }
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
}  // namespace

FloorPaths::FloorPaths(const CollisionChecker& checker, Eigen::VectorXd fold,
                       const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                       const DiffDriveLimits& limits, FloorPathOptions options)
    : checker_(&checker), fold_(std::move(fold)), lo_(lo), limits_(limits), options_(options) {
  MANITOUR_DEMAND(fold_.size() >= 3 && options_.cell_m > 0 && options_.check_step_m > 0 &&
                  options_.check_step_rad > 0 && options_.max_cells >= 1 &&
                  (hi - lo).minCoeff() >= 0);
  cell_ = options_.cell_m;
  const Eigen::Vector2d extent = hi - lo;
  while ((std::floor(extent.x() / cell_) + 1) * (std::floor(extent.y() / cell_) + 1) >
         options_.max_cells) {
    cell_ *= 1.5;
  }
  nx_ = static_cast<int>(std::floor(extent.x() / cell_)) + 1;
  ny_ = static_cast<int>(std::floor(extent.y() / cell_)) + 1;
  cells_ = static_cast<size_t>(nx_) * static_cast<size_t>(ny_);
  free_ = std::make_unique<std::atomic<int8_t>[]>(cells_);
  for (size_t c = 0; c < cells_; ++c) free_[c].store(-1, std::memory_order_relaxed);
}

bool FloorPaths::PoseFree(double x, double y, double yaw) const {
  Eigen::VectorXd q = fold_;
  q[0] = x;
  q[1] = y;
  q[2] = yaw;
  return checker_->IsFreeWithMargin(q, options_.margin_m);
}

bool FloorPaths::SegmentFree(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const {
  const Eigen::Vector2d d = q - p;
  const double length = d.norm();
  if (length < 1e-9) return true;
  const double yaw = std::atan2(d.y(), d.x());
  const int steps = std::max(1, static_cast<int>(std::ceil(length / options_.check_step_m)));
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector2d x = p + d * (static_cast<double>(i) / steps);
    if (!PoseFree(x.x(), x.y(), yaw)) return false;
  }
  return true;
}

bool FloorPaths::TurnFree(const Eigen::Vector2d& p, double yaw1, double yaw2) const {
  const double turn = Wrap(yaw2 - yaw1);
  const int steps =
      std::max(1, static_cast<int>(std::ceil(std::abs(turn) / options_.check_step_rad)));
  for (int i = 0; i <= steps; ++i) {
    if (!PoseFree(p.x(), p.y(), yaw1 + turn * i / steps)) return false;
  }
  return true;
}

int FloorPaths::CellOf(const Eigen::Vector2d& p) const {
  const int ix =
      std::clamp(static_cast<int>(std::floor((p.x() - lo_.x()) / cell_ + 0.5)), 0, nx_ - 1);
  const int iy =
      std::clamp(static_cast<int>(std::floor((p.y() - lo_.y()) / cell_ + 0.5)), 0, ny_ - 1);
  return iy * nx_ + ix;
}

Eigen::Vector2d FloorPaths::Center(int cell) const {
  return lo_ +
         cell_ * Eigen::Vector2d(static_cast<double>(cell % nx_),
                                 static_cast<double>(
                                     cell / nx_));  // NOLINT(bugprone-integer-division): the row
}

bool FloorPaths::CellFree(int cell) const {
  std::atomic<int8_t>& cached = free_[static_cast<size_t>(cell)];
  int8_t f = cached.load(std::memory_order_relaxed);
  if (f < 0) {
    // Free when the folded robot can stand there at every heading (it turns on the spot there).
    ++cells_checked_;
    const Eigen::Vector2d c = Center(cell);
    f = 1;
    for (int k = 0; k < 8 && f; ++k) f = PoseFree(c.x(), c.y(), k * M_PI / 4) ? 1 : 0;
    cached.store(f, std::memory_order_relaxed);
  }
  return f == 1;
}

bool FloorPaths::MoveIsFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const RotateDriveRotateMove m =
      PlanRotateDriveRotate(a.z(), b.x() - a.x(), b.y() - a.y(), b.z(), limits_, 1e-4);
  if (m.distance <= 0) return TurnFree(a.head<2>(), a.z(), b.z());
  const Eigen::Vector2d d = b.head<2>() - a.head<2>();
  const int steps = std::max(1, static_cast<int>(std::ceil(d.norm() / options_.check_step_m)));
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector2d x = a.head<2>() + d * (static_cast<double>(i) / steps);
    if (!PoseFree(x.x(), x.y(), m.heading)) return false;
  }
  return TurnFree(a.head<2>(), a.z(), m.heading) && TurnFree(b.head<2>(), m.heading, b.z());
}

double FloorPaths::Duration(const std::vector<Eigen::Vector3d>& w) const {
  double t = 0;
  for (size_t i = 1; i < w.size(); ++i) {
    const double lin = (w[i].head<2>() - w[i - 1].head<2>()).norm();
    const double rot = std::abs(w[i].z() - w[i - 1].z());
    t += std::max(lin > 0 ? RestToRestTime(lin, limits_.v_lin_mps, limits_.a_lin_mps2) : 0.0,
                  rot > 0 ? RestToRestTime(rot, limits_.w_radps, limits_.alpha_radps2) : 0.0);
  }
  return t;
}

FloorPath FloorPaths::Path(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  FloorPath out;
  const RotateDriveRotateMove m =
      PlanRotateDriveRotate(a.z(), b.x() - a.x(), b.y() - a.y(), b.z(), limits_, 1e-4);
  {
    out.waypoints = {a};
    Eigen::Vector3d q = a;
    if (m.distance > 0) {
      q.z() = a.z() + m.turn1;
      out.waypoints.push_back(q);
      q.head<2>() = b.head<2>();
      out.waypoints.push_back(q);
    }
    q.z() += m.turn2;
    out.waypoints.push_back(q);
    out.time_s = m.time_s;
  }
  if (MoveIsFree(a, b)) {
    out.found = out.straight = true;
    return out;
  }
  // A* over the 8-connected grid; the cells around a and b count as free (the robot stands at a
  // and b, at its own heading, closer to the part than a cell free at every heading may be).
  const int start = CellOf(a.head<2>()), goal = CellOf(b.head<2>());
  auto near_end = [&](int c) {
    for (int e : {start, goal}) {
      if (std::abs(c % nx_ - e % nx_) <= 1 && std::abs(c / nx_ - e / nx_) <= 1) return true;
    }
    return false;
  };
  auto passable = [&](int c) { return near_end(c) || CellFree(c); };
  const size_t n = cells_;
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const Eigen::Vector2d goal_c = Center(goal);
  g[static_cast<size_t>(start)] = 0;
  open.push({(Center(start) - goal_c).norm(), start});
  while (!open.empty()) {
    const auto [f, c] = open.top();
    open.pop();
    if (c == goal) break;
    if (f - (Center(c) - goal_c).norm() > g[static_cast<size_t>(c)] + 1e-9) continue;  // stale
    const int cx = c % nx_, cy = c / nx_;
    for (int k = 0; k < 8; ++k) {
      const int x = cx + kDx[k], y = cy + kDy[k];
      if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
      const int nc = y * nx_ + x;
      if (!passable(nc)) continue;
      if (k % 2 == 1 && (!passable(cy * nx_ + x) || !passable(y * nx_ + cx)))
        continue;  // no corner cutting
      const double ng = g[static_cast<size_t>(c)] + cell_ * (k % 2 ? M_SQRT2 : 1.0);
      if (ng < g[static_cast<size_t>(nc)] - 1e-12) {
        g[static_cast<size_t>(nc)] = ng;
        parent[static_cast<size_t>(nc)] = c;
        open.push({ng + (Center(nc) - goal_c).norm(), nc});
      }
    }
  }
  if (parent[static_cast<size_t>(goal)] < 0 && goal != start) return out;  // no path: straight move
  std::vector<Eigen::Vector2d> cells;
  for (int c = goal; c >= 0; c = parent[static_cast<size_t>(c)]) cells.push_back(Center(c));
  std::reverse(cells.begin(), cells.end());
  cells.front() = a.head<2>();
  cells.back() = b.head<2>();
  // Pull tight: from each corner, the farthest cell centre in sight.
  const std::vector<Eigen::Vector2d> corners = FarthestInSight(
      cells, [&](const Eigen::Vector2d& p, const Eigen::Vector2d& q) { return SegmentFree(p, q); });
  // Rotate–drive–rotate along the corners, forwards or backwards, whichever turns less.
  std::vector<Eigen::Vector3d> w{a};
  double yaw = a.z();
  for (size_t i = 1; i < corners.size(); ++i) {
    const Eigen::Vector2d d = corners[i] - corners[i - 1];
    if (d.norm() < 1e-9) continue;
    const double h = std::atan2(d.y(), d.x());
    const double fwd = Wrap(h - yaw), back = Wrap(h + M_PI - yaw);
    const double turn = (limits_.reverse && std::abs(back) < std::abs(fwd)) ? back : fwd;
    if (std::abs(turn) > 1e-9) {
      yaw += turn;
      w.emplace_back(corners[i - 1].x(), corners[i - 1].y(), yaw);
    }
    w.emplace_back(corners[i].x(), corners[i].y(), yaw);
  }
  const double last = Wrap(b.z() - yaw);
  if (std::abs(last) > 1e-9) w.emplace_back(b.x(), b.y(), yaw + last);
  out.found = true;
  out.waypoints = std::move(w);
  out.time_s = Duration(out.waypoints);
  return out;
}

}  // namespace manitour::motion
