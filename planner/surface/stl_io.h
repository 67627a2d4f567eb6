#pragma once
/// @file
/// STL writer (binary, the format MuJoCo 2.2.2 accepts, and ASCII for tests and humans): the one
/// binary-STL writer of manitour (the scene generators' parts, the simulator's MuJoCo meshes).
/// Reading any mesh format goes through LoadMesh (assimp); ReadStlBinary reads a binary STL back
/// exactly as written (tests, fuzzing).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "planner/surface/mesh.h"

namespace manitour::surface {

/// Binary STL bytes: an 80-byte header (`header` cut to 80 bytes and padded with zero bytes; a
/// leading "solid" becomes "Solid", so that readers do not take the file for ASCII STL), the
/// uint32 triangle count, then per triangle the face normal (FaceNormal, zero for a degenerate
/// triangle), the 3 vertices (float32, little-endian) and a zero attribute word.
std::string FormatStlBinary(const TriangleMesh& mesh, const std::string& header = "manitour");
/// The first 84 bytes of a binary STL: `header` as FormatStlBinary writes it, then `count`.
std::string StlBinaryHeader(const std::string& header, uint32_t count);
/// Appends one 50-byte triangle record of a binary STL: `normal`, the vertices a, b, c
/// (float32, little-endian) and a zero attribute word. For triangles kept in float.
void AppendStlTriangle(std::string* out, const Eigen::Vector3f& normal, const Eigen::Vector3f& a,
                       const Eigen::Vector3f& b, const Eigen::Vector3f& c);

/// ASCII STL text (`solid name … endsolid name`).
std::string FormatStlAscii(const TriangleMesh& mesh, const std::string& name = "manitour");

/// Writes FormatStlBinary atomically. @throws InputError when the file cannot be written.
void WriteStlBinary(const std::filesystem::path& path, const TriangleMesh& mesh,
                    const std::string& header = "manitour");
/// A triangle of a binary STL: its three corners as stored (float32).
using StlTriangle = std::array<Eigen::Vector3f, 3>;

/// The triangle count of binary STL bytes. @pre `bytes` holds 84 + 50·count bytes or more, as
/// FormatStlBinary writes them (MANITOUR_DEMAND).
uint32_t StlBinaryTriangleCount(const std::string& bytes);
/// The triangles of binary STL bytes, corners as stored. @pre as StlBinaryTriangleCount.
std::vector<StlTriangle> StlBinaryTriangles(const std::string& bytes);

/// Reads a binary STL; vertices with bit-identical coordinates are merged, so a closed mesh comes
/// back closed. @throws InputError naming the file when it is not a well-formed binary STL (size
/// must be 84 + 50·count bytes).
TriangleMesh ReadStlBinary(const std::filesystem::path& path);

/// Writes FormatStlAscii atomically. @throws InputError when the file cannot be written.
void WriteStlAscii(const std::filesystem::path& path, const TriangleMesh& mesh);

}  // namespace manitour::surface
