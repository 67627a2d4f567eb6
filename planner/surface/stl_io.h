#pragma once
/// @file
/// STL writer (binary, the format MuJoCo 2.2.2 accepts, and ASCII for tests and humans).
/// Reading goes through LoadMesh (assimp).

#include <filesystem>
#include <string>

#include "planner/surface/mesh.h"

namespace manitour::surface {

/// Binary STL bytes: 80-byte header (starting with `header`, padded with spaces, never "solid"
/// at the start), uint32 triangle count, then per triangle the face normal, 3 vertices (float32,
/// little-endian) and a zero attribute word.
std::string FormatStlBinary(const TriangleMesh& mesh, const std::string& header = "manitour");
/// ASCII STL text (`solid name … endsolid name`).
std::string FormatStlAscii(const TriangleMesh& mesh, const std::string& name = "manitour");

/// Writes FormatStlBinary atomically. @throws InputError when the file cannot be written.
void WriteStlBinary(const std::filesystem::path& path, const TriangleMesh& mesh);
/// Writes FormatStlAscii atomically. @throws InputError when the file cannot be written.
void WriteStlAscii(const std::filesystem::path& path, const TriangleMesh& mesh);

}  // namespace manitour::surface
