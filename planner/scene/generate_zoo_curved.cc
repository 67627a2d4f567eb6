// Zoo families with curved parts: a tank, barrel sections (outside and inside), curved panels
// (convex and concave) and a tube on a stand. Part frames have the world's axes up to a yaw about
// z, their origin on the floor; the robot starts at the world origin facing +x.
#include <cstdio>

#include "planner/scene/generate_zoo_internal.h"

namespace manitour::scene::zoo {

namespace {

constexpr double kDeg = M_PI / 180.0;

std::string Describe(const char* format, double a, double b, double c, size_t tasks) {
  char text[256];
  std::snprintf(text, sizeof(text), format, a, b, c, tasks);
  return text;
}

// Places the part: world translation (x, y, 0) and a yaw about z.
void Place(GeneratedScene* s, double x, double y, double yaw) {
  s->part_xyz = Eigen::Vector3d(x, y, 0.0);
  s->part_rpy = Eigen::Vector3d(0.0, 0.0, yaw);
}

// Segments of an arc of `span` rad at no more than 2° each.
int Segments(double span) { return std::max(4, static_cast<int>(std::ceil(span / (2 * kDeg)))); }

// A vertical shell section (barrel): outer radius r_out, thickness t, z in [z0, z0 + h], angles
// [a0, a0 + span], `n` segments around.
surface::TriangleMesh VerticalShell(double r_out, double t, double z0, double h, double a0,
                                    double span, int n) {
  return ThickGrid(n, 1, [=](int i, int j, int k) {
    const double a = a0 + span * i / n, r = k ? r_out : r_out - t;
    return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z0 + h * j);
  });
}

// A panel curved about a horizontal axis along y through (xa, ·, za): radius r_out, thickness t,
// y in [−w/2, w/2], angles [a0, a0 + span] in the x–z plane (from +x toward +z).
surface::TriangleMesh HorizontalShell(double xa, double za, double r_out, double t, double w,
                                      double a0, double span, int n) {
  return ThickGrid(n, 1, [=](int i, int j, int k) {
    const double a = a0 + span * i / n, r = k ? r_out : r_out - t;
    return Eigen::Vector3d(xa + r * std::cos(a), -w / 2 + w * j, za + r * std::sin(a));
  });
}

}  // namespace

GeneratedScene Cylinder(Draw& d) {
  GeneratedScene s;
  const double R = d.Mm(0.2, 0.45), H = d.Mm(1.0, 1.35);
  constexpr int kSegments = 180;
  s.part_P = VerticalCylinder(R, 0.0, H, kSegments);
  const double span = d.Deg(100, 200);
  const int rows = d.Int(4, 6), cols = d.Int(6, 12);
  const bool staggered = d.Coin(0.4);
  const double z_lo = d.Mm(0.45, 0.6), z_hi = std::min(H - 0.08, d.Mm(0.95, 1.2));
  int index = 0;
  for (const Eigen::Vector2d& st : HoleGrid(rows, cols, staggered)) {
    // The middle of the arc faces the robot (−x).
    const double a = M_PI - span / 2 + span * st.y(), z = Lerp(z_lo, z_hi, st.x());
    const double r = FacetRadius(R, 0.0, 2 * M_PI / kSegments, kSegments, a, true);
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
    s.tasks_P.push_back(MakeTask("o", ++index, r * radial + Eigen::Vector3d(0, 0, z), -radial));
  }
  Place(&s, R + d.Mm(0.9, 1.3), d.Mm(-0.4, 0.4), d.Deg(-25, 25));
  s.description = Describe(
      "Closed vertical tank, radius %.3f m, %.3f m tall, holes outside over %.0f deg of its front; "
      "%zu tasks.",
      R, H, span / kDeg, s.tasks_P.size());
  return s;
}

GeneratedScene BarrelOut(Draw& d) {
  GeneratedScene s;
  const double R = d.Mm(0.45, 0.8), T = d.Mm(0.02, 0.04), z0 = d.Mm(0.25, 0.45),
               H = d.Mm(0.75, 1.0);
  const double span = d.Deg(160, 240), a0 = M_PI - span / 2;  // convex side toward the robot
  const int n = Segments(span);
  s.part_P = VerticalShell(R, T, z0, H, a0, span, n);
  const double holes_span = span - d.Deg(20, 40);
  const int rows = d.Int(4, 8), cols = d.Int(8, 14);
  const bool staggered = d.Coin(0.4);
  const double z_lo = std::max(z0 + 0.06, 0.45), z_hi = std::min(z0 + H - 0.06, 1.2);
  int index = 0;
  for (const Eigen::Vector2d& st : HoleGrid(rows, cols, staggered)) {
    const double a = M_PI - holes_span / 2 + holes_span * st.y(), z = Lerp(z_lo, z_hi, st.x());
    const double r = FacetRadius(R, a0, span / n, n, a, false);
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
    s.tasks_P.push_back(MakeTask("o", ++index, r * radial + Eigen::Vector3d(0, 0, z), -radial));
  }
  Place(&s, R + d.Mm(1.0, 1.3), d.Mm(-0.3, 0.3), d.Deg(-20, 20));
  s.description = Describe(
      "Vertical barrel section, radius %.3f m, %.0f deg, %.3f m tall, convex side toward the "
      "robot, "
      "holes outside; %zu tasks.",
      R, span / kDeg, H, s.tasks_P.size());
  return s;
}

