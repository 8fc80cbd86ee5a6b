// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 4c: boundary nodes, with their logical (i,k) coordinates.
#ifndef CGAL_SUBMAP_2_DISCRETIZE_BOUNDARY_H
#define CGAL_SUBMAP_2_DISCRETIZE_BOUNDARY_H

#include <CGAL/Submap_2/Submap_boundary_2.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// A node of the discretized boundary.
template <class K>
struct Boundary_node_2
{
  typename K::Point_2 point;
  std::array<int, 2> logical;
  long vertex = -1; ///< the boundary vertex it is, or -1 inside an edge
  std::size_t edge; ///< the edge it starts (its node 0 is the edge's source)
};

/// Node `j` of `n` along an edge, as a fraction of its length. Uniform today; a grading law
/// (bias, bump) replaces this function and nothing else.
inline double edge_node_fraction(int j, int n) { return static_cast<double>(j) / n; }

/// \ingroup PkgSubmap2Stages
/// Places `intervals` segments on every edge, by arc length, each vertex of the boundary being
/// a node. Returns one node sequence per loop, in loop order (face on the left), each node
/// one logical step from the next.
template <class K>
std::vector<std::vector<Boundary_node_2<K>>> discretize_boundary(const Submap_boundary_2<K>& boundary)
{
  std::vector<std::vector<Boundary_node_2<K>>> loops(boundary.number_of_loops());
  for(std::size_t l = 0; l < boundary.number_of_loops(); ++l)
    for(std::size_t e = boundary.loop_begin[l]; e < boundary.loop_begin[l + 1]; ++e) {
      const auto& edge = boundary.edges[e];
      const auto& p = boundary.vertices[e].point;
      const auto& q = boundary.vertices[boundary.next(e)].point;
      const auto step = logical_step(edge.direction);
      for(int j = 0; j < edge.intervals; ++j) {
        const typename K::FT t = edge_node_fraction(j, edge.intervals);
        Boundary_node_2<K> node{j == 0 ? p : typename K::Point_2(p.x() + t * (q.x() - p.x()), p.y() + t * (q.y() - p.y())),
                                {{edge.logical_source[0] + j * step[0], edge.logical_source[1] + j * step[1]}},
                                j == 0 ? static_cast<long>(e) : -1, e};
        loops[l].push_back(node);
      }
    }
  return loops;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_DISCRETIZE_BOUNDARY_H
