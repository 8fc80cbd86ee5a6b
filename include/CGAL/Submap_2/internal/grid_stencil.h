// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the nine-node stencil of interior nodes, shared by untangling and smoothing.
#ifndef CGAL_SUBMAP_2_INTERNAL_GRID_STENCIL_H
#define CGAL_SUBMAP_2_INTERNAL_GRID_STENCIL_H

#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/internal/quad_geometry.h>
#include <CGAL/Submap_2/internal/huge_pages.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// Node coordinates as doubles, with the four quads of every interior node indexed by the
// corner slot the node has in each (slot 0: the quad to its north-east, then counter-clockwise).
// Steps of the pattern search of one node: halving the step from the quads' size to 1e-4 of it
// takes 14, so this leaves room for ~80 moves.
constexpr int max_pattern_steps = 100;

template <class K>
struct Grid_stencil
{
  const Quad_mesh_2<K>& mesh;
  std::vector<double> x, y;
  std::vector<std::array<std::uint32_t, 4>> quads_of;
  std::vector<std::uint8_t> movable; // interior node with its four quads

  explicit Grid_stencil(const Quad_mesh_2<K>& m) : mesh(m)
  {
    const std::size_t n = m.number_of_nodes();
    assign_in_huge_pages(x, n, 0.0);
    assign_in_huge_pages(y, n, 0.0);
    assign_in_huge_pages(quads_of, n, std::array<std::uint32_t, 4>{});
    assign_in_huge_pages(movable, n, std::uint8_t(0));
    for(std::size_t v = 0; v < m.number_of_nodes(); ++v) { x[v] = CGAL::to_double(m.points[v].x()); y[v] = CGAL::to_double(m.points[v].y()); }
    std::vector<std::uint8_t> count;
    assign_in_huge_pages(count, n, std::uint8_t(0));
    for(std::size_t q = 0; q < m.quads.size(); ++q)
      for(int c = 0; c < 4; ++c) {
        const std::uint32_t v = m.quads[q][c];
        if(m.on_boundary[v]) continue;
        quads_of[v][c] = static_cast<std::uint32_t>(q);
        ++count[v];
      }
    for(std::size_t v = 0; v < m.number_of_nodes(); ++v) movable[v] = count[v] == 4;
  }

  double quad_quality(std::uint32_t q) const
  {
    std::array<double, 4> qx, qy;
    for(int c = 0; c < 4; ++c) { qx[c] = x[mesh.quads[q][c]]; qy[c] = y[mesh.quads[q][c]]; }
    return scaled_jacobian(qx, qy);
  }

  // Worst scaled Jacobian of the four quads around node v.
  double patch_quality(std::uint32_t v) const
  {
    double worst = 1.0;
    for(std::uint32_t q : quads_of[v]) worst = std::min(worst, quad_quality(q));
    return worst;
  }

  // Where Winslow's equations put node v, given its eight neighbours (central differences,
  // xi along i and eta along k). Returns false where the stencil is degenerate.
  bool winslow_target(std::uint32_t v, double& nx, double& ny) const
  {
    const auto& q0 = mesh.quads[quads_of[v][0]]; const auto& q1 = mesh.quads[quads_of[v][1]];
    const auto& q2 = mesh.quads[quads_of[v][2]]; const auto& q3 = mesh.quads[quads_of[v][3]];
    const std::uint32_t E = q0[1], NE = q0[2], N = q0[3], W = q1[0], NW = q1[3], SW = q2[0], S = q2[1], SE = q3[1];
    const double xi_x = 0.5 * (x[E] - x[W]), xi_y = 0.5 * (y[E] - y[W]);
    const double eta_x = 0.5 * (x[N] - x[S]), eta_y = 0.5 * (y[N] - y[S]);
    const double a = eta_x * eta_x + eta_y * eta_y, b = xi_x * eta_x + xi_y * eta_y, g = xi_x * xi_x + xi_y * xi_y;
    if(!(a + g > 0)) return false;
    nx = (a * (x[E] + x[W]) + g * (x[N] + x[S]) - 0.5 * b * (x[NE] - x[NW] - x[SE] + x[SW])) / (2 * (a + g));
    ny = (a * (y[E] + y[W]) + g * (y[N] + y[S]) - 0.5 * b * (y[NE] - y[NW] - y[SE] + y[SW])) / (2 * (a + g));
    return true;
  }

  // Pattern search that moves node v to maximise the worst scaled Jacobian of its quads; it
  // only ever accepts an improvement, and takes at most `max_pattern_steps` steps (a node whose
  // quality keeps rising by crumbs as it moves would otherwise walk on without end). Returns
  // whether v moved.
  bool improve_node(std::uint32_t v)
  {
    double best = patch_quality(v), step = 0;
    for(std::uint32_t q : quads_of[v])
      for(int c = 0; c < 4; ++c) {
        const auto a = mesh.quads[q][c], b = mesh.quads[q][(c + 1) % 4];
        step = std::max(step, std::hypot(x[a] - x[b], y[a] - y[b]));
      }
    step *= 0.5;
    const double stop = step * 1e-4;
    bool moved = false;
    for(int steps = 0; step > stop && steps < max_pattern_steps; ++steps) {
      const double ox = x[v], oy = y[v];
      double bx = ox, by = oy;
      for(int d = 0; d < 8; ++d) {
        x[v] = ox + step * std::cos(d * CGAL_PI / 4);
        y[v] = oy + step * std::sin(d * CGAL_PI / 4);
        const double q = patch_quality(v);
        if(q > best) { best = q; bx = x[v]; by = y[v]; }
      }
      x[v] = bx; y[v] = by;
      if(bx == ox && by == oy) step *= 0.5;
      else moved = true;
    }
    return moved;
  }

  void write_back(Quad_mesh_2<K>& m) const
  {
    for(std::size_t v = 0; v < m.number_of_nodes(); ++v)
      if(!m.on_boundary[v]) m.points[v] = typename K::Point_2(x[v], y[v]);
  }
};

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_GRID_STENCIL_H
