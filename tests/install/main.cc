// Plans a scene through the installed public API and prints the tour: `consumer SCENE.yaml`.
#include <manitour/manitour.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENE.yaml\n");
    return 2;
  }
  try {
    const manitour::Scene scene = manitour::LoadScene(argv[1]);
    manitour::PlannerOptions options = scene.options;
    options.plan_motions = false;
    int stages = 0;
    manitour::PlanControl control;
    control.progress = [&stages](const std::string&, int, int) { ++stages; };
    const manitour::Plan plan = manitour::MakePlan(scene, options, control);
    std::printf("tasks %d unreached %zu stops %d configurations %d progress_calls %d\ntour",
                plan.stats.tasks, plan.unreached.size(), plan.stats.base_stops,
                plan.stats.configurations, stages);
    for (const auto& step : plan.tour) {
      std::printf(" %s", step.task >= 0 ? plan.tasks[static_cast<size_t>(step.task)].name.c_str()
                                        : "start");
    }
    std::printf("\n");
    return plan.unreached.empty() ? 0 : 1;
  } catch (const manitour::InputError& e) {
    std::fprintf(stderr, "consumer: error: %s\n", e.what());
    return 2;
  }
}
