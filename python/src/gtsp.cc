// manitour.gtsp (issue 13): the native GTSP solver on numpy cost matrices and GTSP-LIB files.
#include <cmath>

#include "bindings.h"
#include "planner/common/error.h"
#include "planner/gtsp/exact.h"
#include "planner/gtsp/gtsplib.h"
#include "planner/gtsp/solver.h"

namespace manitour::python {

namespace {

using gtsp::Instance;
using InstancePtr = std::shared_ptr<Instance>;

// Cluster ids per vertex from either a length-n sequence of ids or a list of vertex lists.
std::vector<int> ClusterIds(const py::handle& clusters, int n) {
  if (clusters.is_none()) throw InputError("clusters: required with a cost matrix");
  const auto seq = py::reinterpret_borrow<py::sequence>(clusters);
  const bool nested =
      py::len(seq) > 0 && py::isinstance<py::sequence>(seq[0]) && !py::isinstance<py::str>(seq[0]);
  std::vector<int> ids;
  if (!nested) {
    ids = py::cast<std::vector<int>>(seq);
    if (static_cast<int>(ids.size()) != n) {
      throw InputError("clusters: expected one cluster id per vertex (" + std::to_string(n) +
                       "), found " + std::to_string(ids.size()));
    }
    return ids;
  }
  ids.assign(static_cast<size_t>(n), -1);
  int c = 0;
  for (const auto& members : seq) {
    for (int v : py::cast<std::vector<int>>(members)) {
      if (v < 0 || v >= n) {
        throw InputError("clusters[" + std::to_string(c) + "]: vertex " + std::to_string(v) +
                         " is outside 0 … " + std::to_string(n - 1));
      }
      if (ids[static_cast<size_t>(v)] >= 0) {
        throw InputError("clusters: vertex " + std::to_string(v) + " is in clusters " +
                         std::to_string(ids[static_cast<size_t>(v)]) + " and " + std::to_string(c));
      }
      ids[static_cast<size_t>(v)] = c;
    }
    ++c;
  }
  for (int v = 0; v < n; ++v) {
    if (ids[static_cast<size_t>(v)] < 0)
      throw InputError("clusters: vertex " + std::to_string(v) + " is in no cluster");
  }
  return ids;
}

InstancePtr FromMatrix(const py::handle& costs, const py::handle& clusters) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(costs);
  if (!a || a.ndim() != 2 || a.shape(0) != a.shape(1)) {
    throw InputError("costs: expected a square 2-D array of arc costs");
  }
  const int n = static_cast<int>(a.shape(0));
  std::vector<double> c(a.data(), a.data() + a.size());
  for (int u = 0; u < n; ++u) c[static_cast<size_t>(u) * n + u] = 0.0;  // the diagonal is ignored
  return std::make_shared<Instance>(Instance::Dense(n, ClusterIds(clusters, n), std::move(c)));
}

// An Instance, a GTSP-LIB path or a cost matrix (with clusters).
InstancePtr AsInstance(const py::handle& what, const py::handle& clusters) {
  if (py::isinstance<Instance>(what)) return what.cast<InstancePtr>();
  if (py::isinstance<py::str>(what) || py::hasattr(what, "__fspath__")) {
    const std::string path = py::str(what);
    py::gil_scoped_release release;
    return std::make_shared<Instance>(gtsp::ReadGtspLib(path));
  }
  return FromMatrix(what, clusters);
}

gtsp::Tour ToTour(const Instance& inst, const py::handle& tour, const std::string& what) {
  const auto t = py::cast<std::vector<int>>(tour);
  const std::string problem = gtsp::TourProblem(inst, t);
  if (!problem.empty()) throw InputError(what + ": " + problem);
  return t;
}

py::tuple Solve(const py::object& what, const py::object& clusters,
                std::optional<double> time_limit, uint64_t seed, const py::object& warm_start,
                int64_t max_iterations, const std::string& mode, int threads,
                std::optional<double> target_cost) {
  const InstancePtr inst = AsInstance(what, clusters);
  gtsp::SolverOptions o = gtsp::SolverOptions::Preset(mode, "mode");
  if (time_limit) o.time_limit_s = *time_limit;
  o.seed = seed;
  o.max_iterations = max_iterations;
  o.num_threads = threads;
  if (target_cost) o.target_cost = *target_cost;
  o.Validate();
  std::optional<gtsp::Tour> warm;
  if (!warm_start.is_none()) warm = ToTour(*inst, warm_start, "warm_start");
  PythonInterrupt interrupt;
  const StopCondition stop = interrupt.Condition();
  gtsp::SolveResult r;
  {
    py::gil_scoped_release release;
    r = gtsp::Solve(*inst, o, warm ? &*warm : nullptr, stop);
  }
  interrupt.RethrowIfRaised();
  py::dict stats;
  stats["iterations"] = r.iterations;
  stats["time_s"] = r.time_s;
  stats["best_time_s"] = r.best_time_s;
  stats["initial_cost"] = r.initial_cost;
  stats["stop"] = gtsp::ToString(r.stop);
  stats["clusters"] = inst->num_clusters();
  stats["vertices"] = inst->num_vertices();
  return py::make_tuple(IntArray(r.tour), r.cost, stats);
}

}  // namespace

