#pragma once
/// @file
/// Bad input from a user (a file, a field, an option) is reported by throwing InputError. Its
/// message is one line that names the file, line or field at fault and says what was expected and
/// what was found. Only tools/ and tests catch it; the command prints `manitour: error: <what()>`
/// and exits 2.

#include <stdexcept>
#include <string>

namespace manitour {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// "FILE:LINE: message" (LINE omitted when 0).
std::string AtLine(const std::string& file, int line, const std::string& message);

}  // namespace manitour
