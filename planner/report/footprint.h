#pragma once
/// @file
/// Geometry for the report's drawings: the convex hull of points on the floor (the footprint of
/// the part and of each obstacle in the top view), a shape's points in the world, and a mesh
/// simplified by vertex clustering for the 3D view.

#include <Eigen/Core>
#include <vector>

#include "planner/report/report_inputs.h"

namespace manitour::report {

/// Counter-clockwise convex hull (Andrew's monotone chain); fewer than 3 distinct points come
/// back as they are (deduplicated).
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points);

/// Points on the surface of a static shape in the world: mesh vertices, box corners, rings of
/// cylinders and capsules, a sphere's equator. `meshes` holds the shape's mesh.
std::vector<Eigen::Vector3d> WorldPoints(const Shape& shape, const std::vector<Mesh>& meshes);

/// The footprint (x, y) of a static shape: the convex hull of its points projected on the floor.
std::vector<Eigen::Vector2d> Footprint(const Shape& shape, const std::vector<Mesh>& meshes);

/// `mesh` with at most about `max_triangles` triangles: vertices are merged on a grid whose cell
/// shrinks until the count fits, degenerate and repeated triangles dropped. A mesh within the
/// budget comes back unchanged.
Mesh SimplifyMesh(const Mesh& mesh, size_t max_triangles);

}  // namespace manitour::report
