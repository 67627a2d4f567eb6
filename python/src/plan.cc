// plan() and Plan (issue 13).
#include <optional>

#include "bindings.h"
#include "plan_object.h"
#include "planner/common/error.h"
#include "planner/plan/plan_io.h"
#include "planner/plan/planner.h"

namespace manitour::python {

namespace {

// One plan of a loaded scene with the scene's (possibly overridden) options, stopped by `stop` and
// reporting progress through `progress` (manitour::MakePlan's control).
plan::Plan RunPlan(const PyScene& scene, const plan::PlannerOptions& options,
                   const plan::PlanControl& control) {
  const sim::SceneSetup& setup = *scene.setup;
  plan::PlanInputs in;
  in.model = setup.model.get();
  in.checker = setup.checker.get();
  in.part = setup.part.get();
  in.tasks = setup.tasks;
  in.start = setup.start;
  in.fold = setup.fold;
  in.scene_file = scene.file;
  in.options_json = scene.OptionsJson(options);
  return plan::MakePlan(in, options, control);
}

std::shared_ptr<PyPlan> Plan(const std::shared_ptr<PyScene>& scene, const std::string& method,
                             std::optional<uint64_t> seed, std::optional<int> threads,
                             std::optional<int> motion_feedback, bool motions,
                             std::optional<double> time_limit, const py::object& progress,
                             const std::string& export_gtsp) {
  plan::PlannerOptions options = scene->PlannerOptions();
  options.configs.method = plan::MethodFromString(method, "method");
  if (seed) options.configs.seed = *seed;
  if (threads) {
    if (*threads < 0)
      throw InputError("threads: expected 0 (all cores) or more, found " +
                       std::to_string(*threads));
    options.configs.threads = *threads;
  }
  if (motion_feedback) {
    if (*motion_feedback < 0 || *motion_feedback > 100) {
      throw InputError("motion_feedback: expected 0 … 100, found " +
                       std::to_string(*motion_feedback));
    }
    options.motion_feedback_rounds = *motion_feedback;
  }
  options.plan_motions = motions;
  options.export_gtsp_path = export_gtsp;
  StopCondition stop;
  if (time_limit) {
    if (!(*time_limit > 0)) throw InputError("time_limit: expected a positive number of seconds");
    stop = StopCondition::After(*time_limit);
  }
  PythonInterrupt interrupt;
  stop = stop | interrupt.Condition();
  const bool report = !progress.is_none();
  auto call_progress = [&](const std::string& stage, int done, int total) {
    if (!report || interrupt.raised()) return;
    py::gil_scoped_acquire gil;
    try {
      progress(stage, done, total);
    } catch (py::error_already_set& e) {
      e.restore();
      interrupt.StorePending();
    }
  };
  auto result = std::make_shared<PyPlan>();
  result->scene = scene;
  {
    py::gil_scoped_release release;
    plan::PlanControl control;
    control.stop = stop;
    control.progress = call_progress;
    result->plan = std::make_shared<const plan::Plan>(RunPlan(*scene, options, control));
  }
  interrupt.RethrowIfRaised();
  return result;
}

Eigen::MatrixXd Rows(const std::vector<Eigen::VectorXd>& rows, int cols) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), cols);
  for (size_t i = 0; i < rows.size(); ++i)
    m.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  return m;
}

const plan::Plan& P(const PyPlan& p) { return *p.plan; }

}  // namespace

