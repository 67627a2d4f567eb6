// Local search of the heuristic solver: re-insertion, 2-opt, or-opt and cluster optimisation.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "planner/common/demand.h"
#include "planner/gtsp/search_internal.h"
#include "planner/gtsp/solver.h"

namespace manitour::gtsp::internal {

LocalSearch::LocalSearch(const Instance& instance, const ClusterNeighbors& neighbors)
    : instance_(instance),
      nb_(neighbors),
      m_(instance.num_clusters()),
      pos_(instance.num_clusters()),
      dirty_(instance.num_clusters(), 0),
      touched_flag_(instance.num_clusters(), 0),
      geometric_(instance.num_clusters() > kSingleWalkClusters && !instance.points().empty()),
      seen_(instance.num_clusters(), 0) {}

void LocalSearch::NewStamp() {
  if (++stamp_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    stamp_ = 1;
  }
}

void LocalSearch::Reindex() {
  for (int i = 0; i < m_; ++i) pos_[instance_.cluster_of(t_[i])] = i;
  prefix_valid_ = false;
}

void LocalSearch::ReindexRange(int from, int to) {
  for (int i = from; i <= to; ++i) pos_[instance_.cluster_of(t_[i])] = i;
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

bool LocalSearch::OptimizeWholeTour() {
  scratch_ = t_;
  const double before = TourCost(instance_, t_);
  const double after = OptimizeVertices(instance_, scratch_);
  if (!(after < before - eps_)) return false;
  for (int i = 0; i < m_; ++i) {
    if (scratch_[i] != t_[i]) {
      Mark(scratch_[(i + m_ - 1) % m_]);
      Mark(scratch_[i]);
      Mark(scratch_[(i + 1) % m_]);
    }
  }
  t_.swap(scratch_);
  Reindex();
  return true;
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
  const bool segment_moves = geometric_ && instance_.symmetric() && !nb_.empty();
  int steps = 0;
  int64_t moves = 0, moves_at_pass = dirty.empty() ? 0 : -1;  // the first pass is over all
  for (;;) {
    while (!queue_.empty()) {
      if ((++steps & 31) == 0 && deadline.Expired()) break;
      const int c = queue_.back();
      queue_.pop_back();
      dirty_[c] = 0;
      const int p = pos_[c];
      if (TryReinsert(p) || TryTwoOpt(p) || TryOrOpt(p, 2) || TryOrOpt(p, 3) ||
          (segment_moves && TrySegmentInsertion(p))) {
        Mark(t_[pos_[c]]);
        ++moves;
      }
    }
    if (!queue_.empty()) break;  // deadline
    if ((m_ > kWindowedClusters || geometric_) ? OptimizeTouchedWindows() : OptimizeWholeTour()) {
      ++moves;
      if (deadline.Expired()) break;
      continue;
    }
    // The don't-look bits miss moves into edges made elsewhere (a cluster is re-examined when its
    // own edges change, not when a better place appears), and, with asymmetric costs, 2-opt moves
    // whose reversed path changed inside. On large geometric instances, a search of the whole tour
    // ends with passes over every cluster until one changes nothing: then no move of the
    // candidate lists improves the tour.
    if (!geometric_ || !dirty.empty() || moves == moves_at_pass || deadline.Expired()) {
      break;
    }
    moves_at_pass = moves;
    for (int i = m_ - 1; i >= 0; --i) Mark(t_[i]);
    for (int c : touched_) touched_flag_[c] = 0;
    touched_.clear();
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
    // Nearby clusters are often consecutive in the tour: each edge is tried once.
    NewStamp();
    const int* near = nb_.of(instance_.cluster_of(v));
    for (int i = 0; i < nb_.k; ++i) {
      const int q = pos_[near[i]];
      const int before = q == 0 ? m_ - 1 : q - 1;
      if (!Seen(before)) try_edge(before);
      if (!Seen(q)) try_edge(q);
    }
  }
  if (best_w < 0) return false;
  const int x = t_[best_q], y = t_[(best_q + 1) % m_];
  // As erasing position p and inserting best_w after best_q: a rotation of the positions between.
  if (best_q == (p + m_ - 1) % m_) {
    t_[p] = best_w;
    prefix_valid_ = false;
  } else if (best_q > p) {
    std::rotate(t_.begin() + p, t_.begin() + p + 1, t_.begin() + best_q + 1);
    t_[best_q] = best_w;
    ReindexRange(p, best_q);
  } else {
    std::rotate(t_.begin() + best_q + 1, t_.begin() + p, t_.begin() + p + 1);
    t_[best_q + 1] = best_w;
    ReindexRange(best_q + 1, p);
  }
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
  ReindexRange(best_e1 + 1, best_e2);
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
    // The two ends' nearby clusters overlap, and are often consecutive: each edge is tried once.
    NewStamp();
    for (int end : {s0, sl}) {
      const int* near = nb_.of(instance_.cluster_of(end));
      for (int i = 0; i < nb_.k; ++i) {
        const int j = pos_[near[i]];
        for (int e : {j - 1, j}) {
          const int off = ((e - p) % m_ + m_) % m_;  // edge e as p + off
          if (off >= length && off <= m_ - 2 && !Seen(off)) try_edge(p + off);
        }
      }
    }
  }
  if (best_q < 0) return false;
  const int x = at(best_q), y = at(best_q + 1);
  Mark(a), Mark(b), Mark(x), Mark(y), Mark(s0), Mark(sl);
  if (geometric_) {
    const std::pair<int, int> range = MoveSegment(t_, p, length, best_q, best_rev);
    ReindexRange(range.first, range.second);
    return true;
  }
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
  return true;
}

// The segment s … e that starts at s = t[p] and runs in direction dir (+1: forward) goes between x
// and y, s next to x: arcs (a, s), (e, b) and (x, y) out, (x, s), (e, y) and (a, b) in, where a is
// before s and b after e (in direction dir), x is a candidate of s, y a tour neighbour of x and e a
// candidate of y. Searched sequentially with positive partial gains (as Lin–Kernighan):
// g1 = d(a, s) − d(s, x) > 0, then g1 + d(x, y) − d(y, e) > 0. An improving segment insertion has a
// rotation of its three arc exchanges whose partial gains are positive, so with complete
// candidate lists, once every cluster has been examined without a move, none improves the tour.
// Symmetric costs (the segment may be reversed).
bool LocalSearch::TrySegmentInsertion(int p) {
  auto at = [&](int i) { return t_[((i % m_) + m_) % m_]; };
  const int s = t_[p];
  const int* near_s = nb_.of(instance_.cluster_of(s));
  double best = eps_;
  int best_dir = 0, best_x = -1, best_y = -1, best_len = 0;
  for (int dir : {1, -1}) {
    const int a = at(p - dir);
    const double das = D(a, s);
    // Offsets in direction dir from p, in [0, m).
    auto offset = [&](int i) { return ((dir * (i - p)) % m_ + m_) % m_; };
    for (int i = 0; i < nb_.k; ++i) {
      const int px = pos_[near_s[i]];
      const int off_x = offset(px);
      if (off_x == m_ - 1) continue;  // x == a
      const int x = t_[px];
      const double g1 = das - D(s, x);
      if (!(g1 > eps_)) continue;
      for (int py : {px + 1 == m_ ? 0 : px + 1, px == 0 ? m_ - 1 : px - 1}) {
        const int off_y = offset(py);
        if (off_y == 0) continue;  // y == s
        const int y = t_[py];
        const double g2 = g1 + D(x, y);
        const int limit = std::min(off_x, off_y);  // the segment ends before x and y
        const int* near_y = nb_.of(instance_.cluster_of(y));
        for (int j = 0; j < nb_.k; ++j) {
          const int off_e = offset(pos_[near_y[j]]);
          if (off_e >= limit) continue;
          const int e = at(p + dir * off_e);
          const double g = g2 - D(y, e);
          if (!(g > eps_)) continue;
          const int b = at(p + dir * (off_e + 1));
          const double gain = g + D(e, b) - D(a, b);
          if (gain > best)
            best = gain, best_dir = dir, best_x = px, best_y = py, best_len = off_e + 1;
        }
      }
    }
  }
  if (best_dir == 0) return false;
  // As positions: the segment from `start`, forward, and the edge after q.
  const int start = best_dir > 0 ? p : ((p - best_len + 1) % m_ + m_) % m_;
  const bool y_after_x = best_y == (best_x + 1) % m_;
  const int q = y_after_x ? best_x : best_y;
  // s next to x: forward order x, s … e, y (y after x) or y, e … s, x (y before x).
  const bool reversed = (best_dir > 0) != y_after_x;
  const int off_q = ((q - start) % m_ + m_) % m_;
  if (off_q < best_len || off_q > m_ - 2) return false;  // not a segment move (cannot happen)
  const int a = at(p - best_dir), e = at(p + best_dir * (best_len - 1));
  const int b = at(p + best_dir * best_len), x = t_[best_x], y = t_[best_y];
  const std::pair<int, int> range = MoveSegment(t_, start, best_len, q, reversed);
  ReindexRange(range.first, range.second);
  Mark(a), Mark(b), Mark(x), Mark(y), Mark(s), Mark(e);
  return true;
}

std::pair<int, int> MoveSegment(Tour& t, int p, int length, int q, bool reversed) {
  const int m = static_cast<int>(t.size());
  p = (p % m + m) % m;
  q = (q % m + m) % m;
  const int off = ((q - p) % m + m) % m;  // q as p + off, length <= off <= m - 2
  MANITOUR_DEMAND(length >= 1 && off >= length && off <= m - 2);
  // Either the clusters after the segment up to q move back (fwd of them), or those from q + 1
  // up to the segment move forward (back of them): the fewer.
  const int fwd = off - length + 1, back = m - off - 1;
  std::pair<int, int> range;
  if (p + length > m || (fwd <= back ? p + off >= m : p < back)) {
    // That stretch wraps around the end of the array: rotate the whole array once.
    const int shift = fwd <= back ? p : (q + 1) % m;
    std::rotate(t.begin(), t.begin() + shift, t.end());
    p = ((p - shift) % m + m) % m;
    range = {0, m - 1};
  }
  if (fwd <= back) {
    std::rotate(t.begin() + p, t.begin() + p + length, t.begin() + p + off + 1);
    if (reversed) std::reverse(t.begin() + p + off + 1 - length, t.begin() + p + off + 1);
    if (range.second == 0) range = {p, p + off};
  } else {
    const int from = p - back;
    std::rotate(t.begin() + from, t.begin() + p, t.begin() + p + length);
    if (reversed) std::reverse(t.begin() + from, t.begin() + from + length);
    if (range.second == 0) range = {from, p + length - 1};
  }
  return range;
}

}  // namespace manitour::gtsp::internal
