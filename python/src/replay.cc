// replay() and Replay (issue 13): a plan in MuJoCo physics.
#include "bindings.h"
#include "plan_object.h"
#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "sim/replay_io.h"

namespace manitour::python {

namespace {

struct PyReplay {
  sim::PlanReplay replay;
  nlohmann::json json;  ///< replay.json
};

const sim::ReplayResult& R(const PyReplay& r) { return r.replay.result; }

std::shared_ptr<PyReplay> Replay(const PyPlan& p, const py::object& video, bool fast,
                                 const py::object& frames, const py::object& scene, double fps) {
  std::shared_ptr<PyScene> s = p.scene;
  if (!scene.is_none()) s = scene.cast<std::shared_ptr<PyScene>>();
  sim::PlanReplayOptions o;
  if (!video.is_none()) o.video_path = py::str(video);
  if (!frames.is_none()) o.frames_dir = py::str(frames);
  o.render.fast = fast;
  if (!(fps >= 1.0 && fps <= 240.0))
    throw InputError("fps: expected 1 … 240, found " + std::to_string(fps));
  o.fps = fps;
  auto out = std::make_shared<PyReplay>();
  py::gil_scoped_release release;
  if (!s) s = LoadPyScene(p.plan->scene_file);
  out->replay = sim::ReplayPlan(*s->setup, *p.plan, o);
  out->json = sim::ReplayJson(out->replay, o);
  return out;
}

}  // namespace

void BindReplay(py::module_& m) {
  py::class_<PyReplay, std::shared_ptr<PyReplay>>(
      m, "Replay",
      "A replay of a plan in MuJoCo physics (DESIGN.md steps 10–13): contacts, the tool pose at "
      "every task, the measured time of every leg. What replay.json holds (sim/replay_io.h).")
      .def_property_readonly(
          "collisions", [](const PyReplay& r) { return R(r).collisions; },
          "Colliding body pairs, summed over the legs.")
      .def_property_readonly(
          "tasks", [](const PyReplay& r) { return R(r).tasks; }, "Legs that end at a task.")
      .def_property_readonly(
          "tasks_reached", [](const PyReplay& r) { return R(r).tasks_reached; },
          "Tasks reached within 2 mm and 1°.")
      .def_property_readonly("max_pose_error_m",
                             [](const PyReplay& r) { return R(r).max_pose_error_m; })
      .def_property_readonly("max_pose_error_rad",
                             [](const PyReplay& r) { return R(r).max_pose_error_rad; })
      .def_property_readonly("predicted_time_s",
                             [](const PyReplay& r) { return R(r).predicted_time_s; })
      .def_property_readonly(
          "measured_time_s", [](const PyReplay& r) { return R(r).measured_time_s; },
          "Sum of the legs' measured times (s, simulated).")
      .def_property_readonly(
          "wall_s", [](const PyReplay& r) { return r.replay.wall_s; },
          "Wall-clock time of the replay (s).")
      .def_property_readonly("leg_kinds",
                             [](const PyReplay& r) {
                               std::vector<std::string> k;
                               for (const auto& l : R(r).legs) k.push_back(ToString(l.kind));
                               return k;
                             })
      .def_property_readonly(
          "leg_predicted_s",
          [](const PyReplay& r) {
            Eigen::VectorXd v(static_cast<Eigen::Index>(R(r).legs.size()));
            for (size_t i = 0; i < R(r).legs.size(); ++i)
              v[static_cast<Eigen::Index>(i)] = R(r).legs[i].predicted_s;
            return v;
          },
          "Predicted duration of every leg (s).")
      .def_property_readonly(
          "leg_measured_s",
          [](const PyReplay& r) {
            Eigen::VectorXd v(static_cast<Eigen::Index>(R(r).legs.size()));
            for (size_t i = 0; i < R(r).legs.size(); ++i)
              v[static_cast<Eigen::Index>(i)] = R(r).legs[i].measured_s;
            return v;
          },
          "Measured duration of every leg until settled (s, simulated).")
      .def_property_readonly(
          "task_names",
          [](const PyReplay& r) {
            std::vector<std::string> n;
            for (const auto& l : R(r).legs)
              if (l.has_target) n.push_back(l.to_task);
            return n;
          },
          "The tasks scored, in tour order.")
      .def_property_readonly(
          "pose_errors_m",
          [](const PyReplay& r) {
            std::vector<double> e;
            for (const auto& l : R(r).legs)
              if (l.has_target) e.push_back(l.pose_error_m);
            return Eigen::VectorXd(
                Eigen::Map<Eigen::VectorXd>(e.data(), static_cast<Eigen::Index>(e.size())));
          },
          "Tool position error at every scored task (m), in task_names order.")
      .def_property_readonly(
          "pose_errors_rad",
          [](const PyReplay& r) {
            std::vector<double> e;
            for (const auto& l : R(r).legs)
              if (l.has_target) e.push_back(l.pose_error_rad);
            return Eigen::VectorXd(
                Eigen::Map<Eigen::VectorXd>(e.data(), static_cast<Eigen::Index>(e.size())));
          },
          "Angle between the tool and task approach axes at every scored task (rad).")
      .def_property_readonly(
          "contacts", [](const PyReplay& r) { return ToPython(r.json["contacts"]); },
          "Contacts: list of dicts {leg, kind, time_s, body_a, body_b, depth_m}.")
      .def_property_readonly(
          "keyframes", [](const PyReplay& r) { return r.replay.keyframes; },
          "Key frame PNG files written (frames=…).")
      .def(
          "to_dict", [](const PyReplay& r) { return ToPython(r.json); }, "replay.json as a dict.")
      .def(
          "save",
          [](const PyReplay& r, const std::string& path) {
            py::gil_scoped_release release;
            WriteFileAtomic(path, r.json.dump(1) + "\n");
          },
          py::arg("path"), "Writes replay.json atomically.")
      .def("__repr__", [](const PyReplay& r) {
        char buf[200];
        std::snprintf(
            buf, sizeof buf,
            "<manitour.Replay: %d collisions, %d/%d tasks, measured %.2f s (predicted %.2f s)>",
            R(r).collisions, R(r).tasks_reached, R(r).tasks, R(r).measured_time_s,
            R(r).predicted_time_s);
        return std::string(buf);
      });

  m.def("replay", &Replay, py::arg("plan"), py::kw_only(), py::arg("video") = py::none(),
        py::arg("fast") = false, py::arg("frames") = py::none(), py::arg("scene") = py::none(),
        py::arg("fps") = 30.0,
        R"doc(Replays a plan in MuJoCo physics, as `manitour replay` does.

video: write an MP4 (H.264, 640×480) there; frames: a folder for one PNG key frame per task;
fast: render without MSAA, shadows and reflections; fps: video frames per simulated second.
scene: the Scene to replay in (default: the plan's own, or its scene file loaded again).
The GIL is released while replaying.)doc");
}

}  // namespace manitour::python
