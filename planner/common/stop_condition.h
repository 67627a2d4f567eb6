#pragma once
/// @file
/// When a long computation (a GTSP solve, a plan) should return early with the best result it has:
/// a deadline, a flag another thread or a signal handler sets, a caller's callback, or any of them.
/// (OMPL's `PlannerTerminationCondition`.) A default-constructed condition never fires. Cheap to
/// copy and to evaluate (the callback, when there is one, is the only indirect call).

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>

namespace manitour {

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never fires.
  StopCondition() = default;

  /// Fires `seconds` (≥ 0) from now.
  static StopCondition After(double seconds);
  /// Fires once `*flag` is true (the flag must outlive every copy of the condition).
  static StopCondition OnFlag(const std::atomic<bool>* flag);
  /// Fires once `callback()` returns true (called from the computing thread).
  static StopCondition OnCallback(std::function<bool()> callback);
  /// Fires when the process got SIGINT or SIGTERM after InstallInterruptHandler().
  static StopCondition OnInterrupt();

  /// This condition or `other` (whichever fires first).
  StopCondition operator|(const StopCondition& other) const;

  /// True once the computation should stop.
  bool operator()() const;

  /// True when the condition can never fire (the default).
  bool never() const { return !deadline_ && flag_ == nullptr && !callback_ && !other_; }

 private:
  std::optional<Clock::time_point> deadline_;
  const std::atomic<bool>* flag_ = nullptr;
  std::function<bool()> callback_;
  std::shared_ptr<const StopCondition> other_;
};

/// The process-wide interrupt flag that InstallInterruptHandler()'s handler sets.
std::atomic<bool>& InterruptFlag();

/// Installs a SIGINT/SIGTERM handler that sets InterruptFlag() (a second signal restores the
/// default action and re-raises it, so a second Ctrl-C kills the process at once).
void InstallInterruptHandler();

}  // namespace manitour
