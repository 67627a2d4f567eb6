#include "planner/common/error.h"

#include <cstdio>
#include <cstdlib>

#include "planner/common/demand.h"

namespace manitour {

std::string AtLine(const std::string& file, int line, const std::string& message) {
  if (line <= 0) return file + ": " + message;
  return file + ":" + std::to_string(line) + ": " + message;
}

namespace internal {
void DemandFailed(const char* condition, const char* file, int line, const char* message) {
  std::fprintf(stderr, "manitour: internal error: %s:%d: demand failed: %s%s%s\n", file, line,
               condition, (message && *message) ? ": " : "", message ? message : "");
  std::fflush(stderr);
  std::abort();
}
}  // namespace internal

}  // namespace manitour
