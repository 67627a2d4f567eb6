#pragma once
/// @file
/// Outputs are never half-written: they are written to a temporary name beside the target and
/// renamed over it once complete.

#include <cstddef>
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

/// Default largest input file ReadFile accepts (bytes): 1 GiB.
inline constexpr size_t kDefaultMaxInputBytes = size_t{1} << 30;
/// The largest input file ReadFile accepts: the environment variable MANITOUR_MAX_INPUT_MB (MiB)
/// when set to a positive integer, else kDefaultMaxInputBytes.
size_t MaxInputBytes();

/// The environment variable `name` as a positive integer below 2⁴⁰, or 0 when it is unset, empty or
/// anything else (the limits' overrides: MANITOUR_MAX_INPUT_MB, MANITOUR_MAX_TRIANGLES).
size_t PositiveFromEnvironment(const char* name);

/// Reads a whole regular file of at most MaxInputBytes(). @throws InputError naming the path when
/// it cannot be opened or read, is a folder, a device, a pipe or a socket, or is too large.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace manitour
