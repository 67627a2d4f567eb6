// manitour.ik and the two metrics (issue 13), for people building their own pipelines.
#include <random>

#include "bindings.h"
#include "planner/common/error.h"
#include "planner/ik/solver.h"
#include "planner/plan/cspace_metric.h"
#include "planner/tasks/tspace_metric.h"
#include "scene_object.h"

namespace manitour::python {

namespace {

Eigen::Quaterniond ToQuaternion(const py::handle& q, const std::string& what) {
  const auto v = ToDoubles(q, 4, what);
  Eigen::Quaterniond r(v[0], v[1], v[2], v[3]);
  if (r.norm() < 1e-12) throw InputError(what + ": zero quaternion");
  return r.normalized();
}

Eigen::Vector3d ToVector3(const py::handle& p, const std::string& what) {
  const auto v = ToDoubles(p, 3, what);
  return {v[0], v[1], v[2]};
}

ik::TargetKind KindFromString(const std::string& kind) {
  if (kind == "axis") return ik::TargetKind::kAxis;
  if (kind == "pose") return ik::TargetKind::kPose;
  throw InputError("kind: expected 'axis' or 'pose', found '" + kind + "'");
}

struct PyIkSolver {
  std::shared_ptr<PyScene> scene;
  std::unique_ptr<ik::Solver> solver;
};

Eigen::VectorXd ToQ(const py::handle& q, int n, const std::string& what) {
  const auto v = ToDoubles(q, n, what);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), n);
}

py::dict CostDict(const plan::CspaceCost& c) {
  py::dict d;
  d["base_moves"] = c.base_moves;
  d["arm_s"] = c.arm_s;
  d["fold_s"] = c.fold_s;
  d["base_s"] = c.base_s;
  d["unfold_s"] = c.unfold_s;
  d["total_s"] = c.total_s;
  return d;
}

Eigen::MatrixXd RowsOf(const py::handle& a, int cols, const std::string& what) {
  auto arr = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!arr || arr.ndim() != 2 || (cols >= 0 && arr.shape(1) != cols)) {
    throw InputError(what + ": expected a 2-D array" +
                     (cols >= 0 ? " with " + std::to_string(cols) + " columns" : std::string()));
  }
  Eigen::MatrixXd m(arr.shape(0), arr.shape(1));
  for (py::ssize_t i = 0; i < arr.shape(0); ++i)
    for (py::ssize_t j = 0; j < arr.shape(1); ++j) m(i, j) = *arr.data(i, j);
  if (!m.allFinite()) throw InputError(what + ": expected finite numbers");
  return m;
}

}  // namespace

