#pragma once
/// @file
/// Checks on a mesh file before it is handed to assimp: a regular file of at most MaxInputBytes()
/// (common/atomic_file.h), and element counts in PLY and OFF headers that the file's size can hold.
/// assimp trusts those counts: a 1 KB PLY declaring 10¹¹ vertices would loop for hours.

#include <cstddef>
#include <filesystem>
#include <string>

namespace manitour::surface {

/// @throws InputError naming the file when it is not a regular file, too large, or its header
///   declares more elements than `file_size` bytes can hold.
void CheckMeshFile(const std::filesystem::path& path);

/// The header check alone, on the first bytes of a file of `file_size` bytes (for tests and
/// fuzzing).
/// @throws InputError naming `name`.
void CheckMeshHeader(const std::string& head, size_t file_size, const std::string& name);

}  // namespace manitour::surface
