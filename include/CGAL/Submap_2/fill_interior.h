// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 5a: the structured mesh of the logical region, and its interior nodes placed
// by interpolation between the boundary nodes.
#ifndef CGAL_SUBMAP_2_FILL_INTERIOR_H
#define CGAL_SUBMAP_2_FILL_INTERIOR_H

#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/discretize_boundary.h>
#include <CGAL/Submap_2/internal/deadline.h>
#include <CGAL/Submap_2/internal/logical_lattice.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Stages
/// Builds the structured mesh of the logical region bounded by `loops` (from
/// `discretize_boundary()`): one quad per lattice cell inside it, cells glued across every
/// lattice edge that is not a boundary step. The region may touch itself (REVERSAL vertices):
/// the nodes of the two sides of a slit stay distinct, so no planar lattice is assumed.
/// Boundary nodes take the positions of the boundary discretization; interior nodes are
/// interpolated along their logical row and column, between the boundary nodes that the row
/// and the column reach first, each weighted by the inverse square of its span (exact for
/// affine maps, and a transfinite-like blend elsewhere). With `period` > 0 (an O-grid) i is
/// periodic: the cells of the last column are glued to those of the first, so the mesh has no
/// seam, and interior nodes are interpolated along their column only (a row may run round the
/// hole without meeting the boundary).
///
/// \throws Not_submappable if the logical polygon overlaps itself.
template <class K>
Quad_mesh_2<K> fill_interior(const std::vector<std::vector<Boundary_node_2<K>>>& loops, int period = 0)
{
  CGAL_precondition(!loops.empty() && period >= 0);
  using FT = typename K::FT;
  using Point = typename K::Point_2;
  Quad_mesh_2<K> mesh;
  const std::vector<std::uint8_t> full = internal::lattice_topology(
    loops, period, mesh, [](const std::array<int, 2>& ik) { return internal::overlap_error(ik[0], ik[1]); });
  const std::size_t n_nodes = mesh.logical.size();
  mesh.points.assign(n_nodes, Point(0, 0));
  mesh.boundary_vertex.assign(n_nodes, -1);
  for(std::size_t l = 0; l < loops.size(); ++l)
    for(std::size_t s = 0; s < loops[l].size(); ++s) {
      const std::uint32_t n = mesh.boundary_loops[l][s];
      mesh.points[n] = loops[l][s].point;
      mesh.boundary_vertex[n] = loops[l][s].vertex;
    }

  // Interior nodes: nearest boundary node along each of the four logical directions. Nodes
  // are numbered row by row, so the left and lower neighbours of a node come before it.
  constexpr std::uint32_t none = UINT32_MAX;
  std::vector<std::array<std::uint32_t, 4>> next(n_nodes, {{none, none, none, none}}); // +i, +k, -i, -k
  for(const auto& q : mesh.quads) {
    next[q[0]][0] = q[1]; next[q[3]][0] = q[2];
    next[q[1]][2] = q[0]; next[q[2]][2] = q[3];
    next[q[0]][1] = q[3]; next[q[1]][1] = q[2];
    next[q[3]][3] = q[0]; next[q[2]][3] = q[1];
  }
  // hit[n][d]: the first boundary node reached from n in direction d, dist[n][d] steps away.
  std::vector<std::array<std::uint32_t, 4>> hit(n_nodes);
  std::vector<std::array<int, 4>> dist(n_nodes);
  const auto propagate = [&](std::size_t n, int d) {
    if(mesh.on_boundary[n]) { hit[n][d] = static_cast<std::uint32_t>(n); dist[n][d] = 0; return; }
    const std::uint32_t m = next[n][d];
    hit[n][d] = hit[m][d];
    dist[n][d] = dist[m][d] + 1;
  };
  const bool rows = period <= 0;
  for(std::size_t n = 0; n < n_nodes; ++n) { if(rows) propagate(n, 2); propagate(n, 3); }
  for(std::size_t n = n_nodes; n-- > 0;) { if(rows) propagate(n, 0); propagate(n, 1); }
  for(std::size_t n = 0; n < n_nodes; ++n) {
    if(n % (1 << 18) == 0) internal::report_progress("fill", double(n) / double(n_nodes)); // about every 10 ms
    if(mesh.on_boundary[n]) continue;
    const Point& c = mesh.points[hit[n][3]]; const Point& d = mesh.points[hit[n][1]]; // column ends
    const FT dc = dist[n][3], dd = dist[n][1];
    const FT cx = (dd * c.x() + dc * d.x()) / (dc + dd), cy = (dd * c.y() + dc * d.y()) / (dc + dd);
    if(!rows) { mesh.points[n] = Point(cx, cy); continue; }
    const Point& a = mesh.points[hit[n][2]]; const Point& b = mesh.points[hit[n][0]]; // row ends (-i, +i)
    const FT da = dist[n][2], db = dist[n][0];
    const FT wr = FT(1) / ((da + db) * (da + db)), wc = FT(1) / ((dc + dd) * (dc + dd));
    const FT rx = (db * a.x() + da * b.x()) / (da + db), ry = (db * a.y() + da * b.y()) / (da + db);
    mesh.points[n] = Point((wr * rx + wc * cx) / (wr + wc), (wr * ry + wc * cy) / (wr + wc));
  }
  return mesh;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_FILL_INTERIOR_H
