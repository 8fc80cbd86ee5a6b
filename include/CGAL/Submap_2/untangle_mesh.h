// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 5b: untangling, for the fills whose interpolation folded.
#ifndef CGAL_SUBMAP_2_UNTANGLE_MESH_H
#define CGAL_SUBMAP_2_UNTANGLE_MESH_H

#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/internal/deadline.h>
#include <CGAL/Submap_2/internal/grid_stencil.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
struct Untangling_report
{
  std::size_t inverted_before = 0, inverted_after = 0;
  int winslow_sweeps = 0;
  int local_passes = 0;
  bool stopped_by_time_limit = false; ///< the run's time limit ended it early
};

namespace internal {

template <class K>
std::size_t count_inverted(const Grid_stencil<K>& g)
{
  std::size_t n = 0;
  for(std::uint32_t q = 0; q < g.mesh.number_of_quads(); ++q) n += g.quad_quality(q) <= 0;
  return n;
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Makes a folded fill valid where it can. First, unguarded Winslow sweeps over all interior
/// nodes (up to `max_sweeps`, kept only if they leave fewer inverted quads); then, around each
/// quad still inverted, a pattern search that moves each interior node to maximise the worst
/// scaled Jacobian of its four quads. Does nothing to a mesh without inverted quads. The mesh
/// may remain folded; the self-check then refuses it. Inside `submap_2()`, it stops when the
/// run's time limit is reached. `max_sweeps` defaults to what keeps
/// the work near 10^8 node updates.
template <class K>
Untangling_report untangle_mesh(Quad_mesh_2<K>& mesh, int max_sweeps = -1)
{
  if(max_sweeps < 0)
    max_sweeps = static_cast<int>(std::min<std::size_t>(1000, std::max<std::size_t>(20, 100000000 / (mesh.number_of_nodes() + 1))));
  Untangling_report report;
  for(std::size_t q = 0; q < mesh.number_of_quads(); ++q) {
    std::array<double, 4> x, y;
    internal::quad_coordinates(mesh, q, x, y);
    report.inverted_before += internal::scaled_jacobian(x, y) <= 0;
  }
  report.inverted_after = report.inverted_before;
  if(report.inverted_before == 0) return report;
  internal::Grid_stencil<K> g(mesh);

  const std::vector<double> x0 = g.x, y0 = g.y;
  for(; report.winslow_sweeps < max_sweeps; ++report.winslow_sweeps) {
    if(internal::out_of_time()) { report.stopped_by_time_limit = true; break; }
    double max_move = 0, extent = 0;
    for(std::uint32_t v = 0; v < mesh.number_of_nodes(); ++v) {
      double nx, ny;
      if(!g.movable[v] || !g.winslow_target(v, nx, ny)) continue;
      max_move = std::max(max_move, std::hypot(nx - g.x[v], ny - g.y[v]));
      extent = std::max({extent, std::abs(nx), std::abs(ny)});
      g.x[v] = nx; g.y[v] = ny;
    }
    if(max_move <= 1e-9 * extent) break;
  }
  std::size_t inverted = internal::count_inverted(g);
  if(inverted > report.inverted_before) { g.x = x0; g.y = y0; inverted = report.inverted_before; }

  for(; inverted > 0 && report.local_passes < 50; ++report.local_passes) {
    if(internal::out_of_time()) { report.stopped_by_time_limit = true; break; }
    bool moved = false;
    for(std::uint32_t q = 0; q < mesh.number_of_quads() && !report.stopped_by_time_limit; ++q) {
      if(q % 1024 == 0 && internal::out_of_time()) report.stopped_by_time_limit = true;
      if(g.quad_quality(q) > 0) continue;
      for(std::uint32_t v : mesh.quads[q])
        if(g.movable[v]) moved |= g.improve_node(v);
    }
    inverted = internal::count_inverted(g);
    if(!moved) break;
  }
  report.inverted_after = inverted;
  g.write_back(mesh);
  return report;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_UNTANGLE_MESH_H
