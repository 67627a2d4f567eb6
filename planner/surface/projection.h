#pragma once
/// @file
/// Fictitious tasks on the part (thesis §7.1–7.2): ISODATA's centroids need not lie on the surface
/// (they can be inside the part, where every configuration reaching them collides). A centroid is
/// moved onto the surface and oriented along the surface normal there, pointing INTO the part
/// (task X = −outward normal), which is how real tasks are oriented.

#include <string>

#include "planner/surface/bvh.h"
#include "planner/tasks/task.h"

namespace manitour::surface {

enum class ProjectionMethod {
  kClosestSurfacePoint,  ///< the exact closest point of the surface, its face normal (default)
  kNearestVertex,        ///< the thesis's §7.1: the closest mesh vertex, its area-weighted normal
};

enum class ProjectionFrame {
  kGramSchmidt,  ///< §7.2.2: Gram–Schmidt of {d, (0,1,0), (0,0,1)}, det = +1 (default)
  kKeepRoll,     ///< the centroid's frame turned by the smallest rotation that puts X on d
};

/// "closest-point" / "nearest-vertex"; @throws InputError naming `field` otherwise.
ProjectionMethod ProjectionMethodFromString(const std::string& name,
                                            const std::string& field = "projection.method");
const char* ToString(ProjectionMethod method);

struct ProjectionOptions {
  ProjectionMethod method = ProjectionMethod::kClosestSurfacePoint;
  ProjectionFrame frame = ProjectionFrame::kGramSchmidt;
};

struct Projection {
  tasks::Task task;      ///< the fictitious task on the surface (name of the centroid)
  int triangle = -1;     ///< triangle it lies on (kClosestSurfacePoint), or -1
  int vertex = -1;       ///< vertex it lies on (kNearestVertex), or -1
  double moved_m = 0.0;  ///< distance from the centroid to its projection (m)
  Eigen::Vector3d outward_normal = Eigen::Vector3d::Zero();  ///< unit, at the projection
};

/// Projects `centroid` onto the surface of `bvh`'s mesh (mesh and task in the same frame).
/// The nearest-vertex method scans all vertices (O(V)), as the thesis did.
Projection ProjectTask(const Bvh& bvh, const tasks::Task& centroid,
                       const ProjectionOptions& options = {});

}  // namespace manitour::surface
