// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 4c: boundary nodes, with their logical (i,k) coordinates.
#ifndef CGAL_SUBMAP_2_DISCRETIZE_BOUNDARY_H
#define CGAL_SUBMAP_2_DISCRETIZE_BOUNDARY_H

#include <CGAL/Submap_2/Submap_boundary_2.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// A node of the discretized boundary.
template <class K>
struct Boundary_node_2
{
  typename K::Point_2 point;   ///< where it is
  std::array<int, 2> logical;  ///< its (i,k)
  long vertex = -1; ///< the boundary vertex it is, or -1 inside an edge
  std::size_t edge; ///< the edge it starts (its node 0 is the edge's source)
};

/// Node `j` of `n` along an edge, as a fraction of its length. Uniform today; a grading law
/// (bias, bump) replaces this function and nothing else.
inline double edge_node_fraction(int j, int n) { return static_cast<double>(j) / n; }

/// \ingroup PkgSubmap2Stages
/// Places `intervals` segments on every edge, by arc length, each vertex of the boundary being
/// a node: on a straight edge along it, on the chord of a circle (`Boundary_vertex_2::circle`)
/// on the circle, by angle between the chord's ends. Returns one node sequence per loop, in
/// loop order (face on the left), each node one logical step from the next.
/// \pre `boundary` passed `assign_intervals()`.
template <class K>
std::vector<std::vector<Boundary_node_2<K>>> discretize_boundary(const Submap_boundary_2<K>& boundary)
{
  CGAL_precondition(boundary.has_consistent_loops() &&
                    std::all_of(boundary.edges.begin(), boundary.edges.end(), [](const Boundary_edge_2& e) { return e.intervals >= 1; }));
  std::vector<std::vector<Boundary_node_2<K>>> loops(boundary.number_of_loops());
  for(std::size_t l = 0; l < boundary.number_of_loops(); ++l)
    for(std::size_t e = boundary.loop_begin[l]; e < boundary.loop_begin[l + 1]; ++e) {
      const auto& edge = boundary.edges[e];
      const auto& p = boundary.vertices[e].point;
      const auto& q = boundary.vertices[boundary.next(e)].point;
      const auto step = logical_step(edge.direction);
      const long c = boundary.vertices[e].circle;
      double a0 = 0, turn = 0; // on a circle: the angle of p, and the chord's signed angle to q
      if(c >= 0) {
        const auto& circle = boundary.circles[std::size_t(c)];
        a0 = std::atan2(CGAL::to_double(p.y()) - circle.cy, CGAL::to_double(p.x()) - circle.cx);
        turn = std::remainder(std::atan2(CGAL::to_double(q.y()) - circle.cy, CGAL::to_double(q.x()) - circle.cx) - a0, 2 * CGAL_PI);
      }
      for(int j = 0; j < edge.intervals; ++j) {
        const double f = edge_node_fraction(j, edge.intervals);
        typename K::Point_2 at = p;
        if(j > 0 && c >= 0) {
          const auto& circle = boundary.circles[std::size_t(c)];
          at = typename K::Point_2(circle.cx + circle.r * std::cos(a0 + f * turn), circle.cy + circle.r * std::sin(a0 + f * turn));
        } else if(j > 0) {
          const typename K::FT t = f;
          at = typename K::Point_2(p.x() + t * (q.x() - p.x()), p.y() + t * (q.y() - p.y()));
        }
        loops[l].push_back(Boundary_node_2<K>{at, {{edge.logical_source[0] + j * step[0], edge.logical_source[1] + j * step[1]}},
                                              j == 0 ? static_cast<long>(e) : -1, e});
      }
    }
  return loops;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_DISCRETIZE_BOUNDARY_H
