// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the logical region as cells of the (i,k) lattice, and the structured mesh topology
// it bounds; shared by the fill (on the real lattice) and the interval stage's embedding check
// (on a compressed one).
#ifndef CGAL_SUBMAP_2_INTERNAL_LOGICAL_LATTICE_H
#define CGAL_SUBMAP_2_INTERNAL_LOGICAL_LATTICE_H

#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/discretize_boundary.h>
#include <CGAL/Submap_2/internal/huge_pages.h>

#include <algorithm>
#include <array>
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
  // Whether a lattice edge, by its index, is a boundary step either way.
  bool h_step(std::size_t e) const { return h_plus[e] | h_minus[e]; }
  bool v_step(std::size_t e) const { return v_plus[e] | v_minus[e]; }
  bool h_boundary(int i, int k) const { return h_step(h_edge(i, k)); }
  bool v_boundary(int i, int k) const { return v_step(v_edge(i, k)); }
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

// The logical (i,k) of a loop's lattice point: a boundary node's, or the point itself.
template <class K>
const std::array<int, 2>& logical_of(const Boundary_node_2<K>& node) { return node.logical; }
inline const std::array<int, 2>& logical_of(const std::array<int, 2>& ik) { return ik; }

template <class Loops, class Location>
Logical_lattice rasterize(const Loops& loops, int period, Location location)
{
  Logical_lattice L;
  int max_i = INT_MIN, max_k = INT_MIN;
  for(const auto& loop : loops)
    for(const auto& node : loop) {
      L.min_i = std::min(L.min_i, logical_of(node)[0]); max_i = std::max(max_i, logical_of(node)[0]);
      L.min_k = std::min(L.min_k, logical_of(node)[1]); max_k = std::max(max_k, logical_of(node)[1]);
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
  for(auto* counts : {&L.h_plus, &L.h_minus}) assign_in_huge_pages(*counts, std::size_t(L.width) * (L.height + 1), std::uint8_t(0));
  for(auto* counts : {&L.v_plus, &L.v_minus}) assign_in_huge_pages(*counts, std::size_t(L.width + 1) * L.height, std::uint8_t(0));
  for(const auto& loop : loops)
    for(std::size_t s = 0; s < loop.size(); ++s) {
      const std::array<int, 2>& at = logical_of(loop[s]);
      const auto [i, k] = L.local(at);
      const auto [di, dk] = L.step(at, logical_of(loop[(s + 1) % loop.size()]));
      if(std::abs(di) + std::abs(dk) != 1) throw location(std::array<int, 2>{{at[0], at[1]}});
      std::uint8_t* count = di == 1 ? &L.h_plus[L.h_edge(i, k)] : di == -1 ? &L.h_minus[L.h_edge(i - 1, k)]
                          : dk == 1 ? &L.v_plus[L.v_edge(i, k)] : &L.v_minus[L.v_edge(i, k - 1)];
      if(++*count > 1) throw location(std::array<int, 2>{{at[0], at[1]}}); // an edge walked twice the same way
    }
  // Winding number of every cell, from the horizontal steps below it (k is never periodic),
  // row by row. Where a winding number is not 0 or 1, the first such cell column by column is
  // named, as the region's lowest-leftmost fault.
  assign_in_huge_pages(L.inside, std::size_t(L.width) * L.height, std::uint8_t(0));
  std::vector<int> winding(std::size_t(L.width), 0);
  bool faulty = false;
  for(int k = 0; k <= L.height; ++k) {
    const std::uint8_t* plus = &L.h_plus[L.h_edge(0, k)];
    const std::uint8_t* minus = &L.h_minus[L.h_edge(0, k)];
    std::uint8_t* inside = k < L.height ? &L.inside[L.cell(0, k)] : nullptr;
    for(int i = 0; i < L.width; ++i) {
      const int w = winding[std::size_t(i)] += plus[i] - minus[i];
      if(inside) { faulty |= w != 0 && w != 1; inside[i] = static_cast<std::uint8_t>(w); }
      else faulty |= w != 0;
    }
  }
  for(int i = 0; faulty && i < L.width; ++i) {
    int w = 0;
    for(int k = 0; k <= L.height; ++k) {
      w += L.h_plus[L.h_edge(i, k)] - L.h_minus[L.h_edge(i, k)];
      if(k == L.height ? w != 0 : w != 0 && w != 1) throw location(std::array<int, 2>{{i + L.min_i, k + L.min_k}});
    }
  }
  // Every step has the face on its left, and on its right only where it is walked both ways.
  for(const auto& loop : loops)
    for(std::size_t s = 0; s < loop.size(); ++s) {
      const std::array<int, 2>& at = logical_of(loop[s]);
      const auto [i, k] = L.local(at);
      const auto step = L.step(at, logical_of(loop[(s + 1) % loop.size()]));
      const int d = step_direction(step);
      const auto left = left_cell(i, k, d), right = left_cell(i + step[0], k + step[1], (d + 2) % 4);
      const std::size_t e = d == 0 ? L.h_edge(i, k) : d == 2 ? L.h_edge(i - 1, k) : d == 1 ? L.v_edge(i, k) : L.v_edge(i, k - 1);
      const bool both_ways = d % 2 == 0 ? L.h_plus[e] && L.h_minus[e] : L.v_plus[e] && L.v_minus[e];
      if(!L.in(left[0], left[1]) || L.in(right[0], right[1]) != both_ways)
        throw location(std::array<int, 2>{{at[0], at[1]}});
    }
  return L;
}

// The structured mesh of the logical region bounded by `loops` (sequences of lattice points,
// each one unit step from the next, the face on the left), without positions: nodes (one per
// group of inside cells glued around a lattice point), quads, neighbours and the boundary
// loops, `on_boundary`, and for each node whether it is interior (`full`). Node `n` of loop `l`
// is `mesh.boundary_loops[l][n]`. The fill meshes the real lattice with it; the interval stage
// runs it on a compressed one, so that it finds an overlapping embedding before the fill does.
// \throws Not_submappable (overlap_error, at `location(i, k)`) if the loops bound no valid region.
template <class K, class Loops, class Location>
std::vector<std::uint8_t> lattice_topology(const Loops& loops, int period, Quad_mesh_2<K>& mesh, Location location)
{
  const Logical_lattice L = rasterize(loops, period, location);
  const int W = L.width, H = L.height;
  // Nodes: at each lattice point, one per group of inside cells glued around it.
  std::vector<std::array<std::uint32_t, 4>> corner;
  assign_in_huge_pages(corner, std::size_t(W) * H, std::array<std::uint32_t, 4>{});
  std::vector<std::uint8_t> full; // 1 = the node has 4 glued cells and no boundary step: interior
  std::size_t cells = 0, steps = 0;
  for(std::uint8_t c : L.inside) cells += c;
  for(const auto& loop : loops) steps += loop.size();
  reserve_in_huge_pages(mesh.logical, cells + steps);
  reserve_in_huge_pages(full, cells + steps);
  reserve_in_huge_pages(mesh.quads, cells);
  const int last_i = L.periodic ? W - 1 : W; // lattice points per row: a period, or W + 1
  for(int k = 0; k <= H; ++k)
    for(int i = 0; i <= last_i; ++i) {
      // Most lattice points are inside four cells with no boundary step around them: one
      // interior node, found from the rows' arrays without the general case's tests.
      if(k > 0 && k < H && i > 0 && i < W) {
        const std::size_t c = std::size_t(k) * W + i, b = c - W, v = std::size_t(k) * (W + 1) + i;
        if(L.inside[c] & L.inside[c - 1] & L.inside[b - 1] & L.inside[b] &
           !(L.v_step(v) | L.v_step(v - W - 1) | L.h_step(c) | L.h_step(c - 1))) {
          mesh.logical.push_back({{i + L.min_i, k + L.min_k}});
          full.push_back(1);
          const std::uint32_t n = static_cast<std::uint32_t>(mesh.logical.size() - 1);
          corner[c][0] = n; corner[c - 1][1] = n; corner[b - 1][2] = n; corner[b][3] = n;
          continue;
        }
      }
      const std::array<std::array<int, 2>, 4> around{{{i, k}, {i - 1, k}, {i - 1, k - 1}, {i, k - 1}}};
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
        for(int c = 0; c < 4; ++c) corner[L.cell(around[c][0], around[c][1])][c] = n;
        continue;
      }
      int start = 0;
      while(!(in[start] && !glue[(start + 3) % 4])) ++start; // a cell that begins a group
      std::uint32_t current = 0;
      for(int c = start, seen = 0; seen < 4; ++seen, c = (c + 1) % 4) {
        if(!in[c]) continue;
        if(c == start || !glue[(c + 3) % 4]) current = new_node(false);
        corner[L.cell(around[c][0], around[c][1])][c] = current;
      }
    }
  const std::size_t n_nodes = mesh.logical.size();

  // Quads and their neighbours.
  std::vector<std::int32_t> quad_of;
  assign_in_huge_pages(quad_of, std::size_t(W) * H, std::int32_t(-1));
  for(int k = 0; k < H; ++k)
    for(int i = 0; i < W; ++i)
      if(L.inside[L.cell(i, k)]) {
        quad_of[L.cell(i, k)] = static_cast<std::int32_t>(mesh.quads.size());
        mesh.quads.push_back(corner[L.cell(i, k)]);
      }
  reserve_in_huge_pages(mesh.neighbors, mesh.quads.size());
  mesh.neighbors.resize(mesh.quads.size());
  for(int k = 0; k < H; ++k)
    for(int i = 0; i < W; ++i) {
      const std::size_t c = L.cell(i, k);
      const std::int32_t q = quad_of[c];
      if(q < 0) continue;
      if(k > 0 && k + 1 < H && i > 0 && i + 1 < W) { // no wrap, and quad_of is -1 outside
        const std::size_t v = std::size_t(k) * (W + 1) + i;
        const auto across = [&](std::size_t cc, bool boundary) { return boundary ? Quad_mesh_2<K>::no_neighbor : quad_of[cc]; };
        mesh.neighbors[q] = {{across(c - W, L.h_step(c)), across(c + 1, L.v_step(v + 1)), across(c + W, L.h_step(c + W)),
                              across(c - 1, L.v_step(v))}};
        continue;
      }
      const auto across = [&](int ci, int ck, bool boundary) {
        return L.in(ci, ck) && !boundary ? quad_of[L.cell(ci, ck)] : Quad_mesh_2<K>::no_neighbor;
      };
      mesh.neighbors[q] = {{across(i, k - 1, L.h_boundary(i, k)), across(i + 1, k, L.v_boundary(i + 1, k)),
                            across(i, k + 1, L.h_boundary(i, k + 1)), across(i - 1, k, L.v_boundary(i, k))}};
    }

  // Boundary nodes, from the walk of every loop: each step must leave the node the previous one
  // reached, and no node may be walked twice or be interior.
  assign_in_huge_pages(mesh.on_boundary, n_nodes, std::uint8_t(0));
  for(const auto& loop : loops) {
    std::vector<std::uint32_t> ids;
    std::uint32_t expected = 0;
    for(std::size_t s = 0; s < loop.size(); ++s) {
      const auto [i, k] = L.local(logical_of(loop[s]));
      const int d = step_direction(L.step(logical_of(loop[s]), logical_of(loop[(s + 1) % loop.size()])));
      const auto left = left_cell(i, k, d);
      const auto& cell_corners = corner[L.cell(left[0], left[1])];
      const std::uint32_t n = cell_corners[left[2]];
      if((s > 0 && n != expected) || mesh.on_boundary[n] || full[n]) throw location(logical_of(loop[s]));
      expected = cell_corners[(left[2] + 1) % 4];
      mesh.on_boundary[n] = 1;
      ids.push_back(n);
    }
    if(expected != ids.front()) throw location(logical_of(loop[0]));
    mesh.boundary_loops.push_back(std::move(ids));
  }
  for(std::size_t n = 0; n < n_nodes; ++n)
    if(!full[n] && !mesh.on_boundary[n]) throw location(mesh.logical[n]);
  return full;
}

} // namespace internal

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_LOGICAL_LATTICE_H
