// `manitour gtsp solve` and `manitour gtsp export-atsp`: the GTSP solver on GTSP-LIB files.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/common/stop_condition.h"
#include "planner/gtsp/gtsplib.h"
#include "planner/gtsp/solver.h"
#include "planner/gtsp/transform.h"
#include "tools/command.h"

namespace manitour::tools {
namespace {

int RunGtspSolve(int argc, char** argv) {
  CLI::App app("Solves a GTSP-LIB instance with the native GTSP solver.", argv[0]);
  std::string file, mode = "default", warm_path, tour_out;
  double time_limit_s = 0.0, target = -1.0;
  uint64_t seed = 1;
  int64_t max_iterations = 0;
  int threads = 1;
  bool json = false, cpu_time = false;
  app.add_option("FILE", file, "GTSP-LIB instance (.gtsp)")->required();
  app.add_option("--time-limit", time_limit_s, "seconds (default: the mode's seconds per cluster)");
  app.add_option("--seed", seed, "random seed");
  app.add_flag("--cpu-time", cpu_time, "the time limit counts CPU time, not the wall clock");
  gtsp::GtspLibOptions read_options;
  app.add_option("--max-dense-vertices", read_options.max_dense_vertices,
                 "largest instance whose costs are stored as an n x n matrix (above: computed on "
                 "demand from the coordinates)");
  app.add_option("--mode", mode, "fast | default | slow | reproducible");
  app.add_option("--max-iterations", max_iterations, "LNS iterations per thread (0: no limit)");
  double iterations_per_cluster = -1, stagnation_per_cluster = -1;
  app.add_option(
      "--iterations-per-cluster", iterations_per_cluster,
      "without --max-iterations: LNS iterations = this x clusters (default: the mode's)");
  app.add_option("--stagnation-per-cluster", stagnation_per_cluster,
                 "stop after this x clusters iterations without a new best (0: never; default: "
                 "the mode's)");
  app.add_option("--target", target, "stop at this cost or lower");
  app.add_option("--threads", threads, "search threads");
  app.add_option("--warm-start", warm_path, "tour file (1-based vertex ids) to start from");
  app.add_option("--tour-out", tour_out, "write the tour here (TSPLIB TOUR_SECTION)");
  double removal = -1.0, threshold = -1.0;
  int neighbors = -1;
  int64_t restart = -1;
  app.add_option("--restart-iterations", restart,
                 "return to the best tour after this many "
                 "iterations without a new best");
  app.add_option("--neighbors", neighbors, "candidate list length (0: scan the whole tour)");
  int population = -1;
  int64_t child_iterations = -1;
  app.add_option("--population", population,
                 "memetic population size (1: a single LNS walk; 0: automatic)");
  app.add_option("--child-iterations", child_iterations,
                 "LNS iterations per population member (0: clusters / 2)");
  app.add_option("--max-removal", removal, "largest fraction of clusters removed by one LNS step");
  app.add_option("--threshold", threshold, "initial acceptance threshold (fraction of the best)");
  app.add_flag("--json", json, "print one JSON object");
  ParseArgs(app, argc, argv);

  gtsp::SolverOptions options = gtsp::SolverOptions::Preset(mode, "--mode");
  // Given flags are taken as they are (NaN included) and checked by name; absent ones keep the
  // preset.
  if (app.count("--max-removal") > 0) {
    if (!(removal > 0.0 && removal <= 1.0)) {
      throw InputError("--max-removal: expected a fraction in (0, 1], found " +
                       std::to_string(removal));
    }
    options.max_removal_fraction = removal;
  }
  if (neighbors >= 0) options.neighbors = neighbors;
  if (population != -1) options.population_size = population;
  if (child_iterations != -1) options.child_iterations = child_iterations;
  if (restart >= 0) options.restart_iterations = restart;
  if (app.count("--threshold") > 0) {
    if (!(threshold >= 0.0 && threshold < 1.0)) {
      throw InputError("--threshold: expected a fraction in [0, 1), found " +
                       std::to_string(threshold));
    }
    options.initial_threshold = threshold;
  }
  options.time_limit_s = time_limit_s;
  options.seed = seed;
  options.max_iterations = max_iterations;
  if (iterations_per_cluster >= 0) options.iterations_per_cluster = iterations_per_cluster;
  if (stagnation_per_cluster >= 0) options.stagnation_per_cluster = stagnation_per_cluster;
  options.target_cost = target;
  options.num_threads = threads;
  options.cpu_time = cpu_time;
  if (!(time_limit_s >= 0.0) || !std::isfinite(time_limit_s))
    throw InputError("--time-limit: expected seconds >= 0, found " + std::to_string(time_limit_s));
  const gtsp::Instance instance = gtsp::ReadGtspLib(file, read_options);
  gtsp::Tour warm;
  if (!warm_path.empty()) {
    warm = gtsp::ReadTourFile(warm_path);
    const std::string why = gtsp::TourProblem(instance, warm);
    if (!why.empty()) throw InputError(warm_path + ": not a tour of " + file + ": " + why);
  }
  // Ctrl-C (SIGINT) or SIGTERM ends the search with the best tour so far; a second one kills.
  InstallInterruptHandler();
  const gtsp::SolveResult r = gtsp::Solve(instance, options, warm_path.empty() ? nullptr : &warm,
                                          StopCondition::OnInterrupt());
  if (!tour_out.empty()) {
    std::string text = "NAME : " + instance.name +
                       ".tour\nTYPE : TOUR\nDIMENSION : " + std::to_string(r.tour.size()) +
                       "\nTOUR_SECTION\n";
    for (int v : r.tour) text += std::to_string(v + 1) + "\n";
    WriteFileAtomic(tour_out, text + "-1\nEOF\n");
  }
  std::vector<int> one_based;
  for (int v : r.tour) one_based.push_back(v + 1);
  if (json) {
    nlohmann::json j;
    j["instance"] = instance.name;
    j["cost"] = r.cost;
    j["tour"] = one_based;
    j["time_s"] = r.time_s;
    j["best_time_s"] = r.best_time_s;
    j["clusters"] = instance.num_clusters();
    j["vertices"] = instance.num_vertices();
    j["iterations"] = r.iterations;
    j["initial_cost"] = r.initial_cost;
    j["stop"] = gtsp::ToString(r.stop);
    j["interrupted"] = r.stop == gtsp::StopReason::kInterrupted;
    j["hit_time_limit"] = r.hit_time_limit;
    j["symmetric"] = instance.symmetric();
    std::cout << j.dump() << "\n";
  } else {
    std::cout << instance.name << ": " << instance.num_clusters() << " clusters, "
              << instance.num_vertices() << " vertices\ncost " << r.cost << " (first tour "
              << r.initial_cost << ") after " << r.iterations << " iterations in " << r.time_s
              << " s (best at " << r.best_time_s << " s), stop: " << gtsp::ToString(r.stop)
              << (r.hit_time_limit ? " (the time cap was hit)" : "") << "\ntour:";
    for (int v : one_based) std::cout << " " << v;
    std::cout << "\n";
    if (r.stop == gtsp::StopReason::kInterrupted) {
      std::cout << "interrupted: the best tour found before the signal\n";
    }
  }
  return 0;
}

int RunGtspExportAtsp(int argc, char** argv) {
  CLI::App app(
      "Writes the Noon-Bean ATSP (or, with --symmetric, its Jonker-Volgenant TSP) of a "
      "GTSP-LIB instance in TSPLIB format.",
      argv[0]);
  std::string file, out;
  bool symmetric = false, json = false;
  app.add_option("FILE", file, "GTSP-LIB instance (.gtsp)")->required();
  app.add_option("OUT", out, "output TSPLIB file")->required();
  app.add_flag("--symmetric", symmetric, "apply Jonker-Volgenant too: a symmetric TSP of 2n nodes");
  app.add_flag("--json", json, "print one JSON object");
  ParseArgs(app, argc, argv);
  const gtsp::Instance instance = gtsp::ReadGtspLib(file);
  gtsp::MatrixTsp tsp = gtsp::NoonBean(instance);
  if (symmetric) tsp = gtsp::JonkerVolgenant(tsp);
  WriteFileAtomic(
      out, gtsp::FormatTsplib(tsp, instance.name + (symmetric ? ".stsp" : ".atsp"), symmetric));
  if (json) {
    nlohmann::json j;
    j["out"] = out;
    j["nodes"] = tsp.n;
    j["offset"] = tsp.offset;
    j["type"] = symmetric ? "TSP" : "ATSP";
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "wrote " << out << ": " << (symmetric ? "TSP" : "ATSP") << " of " << tsp.n
              << " nodes; tour cost = GTSP cost + " << tsp.offset << "\n";
  }
  return 0;
}

}  // namespace

MANITOUR_COMMAND("gtsp solve", "solve a GTSP-LIB instance (native GTSP solver)", RunGtspSolve);
MANITOUR_COMMAND("gtsp export-atsp", "write the Noon-Bean ATSP of a GTSP-LIB instance (TSPLIB)",
                 RunGtspExportAtsp);

}  // namespace manitour::tools
