// Scene, its tasks, robot and part (issue 13).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <mutex>
#include <sstream>

#include "bindings.h"
#include "planner/common/error.h"
#include "planner/plan/scene_options.h"
#include "planner/robot/kinematics.h"
#include "scene_object.h"

namespace manitour::python {

namespace {

// sim::PlannerOptionsFor and sim::OptionsJson read setup.scene: the overridden description is
// swapped in for the call (under a lock, the setup being shared by every Scene made from it).
// TODO(issue 12): plan::PlannerOptionsFromScene(spec) once the public API lands.
std::mutex& SwapMutex() {
  static std::mutex m;
  return m;
}

struct SwapScene {
  SwapScene(sim::SceneSetup* setup, const scene::Scene& spec)
      : setup_(setup), saved_(setup->scene) {
    setup_->scene = spec;
  }
  ~SwapScene() { setup_->scene = saved_; }
  sim::SceneSetup* setup_;
  scene::Scene saved_;
};

// The scene keys an override may set: those that only parametrise the planner. The geometry (robot,
// part, tasks, obstacles) is built once per loaded scene.
const char* const kOverridable[] = {"metric", "isodata", "n_config", "seed", "planner", "tool"};

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read the scene file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A Python value as a YAML node (numbers, booleans, strings and lists of them).
YAML::Node ToYaml(const py::handle& value, const std::string& key) {
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>());
  if (py::isinstance<py::int_>(value)) return YAML::Node(value.cast<int64_t>());
  if (py::isinstance<py::float_>(value)) {
    std::ostringstream s;
    s.precision(17);
    s << value.cast<double>();
    return YAML::Node(s.str());
  }
  if (py::isinstance<py::str>(value)) return YAML::Load(value.cast<std::string>());
  if (py::isinstance<py::sequence>(value)) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& e : value.cast<py::sequence>()) n.push_back(ToYaml(e, key));
    return n;
  }
  throw InputError("override " + key +
                   ": expected a number, a boolean, a string or a list, found " +
                   std::string(py::str(value.get_type().attr("__name__"))));
}

}  // namespace

plan::PlannerOptions PyScene::PlannerOptions() const {
  std::lock_guard<std::mutex> lock(SwapMutex());
  SwapScene swap(setup.get(), spec);
  return plan::PlannerOptionsFromScene(setup->scene, setup->model.get(),
                                       setup->model_info ? &*setup->model_info : nullptr);
}

std::string PyScene::OptionsJson(const plan::PlannerOptions& options) const {
  std::lock_guard<std::mutex> lock(SwapMutex());
  SwapScene swap(setup.get(), spec);
  return plan::OptionsJson(options, setup->scene.robot.urdf.string());
}

std::shared_ptr<PyScene> LoadPyScene(const std::string& path) {
  auto s = std::make_shared<PyScene>();
  s->setup = std::make_shared<sim::SceneSetup>(sim::LoadSceneSetup(path));
  s->file = path;
  s->spec = s->setup->scene;
  s->yaml_text = ReadText(path);
  return s;
}

namespace {

// The scene with `overrides` ({"metric.k_config": 0.5, …}) applied to its file's YAML and validated
// as the file would be (the same messages, naming the key).
std::shared_ptr<PyScene> WithOverrides(const PyScene& base, const py::dict& overrides) {
  YAML::Node root = YAML::Load(base.yaml_text);
  std::string text = base.overrides_text;
  for (const auto& [k, v] : overrides) {
    const std::string key = py::str(k);
    std::vector<std::string> parts;
    std::stringstream ks(key);
    for (std::string p; std::getline(ks, p, '.');) parts.push_back(p);
    if (parts.empty() || std::find_if(parts.begin(), parts.end(), [](const std::string& p) {
                           return p.empty();
                         }) != parts.end()) {
      throw InputError("override '" + key + "': expected a dotted scene key like metric.k_config");
    }
    bool allowed = false;
    for (const char* a : kOverridable) allowed |= parts[0] == a;
    if (!allowed) {
      throw InputError(
          "override '" + key +
          "': only planner parameters (metric, isodata, n_config, seed, planner, tool) "
          "can be overridden; load another scene file to change '" +
          parts[0] + "'");
    }
    // Node assignment copies contents in yaml-cpp; reset() rebinds the handle.
    YAML::Node node = root;
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node child = node[parts[i]];
      if (!child.IsDefined() || child.IsNull()) {
        node[parts[i]] = YAML::Node(YAML::NodeType::Map);
      } else if (!child.IsMap()) {
        throw InputError("override '" + key + "': '" + parts[i] + "' is not a map in " +
                         base.spec.file.string());
      }
      YAML::Node next = node[parts[i]];
      node.reset(next);
    }
    node[parts.back()] = ToYaml(v, key);
    text += (text.empty() ? "" : ", ") + key + "=" + std::string(py::str(v));
  }
  YAML::Emitter out;
  out << root;
  auto s = std::make_shared<PyScene>(base);
  s->spec = scene::ParseScene(out.c_str(), base.spec.file);
  s->overrides_text = text;
  s->yaml_text = out.c_str();
  return s;
}

