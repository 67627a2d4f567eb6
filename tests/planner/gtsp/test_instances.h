#pragma once
// Small random GTSP instances and GTSP-LIB paths for the gtsp tests.
#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "planner/gtsp/instance.h"

namespace manitour::gtsp::testing {

/// A random valid tour of `inst`: the clusters in random order, a random vertex of each.
inline Tour RandomTour(const Instance& inst, std::mt19937_64& rng) {
  std::vector<int> order(inst.num_clusters());
  for (int c = 0; c < inst.num_clusters(); ++c) order[c] = c;
  std::shuffle(order.begin(), order.end(), rng);
  Tour t;
  for (int c : order) {
    const std::vector<int>& v = inst.cluster(c);
    t.push_back(v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)]);
  }
  return t;
}

/// Random instance: n vertices in m non-empty clusters, integer costs in [1, 100]; symmetric or
/// not.
inline Instance RandomInstance(int n, int m, bool symmetric, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<int> cluster(n);
  for (int v = 0; v < n; ++v) {
    cluster[v] = v < m ? v : std::uniform_int_distribution<int>(0, m - 1)(rng);
  }
  std::vector<double> cost(static_cast<std::size_t>(n) * n, 0.0);
  std::uniform_int_distribution<int> w(1, 100);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      if (u == v) continue;
      if (symmetric && v < u)
        cost[u * n + v] = cost[v * n + u];
      else
        cost[u * n + v] = w(rng);
    }
  }
  return Instance::Dense(n, cluster, cost);
}

/// Path of a GTSP-LIB file among the test data (tests/data/gtsplib: the few files the tests read,
/// copied from GTSP-LIB with their rows of its optimum table).
inline std::string GtspLibPath(const std::string& name) {
  return std::string(MANITOUR_SOURCE_DIR) + "/tests/data/gtsplib/" + name + ".gtsp";
}

/// The `value` column of tests/data/gtsplib/optimum_table.csv for `name` (-1 if absent).
inline double TableOptimum(const std::string& name) {
  std::ifstream in(std::string(MANITOUR_SOURCE_DIR) + "/tests/data/gtsplib/optimum_table.csv");
  std::string line;
  std::getline(in, line);  // header: instance,n_vertices,m_clusters,symmetric,file_TYPE,...,value
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    std::string cell;
    for (int i = 0; i < 8 && std::getline(row, cell, ','); ++i) cells.push_back(cell);
    if (cells.size() == 8 && cells[0] == name) return std::stod(cells[7]);
  }
  return -1.0;
}

}  // namespace manitour::gtsp::testing
