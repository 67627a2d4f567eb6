#pragma once
// Fuzz support: the input as text, and a scratch file for parsers that read a path (in /dev/shm
// when it exists, one per process, so parallel jobs do not share it).
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace manitour::fuzz {

inline std::string Text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Writes `bytes` to a per-process scratch file named `name` and returns its path.
inline std::filesystem::path ScratchFile(const std::string& name, const std::string& bytes) {
  const std::filesystem::path dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
  const std::filesystem::path path =
      dir / ("manitour_fuzz_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

}  // namespace manitour::fuzz
