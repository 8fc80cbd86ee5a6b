// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the resolution at which the stages compare measured quantities. Decisions that are
// ties at this resolution (a symmetric face, an edge of exactly 2.5 sizes) must not be decided
// by rounding noise, which differs between the same face at the origin and at 10^8: angles and
// interval goals are rounded to a binary grid far coarser than that noise (at 10^8 a coordinate
// is rounded by 1.5e-8, which moves the angles of 0.4-long edges by about 4e-6 degrees) and far
// finer than anything a mesh can show, and ties are then broken by order, not by noise.
#ifndef CGAL_SUBMAP_2_INTERNAL_RESOLUTION_H
#define CGAL_SUBMAP_2_INTERNAL_RESOLUTION_H

#include <cmath>

namespace CGAL {
namespace Submap_2 {
namespace internal {

constexpr double angle_quantum_deg = 1.0 / 16384; // 6.1e-5 degrees
constexpr double goal_quantum = 1.0 / 1048576;    // 9.5e-7 of an interval
// Relative differences below this (of lengths, areas, costs) are ties.
constexpr double relative_tie = 1e-6;

inline double quantize(double x, double quantum) { return std::round(x / quantum) * quantum; }

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_RESOLUTION_H
