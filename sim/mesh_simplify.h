#pragma once
/// @file
/// Coarse copies of heavy visual meshes for fast frames (issue 11: a vendor's visual meshes made a
/// fast 640×480 frame 4× dearer than the primitive model). Vertex clustering (Rossignac & Borrel
/// 1993): the mesh's bounding box is cut into cubic cells, every vertex moves to the mean of its
/// cell's vertices, and triangles whose corners fall into fewer than three cells vanish. The grid
/// is coarsened until the mesh has at most the requested number of triangles. Deterministic.

#include <cstdint>
#include <string>

namespace manitour::sim {

/// A binary STL with at most `max_triangles` triangles (>= 4) made from `stl` by vertex clustering;
/// `stl` itself when it has no more (or when clustering would leave fewer than 4). Triangle normals
/// are recomputed, duplicates and degenerate triangles dropped.
/// `cell_m`, when given, receives the clustering cell's side (vertices moved by at most its
/// diagonal), or 0 when `stl` was returned as it is.
std::string SimplifyBinaryStl(const std::string& stl, uint32_t max_triangles,
                              double* cell_m = nullptr);

}  // namespace manitour::sim
