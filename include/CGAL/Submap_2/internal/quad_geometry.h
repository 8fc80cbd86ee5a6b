// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: corner Jacobians of quads, shared by smoothing, quality and the self-check.
#ifndef CGAL_SUBMAP_2_INTERNAL_QUAD_GEOMETRY_H
#define CGAL_SUBMAP_2_INTERNAL_QUAD_GEOMETRY_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// Scaled Jacobian (Verdict) of a quad given by its corner coordinates, counter-clockwise: the
// smallest corner cross product divided by the lengths of its two edges. <= 0 means inverted
// or degenerate.
inline double scaled_jacobian(const std::array<double, 4>& x, const std::array<double, 4>& y)
{
  // Each side's length once: corner c's two sides are side c (to c + 1) and side c - 1. The
  // smoothing calls this for every move it tries, twice over four quads.
  std::array<double, 4> length;
  for(int c = 0; c < 4; ++c) {
    const double dx = x[(c + 1) % 4] - x[c], dy = y[(c + 1) % 4] - y[c];
    length[c] = std::sqrt(dx * dx + dy * dy);
  }
  double worst = 1.0;
  for(int c = 0; c < 4; ++c) {
    const int n = (c + 1) % 4, p = (c + 3) % 4;
    const double ax = x[n] - x[c], ay = y[n] - y[c], bx = x[p] - x[c], by = y[p] - y[c];
    const double la = length[c], lb = length[p];
    const double j = la > 0 && lb > 0 ? (ax * by - ay * bx) / (la * lb) : -1.0;
    worst = std::min(worst, j);
  }
  return worst;
}

// Twice the signed area (shoelace) of a quad.
inline double twice_area(const std::array<double, 4>& x, const std::array<double, 4>& y)
{
  return (x[0] - x[2]) * (y[1] - y[3]) - (x[1] - x[3]) * (y[0] - y[2]);
}

template <class Mesh>
void quad_coordinates(const Mesh& mesh, std::size_t q, std::array<double, 4>& x, std::array<double, 4>& y)
{
  for(int c = 0; c < 4; ++c) {
    const auto& p = mesh.points[mesh.quads[q][c]];
    x[c] = CGAL::to_double(p.x());
    y[c] = CGAL::to_double(p.y());
  }
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_QUAD_GEOMETRY_H