void BindIk(py::module_& m) {
  py::class_<ik::Target>(m, "Target",
                         "What the tool must reach: the task frame X_WTask (its X axis the "
                         "approach, into the surface); "
                         "the tool point sits standoff_m in front of the task point.")
      .def(py::init([](const py::object& position, const py::object& quaternion,
                       const std::string& kind, double standoff_m) {
             if (!(standoff_m >= 0)) throw InputError("standoff_m: expected ≥ 0");
             Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
             X.linear() = ToQuaternion(quaternion, "quaternion").toRotationMatrix();
             X.translation() = ToVector3(position, "position");
             return KindFromString(kind) == ik::TargetKind::kPose ? ik::Target::Pose(X, standoff_m)
                                                                  : ik::Target::Axis(X, standoff_m);
           }),
           py::arg("position"), py::arg("quaternion") = std::vector<double>{1, 0, 0, 0},
           py::arg("kind") = "axis", py::arg("standoff_m") = 0.0,
           "position (3,) in m (world); quaternion (w, x, y, z); kind 'axis' (5-DOF, roll free) or "
           "'pose' (6-DOF); standoff_m ≥ 0.")
      .def_property_readonly(
          "pose", [](const ik::Target& t) { return Eigen::Matrix4d(t.X_WTask.matrix()); },
          "4×4 task frame X_WTask (m).")
      .def_property_readonly(
          "goal", [](const ik::Target& t) { return Eigen::Matrix4d(t.Goal().matrix()); },
          "4×4 tool pose the solver aims at (m).")
      .def_property_readonly(
          "kind",
          [](const ik::Target& t) {
            return std::string(t.kind == ik::TargetKind::kAxis ? "axis" : "pose");
          })
      .def_readonly("standoff_m", &ik::Target::standoff_m);

  py::class_<ik::IkResult>(m, "Result", "An IK solution (or the best attempt when not converged).")
      .def_property_readonly(
          "status", [](const ik::IkResult& r) { return std::string(ik::ToString(r.status)); },
          "'converged', 'not converged', 'at limits' or 'in collision'.")
      .def_property_readonly("ok", &ik::IkResult::ok)
      .def_property_readonly(
          "q", [](const ik::IkResult& r) { return Eigen::VectorXd(r.q); },
          "Configuration (m, rad), robot.joint_names order.")
      .def_readonly("position_error_m", &ik::IkResult::position_error_m)
      .def_readonly("rotation_error_rad", &ik::IkResult::rotation_error_rad)
      .def_readonly("iterations", &ik::IkResult::iterations)
      .def_readonly("attempts", &ik::IkResult::attempts)
      .def("__repr__", [](const ik::IkResult& r) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "<manitour.ik.Result %s: %.2e m, %.2e rad, %d attempts>",
                      ik::ToString(r.status), r.position_error_m, r.rotation_error_rad, r.attempts);
        return std::string(buf);
      });

  py::class_<PyIkSolver>(
      m, "Solver",
      "Damped least-squares IK of the scene's robot with joint limits, random restarts and (by "
      "default) the scene's collision checker. One solver per thread.")
      .def(py::init([](const std::shared_ptr<PyScene>& scene, int max_attempts, int max_iterations,
                       bool check_collisions) {
             ik::IkOptions o;
             o.max_attempts = max_attempts;
             o.max_iterations = max_iterations;
             if (check_collisions) o.collision_checker = scene->setup->checker.get();
             PyIkSolver s;
             s.scene = scene;
             s.solver = std::make_unique<ik::Solver>(*scene->setup->model, o);
             return s;
           }),
           py::arg("scene"), py::kw_only(), py::arg("max_attempts") = 30,
           py::arg("max_iterations") = 60, py::arg("check_collisions") = true)
      .def(
          "task_target",
          [](const PyIkSolver& s, int i) {
            const auto& ts = s.scene->setup->tasks;
            if (i < 0) i += static_cast<int>(ts.size());
            if (i < 0 || i >= static_cast<int>(ts.size()))
              throw py::index_error("task index out of range");
            const Eigen::Isometry3d X = ts[static_cast<size_t>(i)].Pose();
            // The planner's tool-frame standoff: the scene's, measured from the tool's working
            // point.
            const double standoff = s.scene->PlannerOptions().configs.standoff_m;
            return s.scene->spec.tasks.kind == tasks::TaskKind::kAxis
                       ? ik::Target::Axis(X, standoff)
                       : ik::Target::Pose(X, standoff);
          },
          py::arg("index"),
          "The Target of the scene's task `index` (its kind and the planner's tool-frame standoff: "
          "the scene's standoff from the tool's working point plus the working point's offset).")
      .def(
          "solve_fixed_base",
          [](PyIkSolver& s, const ik::Target& target, const py::object& base, uint64_t seed) {
            const Eigen::Vector3d b = ToVector3(base, "base");
            std::mt19937_64 rng(seed);
            py::gil_scoped_release release;
            return s.solver->SolveFixedBase(b, target, rng);
          },
          py::arg("target"), py::arg("base"), py::kw_only(), py::arg("seed") = 1,
          "The torso and arm reach `target` with the base fixed at base = (x m, y m, yaw rad).")
      .def(
          "solve_whole_body",
          [](PyIkSolver& s, const ik::Target& target, double r_min_m, double r_max_m,
             uint64_t seed) {
            const ik::BaseRegion region = ik::BaseRegion::InFrontOf(target, r_min_m, r_max_m);
            std::mt19937_64 rng(seed);
            py::gil_scoped_release release;
            return s.solver->SolveWholeBody(target, region, rng);
          },
          py::arg("target"), py::kw_only(), py::arg("r_min_m") = 0.35, py::arg("r_max_m") = 1.05,
          py::arg("seed") = 1,
          "Base and arm together; the base stays in front of the target, r_min_m … r_max_m from "
          "the "
          "goal's floor projection (thesis §7.2.3).")
      .def(
          "residual",
          [](const PyIkSolver& s, const ik::Target& target, const py::object& q) {
            const auto& model = *s.scene->setup->model;
            const Eigen::VectorXd v = ToQ(q, model.num_q(), "q");
            robot::KinematicsData data(model);
            double e_m = 0, e_rad = 0;
            ik::Residual(model, v, target, &data, &e_m, &e_rad);
            return py::make_tuple(e_m, e_rad);
          },
          py::arg("target"), py::arg("q"),
          "(position error m, rotation error rad) of q against target.");
}

