#pragma once
/// @file
/// Internal invariants that are always checked (Drake's DRAKE_DEMAND). A failed demand is a bug in
/// manitour, never a user error: it prints the condition and its place, then aborts.

namespace manitour::internal {
[[noreturn]] void DemandFailed(const char* condition, const char* file, int line,
                               const char* message);
}  // namespace manitour::internal

#define MANITOUR_DEMAND(condition)                                            \
  do {                                                                        \
    if (!(condition)) {                                                       \
      ::manitour::internal::DemandFailed(#condition, __FILE__, __LINE__, ""); \
    }                                                                         \
  } while (0)

#define MANITOUR_DEMAND_MSG(condition, message)                                      \
  do {                                                                               \
    if (!(condition)) {                                                              \
      ::manitour::internal::DemandFailed(#condition, __FILE__, __LINE__, (message)); \
    }                                                                                \
  } while (0)
