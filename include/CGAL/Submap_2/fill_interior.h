// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 5a: the structured mesh of the logical region, and its interior nodes placed
// by interpolation between the boundary nodes.
#ifndef CGAL_SUBMAP_2_FILL_INTERIOR_H
#define CGAL_SUBMAP_2_FILL_INTERIOR_H

#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/discretize_boundary.h>
#include <CGAL/Submap_2/internal/deadline.h>
#include <CGAL/Submap_2/internal/huge_pages.h>
#include <CGAL/Submap_2/internal/logical_lattice.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {

namespace internal {
// The fill's work per node, in reference seconds (add_work()): fitted when the 10^6 square's
// fill took 67 ms, and kept since, so that the work budgets cut where they did.
constexpr double fill_seconds_per_node = 7e-8;
} // namespace internal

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
  // Interior nodes: the nearest boundary node along each of the four logical directions
  // (+i, +k, -i, -k), how many steps away read off the logical coordinates. Nodes are made row
  // by row, so -i and -k come from the nodes one step back as each node is made, and `hit` holds
  // them. Quads come in the same order, corners counter-clockwise from the lower left: every
  // interior node is the lower left corner of one quad, whose right and upper corners a backward
  // pass over the quads completes first; there +i and +k come, the node is placed, and its -k
  // entry of `hit` takes its +k, which the node one step below reads. A boundary node's entry is
  // itself, both ways.
  const bool rows = period <= 0; // an O-grid's rows may run round the hole: columns only
  std::vector<std::array<std::uint32_t, 2>> hit;
  internal::reserve_in_huge_pages(hit, internal::lattice_nodes_bound(loops, period));
  internal::lattice_topology(
    loops, period, mesh, [](const std::array<int, 2>& ik) { return internal::overlap_error(ik[0], ik[1]); },
    [&](std::uint32_t n) { hit.push_back({{n, n}}); },
    [&](std::uint32_t first, std::uint32_t count, std::uint32_t left, const typename Quad_mesh_2<K>::Quad* below) {
      const std::uint32_t row_end = rows ? hit[left][0] : internal::no_node;
      hit.resize(first + count);
      for(std::uint32_t j = 0; j < count; ++j) hit[first + j] = {{row_end, hit[below[j][0]][1]}};
    });
  const std::size_t n_nodes = mesh.logical.size();
  internal::reserve_in_huge_pages(mesh.points, n_nodes);
  mesh.points.resize(n_nodes); // every node is a boundary node or an interior one, each placed below
  internal::assign_in_huge_pages(mesh.boundary_vertex, n_nodes, -1L);
  for(std::size_t l = 0; l < loops.size(); ++l)
    for(std::size_t s = 0; s < loops[l].size(); ++s) {
      const std::uint32_t n = mesh.boundary_loops[l][s];
      mesh.points[n] = loops[l][s].point;
      mesh.boundary_vertex[n] = loops[l][s].vertex;
    }
  const auto steps = [&](std::uint32_t from, std::uint32_t to, int axis) {
    return FT(std::abs(mesh.logical[to][axis] - mesh.logical[from][axis]));
  };
  const std::size_t n_quads = mesh.quads.size();
  std::uint32_t row_end = 0; // +i of the node placed last
  for(std::size_t back = 0; back < n_quads; ++back) {
    if(back % (1 << 18) == 0) internal::report_progress("fill", double(back) / double(n_quads)); // about every 10 ms
    const auto& q = mesh.quads[n_quads - 1 - back];
    const std::uint32_t n = q[0];
    if(mesh.on_boundary[n]) continue;
    // An interior right corner is the lower left one of the quad just before: its +i is held
    // in a register, as reading it back from `hit` would wait on the store of each node.
    const std::uint32_t ai = hit[n][0], bi = mesh.on_boundary[q[1]] ? q[1] : row_end, ci = hit[n][1], di = hit[q[3]][1];
    row_end = bi;
    hit[n][1] = di;
    const Point& c = mesh.points[ci]; const Point& d = mesh.points[di]; // column ends (-k, +k)
    const FT dc = steps(ci, n, 1), dd = steps(n, di, 1), sc = dc + dd;
    if(!rows) {
      const FT w = FT(1) / sc;
      mesh.points[n] = Point((dd * c.x() + dc * d.x()) * w, (dd * c.y() + dc * d.y()) * w);
      continue;
    }
    const Point& a = mesh.points[ai]; const Point& b = mesh.points[bi]; // row ends (-i, +i)
    const FT da = steps(ai, n, 0), db = steps(n, bi, 0), sr = da + db;
    // The row's and the column's interpolations, (db a + da b) / sr and (dd c + dc d) / sc,
    // weighted 1 / sr^2 and 1 / sc^2, with the denominators multiplied out: one division, not eight.
    const FT wr = sc * sc * sc, wc = sr * sr * sr, w = FT(1) / (sr * sc * (sr * sr + sc * sc));
    mesh.points[n] = Point((wr * (db * a.x() + da * b.x()) + wc * (dd * c.x() + dc * d.x())) * w,
                           (wr * (db * a.y() + da * b.y()) + wc * (dd * c.y() + dc * d.y())) * w);
  }
  internal::add_work(double(n_nodes) * internal::fill_seconds_per_node);
  return mesh;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_FILL_INTERIOR_H