Eigen::MatrixXd Positions(const std::vector<tasks::Task>& ts) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(ts.size()), 3);
  for (size_t i = 0; i < ts.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = ts[i].p.transpose();
  return m;
}

Eigen::MatrixXd Quaternions(const std::vector<tasks::Task>& ts) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(ts.size()), 4);
  for (size_t i = 0; i < ts.size(); ++i) {
    const auto& q = ts[i].q;
    m.row(static_cast<Eigen::Index>(i)) << q.w(), q.x(), q.y(), q.z();
  }
  return m;
}

Eigen::MatrixXd Axes(const std::vector<tasks::Task>& ts) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(ts.size()), 3);
  for (size_t i = 0; i < ts.size(); ++i)
    m.row(static_cast<Eigen::Index>(i)) = ts[i].Axis().transpose();
  return m;
}

}  // namespace

/// A list of tasks in the world frame (shared with the scene or plan it came from).
struct PyTasks {
  std::vector<tasks::Task> tasks;
  std::string kind;
};

struct PyRobot {
  std::shared_ptr<PyScene> scene;
  const robot::RobotModel& model() const { return *scene->setup->model; }
};
struct PyPart {
  std::shared_ptr<PyScene> scene;
  const surface::Bvh& bvh() const { return *scene->setup->part; }
};

