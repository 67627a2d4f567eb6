// plan.json (planner/plan/plan_io.h), the replay's input: any text gives a Plan or an InputError,
// within bounded memory and time (the motion budget).
#include "planner/common/error.h"
#include "planner/plan/json_fields.h"
#include "planner/plan/plan_io.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = manitour::fuzz::Text(data, size);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    manitour::plan::internal::JsonSyntaxError(e, text);
    return 0;
  } catch (const nlohmann::json::exception& e) {  // e.g. a number beyond a double
    manitour::plan::internal::JsonParserError(e);
    return 0;
  }
  try {
    const manitour::plan::Plan plan = manitour::plan::PlanFromJson(j, "fuzz/plan.json");
    manitour::plan::PlanToJson(plan);
  } catch (const manitour::InputError&) {
  }
  return 0;
}