GeneratedScene BarrelIn(Draw& d) {
  GeneratedScene s;
  const double R = d.Mm(0.7, 1.0), T = d.Mm(0.02, 0.04), z0 = d.Mm(0.25, 0.45), H = d.Mm(0.75, 1.0);
  const double span = d.Deg(100, 150), a0 = -span / 2;  // open toward the robot
  const int n = Segments(span);
  s.part_P = VerticalShell(R, T, z0, H, a0, span, n);
  const double holes_span = span - d.Deg(16, 30);
  const int rows = d.Int(4, 6), cols = d.Int(6, 12);
  const bool staggered = d.Coin(0.4);
  const double z_lo = std::max(z0 + 0.06, 0.45), z_hi = std::min(z0 + H - 0.06, 1.2);
  int index = 0;
  for (const Eigen::Vector2d& st : HoleGrid(rows, cols, staggered)) {
    const double a = -holes_span / 2 + holes_span * st.y(), z = Lerp(z_lo, z_hi, st.x());
    const double r = FacetRadius(R - T, a0, span / n, n, a, false);
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
    s.tasks_P.push_back(MakeTask("i", ++index, r * radial + Eigen::Vector3d(0, 0, z), radial));
  }
  Place(&s, d.Mm(0.9, 1.3), d.Mm(-0.3, 0.3), d.Deg(-20, 20));
  s.description = Describe(
      "Vertical barrel section, radius %.3f m, %.0f deg, %.3f m tall, open toward the robot, holes "
      "on the inner surface; %zu tasks.",
      R, span / kDeg, H, s.tasks_P.size());
  return s;
}

namespace {

// Two posts under the panel's lower edge, just behind it: the outer corner of that edge is at
// (x_edge, z_edge) and every point of the panel lies at x ≥ x_edge and z ≥ z_edge near it.
void PanelPosts(GeneratedScene* s, double x_edge, double z_edge, double w) {
  for (int side : {-1, 1}) {
    s->obstacles.push_back(
        BoxObstacle(side < 0 ? "post_left" : "post_right", Eigen::Vector3d(0.06, 0.06, z_edge),
                    Eigen::Vector3d(x_edge + 0.03, side * (w / 2 - 0.12), z_edge / 2)));
  }
}

// Curved panel: radius, thickness, width, height of the middle, arc span.
struct PanelSize {
  double R, T, W, zc, span;
};

PanelSize DrawPanel(Draw& d) {
  PanelSize p;
  p.R = d.Mm(0.7, 1.5);
  p.span = d.Mm(0.45, 0.7) / p.R;  // the arc is 0.45–0.7 m tall
  p.W = d.Mm(0.8, 1.4);
  p.T = d.Mm(0.02, 0.03);
  p.zc = d.Mm(0.75, 0.9);
  return p;
}

}  // namespace

GeneratedScene PanelConvex(Draw& d) {
  GeneratedScene s;
  const PanelSize p = DrawPanel(d);
  // Axis behind the panel at (R, zc): the outer surface's middle is at x = 0, facing −x.
  const double a0 = M_PI - p.span / 2;
  const int n = Segments(p.span);
  s.part_P = HorizontalShell(p.R, p.zc, p.R, p.T, p.W, a0, p.span, n);
  const double holes_span = p.span * d.Uniform(0.6, 0.8);
  const int rows = d.Int(4, 6), cols = d.Int(6, 10);
  const bool staggered = d.Coin(0.4);
  int index = 0;
  for (const Eigen::Vector2d& st : HoleGrid(rows, cols, staggered)) {
    const double a = M_PI - holes_span / 2 + holes_span * st.x();
    const double r = FacetRadius(p.R, a0, p.span / n, n, a, false);
    const Eigen::Vector3d radial(std::cos(a), 0.0, std::sin(a));
    const double y = Lerp(-p.W / 2 + 0.06, p.W / 2 - 0.06, st.y());
    s.tasks_P.push_back(
        MakeTask("o", ++index, Eigen::Vector3d(p.R, y, p.zc) + r * radial, -radial));
  }
  // The lower edge is at angle a0 + span (below the axis).
  PanelPosts(&s, p.R * (1 - std::cos(p.span / 2)), p.zc - p.R * std::sin(p.span / 2), p.W);
  Place(&s, d.Mm(1.0, 1.3), d.Mm(-0.3, 0.3), d.Deg(-15, 15));
  ObstaclesToWorld(&s);
  s.description = Describe(
      "Panel curved about a horizontal axis, radius %.3f m, %.3f m wide, middle at %.3f m, convex "
      "side toward the robot, on two posts; %zu tasks.",
      p.R, p.W, p.zc, s.tasks_P.size());
  return s;
}

