// SPDX-License-Identifier: GPL-3.0-or-later
// What the fuzz harnesses ask of what a reader accepts: a failed property stops the run, which
// libFuzzer reports as a crash with its input.
#ifndef SUBMAP_2_FUZZ_CHECKS_H
#define SUBMAP_2_FUZZ_CHECKS_H

#include <cmath>

namespace fuzz {

inline void require(bool condition)
{
  if(!condition) __builtin_trap();
}

// Finite, and within the readers' 1e100.
template <class Point>
bool in_range(const Point& p)
{
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= 1e100 && std::abs(p.y()) <= 1e100;
}

} // namespace fuzz

#endif // SUBMAP_2_FUZZ_CHECKS_H
