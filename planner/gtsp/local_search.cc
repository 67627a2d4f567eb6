// Local search of the heuristic solver: re-insertion, 2-opt, or-opt and cluster optimisation.
#include <algorithm>
#include <cmath>

#include "planner/gtsp/search_internal.h"
#include "planner/gtsp/solver.h"

namespace manitour::gtsp::internal {

LocalSearch::LocalSearch(const Instance& instance, const ClusterNeighbors& neighbors)
    : instance_(instance),
      nb_(neighbors),
      m_(instance.num_clusters()),
      pos_(instance.num_clusters()),
      dirty_(instance.num_clusters(), 0),
      touched_flag_(instance.num_clusters(), 0) {}

void LocalSearch::Reindex() {
  for (int i = 0; i < m_; ++i) pos_[instance_.cluster_of(t_[i])] = i;
  prefix_valid_ = false;
}

void LocalSearch::UpdatePrefix() {
  if (prefix_valid_) return;
  pf_.assign(m_, 0.0);
  pb_.assign(m_, 0.0);
  for (int l = 0; l + 1 < m_; ++l) {
    pf_[l + 1] = pf_[l] + D(t_[l], t_[l + 1]);
    pb_[l + 1] = pb_[l] + D(t_[l + 1], t_[l]);
  }
  prefix_valid_ = true;
}

void LocalSearch::Mark(int vertex) {
  const int c = instance_.cluster_of(vertex);
  if (!dirty_[c]) {
    dirty_[c] = 1;
    queue_.push_back(c);
  }
  if (!touched_flag_[c]) {
    touched_flag_[c] = 1;
    touched_.push_back(c);
  }
}

bool LocalSearch::OptimizeTouchedWindows() {
  // Windows of ±kWindowMargin positions around the touched clusters, merged where they overlap.
  std::vector<int> at;
  at.reserve(touched_.size());
  for (int c : touched_) at.push_back(pos_[c]), touched_flag_[c] = 0;
  touched_.clear();
  if (at.empty()) return false;
  std::sort(at.begin(), at.end());
  bool improved = false;
  auto run = [&](int from, int len) {
    len = std::min(len, m_ - 2);
    if (OptimizeWindow(instance_, t_, from, len) > eps_) {
      improved = true;
      for (int k = -1; k <= len; ++k) Mark(t_[((from + k) % m_ + m_) % m_]);
    }
  };
  int from = at[0] - kWindowMargin, to = at[0] + kWindowMargin;
  for (std::size_t i = 1; i < at.size(); ++i) {
    if (at[i] - kWindowMargin <= to + 1) {
      to = at[i] + kWindowMargin;
    } else {
      run(from, to - from + 1);
      from = at[i] - kWindowMargin, to = at[i] + kWindowMargin;
    }
  }
  run(from, to - from + 1);
  prefix_valid_ = false;
  return improved;
}

void LocalSearch::Run(Tour& tour, const std::vector<int>& dirty, const Deadline& deadline) {
  if (m_ < 3) {
    OptimizeVertices(instance_, tour);
    return;
  }
  t_ = tour;
  Reindex();
  double cost = TourCost(instance_, t_);
  eps_ = 1e-9 * std::max(1.0, std::fabs(cost) / m_);
  queue_.clear();
  std::fill(dirty_.begin(), dirty_.end(), 0);
  for (int c : touched_) touched_flag_[c] = 0;
  touched_.clear();
  if (dirty.empty()) {
    for (int i = m_ - 1; i >= 0; --i) Mark(t_[i]);
  } else {
    for (int c : dirty) Mark(instance_.cluster(c)[0]);
  }
  int steps = 0;
  for (;;) {
    while (!queue_.empty()) {
      if ((++steps & 31) == 0 && deadline.Expired()) break;
      const int c = queue_.back();
      queue_.pop_back();
      dirty_[c] = 0;
      const int p = pos_[c];
      if (TryReinsert(p) || TryTwoOpt(p) || TryOrOpt(p, 2) || TryOrOpt(p, 3)) Mark(t_[pos_[c]]);
    }
    if (!queue_.empty()) break;  // deadline
    if (m_ > kWindowedClusters) {
      if (!OptimizeTouchedWindows()) break;
      if (deadline.Expired()) break;
      continue;
    }
    scratch_ = t_;
    const double before = TourCost(instance_, t_);
    const double after = OptimizeVertices(instance_, scratch_);
    if (!(after < before - eps_)) break;
    for (int i = 0; i < m_; ++i) {
      if (scratch_[i] != t_[i]) {
        Mark(scratch_[(i + m_ - 1) % m_]);
        Mark(scratch_[i]);
        Mark(scratch_[(i + 1) % m_]);
      }
    }
    t_.swap(scratch_);
    Reindex();
    if (deadline.Expired()) break;
  }
  // The tour only ever improved; keep it.
  tour = t_;
}

bool LocalSearch::TryReinsert(int p) {
  const int a = t_[(p + m_ - 1) % m_], v = t_[p], b = t_[(p + 1) % m_];
  const std::vector<int>& members = instance_.cluster(instance_.cluster_of(v));
  const double gain = D(a, v) + D(v, b) - D(a, b);
  double best = -eps_;
  int best_w = -1, best_q = -1;  // insert best_w after position best_q (q == p-1: in place)
  for (int w : members) {
    const double d = D(a, w) + D(w, b) - D(a, b) - gain;
    if (d < best) best = d, best_w = w, best_q = (p + m_ - 1) % m_;
  }
  auto try_edge = [&](int q) {
    if (q == p || q == (p + m_ - 1) % m_) return;
    const int x = t_[q], y = t_[(q + 1) % m_];
    const double base = -D(x, y) - gain;
    for (int w : members) {
      const double d = D(x, w) + D(w, y) + base;
      if (d < best) best = d, best_w = w, best_q = q;
    }
  };
  if (nb_.empty()) {
    for (int q = 0; q < m_; ++q) try_edge(q);
  } else {
    const int* near = nb_.of(instance_.cluster_of(v));
    for (int i = 0; i < nb_.k; ++i) {
      const int q = pos_[near[i]];
      try_edge((q + m_ - 1) % m_);
      try_edge(q);
    }
  }
  if (best_w < 0) return false;
  const int x = t_[best_q], y = t_[(best_q + 1) % m_];
  t_.erase(t_.begin() + p);
  if (best_q == (p + m_ - 1) % m_) {
    t_.insert(t_.begin() + p, best_w);
  } else {
    const int q = best_q < p ? best_q : best_q - 1;
    t_.insert(t_.begin() + q + 1, best_w);
  }
  Reindex();
  Mark(a), Mark(b), Mark(x), Mark(y);
  return true;
}

bool LocalSearch::TryTwoOpt(int p) {
  const bool asym = !instance_.symmetric();
  if (asym) UpdatePrefix();
  double best = -eps_;
  int best_e1 = -1, best_e2 = -1;
  auto try_pair = [&](int e, int f) {
    const int e1 = std::min(e, f), e2 = std::max(e, f);
    if (e2 - e1 < 2 || (e1 == 0 && e2 == m_ - 1)) return;
    const int a = t_[e1], b = t_[e1 + 1], c = t_[e2], d = t_[(e2 + 1) % m_];
    double delta = D(a, c) + D(b, d) - D(a, b) - D(c, d);
    if (asym) delta += (pb_[e2] - pb_[e1 + 1]) - (pf_[e2] - pf_[e1 + 1]);
    if (delta < best) best = delta, best_e1 = e1, best_e2 = e2;
  };
  if (nb_.empty()) {
    for (int e : {(p + m_ - 1) % m_, p}) {
      for (int f = 0; f < m_; ++f) try_pair(e, f);
    }
  } else {
    // New arcs between t[p] and a vertex of a nearby cluster.
    const int* near = nb_.of(instance_.cluster_of(t_[p]));
    for (int i = 0; i < nb_.k; ++i) {
      const int j = pos_[near[i]];
      try_pair(p, j);
      try_pair((p + m_ - 1) % m_, (j + m_ - 1) % m_);
    }
  }
  if (best_e1 < 0) return false;
  Mark(t_[best_e1]), Mark(t_[best_e1 + 1]), Mark(t_[best_e2]), Mark(t_[(best_e2 + 1) % m_]);
  std::reverse(t_.begin() + best_e1 + 1, t_.begin() + best_e2 + 1);
  Reindex();
  return true;
}

bool LocalSearch::TryOrOpt(int p, int length) {
  if (m_ < length + 3) return false;
  // Indices stay within (-m, 2m).
  auto at = [&](int i) { return t_[i < 0 ? i + m_ : (i >= m_ ? i - m_ : i)]; };
  const int s0 = at(p), sl = at(p + length - 1), a = at(p - 1), b = at(p + length);
  double fwd = 0.0, rev = 0.0;
  for (int i = 0; i + 1 < length; ++i) {
    fwd += D(at(p + i), at(p + i + 1));
    rev += D(at(p + i + 1), at(p + i));
  }
  const double gain = D(a, s0) + D(sl, b) - D(a, b);
  double best = -eps_;
  int best_q = -1;
  bool best_rev = false;
  // Edges (x, y) of the tour without the segment: positions p+length .. p-2 (cyclic).
  auto try_edge = [&](int q) {
    const int x = at(q), y = at(q + 1);
    const double base = -D(x, y) - gain;
    const double df = D(x, s0) + D(sl, y) + base;
    const double dr = D(x, sl) + D(s0, y) + rev - fwd + base;
    if (df < best) best = df, best_q = q, best_rev = false;
    if (dr < best) best = dr, best_q = q, best_rev = true;
  };
  if (nb_.empty()) {
    for (int k = 0; k < m_ - length - 1; ++k) try_edge(p + length + k);
  } else {
    for (int end : {s0, sl}) {
      const int* near = nb_.of(instance_.cluster_of(end));
      for (int i = 0; i < nb_.k; ++i) {
        const int j = pos_[near[i]];
        for (int e : {j - 1, j}) {
          const int off = ((e - p) % m_ + m_) % m_;  // edge e as p + off
          if (off >= length && off <= m_ - 2) try_edge(p + off);
        }
      }
    }
  }
  if (best_q < 0) return false;
  const int x = at(best_q), y = at(best_q + 1);
  // Rebuild: the rest of the tour from b, with the segment after x.
  scratch_.clear();
  for (int k = 0; k < m_ - length; ++k) {
    const int q = p + length + k;
    scratch_.push_back(at(q));
    if (q == best_q) {
      for (int i = 0; i < length; ++i) {
        scratch_.push_back(best_rev ? at(p + length - 1 - i) : at(p + i));
      }
    }
  }
  t_.swap(scratch_);
  Reindex();
  Mark(a), Mark(b), Mark(x), Mark(y), Mark(s0), Mark(sl);
  return true;
}

}  // namespace manitour::gtsp::internal
