#pragma once
/// @file
/// Checks on a mesh file before it is handed to assimp: a regular file of at most MaxInputBytes()
/// (common/atomic_file.h), and element counts in PLY and OFF headers that the file's size can hold.
/// assimp trusts those counts: a 1 KB PLY declaring 10¹¹ vertices would loop for hours.

#include <cstddef>
#include <filesystem>
#include <string>

namespace manitour::surface {

/// Default most triangles a mesh file may hold: 2 million. A part of 1.3 million triangles takes
/// ~25 s and ~1.1 GB to plan with (its convex pieces and surface index); ten million would take
/// minutes and ~9 GB.
inline constexpr size_t kDefaultMaxMeshTriangles = 2000000;
/// The most triangles a mesh file may hold: the environment variable MANITOUR_MAX_TRIANGLES when
/// set to a positive integer, else kDefaultMaxMeshTriangles.
size_t MaxMeshTriangles();
/// @throws InputError naming `name`, the limit and how to raise it when `triangles` is over it.
void CheckTriangleCount(unsigned long long triangles, const std::string& name);

/// @throws InputError naming the file when it is not a regular file, too large, or its header
///   declares more elements than `file_size` bytes can hold or more faces than MaxMeshTriangles()
///   (a binary STL's triangle count, a PLY's or an OFF's faces; other formats are counted once
///   read, by the loaders).
void CheckMeshFile(const std::filesystem::path& path);

/// The header check alone, on the first bytes of a file of `file_size` bytes (for tests and
/// fuzzing).
/// @throws InputError naming `name`.
void CheckMeshHeader(const std::string& head, size_t file_size, const std::string& name);

}  // namespace manitour::surface
