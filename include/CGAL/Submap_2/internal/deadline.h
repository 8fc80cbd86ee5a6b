// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the time limit, the work count and the progress callback of a run, seen by every
// stage that could run long.
#ifndef CGAL_SUBMAP_2_INTERNAL_DEADLINE_H
#define CGAL_SUBMAP_2_INTERNAL_DEADLINE_H

#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/internal/point_text.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <string>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// A run's progress callback (the `progress` named parameter), shared by the threads of a
// model's faces: one call at a time, and once it has said stop, every thread stops.
using Progress_function = std::function<bool(const std::string& stage, double fraction)>; // as Progress_callback

struct Progress
{
  Progress_function callback;
  std::mutex mutex;
  std::string stopped_in; // the stage at which the callback said stop: written once, before `cancelled`
  std::atomic<bool> cancelled{false};
};

// The deadline of the run on this thread. `submap_2()` sets it for its duration (a
// `Deadline_scope`), so that stages called alone, and their signatures, know nothing of it.
struct Deadline
{
  std::chrono::steady_clock::time_point end;
  double limit = std::numeric_limits<double>::infinity(); // seconds, as the user gave it
  Progress* progress = nullptr; // none: nothing is reported
  double* work = nullptr;       // the run's work so far (add_work()), shared with an enclosing run

  static const Deadline*& current()
  {
    thread_local const Deadline* d = nullptr;
    return d;
  }
};

class Deadline_scope
{
public:
  // With a non-empty `progress`, the run reports to it (an enclosing run's callback holds
  // otherwise).
  explicit Deadline_scope(double seconds, const Progress_function& progress = {})
    : m_previous(Deadline::current())
  {
    m_progress.callback = progress;
    m_deadline.limit = seconds;
    // Far enough never to come, without overflowing the clock.
    const double capped = std::min(seconds, 1e9);
    m_deadline.end = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(capped));
    // An enclosing run's deadline still holds if it is earlier.
    if(m_previous && m_previous->end < m_deadline.end) m_deadline = *m_previous;
    m_deadline.progress = m_progress.callback ? &m_progress : m_previous ? m_previous->progress : nullptr;
    m_deadline.work = m_previous ? m_previous->work : &m_work;
    Deadline::current() = &m_deadline;
  }
  // A run on another thread under `outer`, the deadline of the thread that started it: the
  // same end and limit, and its own work count.
  explicit Deadline_scope(const Deadline& outer) : m_deadline(outer), m_previous(Deadline::current())
  {
    m_deadline.work = &m_work;
    Deadline::current() = &m_deadline;
  }
  ~Deadline_scope() { Deadline::current() = m_previous; }
  Deadline_scope(const Deadline_scope&) = delete;
  Deadline_scope& operator=(const Deadline_scope&) = delete;

private:
  Progress m_progress;
  double m_work = 0;
  Deadline m_deadline;
  const Deadline* m_previous;
};

// Seconds left before the deadline (infinity without one; 0 once it has passed).
inline double seconds_left()
{
  const Deadline* d = Deadline::current();
  if(!d) return std::numeric_limits<double>::infinity();
  return std::max(0.0, std::chrono::duration<double>(d->end - std::chrono::steady_clock::now()).count());
}

inline bool out_of_time() { return seconds_left() <= 0; }

// The run's work, in reference seconds: counts of what the long stages do (the MIP solver's
// simplex iterations and branch-and-bound nodes, the untangler's Newton steps, the fill's
// nodes, the smoother's sweeps), each weighted by its time on the development machine
// (doc/pipeline.md, "Robustness"). Unlike the clock it is the same on every run and under any
// load, so the package's own budgets (the disjunctive interval program's, the late corner
// attempts') are counted in it, and only the user's time limit in seconds.
inline void add_work(double reference_seconds)
{
  const Deadline* d = Deadline::current();
  if(d && d->work) *d->work += reference_seconds;
}

// The run's work so far, in reference seconds (0 outside one).
inline double work_done()
{
  const Deadline* d = Deadline::current();
  return d && d->work ? *d->work : 0.0;
}

inline Time_limit_reached time_limit_error(const std::string& stage)
{
  const Deadline* d = Deadline::current();
  const std::string limit = d ? shortest_text(d->limit) : std::string("?");
  return Time_limit_reached("the time limit of " + limit + " s was reached in " + stage +
                            "; allow more time (--time-limit) or use a larger size");
}

inline Cancelled cancelled_error(const std::string& stage)
{
  return Cancelled("the run was cancelled by its progress callback in " + stage);
}

// Throws Cancelled, naming the stage at which the progress callback said stop, once it has: at
// the end of a run too, as a stage that keeps an earlier mesh at its time limit may have caught
// the cancel.
inline void check_cancelled()
{
  const Deadline* d = Deadline::current();
  if(d && d->progress && d->progress->cancelled) throw cancelled_error(d->progress->stopped_in);
}

// Throws Time_limit_reached, naming `stage`, once the deadline has passed (Cancelled once the
// progress callback said stop).
inline void check_time(const char* stage)
{
  check_cancelled();
  if(out_of_time()) throw time_limit_error(stage);
}

// Tells the run's progress callback, if any, that `stage` is `fraction` done, and throws
// Cancelled if it (or an earlier call) said stop.
inline void report_progress(const char* stage, double fraction)
{
  const Deadline* d = Deadline::current();
  if(!d || !d->progress) return;
  Progress& p = *d->progress;
  {
    const std::lock_guard<std::mutex> lock(p.mutex);
    if(!p.cancelled && !p.callback(stage, std::clamp(fraction, 0.0, 1.0))) {
      p.stopped_in = stage;
      p.cancelled = true;
    }
  }
  check_cancelled();
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_DEADLINE_H
