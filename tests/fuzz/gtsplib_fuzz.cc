// GTSP-LIB instances and tour files (planner/gtsp/gtsplib.h); a parsed instance is also written
// back and read again, which must give the same sizes.
#include <cstdlib>

#include "planner/common/error.h"
#include "planner/gtsp/gtsplib.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text = manitour::fuzz::Text(data + 1, size - 1);
  try {
    if (data[0] & 1) {
      manitour::gtsp::ReadTourFile(manitour::fuzz::ScratchFile("tour.txt", text).string());
      return 0;
    }
    manitour::gtsp::GtspLibOptions options;
    options.max_dense_vertices = 200;
    const manitour::gtsp::Instance instance =
        manitour::gtsp::ParseGtspLib(text, "fuzz.gtsp", options);
    if (instance.dense() && instance.num_vertices() <= 200) {
      const manitour::gtsp::Instance again = manitour::gtsp::ParseGtspLib(
          manitour::gtsp::FormatGtspLib(instance, "again"), "again.gtsp");
      if (again.num_vertices() != instance.num_vertices() ||
          again.num_clusters() != instance.num_clusters()) {
        std::abort();
      }
    }
  } catch (const manitour::InputError&) {
  }
  return 0;
}
