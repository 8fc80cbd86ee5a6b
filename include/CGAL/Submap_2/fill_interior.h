// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 5a: the structured mesh of the logical region, and its interior nodes placed
// by interpolation between the boundary nodes.
#ifndef CGAL_SUBMAP_2_FILL_INTERIOR_H
#define CGAL_SUBMAP_2_FILL_INTERIOR_H

#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/discretize_boundary.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// The logical region as lattice cells. Boundary steps are counted per lattice edge and
// direction, so a slit (a REVERSAL, where the region touches itself) is an edge walked both
// ways, with the face on both sides.
// In an O-grid (`periodic`) i is taken modulo `width`, the period, and min_i is 0.
struct Logical_lattice
{
  int min_i = INT_MAX, min_k = INT_MAX, width = 0, height = 0;
  bool periodic = false;
  std::vector<std::uint8_t> h_plus, h_minus, v_plus, v_minus, inside;

  int wrap(int i) const { return periodic ? ((i % width) + width) % width : i; }
  std::size_t cell(int i, int k) const { return std::size_t(k) * width + wrap(i); }
  std::size_t h_edge(int i, int k) const { return std::size_t(k) * width + wrap(i); }        // (i,k)-(i+1,k)
  std::size_t v_edge(int i, int k) const { return std::size_t(k) * (width + 1) + wrap(i); }  // (i,k)-(i,k+1)
  bool in(int i, int k) const
  {
    i = wrap(i);
    return i >= 0 && k >= 0 && i < width && k < height && inside[cell(i, k)];
  }
  // Lattice coordinates of a node's logical position.
  std::array<int, 2> local(const std::array<int, 2>& ik) const { return {{wrap(ik[0] - min_i), ik[1] - min_k}}; }
  // The unit step between two consecutive boundary nodes, (0, 0) if they are not one apart.
  std::array<int, 2> step(const std::array<int, 2>& from, const std::array<int, 2>& to) const
  {
    int di = to[0] - from[0];
    if(periodic) di = ((di + 1) % width + width) % width - 1;
    const int dk = to[1] - from[1];
    if(std::abs(di) + std::abs(dk) != 1) return {{0, 0}};
    return {{di, dk}};
  }
  bool h_boundary(int i, int k) const { return h_plus[h_edge(i, k)] || h_minus[h_edge(i, k)]; }
  bool v_boundary(int i, int k) const { return v_plus[v_edge(i, k)] || v_minus[v_edge(i, k)]; }
};

inline Not_submappable overlap_error(int i, int k)
{
  return Not_submappable("interior fill: the logical polygon overlaps itself near (i,k) = (" + std::to_string(i) +
                         ", " + std::to_string(k) + "); the interval assignment found no embedding");
}

// Direction (0..3, as Logical_direction) of a unit step.
inline int step_direction(const std::array<int, 2>& step)
{
  return step[0] > 0 ? 0 : step[1] > 0 ? 1 : step[0] < 0 ? 2 : 3;
}

// Cell to the left of a unit step from lattice point (i,k) in direction d, and the corner
// slot (0 = (i,k) of the cell, counter-clockwise) that the step's start point is in that cell.
inline std::array<int, 3> left_cell(int i, int k, int d)
{
  switch(d) {
    case 0: return {{i, k, 0}};
    case 1: return {{i - 1, k, 1}};
    case 2: return {{i - 1, k - 1, 2}};
    default: return {{i, k - 1, 3}};
  }
}

