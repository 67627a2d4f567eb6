#pragma once
/// @file
/// Progress of long stages on stderr, only when stderr is a terminal (so logs and --json stay
/// clean).

#include <chrono>
#include <cstddef>
#include <string>

namespace manitour {

class Progress {
 public:
  /// `label` names the stage; `total` is the number of steps (0 if unknown).
  Progress(std::string label, std::size_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Reports that `done` steps are complete (rate-limited to ~10 updates a second).
  void Update(std::size_t done);
  /// Ends the line.
  void Finish();

  /// Forces progress on or off (default: on iff stderr is a terminal).
  static void SetEnabled(bool enabled);

 private:
  std::string label_;
  std::size_t total_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace manitour