void BindRobotAndPart(py::module_& m) {
  py::class_<PyRobot>(m, "Robot",
                      "The scene's robot model (from its URDF): the kinematic chain to the tool.")
      .def_property_readonly("name", [](const PyRobot& r) { return r.model().name(); })
      .def_property_readonly("urdf",
                             [](const PyRobot& r) { return r.scene->spec.robot.urdf.string(); })
      .def_property_readonly("tool_frame", [](const PyRobot& r) { return r.model().tool_frame(); })
      .def_property_readonly(
          "joint_names", [](const PyRobot& r) { return r.model().joint_names(); },
          "Names of the entries of q (TIAGo: base_x, base_y, base_yaw, torso, arm_1 … arm_7).")
      .def_property_readonly("num_q", [](const PyRobot& r) { return r.model().num_q(); })
      .def_property_readonly(
          "num_base_joints", [](const PyRobot& r) { return r.model().num_base_joints(); },
          "Leading virtual base joints of q (3: x, y, yaw; 0 for a fixed base).")
      .def_property_readonly(
          "lower", [](const PyRobot& r) { return r.model().lower_limits(); },
          "Lower joint limits (m or rad; -inf when unbounded).")
      .def_property_readonly(
          "upper", [](const PyRobot& r) { return r.model().upper_limits(); },
          "Upper joint limits (m or rad; +inf when unbounded).")
      .def_property_readonly(
          "velocity", [](const PyRobot& r) { return r.model().velocity_limits(); },
          "Joint velocity limits (m/s or rad/s).")
      .def(
          "tool_pose",
          [](const PyRobot& r, const py::object& q) {
            const auto v = ToDoubles(q, r.model().num_q(), "q");
            robot::KinematicsData data(r.model());
            return Eigen::Matrix4d(
                robot::ToolPose(r.model(), Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()),
                                &data)
                    .matrix());
          },
          py::arg("q"),
          "4×4 pose X_WT of the tool frame in the world for configuration q (m, rad).")
      .def(
          "is_free",
          [](const PyRobot& r, const py::object& q) {
            const auto v = ToDoubles(q, r.model().num_q(), "q");
            return r.scene->setup->checker->IsFree(
                Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()));
          },
          py::arg("q"), "True if configuration q is collision-free in the scene (MuJoCo).")
      .def("__repr__", [](const PyRobot& r) {
        return "<manitour.Robot " + r.model().name() + ": " + std::to_string(r.model().num_q()) +
               " joints>";
      });

  py::class_<PyPart>(m, "Part", "The scene's part: its mesh placed in the world.")
      .def_property_readonly(
          "mesh", [](const PyPart& p) { return p.scene->spec.part.mesh.string(); },
          "The mesh file.")
      .def_property_readonly(
          "pose", [](const PyPart& p) { return Eigen::Matrix4d(p.scene->spec.part.X_WP.matrix()); },
          "4×4 pose X_WP of the part frame in the world (m).")
      .def_property_readonly("scale", [](const PyPart& p) { return p.scene->spec.part.scale; })
      .def_property_readonly(
          "vertices",
          [](const PyPart& p) {
            const auto& v = p.bvh().mesh().vertices;
            Eigen::MatrixXd m(static_cast<Eigen::Index>(v.size()), 3);
            for (size_t i = 0; i < v.size(); ++i)
              m.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
            return m;
          },
          "(V, 3) mesh vertices in the world frame (m).")
      .def_property_readonly(
          "triangles",
          [](const PyPart& p) {
            const auto& t = p.bvh().mesh().triangles;
            Eigen::MatrixXi m(static_cast<Eigen::Index>(t.size()), 3);
            for (size_t i = 0; i < t.size(); ++i)
              m.row(static_cast<Eigen::Index>(i)) = t[i].transpose();
            return m;
          },
          "(F, 3) vertex indices of the triangles, counter-clockwise seen from outside.")
      .def(
          "closest",
          [](const PyPart& p, const py::object& point) {
            const auto v = ToDoubles(point, 3, "point");
            const surface::SurfacePoint s = p.bvh().Closest(Eigen::Vector3d(v[0], v[1], v[2]));
            return py::make_tuple(Eigen::Vector3d(s.point), Eigen::Vector3d(s.normal), s.distance);
          },
          py::arg("point"),
          "Closest surface point to `point` (world, m): (point (3,), unit face normal (3,), "
          "distance m).")
      .def("__repr__", [](const PyPart& p) {
        return "<manitour.Part " + p.scene->spec.part.mesh.string() + ": " +
               std::to_string(p.bvh().mesh().size()) + " triangles>";
      });
}