template <class K>
Logical_lattice rasterize(const std::vector<std::vector<Boundary_node_2<K>>>& loops, int period)
{
  Logical_lattice L;
  int max_i = INT_MIN, max_k = INT_MIN;
  for(const auto& loop : loops)
    for(const auto& node : loop) {
      L.min_i = std::min(L.min_i, node.logical[0]); max_i = std::max(max_i, node.logical[0]);
      L.min_k = std::min(L.min_k, node.logical[1]); max_k = std::max(max_k, node.logical[1]);
    }
  L.width = max_i - L.min_i;
  L.height = max_k - L.min_k;
  if(period > 0) { L.periodic = true; L.min_i = 0; L.width = period; }
  // Quads and neighbours are indexed with 32-bit integers (submap_2() refuses far smaller
  // meshes, by their memory, before the fill).
  if(double(L.width + 1) * double(L.height + 1) > 2147483647.0)
    throw Not_submappable("interior fill: the logical region spans " + std::to_string(L.width) + " x " +
                          std::to_string(L.height) + " intervals, more than the 32-bit indices of Quad_mesh_2 hold; "
                          "use a larger size");
  L.h_plus.assign(std::size_t(L.width) * (L.height + 1), 0);
  L.h_minus = L.h_plus;
  L.v_plus.assign(std::size_t(L.width + 1) * L.height, 0);
  L.v_minus = L.v_plus;
  for(const auto& loop : loops)
    for(std::size_t s = 0; s < loop.size(); ++s) {
      const auto [i, k] = L.local(loop[s].logical);
      const auto [di, dk] = L.step(loop[s].logical, loop[(s + 1) % loop.size()].logical);
      if(std::abs(di) + std::abs(dk) != 1) throw overlap_error(loop[s].logical[0], loop[s].logical[1]);
      std::uint8_t* count = di == 1 ? &L.h_plus[L.h_edge(i, k)] : di == -1 ? &L.h_minus[L.h_edge(i - 1, k)]
                          : dk == 1 ? &L.v_plus[L.v_edge(i, k)] : &L.v_minus[L.v_edge(i, k - 1)];
      if(++*count > 1) throw overlap_error(loop[s].logical[0], loop[s].logical[1]); // an edge walked twice the same way
    }
  // Winding number of every cell, from the horizontal steps below it (k is never periodic).
  L.inside.assign(std::size_t(L.width) * L.height, 0);
  for(int i = 0; i < L.width; ++i) {
    int w = 0;
    for(int k = 0; k <= L.height; ++k) {
      w += L.h_plus[L.h_edge(i, k)] - L.h_minus[L.h_edge(i, k)];
      if(k == L.height) { if(w != 0) throw overlap_error(i + L.min_i, k + L.min_k); break; }
      if(w != 0 && w != 1) throw overlap_error(i + L.min_i, k + L.min_k);
      L.inside[L.cell(i, k)] = static_cast<std::uint8_t>(w);
    }
  }
  // Every step has the face on its left, and on its right only where it is walked both ways.
  for(const auto& loop : loops)
    for(std::size_t s = 0; s < loop.size(); ++s) {
      const auto [i, k] = L.local(loop[s].logical);
      const auto step = L.step(loop[s].logical, loop[(s + 1) % loop.size()].logical);
      const int d = step_direction(step);
      const auto left = left_cell(i, k, d), right = left_cell(i + step[0], k + step[1], (d + 2) % 4);
      const std::size_t e = d == 0 ? L.h_edge(i, k) : d == 2 ? L.h_edge(i - 1, k) : d == 1 ? L.v_edge(i, k) : L.v_edge(i, k - 1);
      const bool both_ways = d % 2 == 0 ? L.h_plus[e] && L.h_minus[e] : L.v_plus[e] && L.v_minus[e];
      if(!L.in(left[0], left[1]) || L.in(right[0], right[1]) != both_ways)
        throw overlap_error(loop[s].logical[0], loop[s].logical[1]);
    }
  return L;
}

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
  using FT = typename K::FT;
  using Point = typename K::Point_2;
  const internal::Logical_lattice L = internal::rasterize(loops, period);
  const int W = L.width, H = L.height;
  Quad_mesh_2<K> mesh;

  // Nodes: at each lattice point, one per group of inside cells glued around it.
  std::vector<std::array<std::uint32_t, 4>> corner(std::size_t(W) * H);
  std::vector<std::uint8_t> full; // 1 = the node has 4 glued cells and no boundary step: interior
  std::size_t cells = 0, steps = 0;
  for(std::uint8_t c : L.inside) cells += c;
  for(const auto& loop : loops) steps += loop.size();
  mesh.logical.reserve(cells + steps);
  full.reserve(cells + steps);
  mesh.quads.reserve(cells);
  const int last_i = L.periodic ? W - 1 : W; // lattice points per row: a period, or W + 1
  for(int k = 0; k <= H; ++k)
    for(int i = 0; i <= last_i; ++i) {
      const std::array<std::array<int, 2>, 4> cells{{{i, k}, {i - 1, k}, {i - 1, k - 1}, {i, k - 1}}};
      const bool in[4] = {L.in(i, k), L.in(i - 1, k), L.in(i - 1, k - 1), L.in(i, k - 1)};
      if(!(in[0] || in[1] || in[2] || in[3])) continue;
      const bool edge_free[4] = {k < H && !L.v_boundary(i, k), (L.periodic || i > 0) && !L.h_boundary(i - 1, k),
                                 k > 0 && !L.v_boundary(i, k - 1), (L.periodic || i < W) && !L.h_boundary(i, k)};
      bool glue[4];
      for(int c = 0; c < 4; ++c) glue[c] = in[c] && in[(c + 1) % 4] && edge_free[c];
      const auto new_node = [&](bool interior) {
        mesh.logical.push_back({{i + L.min_i, k + L.min_k}});
        full.push_back(interior);
        return static_cast<std::uint32_t>(mesh.logical.size() - 1);
      };
      if(glue[0] && glue[1] && glue[2] && glue[3]) {
        const std::uint32_t n = new_node(true);
        for(int c = 0; c < 4; ++c) corner[L.cell(cells[c][0], cells[c][1])][c] = n;
        continue;
      }
      int start = 0;
      while(!(in[start] && !glue[(start + 3) % 4])) ++start; // a cell that begins a group
      std::uint32_t current = 0;
      for(int c = start, seen = 0; seen < 4; ++seen, c = (c + 1) % 4) {
        if(!in[c]) continue;
        if(c == start || !glue[(c + 3) % 4]) current = new_node(false);
        corner[L.cell(cells[c][0], cells[c][1])][c] = current;
      }
    }
  const std::size_t n_nodes = mesh.logical.size();

  // Quads and their neighbours.
  std::vector<std::int32_t> quad_of(std::size_t(W) * H, -1);
  for(int k = 0; k < H; ++k)
    for(int i = 0; i < W; ++i)
      if(L.inside[L.cell(i, k)]) {
        quad_of[L.cell(i, k)] = static_cast<std::int32_t>(mesh.quads.size());
        mesh.quads.push_back(corner[L.cell(i, k)]);
      }
  mesh.neighbors.resize(mesh.quads.size());
  for(int k = 0; k < H; ++k)
    for(int i = 0; i < W; ++i) {
      const std::int32_t q = quad_of[L.cell(i, k)];
      if(q < 0) continue;
      const auto across = [&](int ci, int ck, bool boundary) {
        return L.in(ci, ck) && !boundary ? quad_of[L.cell(ci, ck)] : Quad_mesh_2<K>::no_neighbor;
      };
      mesh.neighbors[q] = {{across(i, k - 1, L.h_boundary(i, k)), across(i + 1, k, L.v_boundary(i + 1, k)),
                            across(i, k + 1, L.h_boundary(i, k + 1)), across(i - 1, k, L.v_boundary(i, k))}};
    }

  // Boundary nodes, from the walk of every loop.
  mesh.points.assign(n_nodes, Point(0, 0));
  mesh.on_boundary.assign(n_nodes, 0);
  mesh.boundary_vertex.assign(n_nodes, -1);
  for(const auto& loop : loops) {
    std::vector<std::uint32_t> ids;
    std::uint32_t expected = 0;
    for(std::size_t s = 0; s < loop.size(); ++s) {
      const auto [i, k] = L.local(loop[s].logical);
      const int d = internal::step_direction(L.step(loop[s].logical, loop[(s + 1) % loop.size()].logical));
      const auto left = internal::left_cell(i, k, d);
      const auto& cell_corners = corner[L.cell(left[0], left[1])];
      const std::uint32_t n = cell_corners[left[2]];
      if((s > 0 && n != expected) || mesh.on_boundary[n] || full[n])
        throw internal::overlap_error(loop[s].logical[0], loop[s].logical[1]);
      expected = cell_corners[(left[2] + 1) % 4];
      mesh.on_boundary[n] = 1;
      mesh.points[n] = loop[s].point;
      mesh.boundary_vertex[n] = loop[s].vertex;
      ids.push_back(n);
    }
    if(expected != ids.front()) throw internal::overlap_error(loop[0].logical[0], loop[0].logical[1]);
    mesh.boundary_loops.push_back(std::move(ids));
  }
  for(std::size_t n = 0; n < n_nodes; ++n)
    if(!full[n] && !mesh.on_boundary[n])
      throw internal::overlap_error(mesh.logical[n][0], mesh.logical[n][1]);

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
  const bool rows = !L.periodic;
  for(std::size_t n = 0; n < n_nodes; ++n) { if(rows) propagate(n, 2); propagate(n, 3); }
  for(std::size_t n = n_nodes; n-- > 0;) { if(rows) propagate(n, 0); propagate(n, 1); }
  for(std::size_t n = 0; n < n_nodes; ++n) {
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
