// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 5c: Winslow smoothing of the interior nodes that never inverts a quad.
#ifndef CGAL_SUBMAP_2_SMOOTH_MESH_H
#define CGAL_SUBMAP_2_SMOOTH_MESH_H

#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/Named_function_parameters.h>
#include <CGAL/Submap_2/internal/deadline.h>
#include <CGAL/Submap_2/internal/grid_stencil.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// What the smoothing did.
struct Smoothing_report
{
  int sweeps = 0;                 ///< sweeps over the interior nodes
  std::size_t moves_rejected = 0; ///< moves refused because they would have spoiled a quad
  double last_max_move = 0;       ///< largest node move of the last sweep
  std::size_t nodes_optimized = 0; ///< moves of the local optimisation of poor quads
  bool stopped_by_time_limit = false; ///< the run's time limit ended it early (the mesh is valid)
};

namespace internal {
// The work of a node in a sweep and of a node's local optimisation, in reference seconds
// (add_work()).
constexpr double seconds_per_node_update = 2.5e-7, seconds_per_node_optimization = 1e-5;
} // namespace internal

/// Quads with a scaled Jacobian below this get their nodes optimised after the sweeps.
constexpr double poor_quality = 0.7;

/// Sweeps stop at about 5e7 node updates (at least 10 sweeps): the fill is already close to
/// smooth, and Gauss-Seidel's last sweeps on a large grid move nodes by little (doc/benchmarks.md).
inline int max_smoothing_sweeps(std::size_t nodes)
{
  return static_cast<int>(std::max<std::size_t>(10, std::min<std::size_t>(1000000, 50000000 / (nodes + 1))));
}

/// \ingroup PkgSubmap2Stages
/// Gauss-Seidel Winslow smoothing of the interior nodes on the structured grid, boundary
/// fixed. Winslow's equations (the inverse Laplace map) keep grid lines from folding in
/// non-convex regions where plain Laplace smoothing pulls nodes across a reflex corner. A move
/// is kept only if the worst scaled Jacobian of the node's four quads stays positive and not
/// below the smaller of its old value and `poor_quality`, so smoothing never inverts a quad. Sweeps stop
/// after `number_of_iterations` (and `max_smoothing_sweeps()`), or once no node moves more
/// than `smoothing_tolerance * element_size`.
/// Then the nodes of quads still below `poor_quality` are moved, one at a time, to maximise the
/// worst scaled Jacobian around them (a pattern search that only accepts improvements).
/// Inside `submap_2()`, sweeps and passes stop when the run's time limit is reached.
///
/// \submap_named_parameters{element_size number_of_iterations smoothing_tolerance}
template <class K, class NamedParameters = parameters::Default_named_parameters>
Smoothing_report smooth_mesh(Quad_mesh_2<K>& mesh, const NamedParameters& np = parameters::default_values())
{
  CGAL_precondition(mesh.has_consistent_arrays());
  const internal::Options& parameters = internal::options(np);
  Smoothing_report report;
  internal::Grid_stencil<K> g(mesh);
  const double tolerance = parameters.smoothing_tolerance * parameters.element_size;
  const int sweeps = std::min(parameters.number_of_iterations, max_smoothing_sweeps(mesh.number_of_nodes()));
  while(report.sweeps < sweeps) {
    internal::report_progress("smooth", double(report.sweeps) / sweeps); // of the most it may take
    if(internal::out_of_time()) { report.stopped_by_time_limit = true; break; }
    ++report.sweeps;
    internal::add_work(double(mesh.number_of_nodes()) * internal::seconds_per_node_update);
    double max_move = 0;
    for(std::uint32_t v = 0; v < mesh.number_of_nodes(); ++v) {
      double nx, ny;
      if(!g.movable[v] || !g.winslow_target(v, nx, ny)) continue;
      // Not std::hypot: glibc's, exact and guarded against overflow, was a quarter of the
      // smoothing's time, and validated coordinates (at most 1e100) cannot overflow the squares.
      const double dx = nx - g.x[v], dy = ny - g.y[v], move = std::sqrt(dx * dx + dy * dy);
      if(!(move >= 1e-3 * tolerance)) continue;
      const double before = g.patch_quality(v), ox = g.x[v], oy = g.y[v];
      g.x[v] = nx; g.y[v] = ny;
      const double after = g.patch_quality(v);
      if(!(after > 0 && after >= std::min(before, poor_quality))) { g.x[v] = ox; g.y[v] = oy; ++report.moves_rejected; continue; }
      max_move = std::max(max_move, move);
    }
    report.last_max_move = max_move;
    if(max_move < tolerance) break;
  }
  // Winslow leaves the quads at strongly reflex boundary vertices poor: optimise those locally.
  for(int pass = 0; pass < 10 && !report.stopped_by_time_limit; ++pass) {
    if(internal::out_of_time()) { report.stopped_by_time_limit = true; break; }
    bool moved = false;
    for(std::uint32_t q = 0; q < mesh.number_of_quads() && !report.stopped_by_time_limit; ++q) {
      if(q % 1024 == 0 && internal::out_of_time()) report.stopped_by_time_limit = true;
      if(g.quad_quality(q) >= poor_quality) continue;
      for(std::uint32_t v : mesh.quads[q]) {
        if(!g.movable[v]) continue;
        internal::add_work(internal::seconds_per_node_optimization);
        if(g.improve_node(v)) { moved = true; ++report.nodes_optimized; }
      }
    }
    if(!moved) break;
  }
  g.write_back(mesh);
  return report;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_SMOOTH_MESH_H
