// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: running a MixedIntegerProgramTraits model within the run's time limit and a work
// limit, counting its work, and reading back integer values.
#ifndef CGAL_SUBMAP_2_INTERNAL_SOLVE_PROGRAM_H
#define CGAL_SUBMAP_2_INTERNAL_SOLVE_PROGRAM_H

#include <CGAL/Submap_2/GLPK_mixed_integer_program_traits.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/internal/deadline.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// Whether a MIP traits class takes a time limit and reports its status, as
// Submap_2::GLPK_mixed_integer_program_traits does; other models are run as they are.
template <class T, class = void>
struct Has_program_status : std::false_type {};
template <class T>
struct Has_program_status<T, std::void_t<decltype(std::declval<T&>().set_time_limit(1.0)),
                                         decltype(std::declval<const T&>().status())>> : std::true_type {};

// Whether it also takes a work limit and counts its work, as GLPK's model does; the work of
// other models is not counted (their solves run to the time limit alone).
template <class T, class = void>
struct Has_program_work : std::false_type {};
template <class T>
struct Has_program_work<T, std::void_t<decltype(std::declval<T&>().set_work_limit(1.0)),
                                       decltype(std::declval<const T&>().work())>> : std::true_type {};

// Reference seconds per unit of GLPK's `work()`: the least-squares fit over the solves of 4,573
// programs of eight real faces on the development machine (doc/pipeline.md, "Robustness").
constexpr double glpk_seconds_per_work = 1.6e-8;

// Solves `program` within the time left to the run, adding the wall time to `seconds` and its
// work to the run's (add_work()).
// Returns true if it was solved, false if it is infeasible (or, for a traits class without a
// status, if the solver reports failure); `message` then holds the solver's reason.
// \throws Time_limit_reached, naming `stage`, when the limit comes first; Not_submappable when
//         the solver fails otherwise.
// `cap` bounds this one solve's work, in reference seconds: a program that does not finish
// within it fails the current attempt (Not_submappable), so that the next corner assignment is
// tried, rather than using up the run's time.
template <class MIPTraits>
bool solve_program(MIPTraits& program, double& seconds, std::string& message, const char* stage,
                   double cap = std::numeric_limits<double>::infinity())
{
  check_time(stage);
  const auto start = std::chrono::steady_clock::now();
  // A model that counts no work has the cap as seconds.
  if constexpr(Has_program_status<MIPTraits>::value)
    program.set_time_limit(Has_program_work<MIPTraits>::value ? seconds_left() : std::min(cap, seconds_left()));
  if constexpr(Has_program_work<MIPTraits>::value) program.set_work_limit(cap / glpk_seconds_per_work);
  const bool ok = program.solve();
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if constexpr(Has_program_work<MIPTraits>::value) add_work(program.work() * glpk_seconds_per_work);
  if(!ok) message = program.error_message();
  if constexpr(Has_program_status<MIPTraits>::value) {
    if(program.status() == Program_status::LIMIT_REACHED && !out_of_time())
      throw Not_submappable(std::string(stage) + ": the MIP solver did not finish within the work this solve may take (" +
                            std::to_string(int(std::ceil(cap * 1000))) + " ms on the reference machine)");
    if(program.status() == Program_status::LIMIT_REACHED) throw time_limit_error(stage);
    if(program.status() == Program_status::FAILED)
      throw Not_submappable(std::string(stage) + ": the MIP solver failed (" + message + ")");
  } else {
    check_time(stage); // a solver that knows no limit may have run past it
  }
  return ok;
}

// The least of the ascending `candidates` that is `feasible`, by binary search; feasibility is
// monotone, and the last candidate must be feasible.
template <class Predicate>
double least_feasible(const std::vector<double>& candidates, Predicate feasible)
{
  std::size_t first = 0, last = candidates.size() - 1;
  while(first < last) {
    const std::size_t mid = (first + last) / 2;
    if(feasible(candidates[mid])) last = mid; else first = mid + 1;
  }
  return candidates[first];
}

template <class Variable>
int integer_value(const Variable* v)
{
  return static_cast<int>(std::lround(v->solution_value()));
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_SOLVE_PROGRAM_H
