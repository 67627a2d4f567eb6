#pragma once
/// @file
/// A small PNG writer (8-bit RGB, no dependency): the image data is stored in uncompressed deflate
/// blocks, so files are about width × height × 3 bytes; any PNG reader opens them.

#include <cstdint>
#include <string>
#include <vector>

namespace manitour::sim {

/// PNG bytes of an RGB image (`rgb` has width × height × 3 bytes). With `bottom_up`, the first row
/// of `rgb` is the bottom of the image (OpenGL's order, as mjr_readPixels returns it).
std::string EncodePng(int width, int height, const std::vector<uint8_t>& rgb, bool bottom_up);

/// Writes EncodePng(…) to `path` atomically. @throws InputError naming the path.
void WritePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb,
              bool bottom_up);

}  // namespace manitour::sim
