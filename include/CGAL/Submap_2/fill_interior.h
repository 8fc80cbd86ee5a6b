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
  // (+i, +k, -i, -k), how many steps away read off the logical coordinates. Along a row, they
  // are the boundary nodes at the two ends of the node's run (lattice_topology()). Along a
  // column, they come from the nodes one step away: nodes are made row by row, so -k from the
  // node below as each node is made, kept in `column_end`; a backward pass over the runs then
  // completes the nodes above first, takes +k from the node above, places the node, and leaves
  // its +k in `column_end` for the node below. A boundary node's entry is itself.
  struct Run { std::uint32_t first, count, quad, row_start; }; // its nodes, its first quad, its -i end
  const bool rows = period <= 0; // an O-grid's rows may run round the hole: columns only
  std::vector<std::uint32_t> column_end;
  std::vector<Run> runs;
  std::size_t interior_nodes = 0;
  internal::reserve_in_huge_pages(column_end, internal::lattice_nodes_bound(loops, period));
  internal::lattice_topology(
    loops, period, mesh, [](const std::array<int, 2>& ik) { return internal::overlap_error(ik[0], ik[1]); },
    [&](std::uint32_t n) { column_end.push_back(n); },
    [&](std::uint32_t first, std::uint32_t count, std::uint32_t left, std::uint32_t quad, const typename Quad_mesh_2<K>::Quad* below) {
      runs.push_back({first, count, quad, left});
      interior_nodes += count;
      // Appended without zeroing first; the generator reads entries before `first`, so the array
      // must not move meanwhile (the bound reserved above holds for valid loops).
      if(column_end.capacity() < std::size_t(first) + count) column_end.reserve(2 * (std::size_t(first) + count));
      internal::append_generated(column_end, count, [&column_end, below](std::uint32_t j) { return column_end[below[j][0]]; });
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
  std::size_t placed = 0, next_report = 0;
  for(std::size_t r = runs.size(); r-- > 0;) {
    if(placed >= next_report) { // about every 10 ms
      internal::report_progress("fill", double(placed) / double(interior_nodes));
      next_report += 1 << 18;
    }
    const Run& run = runs[r];
    placed += run.count;
    const typename Quad_mesh_2<K>::Quad* quad = mesh.quads.data() + run.quad;
    const std::uint32_t ai = run.row_start, bi = quad[run.count - 1][1]; // row ends (-i, +i)
    CGAL_assertion(!rows || (mesh.on_boundary[ai] && mesh.on_boundary[bi]));
    // Read once a run (stores into mesh.points could alias them, for all the compiler knows):
    // the run's nodes are one row, node first + j at i0 + j, and its row ends (none in an O-grid).
    const int i0 = mesh.logical[run.first][0], k = mesh.logical[run.first][1];
    const int ia = rows ? mesh.logical[ai][0] : 0, ib = rows ? mesh.logical[bi][0] : 0;
    const Point a = rows ? mesh.points[ai] : Point(FT(0), FT(0)), b = rows ? mesh.points[bi] : Point(FT(0), FT(0));
    for(std::uint32_t j = run.count; j-- > 0;) {
      const std::uint32_t n = run.first + j, ci = column_end[n], di = column_end[quad[j][3]];
      column_end[n] = di;
      const Point& c = mesh.points[ci]; const Point& d = mesh.points[di]; // column ends (-k, +k)
      const FT dc = FT(std::abs(k - mesh.logical[ci][1])), dd = FT(std::abs(mesh.logical[di][1] - k)), sc = dc + dd;
      if(!rows) {
        const FT w = FT(1) / sc;
        mesh.points[n] = Point((dd * c.x() + dc * d.x()) * w, (dd * c.y() + dc * d.y()) * w);
        continue;
      }
      const int i = i0 + int(j);
      const FT da = FT(std::abs(i - ia)), db = FT(std::abs(ib - i)), sr = da + db;
      // The row's and the column's interpolations, (db a + da b) / sr and (dd c + dc d) / sc,
      // weighted 1 / sr^2 and 1 / sc^2, with the denominators multiplied out: one division, not eight.
      const FT wr = sc * sc * sc, wc = sr * sr * sr, w = FT(1) / (sr * sc * (sr * sr + sc * sc));
      mesh.points[n] = Point((wr * (db * a.x() + da * b.x()) + wc * (dd * c.x() + dc * d.x())) * w,
                             (wr * (db * a.y() + da * b.y()) + wc * (dd * c.y() + dc * d.y())) * w);
    }
  }
  internal::add_work(double(n_nodes) * internal::fill_seconds_per_node);
  return mesh;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_FILL_INTERIOR_H
