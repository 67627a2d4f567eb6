#pragma once
/// @file
/// The planner's one way to run independent work items in parallel (TBB; callers link TBB::tbb).

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstddef>

namespace manitour {

/// Runs fn(i) for every i in [0, n) on `threads` worker threads (0 = all cores). The items must
/// be independent (each writes only its own results), so that results do not depend on `threads`.
template <class Fn>
void ParallelFor(int threads, std::size_t n, const Fn& fn) {
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] { tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) { fn(i); }); });
}

}  // namespace manitour
