#pragma once
/// @file
/// Transforms for users of ATSP/TSP solvers (LKH, Concorde): Noon–Bean (1993) GTSP → ATSP and
/// Jonker–Volgenant (1983) ATSP → symmetric TSP, written in TSPLIB format, with the mapping of a
/// tour of the transformed instance back to a GTSP tour (thesis §6.2, where OR-Tools on this
/// transform returned infeasible tours: the mapping reports that instead of hiding it).
#include <cstdint>
#include <string>
#include <vector>

#include "planner/gtsp/instance.h"

namespace manitour::gtsp {

/// A TSP/ATSP as an explicit integer matrix (row-major n×n).
struct MatrixTsp {
  int n = 0;
  std::vector<int64_t> cost;  ///< cost[i * n + j]: arc i → j
  int64_t offset = 0;         ///< cost(transformed tour) = cost(original tour) + offset
  int64_t At(int i, int j) const { return cost[static_cast<std::size_t>(i) * n + j]; }
};

/// Noon–Bean: vertices are kept; inside each cluster a zero-cost cycle over its vertices (ascending
/// ids); an arc x → w between clusters costs cost(next(x), w) + M, where next(x) follows x on its
/// cluster's cycle (a tour enters a cluster at v, sweeps its cycle, and leaves paying v's cost). M
/// = m · max|cost| + 1; other intra-cluster arcs cost a larger "infinity". An optimal ATSP tour
/// maps to an optimal GTSP tour, and cost_ATSP = cost_GTSP + m · M (`offset`). Costs are rounded to
/// integers.
MatrixTsp NoonBean(const Instance& instance);

/// Jonker–Volgenant: ATSP vertex i becomes i (in) and n + i (out) with the edge in–out of cost 0,
/// the edge out(i)–in(j) of cost c(i, j) + M, others "infinity". cost_STSP = cost_ATSP + n · M.
MatrixTsp JonkerVolgenant(const MatrixTsp& atsp);

/// TSPLIB text: TYPE ATSP or TSP, EDGE_WEIGHT_TYPE EXPLICIT, FULL_MATRIX.
std::string FormatTsplib(const MatrixTsp& tsp, const std::string& name, bool symmetric);

/// Maps an ATSP tour of NoonBean(instance) (all n vertices, 0-based) back to a GTSP tour: the first
/// vertex of every run of one cluster. Returns false (and a repaired tour that keeps the first run
/// of each cluster) if the ATSP tour visits some cluster in more than one run (not GTSP-feasible).
bool NoonBeanTourToGtsp(const Instance& instance, const std::vector<int>& atsp_tour,
                        Tour& gtsp_tour);

/// Maps a tour of JonkerVolgenant(atsp) (2n vertices) back to an ATSP tour (n vertices). Returns
/// false if the tour does not alternate in/out copies of the same vertex.
bool JonkerVolgenantTourToAtsp(int atsp_n, const std::vector<int>& stsp_tour,
                               std::vector<int>& atsp_tour);

}  // namespace manitour::gtsp
