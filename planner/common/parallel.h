#pragma once
/// @file
/// The planner's one way to run independent work items in parallel (TBB; callers link TBB::tbb).

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstddef>

#if defined(__SANITIZE_THREAD__)
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>
#endif

namespace manitour {

#if defined(__SANITIZE_THREAD__)
/// ThreadSanitizer builds (make test-tsan): Debian's TBB is not instrumented, so TSan sees neither
/// its scheduler's synchronisation nor its work stealing and reports TBB's own internals. There the
/// same items run on plain threads taking indices from one counter (thread start and join are
/// seen), with the first exception rethrown, as TBB does: what TSan checks is that the items are
/// independent.
template <class Fn>
void ParallelFor(int threads, std::size_t n, const Fn& fn) {
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers = std::min(n, threads > 0 ? static_cast<std::size_t>(threads) : cores);
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        fn(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;  // no new items
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}
#else
/// Runs fn(i) for every i in [0, n) on `threads` worker threads (0 = all cores). The items must
/// be independent (each writes only its own results), so that results do not depend on `threads`.
template <class Fn>
void ParallelFor(int threads, std::size_t n, const Fn& fn) {
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] { tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) { fn(i); }); });
}
#endif

}  // namespace manitour
