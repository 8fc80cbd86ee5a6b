// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the structured quad mesh produced by the fill and refined by the later stages.
#ifndef CGAL_SUBMAP_2_QUAD_MESH_2_H
#define CGAL_SUBMAP_2_QUAD_MESH_2_H

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// A structured quad mesh as index arrays: compact, and cheap to turn into a `Surface_mesh`.
/// Quad `q` is the logical cell `[i, i+1] x [k, k+1]`, its nodes counter-clockwise from (i,k).
template <class K>
struct Quad_mesh_2
{
  using Quad = std::array<std::uint32_t, 4>;      ///< the four node indices of a quad
  static constexpr std::int32_t no_neighbor = -1; ///< in `neighbors`: the side is on the boundary

  std::vector<typename K::Point_2> points;           ///< the position of every node
  std::vector<std::array<int, 2>> logical;           ///< (i,k) of every node
  std::vector<std::uint8_t> on_boundary;             ///< 1 for boundary nodes
  std::vector<long> boundary_vertex;                 ///< boundary vertex a node is, or -1
  std::vector<Quad> quads;                           ///< every quad, counter-clockwise
  /// Quad across the side from node s to node s+1 of each quad (south, east, north, west), or
  /// `no_neighbor` on the boundary.
  std::vector<std::array<std::int32_t, 4>> neighbors;
  /// Node sequences of the boundary loops, the face on the left.
  std::vector<std::vector<std::uint32_t>> boundary_loops;

  std::size_t number_of_nodes() const { return points.size(); } ///< the number of nodes
  std::size_t number_of_quads() const { return quads.size(); }  ///< the number of quads
  /// Whether the per-node arrays have one entry a node and the per-quad ones one a quad: what
  /// every stage after the fill takes as given.
  bool has_consistent_arrays() const
  {
    const std::size_t n = points.size();
    return logical.size() == n && on_boundary.size() == n && boundary_vertex.size() == n && neighbors.size() == quads.size();
  }
};

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_QUAD_MESH_2_H
