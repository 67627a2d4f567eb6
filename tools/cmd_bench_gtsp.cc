// `manitour bench gtsp`: the GTSP solver on GTSP-LIB instances against the optimum table.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/common/text.h"
#include "planner/gtsp/gtsplib.h"
#include "planner/gtsp/solver.h"
#include "tools/command.h"

namespace manitour::tools {
namespace {

// instance name → optimal or best-known value, from a CSV with columns `instance` and `value`.
std::map<std::string, double> ReadOptima(const std::string& path) {
  std::map<std::string, double> optima;
  std::istringstream in(ReadFile(path));
  std::string line;
  int name_col = -1, value_col = -1, row = 0;
  while (std::getline(in, line)) {
    ++row;
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"')
        quoted = !quoted;
      else if (ch == ',' && !quoted)
        cells.push_back(cell), cell.clear();
      else
        cell += ch;
    }
    cells.push_back(cell);
    if (row == 1) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i] == "instance") name_col = static_cast<int>(i);
        if (cells[i] == "value") value_col = static_cast<int>(i);
      }
      if (name_col < 0 || value_col < 0) {
        throw InputError(AtLine(path, 1, "expected columns 'instance' and 'value'"));
      }
      continue;
    }
    if (static_cast<int>(cells.size()) <= std::max(name_col, value_col)) continue;
    try {
      optima[cells[name_col]] = std::stod(cells[value_col]);
    } catch (const std::exception&) {
      throw InputError(AtLine(
          path, row, "expected a number in column 'value', found '" + cells[value_col] + "'"));
    }
  }
  return optima;
}

std::string DefaultTable(const std::string& first_file) {
  const std::filesystem::path dir = std::filesystem::path(first_file).parent_path();
  for (const auto& p : {dir / "optimum_table.csv", dir / ".." / "optimum_table.csv"}) {
    if (std::filesystem::exists(p)) return p.string();
  }
  return "";
}

