#pragma once
/// @file
/// Closed triangle meshes of simple shapes (outward normals), for tests, benchmarks and the scene
/// generator.

#include <Eigen/Core>

#include "planner/surface/mesh.h"

namespace manitour::surface {

/// Axis-aligned box centred at the origin with full side lengths `size` (m), 12 triangles.
TriangleMesh MakeBox(const Eigen::Vector3d& size);

/// UV sphere of `radius` (m) centred at the origin: `slices` ≥ 3 around z, `stacks` ≥ 2 from pole
/// to pole; 2·slices·(stacks − 1) triangles. Vertices lie exactly on the sphere.
TriangleMesh MakeUvSphere(double radius, int slices, int stacks);

}  // namespace manitour::surface