void BindScene(py::module_& m) {
  BindRobotAndPart(m);
  py::class_<PyTasks, std::shared_ptr<PyTasks>>(
      m, "Tasks",
      "Tasks in the world frame: a task is an origin (m) and an orientation whose X axis is the "
      "tool's approach direction, pointing into the surface.")
      .def("__len__", [](const PyTasks& t) { return t.tasks.size(); })
      .def_property_readonly(
          "names",
          [](const PyTasks& t) {
            std::vector<std::string> n;
            for (const auto& x : t.tasks) n.push_back(x.name);
            return n;
          },
          "Task names, in file order.")
      .def_property_readonly(
          "positions", [](const PyTasks& t) { return Positions(t.tasks); },
          "(N, 3) task origins O_t in the world frame (m).")
      .def_property_readonly(
          "quaternions", [](const PyTasks& t) { return Quaternions(t.tasks); },
          "(N, 4) unit orientations (w, x, y, z) in the world frame.")
      .def_property_readonly(
          "axes", [](const PyTasks& t) { return Axes(t.tasks); },
          "(N, 3) unit approach directions (the task frames' X axes, into the surface).")
      .def_property_readonly(
          "kind", [](const PyTasks& t) { return t.kind; },
          "'axis' (5-DOF, roll free) or 'pose' (6-DOF).")
      .def(
          "pose",
          [](const PyTasks& t, int i) {
            if (i < 0) i += static_cast<int>(t.tasks.size());
            if (i < 0 || i >= static_cast<int>(t.tasks.size()))
              throw py::index_error("task index out of range");
            return Eigen::Matrix4d(t.tasks[static_cast<size_t>(i)].Pose().matrix());
          },
          py::arg("index"), "4×4 homogeneous pose X_WT of task `index` (m).")
      .def("__repr__", [](const PyTasks& t) {
        return "<manitour.Tasks: " + std::to_string(t.tasks.size()) + " " + t.kind + " tasks>";
      });

  py::class_<PyScene, std::shared_ptr<PyScene>> scene(
      m, "Scene",
      "A loaded scene file: robot, part, tasks, obstacles and planner parameters "
      "(planner/scene/README.md documents every key).");
  scene
      .def_static(
          "load",
          [](const std::string& path, py::object overrides) {
            std::shared_ptr<PyScene> s;
            {
              py::gil_scoped_release release;
              s = LoadPyScene(path);
            }
            if (!overrides.is_none()) s = WithOverrides(*s, overrides.cast<py::dict>());
            return s;
          },
          py::arg("path"), py::arg("overrides") = py::none(),
          "Loads and validates a scene file (scene.yaml); `overrides` as in with_overrides(). "
          "Raises ValueError naming the file, line and key at fault.")
      .def("with_overrides", &WithOverrides, py::arg("overrides"),
           "This scene with planner parameters changed, e.g. {'metric.k_config': 0.7, "
           "'isodata.k_init': 6, 'planner.motion_feedback': 0}: dotted keys of the scene file "
           "(metric, isodata, n_config, seed, planner, tool), validated as the file is. The "
           "geometry is shared, not rebuilt.")
      .def_property_readonly(
          "file", [](const PyScene& s) { return s.file; }, "The scene file as given.")
      .def_property_readonly(
          "overrides", [](const PyScene& s) { return s.overrides_text; },
          "The overrides applied, as 'key=value, …' ('' for none).")
      .def_property_readonly(
          "tasks",
          [](const PyScene& s) {
            auto t = std::make_shared<PyTasks>();
            t->tasks = s.setup->tasks;
            t->kind = tasks::ToString(s.spec.tasks.kind);
            return t;
          },
          "The tasks in the world frame (the part's pose applied).")
      .def_property_readonly(
          "seed", [](const PyScene& s) { return s.spec.seed; }, "The scene's top-level seed.")
      .def_property_readonly(
          "standoff_m", [](const PyScene& s) { return s.spec.tool.standoff_m; },
          "Tool standoff (m): the tool point sits this far in front of a task.")
      .def_property_readonly(
          "start", [](const PyScene& s) { return Eigen::VectorXd(s.setup->start); },
          "Start (and end) configuration q (m, rad), in robot.joint_names order.")
      .def_property_readonly(
          "fold", [](const PyScene& s) { return Eigen::VectorXd(s.setup->fold); },
          "Fold (tuck) configuration used while the base moves (m, rad).")
      .def_property_readonly(
          "options",
          [](const PyScene& s) {
            return ToPython(nlohmann::json::parse(s.OptionsJson(s.PlannerOptions())));
          },
          "The planner options the scene sets (as recorded in plan.json's 'options').")
      .def_property_readonly(
          "robot", [](const std::shared_ptr<PyScene>& s) { return PyRobot{s}; },
          "The robot: joint names, limits, forward kinematics.")
      .def_property_readonly(
          "part", [](const std::shared_ptr<PyScene>& s) { return PyPart{s}; },
          "The part: mesh, pose, closest surface point.")
      .def_property_readonly(
          "obstacles", [](const PyScene& s) { return s.spec.obstacles.size(); },
          "Number of fixed obstacles.")
      .def("__repr__", [](const PyScene& s) {
        return "<manitour.Scene " + s.file + ": " + std::to_string(s.setup->tasks.size()) +
               " tasks" + (s.overrides_text.empty() ? "" : ", " + s.overrides_text) + ">";
      });
}

}  // namespace manitour::python
