#pragma once
/// @file
/// Meshes for MuJoCo 2.2.2, which reads only binary STL and OBJ: any format assimp reads is
/// converted to binary STL bytes (all meshes of the file, node transforms applied, triangulated).
/// A COLLADA file's `<up_axis>` is ignored: its coordinates are used as authored (robot
/// descriptions are Z up, as ROS frames are), where assimp would turn a Z_UP file onto Y up.

#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace manitour::sim {

/// The most triangles MuJoCo 2.2.2 reads from one STL file ("number of faces should be between 1
/// and 200000").
inline constexpr uint32_t kMujocoMaxStlTriangles = 200000;

/// Loads `path` with assimp and returns a binary STL (80-byte header, triangle count, triangles)
/// with every vertex multiplied component-wise by `scale`. A mesh of more than
/// kMujocoMaxStlTriangles triangles is returned as a vertex-clustered copy within that count
/// (sim/mesh_simplify.h), with a warning on stderr naming the file and how far vertices moved:
/// MuJoCo draws it, and collides with its hull when it is convex (a concave part collides through
/// convex pieces of the full mesh, sim/scene.h).
/// @throws InputError naming the file when assimp cannot read it or it has no triangles.
std::string MeshFileToBinaryStl(const std::string& path,
                                const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// Axis-aligned bounds of a binary STL produced by MeshFileToBinaryStl (min, max), in its frame.
void BinaryStlBounds(const std::string& stl, Eigen::Vector3d* lo, Eigen::Vector3d* hi);

}  // namespace manitour::sim