void BindGtsp(py::module_& m) {
  py::class_<Instance, InstancePtr>(
      m, "Instance",
      "A Generalized TSP instance: n vertices in m clusters, arc costs u → v. A tour visits every "
      "cluster exactly once through one vertex (0-based vertex ids).")
      .def(py::init(&FromMatrix), py::arg("costs"), py::arg("clusters"),
           "From an (n, n) cost matrix (costs[u, v] = cost of u → v; the diagonal is ignored) and "
           "`clusters`: one cluster id in [0, m) per vertex, or a list of the clusters' vertex "
           "lists.")
      .def_property_readonly("num_vertices", &Instance::num_vertices)
      .def_property_readonly("num_clusters", &Instance::num_clusters)
      .def_property_readonly("symmetric", &Instance::symmetric)
      .def_property_readonly("dense", &Instance::dense,
                             "True when the costs are a matrix (else computed on demand).")
      .def_readwrite("name", &Instance::name)
      .def_property_readonly("cluster_of_vertex",
                             [](const Instance& i) { return IntArray(i.cluster_of_vertex()); })
      .def_property_readonly(
          "clusters",
          [](const Instance& i) {
            py::list l;
            for (int c = 0; c < i.num_clusters(); ++c) l.append(IntArray(i.cluster(c)));
            return l;
          },
          "The vertices of every cluster, ascending.")
      .def_property_readonly(
          "costs",
          [](const Instance& i) {
            if (i.num_vertices() > 20000)
              throw InputError("costs: the instance has more than 20000 vertices");
            const int n = i.num_vertices();
            py::array_t<double> a({n, n});
            double* d = a.mutable_data();
            py::gil_scoped_release release;
            for (int u = 0; u < n; ++u)
              for (int v = 0; v < n; ++v) d[static_cast<size_t>(u) * n + v] = i.Cost(u, v);
            return a;
          },
          "(n, n) cost matrix (computed for an on-demand instance).")
      .def(
          "cost",
          [](const Instance& i, int u, int v) {
            if (u < 0 || v < 0 || u >= i.num_vertices() || v >= i.num_vertices())
              throw py::index_error("vertex out of range");
            return i.Cost(u, v);
          },
          py::arg("u"), py::arg("v"))
      .def(
          "tour_cost",
          [](const Instance& i, const py::object& tour) {
            return gtsp::TourCost(i, ToTour(i, tour, "tour"));
          },
          py::arg("tour"), "Length of the closed tour. Raises ValueError for an invalid tour.")
      .def(
          "tour_problem",
          [](const Instance& i, const py::object& tour) {
            return gtsp::TourProblem(i, py::cast<std::vector<int>>(tour));
          },
          py::arg("tour"), "Why `tour` is not a valid GTSP tour, or '' if it is.")
      .def("__repr__", [](const Instance& i) {
        return "<manitour.gtsp.Instance " + (i.name.empty() ? std::string("") : i.name + ": ") +
               std::to_string(i.num_vertices()) + " vertices, " + std::to_string(i.num_clusters()) +
               " clusters>";
      });

  m.def(
      "read",
      [](const std::string& path) {
        py::gil_scoped_release release;
        return std::make_shared<Instance>(gtsp::ReadGtspLib(path));
      },
      py::arg("path"),
      "Reads a GTSP-LIB file. Raises ValueError 'FILE:LINE: expected …, found …'.");
  m.def(
      "write",
      [](const Instance& inst, const std::string& path, const py::object& name) {
        const std::string n = name.is_none()
                                  ? (inst.name.empty() ? std::string("manitour") : inst.name)
                                  : std::string(py::str(name));
        py::gil_scoped_release release;
        gtsp::WriteGtspLib(inst, n, path);
      },
      py::arg("instance"), py::arg("path"), py::arg("name") = py::none(),
      "Writes GTSP-LIB (EXPLICIT FULL_MATRIX) atomically; costs must be integers.");
  m.def("solve", &Solve, py::arg("costs"), py::arg("clusters") = py::none(), py::kw_only(),
        py::arg("time_limit") = py::none(), py::arg("seed") = 1, py::arg("warm_start") = py::none(),
        py::arg("max_iterations") = 0, py::arg("mode") = "default", py::arg("threads") = 1,
        py::arg("target_cost") = py::none(),
        R"doc(Solves a GTSP with the native heuristic solver (GLNS/GK family).

costs: an (n, n) numpy cost matrix with `clusters` (one id per vertex, or a list of vertex lists),
an Instance, or the path of a GTSP-LIB file.
time_limit: wall-clock limit (s); default the mode's time per cluster × clusters.
seed: random seed; max_iterations: stop after this many iterations (reproducible); mode: 'fast',
'default' or 'slow'; threads: independent search threads; target_cost: stop at this cost.
warm_start: a valid tour to start from (the result is never worse).
Returns (tour, cost, stats): tour a numpy array of 0-based vertex ids, one per cluster, in visiting
order (a cycle); cost its length; stats a dict (iterations, time_s, best_time_s, initial_cost, stop).
The GIL is released while solving.)doc");
  m.def(
      "solve_exact",
      [](const py::object& what, const py::object& clusters, int max_clusters) {
        const InstancePtr inst = AsInstance(what, clusters);
        gtsp::ExactOptions o;
        if (max_clusters < 1 || max_clusters > 30)
          throw InputError("max_clusters: expected 1 … 30");
        o.max_clusters = max_clusters;
        // Ctrl-C stops the dynamic programme (checked through PyErr_CheckSignals with the GIL
        // re-acquired) and raises KeyboardInterrupt.
        PythonInterrupt interrupt;
        const StopCondition stop = interrupt.Condition();
        gtsp::ExactResult r;
        {
          py::gil_scoped_release release;
          r = gtsp::SolveExact(*inst, o, stop);
        }
        interrupt.RethrowIfRaised();
        if (!r.optimal()) return py::object(py::none());
        return py::object(py::make_tuple(IntArray(r.tour), r.cost));
      },
      py::arg("costs"), py::arg("clusters") = py::none(), py::kw_only(),
      py::arg("max_clusters") = 20,
      "Optimal tour by dynamic programming (Held–Karp over clusters) for small instances: (tour, "
      "cost), or None when the instance exceeds max_clusters or 1 GiB of table.");
}

}  // namespace manitour::python
