#pragma once
// A test mesh: a closed section of a thick vertical cylinder wall (a barrel seen from inside is
// concave), outward normals.

#include <cmath>

#include "planner/surface/mesh.h"

namespace manitour::testing {

// A closed shell: the part of a thick vertical cylinder wall between angles a0 and a0 + span.
inline surface::TriangleMesh ShellMesh(double r_in, double r_out, double height, double a0,
                                       double span, int n) {
  surface::TriangleMesh m;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + span * i / n;
    for (double r : {r_in, r_out}) {
      for (double z : {0.0, height}) {
        m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
      }
    }
  }
  // Vertex (i, ring k: 0 inner, 1 outer, level l: 0 bottom, 1 top) = 4 i + 2 k + l.
  auto v = [](int i, int k, int l) { return 4 * i + 2 * k + l; };
  auto quad = [&](int a, int b, int c, int d) {  // a b c d counter-clockwise from outside
    m.triangles.emplace_back(a, b, c);
    m.triangles.emplace_back(a, c, d);
  };
  for (int i = 0; i < n; ++i) {
    quad(v(i, 1, 0), v(i + 1, 1, 0), v(i + 1, 1, 1), v(i, 1, 1));  // outer
    quad(v(i + 1, 0, 0), v(i, 0, 0), v(i, 0, 1), v(i + 1, 0, 1));  // inner
    quad(v(i, 0, 1), v(i, 1, 1), v(i + 1, 1, 1), v(i + 1, 0, 1));  // top
    quad(v(i + 1, 0, 0), v(i + 1, 1, 0), v(i, 1, 0), v(i, 0, 0));  // bottom
  }
  quad(v(0, 0, 0), v(0, 1, 0), v(0, 1, 1), v(0, 0, 1));  // end at a0
  quad(v(n, 1, 0), v(n, 0, 0), v(n, 0, 1), v(n, 1, 1));  // end at a0 + span
  surface::OrientOutward(m);
  return m;
}

}  // namespace manitour::testing
