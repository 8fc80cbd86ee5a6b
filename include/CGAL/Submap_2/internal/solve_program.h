// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: running a MixedIntegerProgramTraits model and reading back integer values.
#ifndef CGAL_SUBMAP_2_INTERNAL_SOLVE_PROGRAM_H
#define CGAL_SUBMAP_2_INTERNAL_SOLVE_PROGRAM_H

#include <CGAL/Submap_2/Submap_error.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#ifdef CGAL_USE_GLPK
#include <glpk.h>
#endif

namespace CGAL {
namespace Submap_2 {
namespace internal {

// Solves `program`, adding the wall time to `seconds`. Returns false when the solver reports
// failure (infeasible, or gave up); `message` then holds its reason.
template <class MIPTraits>
bool solve_program(MIPTraits& program, double& seconds, std::string& message)
{
#ifdef CGAL_USE_GLPK
  glp_term_out(GLP_OFF); // GLPK otherwise prints its progress and errors to stdout
#endif
  const auto start = std::chrono::steady_clock::now();
  const bool ok = program.solve();
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(!ok) message = program.error_message();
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
