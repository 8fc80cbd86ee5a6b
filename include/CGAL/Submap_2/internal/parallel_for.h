// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: independent tasks (a model's faces) on several threads, with results that do not
// depend on how many.
#ifndef CGAL_SUBMAP_2_INTERNAL_PARALLEL_FOR_H
#define CGAL_SUBMAP_2_INTERNAL_PARALLEL_FOR_H

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// The threads `number_of_threads` asks for: itself if positive, else the machine's cores.
inline unsigned threads_to_use(int number_of_threads)
{
  if(number_of_threads > 0) return unsigned(number_of_threads);
  return std::max(1u, std::thread::hardware_concurrency());
}

// Runs task(i) for every i in [0, n), each once, on `threads` new threads that take the
// indices in increasing order; the caller keeps what task(i) makes at index i. Once a task
// throws, no larger index is started, and after all threads end the exception of the smallest
// index is rethrown: the one a loop over the indices on one thread would have thrown. Each task
// runs on a thread of its own making, never the caller's, so that thread-local state (the run's
// deadline) is the task's, however many threads there are. Each thread calls `at_thread_end()`
// last, to free what the tasks' libraries keep per thread.
template <class Task, class AtThreadEnd>
void parallel_for(std::size_t n, unsigned threads, const Task& task, const AtThreadEnd& at_thread_end)
{
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> first_failed{n};
  std::vector<std::exception_ptr> error(n);
  const auto work = [&] {
    for(std::size_t i; (i = next.fetch_add(1)) < n;) {
      if(i > first_failed.load()) break; // a serial loop would have stopped before it
      try {
        task(i);
      } catch(...) {
        error[i] = std::current_exception();
        for(std::size_t f = first_failed.load(); i < f && !first_failed.compare_exchange_weak(f, i);) {}
      }
    }
    at_thread_end();
  };
  std::vector<std::thread> pool;
  for(unsigned t = 0; t < std::min<std::size_t>(threads, std::max<std::size_t>(n, 1)); ++t) {
    try {
      pool.emplace_back(work);
    } catch(const std::system_error&) { // no more threads to be had: those started do it all
      if(pool.empty()) throw;
      break;
    }
  }
  for(auto& t : pool) t.join();
  if(first_failed.load() < n) std::rethrow_exception(error[first_failed.load()]);
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_PARALLEL_FOR_H
