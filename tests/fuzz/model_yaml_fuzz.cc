// Robot metadata (tiago.yaml), disabled collision pairs (tiago.collision.yaml),
// planner/robot/model_info.h, and C-space metric calibration files (planner/plan/calibration.h):
// the first byte picks the format (odd: metadata; else bit 1: calibration; else disabled pairs).
#include "planner/common/error.h"
#include "planner/plan/calibration.h"
#include "planner/robot/model_info.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text = manitour::fuzz::Text(data + 1, size - 1);
  try {
    if (data[0] & 1) {
      manitour::robot::LoadModelInfo(manitour::fuzz::ScratchFile("robot.yaml", text));
    } else if (data[0] & 2) {
      manitour::plan::CspaceMetricOptions options;
      manitour::plan::ParseCalibration(text, "fuzz.calibration.yaml", &options);
    } else {
      manitour::robot::ParseDisabledCollisions(text, "fuzz.collision.yaml");
    }
  } catch (const manitour::InputError&) {
  }
  return 0;
}
