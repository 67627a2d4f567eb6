// Tasks files (planner/tasks/task_io.h): the first byte picks CSV or YAML.
#include "planner/common/error.h"
#include "planner/tasks/task_io.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text = manitour::fuzz::Text(data + 1, size - 1);
  try {
    if (data[0] & 1) {
      manitour::tasks::ParseTasksYaml(text, "fuzz/tasks.yaml");
    } else {
      manitour::tasks::ParseTasksCsv(text, "fuzz/tasks.csv");
    }
  } catch (const manitour::InputError&) {
  }
  return 0;
}