GeneratedScene PanelConcave(Draw& d) {
  GeneratedScene s;
  const PanelSize p = DrawPanel(d);
  // Axis in front of the panel at (−(R − T), zc): the inner surface's middle is at x = 0.
  const double xa = -(p.R - p.T), a0 = -p.span / 2;
  const int n = Segments(p.span);
  s.part_P = HorizontalShell(xa, p.zc, p.R, p.T, p.W, a0, p.span, n);
  const double holes_span = p.span * d.Uniform(0.6, 0.8);
  const int rows = d.Int(4, 6), cols = d.Int(6, 10);
  const bool staggered = d.Coin(0.4);
  int index = 0;
  for (const Eigen::Vector2d& st : HoleGrid(rows, cols, staggered)) {
    const double a = -holes_span / 2 + holes_span * st.x();
    const double r = FacetRadius(p.R - p.T, a0, p.span / n, n, a, false);
    const Eigen::Vector3d radial(std::cos(a), 0.0, std::sin(a));
    const double y = Lerp(-p.W / 2 + 0.06, p.W / 2 - 0.06, st.y());
    s.tasks_P.push_back(MakeTask("i", ++index, Eigen::Vector3d(xa, y, p.zc) + r * radial, radial));
  }
  PanelPosts(&s, xa + p.R * std::cos(p.span / 2), p.zc - p.R * std::sin(p.span / 2), p.W);
  Place(&s, d.Mm(1.1, 1.4), d.Mm(-0.3, 0.3), d.Deg(-15, 15));
  ObstaclesToWorld(&s);
  s.description = Describe(
      "Panel curved about a horizontal axis, radius %.3f m, %.3f m wide, middle at %.3f m, concave "
      "side toward the robot, holes on the inner face, on two posts; %zu tasks.",
      p.R, p.W, p.zc, s.tasks_P.size());
  return s;
}

GeneratedScene Stand(Draw& d) {
  GeneratedScene s;
  const double r = d.Mm(0.08, 0.18), L = d.Mm(0.9, 1.5), zc = d.Mm(0.75, 0.95);
  constexpr int kSegments = 96;
  s.part_P = HorizontalCylinder(r, zc, -L / 2, L / 2, kSegments);
  // Elevation θ from the front (−x, θ = 0) up toward the top (θ = 90°): angle α = π − θ.
  const double theta_lo = d.Deg(-20, 0), theta_hi = d.Deg(60, 85);
  const int rows = d.Int(3, 5), cols = d.Int(7, 12);
  const bool staggered = d.Coin(0.4);
  int index = 0;
  for (const Eigen::Vector2d& st : HoleGrid(rows, cols, staggered)) {
    const double alpha = M_PI - Lerp(theta_lo, theta_hi, st.x());
    const double re = FacetRadius(r, 0.0, 2 * M_PI / kSegments, kSegments, alpha, true);
    const Eigen::Vector3d radial(std::cos(alpha), 0.0, std::sin(alpha));
    const double y = Lerp(-L / 2 + 0.08, L / 2 - 0.08, st.y());
    s.tasks_P.push_back(MakeTask("t", ++index, Eigen::Vector3d(0, y, zc) + re * radial, -radial));
  }
  // Two legs up to the tube's lowest line, each on a foot that reaches a little forward.
  for (int side : {-1, 1}) {
    const double y = side * (L / 2 - 0.15);
    const std::string name = side < 0 ? "left" : "right";
    s.obstacles.push_back(BoxObstacle("leg_" + name, Eigen::Vector3d(0.06, 0.06, zc - r - 0.03),
                                      Eigen::Vector3d(0, y, 0.03 + (zc - r - 0.03) / 2)));
    s.obstacles.push_back(BoxObstacle("foot_" + name, Eigen::Vector3d(0.4, 0.08, 0.03),
                                      Eigen::Vector3d(0.08, y, 0.015)));
  }
  Place(&s, d.Mm(1.1, 1.4), d.Mm(-0.3, 0.3), d.Deg(-15, 15));
  ObstaclesToWorld(&s);
  s.description = Describe(
      "Horizontal tube, radius %.3f m, %.3f m long, axis at %.3f m, on a stand (two legs on feet), "
      "holes on its upper front; %zu tasks.",
      r, L, zc, s.tasks_P.size());
  return s;
}

}  // namespace manitour::scene::zoo