int RunBenchGtsp(int argc, char** argv) {
  CLI::App app(
      "Benchmarks the GTSP solver on GTSP-LIB files: cost, gap to the optimum table and "
      "time per instance, then the mean gap.",
      argv[0]);
  std::vector<std::string> files;
  double per_cluster_s = 0.02;
  int seeds = 3, threads = 1;
  std::string table, mode = "default";
  bool json = false, full_budget = false, cpu_time = false;
  app.add_flag("--full-budget", full_budget, "do not stop a run when it reaches the known optimum");
  app.add_option("FILES", files, "GTSP-LIB instances")->required();
  app.add_option("--time-limit-per-cluster", per_cluster_s, "seconds per cluster (budget)");
  app.add_flag("--cpu-time", cpu_time,
               "the budget counts the CPU time of the search threads, not the wall clock (for a "
               "shared machine)");
  app.add_option("--seeds", seeds,
                 "runs per instance, seeds 1..K (default 3); the table shows the mean gap, the "
                 "worst gap over the seeds and the mean time");
  app.add_option("--threads", threads, "search threads per run");
  gtsp::GtspLibOptions read_options;
  app.add_option("--max-dense-vertices", read_options.max_dense_vertices,
                 "largest instance whose costs are stored as an n x n matrix (above: computed on "
                 "demand from the coordinates)");
  app.add_option("--mode", mode, "solver preset: fast | default | slow");
  app.add_option("--optimum-table", table,
                 "CSV with columns instance,value (default: "
                 "optimum_table.csv beside or above the first file)");
  app.add_flag("--json", json, "print one JSON object");
  ParseArgs(app, argc, argv);
  if (!(per_cluster_s > 0.0)) throw InputError("--time-limit-per-cluster: expected > 0");
  if (seeds < 1) throw InputError("--seeds: expected >= 1, found " + std::to_string(seeds));
  if (table.empty()) table = DefaultTable(files[0]);
  const std::map<std::string, double> optima =
      table.empty() ? std::map<std::string, double>{} : ReadOptima(table);
  nlohmann::json rows = nlohmann::json::array();
  double gap_sum = 0.0, time_sum = 0.0, worst_gap = 0.0;
  int gap_count = 0;
  if (!json) {
    std::printf("%-16s %6s %7s %12s %12s %12s %9s %9s %8s\n", "instance", "m", "n", "optimum",
                "mean_cost", "best_cost", "gap_%", "worst_%", "time_s");
  }
  for (const std::string& file : files) {
    const gtsp::Instance instance = gtsp::ReadGtspLib(file, read_options);
    std::string name =
        instance.name.empty() ? std::filesystem::path(file).stem().string() : instance.name;
    double opt = -1.0;
    for (const auto& [key, value] : optima) {
      if (ToLower(key) == ToLower(name) ||
          ToLower(key) == ToLower(std::filesystem::path(file).stem().string())) {
        opt = value;
      }
    }
    double cost_sum = 0.0, best = 0.0, run_time = 0.0, worst = 0.0;
    nlohmann::json runs = nlohmann::json::array();
    for (int s = 1; s <= seeds; ++s) {
      gtsp::SolverOptions o = gtsp::SolverOptions::Preset(mode, "--mode");
      o.time_limit_s = per_cluster_s * instance.num_clusters();
      o.seed = static_cast<uint64_t>(s);
      o.num_threads = threads;
      o.cpu_time = cpu_time;
      if (opt >= 0.0 && !full_budget) o.target_cost = opt;
      const gtsp::SolveResult r = gtsp::Solve(instance, o);
      if (!gtsp::IsValidTour(instance, r.tour)) throw std::runtime_error("invalid tour on " + name);
      cost_sum += r.cost;
      best = s == 1 ? r.cost : std::min(best, r.cost);
      run_time += r.time_s;
      if (opt > 0.0) worst = std::max(worst, 100.0 * (r.cost - opt) / opt);
      runs.push_back({{"seed", s},
                      {"cost", r.cost},
                      {"time_s", r.time_s},
                      {"best_time_s", r.best_time_s},
                      {"iterations", r.iterations},
                      {"stop", gtsp::ToString(r.stop)}});
    }
    const double mean_cost = cost_sum / seeds;
    const double gap = opt > 0.0 ? 100.0 * (mean_cost - opt) / opt : 0.0;
    if (opt > 0.0) {
      gap_sum += gap;
      worst_gap = std::max(worst_gap, worst);
      ++gap_count;
    }
    time_sum += run_time / seeds;
    rows.push_back({{"instance", name},
                    {"clusters", instance.num_clusters()},
                    {"vertices", instance.num_vertices()},
                    {"optimum", opt},
                    {"mean_cost", mean_cost},
                    {"best_cost", best},
                    {"gap_percent", gap},
                    {"worst_gap_percent", worst},
                    {"mean_time_s", run_time / seeds},
                    {"runs", runs}});
    if (!json) {
      std::printf("%-16s %6d %7d %12.0f %12.1f %12.0f %9.4f %9.4f %8.3f\n", name.c_str(),
                  instance.num_clusters(), instance.num_vertices(), opt, mean_cost, best, gap,
                  worst, run_time / seeds);
      std::fflush(stdout);
    }
  }
  const double mean_gap = gap_count ? gap_sum / gap_count : 0.0;
  const double mean_time = files.empty() ? 0.0 : time_sum / files.size();
  if (json) {
    nlohmann::json j;
    j["instances"] = rows;
    j["mean_gap_percent"] = mean_gap;
    j["worst_gap_percent"] = worst_gap;
    j["mean_time_s"] = mean_time;
    j["time_limit_per_cluster_s"] = per_cluster_s;
    j["seeds"] = seeds;
    j["threads"] = threads;
    j["cpu_time"] = cpu_time;
    std::cout << j.dump() << "\n";
  } else {
    std::printf(
        "mean gap %.4f %%, worst run %.4f %%, mean time %.3f s (%d instances, %d seeds, "
        "%.4f %s s per cluster, %d thread(s))\n",
        mean_gap, worst_gap, mean_time, static_cast<int>(files.size()), seeds, per_cluster_s,
        cpu_time ? "CPU" : "wall-clock", threads);
  }
  return 0;
}

}  // namespace

MANITOUR_COMMAND("bench gtsp", "benchmark the GTSP solver on GTSP-LIB against known optima",
                 RunBenchGtsp);

}  // namespace manitour::tools