void BindMetrics(py::module_& m) {
  py::class_<plan::CspaceMetric, std::shared_ptr<plan::CspaceMetric>>(
      m, "CspaceMetric",
      "The C-space metric d_config (thesis §6.1): an estimate in seconds of the time from one "
      "configuration to another (arm terms over the joint limits; a base change is fold → drive → "
      "unfold), with the scene's constants: the metric the plans' GTSP costs use.")
      .def(py::init([](const std::shared_ptr<PyScene>& scene) {
             const plan::PlannerOptions o = scene->PlannerOptions();
             return std::make_shared<plan::CspaceMetric>(
                 plan::ResolveMetricOptions(*scene->setup->model, o, scene->setup->fold));
           }),
           py::arg("scene"))
      .def(
          "__call__",
          [](const plan::CspaceMetric& d, const py::object& q1, const py::object& q2) {
            return d(ToQ(q1, d.size(), "q1"), ToQ(q2, d.size(), "q2"));
          },
          py::arg("q1"), py::arg("q2"), "d_config(q1, q2) in seconds.")
      .def(
          "evaluate",
          [](const plan::CspaceMetric& d, const py::object& q1, const py::object& q2) {
            return CostDict(d.Evaluate(ToQ(q1, d.size(), "q1"), ToQ(q2, d.size(), "q2")));
          },
          py::arg("q1"), py::arg("q2"),
          "The parts (s): base_moves, arm_s, fold_s, base_s (before k_config), unfold_s, total_s.")
      .def(
          "pairwise",
          [](const plan::CspaceMetric& d, const py::object& qs) {
            const Eigen::MatrixXd Q = RowsOf(qs, d.size(), "configurations");
            Eigen::MatrixXd D = Eigen::MatrixXd::Zero(Q.rows(), Q.rows());
            py::gil_scoped_release release;
            for (Eigen::Index i = 0; i < Q.rows(); ++i)
              for (Eigen::Index j = 0; j < Q.rows(); ++j)
                if (i != j) D(i, j) = d(Q.row(i).transpose(), Q.row(j).transpose());
            return D;
          },
          py::arg("configurations"),
          "(N, N) matrix of d_config between the rows of an (N, n) array (s).")
      .def_property_readonly("size", &plan::CspaceMetric::size, "Entries of a configuration.")
      .def_property_readonly("k_config",
                             [](const plan::CspaceMetric& d) { return d.options().k_config; });

  py::class_<tasks::TaskMetricOptions>(
      m, "TspaceMetric",
      "The T-space metric d_tasks (thesis §5.2, eq. 3): sqrt(‖O_v − O_u‖² + k_tasks · θ²) in m, θ "
      "the angle between approach axes ('axis') or the rotation angle ('pose').")
      .def(py::init([](double k_tasks, const std::string& kind) {
             tasks::TaskMetricOptions o;
             o.k_tasks = k_tasks;
             o.kind = tasks::TaskKindFromString(kind);
             o.Validate();
             return o;
           }),
           py::kw_only(), py::arg("k_tasks") = 0.1, py::arg("kind") = "axis",
           "k_tasks in m²/rad², ≥ 0; kind 'axis' or 'pose'.")
      .def_static(
          "for_scene",
          [](const std::shared_ptr<PyScene>& scene) { return scene->PlannerOptions().task_metric; },
          py::arg("scene"), "The scene's T-space metric (its k_tasks and rotation distance).")
      .def_readonly("k_tasks", &tasks::TaskMetricOptions::k_tasks)
      .def_property_readonly(
          "kind",
          [](const tasks::TaskMetricOptions& o) { return std::string(tasks::ToString(o.kind)); })
      .def(
          "__call__",
          [](const tasks::TaskMetricOptions& o, const py::object& p1, const py::object& q1,
             const py::object& p2, const py::object& q2) {
            tasks::Task a, b;
            a.p = ToVector3(p1, "p1");
            a.q = ToQuaternion(q1, "q1");
            b.p = ToVector3(p2, "p2");
            b.q = ToQuaternion(q2, "q2");
            return tasks::TaskDistance(a, b, o);
          },
          py::arg("p1"), py::arg("q1"), py::arg("p2"), py::arg("q2"),
          "d_tasks between task (p1 m, q1 (w, x, y, z)) and task (p2, q2), in m.")
      .def(
          "pairwise",
          [](const tasks::TaskMetricOptions& o, const py::object& positions,
             const py::object& quaternions) {
            const Eigen::MatrixXd P = RowsOf(positions, 3, "positions");
            const Eigen::MatrixXd Q = RowsOf(quaternions, 4, "quaternions");
            if (P.rows() != Q.rows())
              throw InputError("positions and quaternions: different numbers of rows");
            std::vector<tasks::Task> t(static_cast<size_t>(P.rows()));
            for (Eigen::Index i = 0; i < P.rows(); ++i) {
              auto& x = t[static_cast<size_t>(i)];
              x.p = P.row(i).transpose();
              x.q = Eigen::Quaterniond(Q(i, 0), Q(i, 1), Q(i, 2), Q(i, 3));
              if (x.q.norm() < 1e-12)
                throw InputError("quaternions[" + std::to_string(i) + "]: zero quaternion");
              x.q.normalize();
            }
            Eigen::MatrixXd D = Eigen::MatrixXd::Zero(P.rows(), P.rows());
            for (size_t i = 0; i < t.size(); ++i)
              for (size_t j = 0; j < t.size(); ++j)
                if (i != j)
                  D(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
                      tasks::TaskDistance(t[i], t[j], o);
            return D;
          },
          py::arg("positions"), py::arg("quaternions"),
          "(N, N) matrix of d_tasks between tasks given as (N, 3) positions and (N, 4) quaternions "
          "(m).");
}

}  // namespace manitour::python