void BindPlan(py::module_& m) {
  py::class_<PyPlan, std::shared_ptr<PyPlan>>(
      m, "Plan",
      "A plan (DESIGN.md steps 1–9): the tour over GTSP vertices (configurations), its base stops, "
      "the motions, the unreached tasks, the statistics. What plan.json holds "
      "(planner/plan/plan_io.h).")
      .def_static(
          "load",
          [](const std::string& path) {
            auto p = std::make_shared<PyPlan>();
            py::gil_scoped_release release;
            p->plan = std::make_shared<const plan::Plan>(plan::ReadPlan(path));
            return p;
          },
          py::arg("path"), "Reads plan.json. Raises ValueError naming the file and field at fault.")
      .def(
          "save",
          [](const PyPlan& p, const std::string& path) {
            py::gil_scoped_release release;
            plan::WritePlan(path, P(p));
          },
          py::arg("path"), "Writes plan.json atomically (the format `manitour plan` writes).")
      .def(
          "to_dict", [](const PyPlan& p) { return ToPython(plan::PlanToJson(P(p))); },
          "plan.json as a dict.")
      .def(
          "to_json", [](const PyPlan& p) { return plan::PlanToJson(P(p)).dump(1); },
          "plan.json as text.")
      .def(
          "summary", [](const PyPlan& p) { return ToPython(plan::PlanSummaryJson(P(p))); },
          "The `manitour plan --json` summary (counts, tour cost, times).")
      .def_property_readonly("scene_file", [](const PyPlan& p) { return P(p).scene_file; })
      .def_property_readonly("seed", [](const PyPlan& p) { return P(p).seed; })
      .def_property_readonly(
          "method", [](const PyPlan& p) { return std::string(plan::ToString(P(p).method)); })
      .def_property_readonly(
          "joint_names", [](const PyPlan& p) { return P(p).joint_names; },
          "Meaning of the entries of every configuration.")
      .def_property_readonly("task_names",
                             [](const PyPlan& p) {
                               std::vector<std::string> n;
                               for (const auto& t : P(p).tasks) n.push_back(t.name);
                               return n;
                             })
      .def_property_readonly(
          "tour",
          [](const PyPlan& p) {
            std::vector<int> v;
            for (const auto& s : P(p).tour) v.push_back(s.vertex);
            return IntArray(v);
          },
          "Vertices (indices into configurations) in tour order: the start (0), every reached task "
          "once, the start.")
      .def_property_readonly(
          "tour_tasks",
          [](const PyPlan& p) {
            std::vector<int> v;
            for (const auto& s : P(p).tour) v.push_back(s.task);
            return IntArray(v);
          },
          "Task index (into task_names) of every tour step; -1 for the start.")
      .def_property_readonly(
          "tour_base_stops",
          [](const PyPlan& p) {
            std::vector<int> v;
            for (const auto& s : P(p).tour) v.push_back(s.base_stop);
            return IntArray(v);
          },
          "Base stop index of every tour step (0 = the start's base).")
      .def_property_readonly(
          "predicted_costs_s",
          [](const PyPlan& p) {
            Eigen::VectorXd v(static_cast<Eigen::Index>(P(p).tour.size()));
            for (size_t i = 0; i < P(p).tour.size(); ++i)
              v[static_cast<Eigen::Index>(i)] = P(p).tour[i].predicted_cost_s;
            return v;
          },
          "C-space metric from the previous tour step (s); 0 for the first.")
      .def_property_readonly(
          "base_stops",
          [](const PyPlan& p) {
            const plan::Plan& pl = P(p);
            std::vector<Eigen::VectorXd> stops;
            for (const auto& s : pl.tour) {
              if (s.base_stop >= static_cast<int>(stops.size())) {
                stops.resize(static_cast<size_t>(s.base_stop) + 1, Eigen::VectorXd::Zero(3));
                stops[static_cast<size_t>(s.base_stop)] =
                    pl.configurations[static_cast<size_t>(s.vertex)].q.head(3);
              }
            }
            return Rows(stops, 3);
          },
          "(S, 3) base poses [x (m), y (m), yaw (rad)] of the stops along the tour; row 0 is the "
          "start's base.")
      .def_property_readonly(
          "configurations",
          [](const PyPlan& p) {
            std::vector<Eigen::VectorXd> q;
            for (const auto& c : P(p).configurations) q.push_back(c.q);
            return Rows(q, static_cast<int>(P(p).joint_names.size()));
          },
          "(V, n) configurations (GTSP vertices, m and rad); row 0 is the start.")
      .def_property_readonly(
          "configuration_tasks",
          [](const PyPlan& p) {
            std::vector<int> v;
            for (const auto& c : P(p).configurations) v.push_back(c.task);
            return IntArray(v);
          },
          "Task index (the GTSP cluster) of every configuration; -1 for the start.")
      .def_property_readonly(
          "tour_configurations",
          [](const PyPlan& p) {
            std::vector<Eigen::VectorXd> q;
            for (const auto& s : P(p).tour)
              q.push_back(P(p).configurations[static_cast<size_t>(s.vertex)].q);
            return Rows(q, static_cast<int>(P(p).joint_names.size()));
          },
          "(len(tour), n) the configuration of every tour step.")
      .def_property_readonly(
          "base_candidates",
          [](const PyPlan& p) {
            std::vector<Eigen::VectorXd> b;
            for (const auto& c : P(p).base_candidates) b.push_back(c.pose);
            return Rows(b, 3);
          },
          "(B, 3) base candidates [x (m), y (m), yaw (rad)].")
      .def_property_readonly(
          "leg_kinds",
          [](const PyPlan& p) {
            std::vector<std::string> k;
            for (const auto& l : P(p).legs) k.push_back(ToString(l.kind));
            return k;
          },
          "Kind of every motion leg: 'arm', 'fold', 'base' or 'unfold'.")
      .def_property_readonly(
          "leg_tasks",
          [](const PyPlan& p) {
            std::vector<std::string> k;
            for (const auto& l : P(p).legs) k.push_back(l.to_task);
            return k;
          },
          "Task performed at the end of every leg ('' if none).")
      .def_property_readonly(
          "leg_predicted_s",
          [](const PyPlan& p) {
            Eigen::VectorXd v(static_cast<Eigen::Index>(P(p).legs.size()));
            for (size_t i = 0; i < P(p).legs.size(); ++i)
              v[static_cast<Eigen::Index>(i)] = P(p).legs[i].predicted_s;
            return v;
          },
          "Predicted duration of every leg (s), from the time-parametrised motion.")
      .def_property_readonly(
          "unreached",
          [](const PyPlan& p) {
            std::vector<std::pair<std::string, std::string>> u;
            for (const auto& x : P(p).unreached)
              u.emplace_back(P(p).tasks[static_cast<size_t>(x.task)].name, x.reason);
            return u;
          },
          "Tasks the plan does not cover: list of (name, reason).")
      .def_property_readonly(
          "motion_failures",
          [](const PyPlan& p) { return ToPython(plan::PlanToJson(P(p))["motion_failures"]); },
          "Legs without a collision-free path (kept as straight moves): list of dicts.")
      .def_property_readonly(
          "stats", [](const PyPlan& p) { return ToPython(plan::PlanToJson(P(p))["stats"]); },
          "Counts and times: tasks, configurations, base_stops, tour_cost_s (s), motion_time_s "
          "(s), "
          "time_s per stage (s), …")
      .def_property_readonly(
          "ok",
          [](const PyPlan& p) { return P(p).unreached.empty() && P(p).motion_failures.empty(); },
          "True when every task is reached and every leg has a path.")
      .def("__repr__", [](const PyPlan& p) {
        const plan::Plan& pl = P(p);
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "<manitour.Plan %s seed %llu: %d tasks (%zu unreached), %d configurations, "
                      "%d base stops, motion %.2f s>",
                      plan::ToString(pl.method), static_cast<unsigned long long>(pl.seed),
                      pl.stats.tasks, pl.unreached.size(), pl.stats.configurations,
                      pl.stats.base_stops, pl.stats.motion_time_s);
        return std::string(buf);
      });

  m.def("plan", &Plan, py::arg("scene"), py::kw_only(), py::arg("method") = "clustered",
        py::arg("seed") = py::none(), py::arg("threads") = py::none(),
        py::arg("motion_feedback") = py::none(), py::arg("motions") = true,
        py::arg("time_limit") = py::none(), py::arg("progress") = py::none(),
        py::arg("export_gtsp") = "",
        R"doc(Plans a scene (DESIGN.md steps 1–9), as `manitour plan` does.

method: 'clustered' (default), 'naive' or 'two-stage'.
seed: top-level seed (default: the scene's); the same seed and thread count give the same plan.
threads: worker threads (default: the scene's; 0 = all cores).
motion_feedback: GTSP re-solves with planned arc durations (default: the scene's; 0 = none).
motions: plan the motions (step 9); False is `--no-motions`.
time_limit: wall-clock limit of the plan (s).
progress: callable(stage: str, done: int, total: int), called from the planning thread with the GIL.
export_gtsp: also write the GTSP instance there (GTSP-LIB, costs in ms).
The GIL is released while planning; Ctrl-C (or an exception in `progress`) stops the plan and is
raised. Raises ValueError for bad options.)doc");
}

}  // namespace manitour::python
