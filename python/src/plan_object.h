#pragma once
// The Python `Plan`: a plan::Plan (what plan.json holds) and, when it was planned in this process,
// the Scene it came from (so that replay() needs no reload).
#include <memory>

#include "planner/plan/plan.h"
#include "scene_object.h"

namespace manitour::python {

struct PyPlan {
  std::shared_ptr<const plan::Plan> plan;
  std::shared_ptr<PyScene> scene;  ///< may be null (a plan read from a file)
};

}  // namespace manitour::python
