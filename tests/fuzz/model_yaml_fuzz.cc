// Robot metadata (tiago.yaml) and disabled collision pairs (tiago.collision.yaml),
// planner/robot/model_info.h: the first byte picks the format.
#include "planner/common/error.h"
#include "planner/robot/model_info.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text = manitour::fuzz::Text(data + 1, size - 1);
  try {
    if (data[0] & 1) {
      manitour::robot::LoadModelInfo(manitour::fuzz::ScratchFile("robot.yaml", text));
    } else {
      manitour::robot::ParseDisabledCollisions(text, "fuzz.collision.yaml");
    }
  } catch (const manitour::InputError&) {
  }
  return 0;
}
