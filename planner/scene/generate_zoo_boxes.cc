// Zoo families with box-shaped parts: holes on several faces, on a top face, among obstacles, and
// close to walls. Part frame: origin on the floor under the box centre, the world's axes up to a
// yaw about z; the front face (−x) looks at the robot, which starts at the world origin facing +x.
#include <cstdio>

#include "planner/scene/generate_zoo_internal.h"

namespace manitour::scene::zoo {

namespace {

struct Box {
  double sx, sy, sz;  // full sides (m); x in [−sx/2, sx/2], y in [−sy/2, sy/2], z in [0, sz]
};

void AddBox(GeneratedScene* s, const Box& b) {
  s->part_P =
      BoxMesh(Eigen::Vector3d(-b.sx / 2, -b.sy / 2, 0), Eigen::Vector3d(b.sx / 2, b.sy / 2, b.sz));
}

// Holes on the front face (x = −sx/2, approach +x): rows over z in [z_lo, z_hi], columns over y.
void FrontHoles(GeneratedScene* s, const Box& b, int rows, int cols, bool staggered, double z_lo,
                double z_hi) {
  int index = 0;
  for (const Eigen::Vector2d& st : HoleGrid(rows, cols, staggered)) {
    const Eigen::Vector3d p(-b.sx / 2, Lerp(-b.sy / 2 + 0.07, b.sy / 2 - 0.07, st.y()),
                            Lerp(z_lo, z_hi, st.x()));
    s->tasks_P.push_back(MakeTask("f", ++index, p, Eigen::Vector3d::UnitX()));
  }
}

// Holes on the side face y = side·sy/2 (approach −side·y): rows over z, columns over x.
void SideHoles(GeneratedScene* s, const Box& b, int side, int rows, int cols, double z_lo,
               double z_hi) {
  int index = 0;
  for (const Eigen::Vector2d& st : HoleGrid(rows, cols, false)) {
    const Eigen::Vector3d p(Lerp(-b.sx / 2 + 0.06, b.sx / 2 - 0.06, st.y()), side * b.sy / 2,
                            Lerp(z_lo, z_hi, st.x()));
    s->tasks_P.push_back(MakeTask("s", ++index, p, Eigen::Vector3d(0, -side, 0)));
  }
}

// Holes on the top face (approach −z): rows over x from the front edge back by `depth`, columns
// over y.
void TopHoles(GeneratedScene* s, const Box& b, int rows, int cols, bool staggered, double depth) {
  int index = 0;
  const double x0 = -b.sx / 2 + 0.05, x1 = std::min(b.sx / 2 - 0.05, -b.sx / 2 + depth);
  for (const Eigen::Vector2d& st : HoleGrid(rows, cols, staggered)) {
    const Eigen::Vector3d p(Lerp(x0, x1, st.x()), Lerp(-b.sy / 2 + 0.08, b.sy / 2 - 0.08, st.y()),
                            b.sz);
    s->tasks_P.push_back(MakeTask("t", ++index, p, -Eigen::Vector3d::UnitZ()));
  }
}

// Puts the box's front face at world x = front_x (before the yaw).
void Place(GeneratedScene* s, const Box& b, double front_x, double y, double yaw) {
  s->part_xyz = Eigen::Vector3d(front_x + b.sx / 2, y, 0.0);
  s->part_rpy = Eigen::Vector3d(0.0, 0.0, yaw);
}

std::string Describe(const char* what, const Box& b, size_t tasks, const std::string& more = "") {
  char text[256];
  std::snprintf(text, sizeof(text), "%s, %.3f x %.3f x %.3f m%s; %zu tasks.", what, b.sx, b.sy,
                b.sz, more.c_str(), tasks);
  return text;
}

}  // namespace

GeneratedScene BoxFaces(Draw& d) {
  GeneratedScene s;
  const Box b{d.Mm(0.3, 0.55), d.Mm(0.6, 1.2), d.Mm(0.6, 0.8)};
  AddBox(&s, b);
  const double z_hi = b.sz - 0.07;
  FrontHoles(&s, b, d.Int(2, 4), d.Int(4, 7), d.Coin(0.4), 0.4, z_hi);
  const int side = d.Coin(0.5) ? 1 : -1;
  SideHoles(&s, b, side, d.Int(2, 3), d.Int(3, 4), 0.4, z_hi);
  TopHoles(&s, b, d.Int(2, 3), d.Int(3, 7), d.Coin(0.4), 0.35);
  Place(&s, b, d.Mm(1.0, 1.3), d.Mm(-0.3, 0.3), d.Deg(-15, 15));
  s.description =
      Describe("Box on the floor, holes on the front, one side and the top", b, s.tasks_P.size());
  return s;
}

GeneratedScene BoxTop(Draw& d) {
  GeneratedScene s;
  const Box b{d.Mm(0.5, 0.9), d.Mm(0.8, 1.4), d.Mm(0.55, 0.75)};
  AddBox(&s, b);
  TopHoles(&s, b, d.Int(3, 5), d.Int(6, 9), d.Coin(0.4), d.Mm(0.3, 0.45));
  const double z = b.sz - d.Mm(0.08, 0.15);
  FrontHoles(&s, b, 1, d.Int(4, 8), false, z, z);
  Place(&s, b, d.Mm(1.0, 1.3), d.Mm(-0.3, 0.3), d.Deg(-15, 15));
  s.description = Describe(
      "Low wide box (a table-like part), holes on its top and one row on "
      "its front",
      b, s.tasks_P.size());
  return s;
}

GeneratedScene Obstacles(Draw& d) {
  GeneratedScene s;
  const Box b{d.Mm(0.3, 0.5), d.Mm(0.8, 1.4), d.Mm(0.8, 1.2)};
  AddBox(&s, b);
  FrontHoles(&s, b, d.Int(4, 5), d.Int(6, 10), d.Coin(0.4), 0.45, std::min(b.sz - 0.07, 1.15));
  Place(&s, b, d.Mm(1.0, 1.3), d.Mm(-0.3, 0.3), d.Deg(-10, 10));
  const Eigen::Isometry3d X_WP = s.X_WP();
  // Pillars and crates in front of the part (0.6–1.0 m before its face) or beside it, apart from
  // each other by 0.1 m, the part by 0.4 m and the robot's start by 0.8 m (footprints as squares
  // around their circumscribed circles).
  const int wanted = d.Int(2, 4);
  std::vector<std::pair<Eigen::Vector2d, double>> placed;  // centre (part frame), half side
  for (int tries = 0; tries < 200 && static_cast<int>(placed.size()) < wanted; ++tries) {
    const bool pillar = d.Coin(0.5);
    const Eigen::Vector3d size =
        pillar ? Eigen::Vector3d(d.Mm(0.12, 0.25), d.Mm(0.12, 0.25), d.Mm(1.2, 2.0))
               : Eigen::Vector3d(d.Mm(0.3, 0.5), d.Mm(0.3, 0.5), d.Mm(0.4, 0.8));
    const double half = size.head<2>().norm() / 2;  // any yaw
    Eigen::Vector2d c;
    if (d.Coin(0.5)) {  // in front
      c = {-b.sx / 2 - d.Mm(0.6, 1.0) - half, d.Uniform(-1, 1) * (b.sy / 2 + 0.4)};
    } else {  // beside
      const int side = d.Coin(0.5) ? 1 : -1;
      c = {d.Uniform(-b.sx / 2, b.sx / 2 + 0.3), side * (b.sy / 2 + d.Mm(0.4, 0.8) + half)};
    }
    const Eigen::Vector3d c_W = X_WP * Eigen::Vector3d(c.x(), c.y(), 0);
    bool ok = c_W.head<2>().norm() >= 0.8 + half;
    for (const auto& [other, other_half] : placed) {
      ok = ok && (c - other).cwiseAbs().maxCoeff() >= half + other_half + 0.1;
    }
    if (!ok) continue;
    placed.emplace_back(c, half);
    const std::string name = (pillar ? "pillar_" : "crate_") + std::to_string(placed.size());
    s.obstacles.push_back(
        BoxObstacle(name, size, Eigen::Vector3d(c.x(), c.y(), size.z() / 2), d.Deg(0, 89)));
  }
  ObstaclesToWorld(&s);
  s.description =
      Describe("Box with holes on its front face", b, s.tasks_P.size(),
               ", " + std::to_string(s.obstacles.size()) + " pillars and crates around it");
  return s;
}

GeneratedScene Wall(Draw& d) {
  GeneratedScene s;
  const Box b{d.Mm(0.3, 0.5), d.Mm(0.6, 1.0), d.Mm(0.75, 1.1)};
  AddBox(&s, b);
  const double z_hi = std::min(b.sz - 0.07, 1.15);
  FrontHoles(&s, b, d.Int(4, 5), d.Int(5, 8), d.Coin(0.4), 0.45, z_hi);
  const int wall_side = d.Coin(0.5) ? 1 : -1;
  SideHoles(&s, b, -wall_side, d.Int(2, 3), d.Int(2, 3), 0.45, z_hi);  // the face away from it
  const double gap = d.Mm(0.15, 0.5), height = d.Mm(1.4, 2.0);
  // The side wall runs from 0.6–0.9 m before the part's face to 1.2 m behind it (never reaching
  // the robot's start: the part is shifted toward the wall's side).
  const double x0 = -b.sx / 2 - d.Mm(0.6, 0.9), x1 = b.sx / 2 + 1.2;
  const double wall_y = wall_side * (b.sy / 2 + gap + 0.05);
  s.obstacles.push_back(BoxObstacle("side_wall", Eigen::Vector3d(x1 - x0, 0.1, height),
                                    Eigen::Vector3d((x0 + x1) / 2, wall_y, height / 2)));
  const bool back_wall = d.Coin(0.5);
  if (back_wall) {
    // Behind the part, from the side wall across to 1.2 m past the part's other side.
    const double bx = b.sx / 2 + d.Mm(0.05, 0.3) + 0.05;
    const double y_in = wall_y - wall_side * 0.05, y_out = -wall_side * (b.sy / 2 + 1.2);
    s.obstacles.push_back(BoxObstacle("back_wall",
                                      Eigen::Vector3d(0.1, std::abs(y_in - y_out), height),
                                      Eigen::Vector3d(bx, (y_in + y_out) / 2, height / 2)));
  }
  Place(&s, b, d.Mm(1.0, 1.3), wall_side * d.Mm(0.0, 0.3), d.Deg(-10, 10));
  ObstaclesToWorld(&s);
  char more[96];
  std::snprintf(more, sizeof(more), ", %.3f m from a side wall%s", gap,
                back_wall ? " with a back wall" : "");
  s.description = Describe("Box with holes on its front and one side", b, s.tasks_P.size(), more);
  return s;
}

}  // namespace manitour::scene::zoo
