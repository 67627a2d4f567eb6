#pragma once
/// @file
/// Small string helpers shared by the readers and the commands.

#include <algorithm>
#include <cctype>
#include <string>

namespace manitour {

/// `text` with its letters in lower case, byte by byte (std::tolower: ASCII in the C locale).
inline std::string ToLower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

}  // namespace manitour
