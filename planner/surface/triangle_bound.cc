#include "planner/surface/triangle_bound.h"

#include <limits>

namespace manitour::surface::internal {
namespace {

constexpr double kFloatUnit = 0.5 * std::numeric_limits<float>::epsilon();  // 2^-24
// Relative rounding allowed for the double arithmetic of the build and the query's p − origin.
constexpr double kDoubleSlack = 1e-15;

Eigen::Vector3d RoundedToFloat(const Eigen::Vector3d& x) {
  return {static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z())};
}

float Up(double x) {
  return std::nextafter(static_cast<float>(x), std::numeric_limits<float>::infinity());
}

}  // namespace

void TriangleBounds::Add(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c) {
  TrianglePlanes t{};  // all zero: the trivial bound
  const Eigen::Vector3d v[3] = {a - origin_, b - origin_, c - origin_};
  Eigen::Vector3d n = (b - a).cross(c - a);
  const double len = n.norm();
  if (!(len > 0.0) || !std::isfinite(len)) {
    planes_.push_back(t);
    return;
  }
  n /= len;
  double scale = 0.0, slack = 0.0;
  for (int k = 0; k < 3; ++k) {
    scale = std::max(scale, v[k].lpNorm<1>() + (v[(k + 1) % 3] - v[k]).lpNorm<1>());
    slack += kDoubleSlack * v[k].lpNorm<1>();
  }

  // Plane 0: the rounded normal, offset to the middle of the vertices' projections; the vertices
  // lie within `slab` of it.
  const Eigen::Vector3d w0 = RoundedToFloat(n);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& x : v) {
    lo = std::min(lo, w0.dot(x));
    hi = std::max(hi, w0.dot(x));
  }
  const float o0 = static_cast<float>(0.5 * (lo + hi));
  const double slab = std::max(hi - o0, o0 - lo) + slack;
  // Thin enough for float rounding alone (a few ulp of the coordinates); otherwise no bound.
  if (!(slab <= std::ldexp(scale, -18))) {
    planes_.push_back(t);
    return;
  }
  for (int i = 0; i < 3; ++i) t.w[i][0] = static_cast<float>(w0[i]);
  t.o[0] = o0;

  // Planes 1–3: outward edge normals, offset so that every vertex lies on the inner side.
  TrianglePlanes with_edges = t;
  bool edges_ok = true;
  for (int k = 0; k < 3 && edges_ok; ++k) {
    Eigen::Vector3d m = (v[(k + 1) % 3] - v[k]).cross(n);
    const double m_len = m.norm();
    if (!(m_len > 0.0)) {
      edges_ok = false;
      break;
    }
    const Eigen::Vector3d wk = RoundedToFloat(m / m_len);
    const double sigma = std::abs(wk.dot(w0)) / (wk.norm() * w0.norm());
    if (!(sigma <= kSigma)) {
      edges_ok = false;
      break;
    }
    double offset = -std::numeric_limits<double>::infinity();
    for (const auto& x : v) offset = std::max(offset, wk.dot(x));
    for (int i = 0; i < 3; ++i) with_edges.w[i][k + 1] = static_cast<float>(wk[i]);
    with_edges.o[k + 1] = Up(offset + slack);
  }
  if (edges_ok) t = with_edges;
  for (const float o : t.o) offset_max_ = std::max(offset_max_, static_cast<double>(std::abs(o)));
  slab_max_ = std::max(slab_max_, slab);
  planes_.push_back(t);
}

TriangleBounds::Query TriangleBounds::MakeQuery(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d q = p - origin_;
  Query out;
  for (int i = 0; i < 3; ++i) out.q[i] = static_cast<float>(q[i]);
  const Eigen::Vector3d qf(out.q[0], out.q[1], out.q[2]);
  out.round_m = (q - qf).norm() + kDoubleSlack * q.lpNorm<1>();
  // The float dot product w·q − o errs by at most ~4 ulp of Σ|w_i q_i| + |o| (|w_i| ≤ 1); twice
  // that, plus the query's own rounding (twice, for |w| slightly above 1).
  const double eps = 2.0 * out.round_m + 8.0 * kFloatUnit * (qf.lpNorm<1>() + offset_max_);
  out.eps_plane = Up(eps + slab_max_);
  out.eps_edge = Up(eps);
  return out;
}

}  // namespace manitour::surface::internal
