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
#include <stdexcept>
#include <string>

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

/// The signal that set InterruptFlag() (SIGINT or SIGTERM), 0 when none did.
int InterruptSignal();

/// The exit status of a command stopped by InterruptSignal(): 128 + the signal (130 for SIGINT,
/// 143 for SIGTERM; 130 when the flag was set without a signal).
int InterruptExitCode();

/// "SIGINT", "SIGTERM" (or "interrupt" when the flag was set without a signal).
std::string InterruptName();

/// Thrown by a computation that cannot return a useful partial result (a replay, a metric
/// validation) when its StopCondition fires: it unwinds without writing the outputs it had not
/// written yet (outputs are written atomically, so each is complete or absent). The command
/// prints one line and exits InterruptExitCode().
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& where)
      : std::runtime_error("interrupted during " + where) {}
};

/// Installs a SIGINT/SIGTERM handler that sets InterruptFlag() (a second signal restores the
/// default action and re-raises it, so a second Ctrl-C kills the process at once).
void InstallInterruptHandler();

}  // namespace manitour
