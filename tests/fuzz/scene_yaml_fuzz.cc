// Scene YAML (planner/scene/scene.h): any text gives a Scene or an InputError.
#include "planner/common/error.h"
#include "planner/scene/scene.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    manitour::scene::ParseScene(manitour::fuzz::Text(data, size), "fuzz/scene.yaml");
  } catch (const manitour::InputError&) {
  }
  return 0;
}
