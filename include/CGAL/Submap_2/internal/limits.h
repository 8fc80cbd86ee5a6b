// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the limits of the package in one place (doc/errors.md lists them).
#ifndef CGAL_SUBMAP_2_INTERNAL_LIMITS_H
#define CGAL_SUBMAP_2_INTERNAL_LIMITS_H

#include <cstddef>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// Input coordinates of larger magnitude are refused: squared distances of the face's extent are
// formed in double precision, and 1e100 squared is far from overflow.
constexpr double max_coordinate = 1e100;
// A face must span at least this much: its squared extent must not underflow.
constexpr double min_extent = 1e-100;
// The WKT readers read at most this much text; more is refused, not read (a runaway input
// such as /dev/zero must not take the machine's memory).
constexpr std::size_t max_input_bytes = std::size_t(256) << 20;
// Interval counts are ints: no edge may ask for more than this, nor the boundary in all.
constexpr double max_edge_intervals = 1e8;
constexpr double max_boundary_intervals = 1e9;
// Peak memory of a run, measured (doc/benchmarks.md): a Surface_mesh built by copying the fill's
// mesh lives beside it, about 204 bytes a quad (the CLI, which takes the mesh apart as it builds,
// 119 to 127); the rasterized lattice adds about 30 bytes a lattice cell, a boundary node about
// 100 bytes.
constexpr double bytes_per_quad = 220;
constexpr double bytes_per_lattice_cell = 32;
constexpr double bytes_per_boundary_node = 100;

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_LIMITS_H
