#pragma once
// The Python `Scene`: a loaded scene file (robot model, MuJoCo scene and collision checker, part
// surface, tasks in the world frame) shared by every object made from it, plus the scene
// description whose planner parameters the plans use (which `Scene.with_overrides` may change
// without rebuilding the geometry).
#include <memory>
#include <string>

#include "planner/plan/planner.h"
#include "planner/scene/scene.h"
#include "sim/scene_setup.h"

namespace manitour::python {

struct PyScene {
  std::shared_ptr<sim::SceneSetup> setup;
  std::string file;            ///< the path as given (recorded in plan.json as "scene")
  scene::Scene spec;           ///< the scene description (with overrides applied)
  std::string overrides_text;  ///< "key=value, …" of the overrides, for repr
  std::string yaml_text;       ///< the scene file's YAML with the overrides applied

  /// The planner options the scene sets (PlannerOptionsFor on `spec`).
  plan::PlannerOptions PlannerOptions() const;
  /// The resolved options as JSON text (recorded in plan.json).
  std::string OptionsJson(const plan::PlannerOptions& options) const;
};

/// Loads a scene file (GIL released by the caller). @throws InputError.
std::shared_ptr<PyScene> LoadPyScene(const std::string& path);

}  // namespace manitour::python
