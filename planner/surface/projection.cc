#include "planner/surface/projection.h"

#include <limits>

#include "planner/common/demand.h"
#include "planner/common/error.h"

namespace manitour::surface {

ProjectionMethod ProjectionMethodFromString(const std::string& name, const std::string& field) {
  if (name == "closest-point") return ProjectionMethod::kClosestSurfacePoint;
  if (name == "nearest-vertex") return ProjectionMethod::kNearestVertex;
  throw InputError(field + ": expected 'closest-point' or 'nearest-vertex', found '" + name + "'");
}

const char* ToString(ProjectionMethod method) {
  return method == ProjectionMethod::kClosestSurfacePoint ? "closest-point" : "nearest-vertex";
}

Projection ProjectTask(const Bvh& bvh, const tasks::Task& centroid,
                       const ProjectionOptions& options) {
  Projection out;
  const TriangleMesh& mesh = bvh.mesh();
  Eigen::Vector3d point, normal;
  if (options.method == ProjectionMethod::kClosestSurfacePoint) {
    const SurfacePoint sp = bvh.Closest(centroid.p);
    point = sp.point;
    normal = sp.normal;
    out.triangle = sp.triangle;
  } else {
    double best = std::numeric_limits<double>::infinity();
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
      const double d2 = (mesh.vertices[v] - centroid.p).squaredNorm();
      if (d2 < best) {
        best = d2;
        out.vertex = static_cast<int>(v);
      }
    }
    MANITOUR_DEMAND(out.vertex >= 0);
    point = mesh.vertices[out.vertex];
    // Only the chosen vertex's normal is needed: sum the faces around it.
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (const auto& f : mesh.triangles) {
      if (f[0] == out.vertex || f[1] == out.vertex || f[2] == out.vertex) {
        n += (mesh.vertices[f[1]] - mesh.vertices[f[0]])
                 .cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]);
      }
    }
    normal = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
  }
  if (normal.squaredNorm() == 0.0) {
    // Degenerate geometry: fall back on the thesis's direction, centroid → projection, or keep
    // the centroid's own axis.
    const Eigen::Vector3d d = point - centroid.p;
    normal =
        d.norm() > 1e-12 ? Eigen::Vector3d(-d.normalized()) : Eigen::Vector3d(-centroid.Axis());
  }
  out.outward_normal = normal;
  out.moved_m = (point - centroid.p).norm();
  out.task.name = centroid.name;
  out.task.p = point;
  const Eigen::Vector3d approach = -normal;  // into the part
  out.task.q = options.frame == ProjectionFrame::kGramSchmidt
                   ? tasks::FrameFromAxis(approach)
                   : tasks::AlignAxis(centroid.q, approach);
  return out;
}

}  // namespace manitour::surface
