#pragma once
/// @file
/// Outputs are never half-written: they are written to a temporary name beside the target and renamed
/// over it once complete.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace manitour {

/// Writes `contents` to `path` atomically (temporary file + rename). Creates parent folders.
/// @throws InputError naming the path when it cannot be written.
void WriteFileAtomic(const std::filesystem::path& path, const std::string& contents);

/// Calls `write` with a stream to a temporary file, then renames it to `path`. If `write` throws,
/// the temporary file is removed and the exception propagates; `path` is untouched.
void WriteFileAtomic(const std::filesystem::path& path,
                     const std::function<void(std::ostream&)>& write);

/// Reads a whole file. @throws InputError naming the path when it cannot be read.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace manitour
