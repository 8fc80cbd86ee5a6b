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

#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <cstring>
#include <iterator>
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
  // The width and the arrays are locals: a byte store may alias anything, and the loop would
  // read them again at each cell, one cell at a time, instead of many a vector.
  const int W = L.width, H = L.height;
  std::vector<int> winding(std::size_t(W), 0);
  int* const wind = winding.data();
  bool faulty = false;
  for(int k = 0; k <= H; ++k) {
    const std::uint8_t* plus = &L.h_plus[L.h_edge(0, k)];
    const std::uint8_t* minus = &L.h_minus[L.h_edge(0, k)];
    unsigned bad = 0;
    if(k < H) {
      std::uint8_t* inside = &L.inside[L.cell(0, k)];
      for(int i = 0; i < W; ++i) {
        const int w = wind[i] += plus[i] - minus[i];
        bad |= static_cast<unsigned>(w) > 1u; // neither 0 nor 1
        inside[i] = static_cast<std::uint8_t>(w);
      }
    } else
      for(int i = 0; i < W; ++i) bad |= (wind[i] += plus[i] - minus[i]) != 0;
    faulty |= bad != 0;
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

// At least as many as the nodes lattice_topology() makes from valid loops: an interior node is
// the lower left corner of one inside cell, a boundary node the start of a boundary step. The
// cells are counted by the loops' area (signed, so holes count against it), or in an O-grid by
// the strip between its loops.
template <class Loops>
std::size_t lattice_nodes_bound(const Loops& loops, int period)
{
  std::int64_t twice_area = 0, steps = 0, min_k = INT_MAX, max_k = INT_MIN;
  for(const auto& loop : loops)
    for(std::size_t s = 0; s < loop.size(); ++s) {
      const auto& a = logical_of(loop[s]);
      const auto& b = logical_of(loop[(s + 1) % loop.size()]);
      twice_area += std::int64_t(a[0]) * b[1] - std::int64_t(b[0]) * a[1];
      min_k = std::min<std::int64_t>(min_k, a[1]);
      max_k = std::max<std::int64_t>(max_k, a[1]);
      ++steps;
    }
  const std::int64_t cells = period > 0 ? std::int64_t(period) * (max_k - min_k) : twice_area / 2;
  return std::size_t(std::max<std::int64_t>(cells, 0) + steps);
}

// A random-access iterator over f(j), j = 0, 1, ...: enough for vector::insert().
template <class T, class F>
struct Generated_iterator
{
  using iterator_category = std::random_access_iterator_tag;
  using value_type = T;
  using difference_type = std::ptrdiff_t;
  using pointer = const T*;
  using reference = T;
  const F* generator;
  std::uint32_t j;
  T operator*() const { return (*generator)(j); }
  Generated_iterator& operator++() { ++j; return *this; }
  Generated_iterator& operator--() { --j; return *this; }
  Generated_iterator& operator+=(difference_type d) { j = std::uint32_t(difference_type(j) + d); return *this; }
  difference_type operator-(const Generated_iterator& o) const { return difference_type(j) - difference_type(o.j); }
  bool operator==(const Generated_iterator& o) const { return j == o.j; }
  bool operator!=(const Generated_iterator& o) const { return j != o.j; }
};

// v.insert(v.end(), f(0), ..., f(count - 1)), each written once: resize() would write zeros first.
// insert() copies a forward range front to back, each element once (libstdc++ and libc++ do),
// so a generator with state, such as a counter, is called for 0, 1, ... in turn.
template <class T, class F>
void append_generated(std::vector<T>& v, std::uint32_t count, F f)
{
  v.insert(v.end(), Generated_iterator<T, F>{&f, 0}, Generated_iterator<T, F>{&f, count});
}

// The end of the run of set flags from `flags[i]` on: the first 0 at or after it, which the
// caller knows is there. memchr() reads the row many bytes at a time.
inline int run_end(const std::vector<std::uint8_t>& flags, int i)
{
  const void* zero = std::memchr(&flags[std::size_t(i)], 0, flags.size() - std::size_t(i));
  return int(static_cast<const std::uint8_t*>(zero) - flags.data());
}

// No node: lattice_topology()'s `left` in a periodic lattice.
constexpr std::uint32_t no_node = UINT32_MAX;

// The structured mesh of the logical region bounded by `loops` (sequences of lattice points,
// each one unit step from the next, the face on the left), without positions: nodes (one per
// group of inside cells glued around a lattice point), quads (one per inside cell, row by row),
// neighbours, the boundary loops and `on_boundary`. Node `n` of loop `l` is
// `mesh.boundary_loops[l][n]`. Nodes are made row by row, n = 0, 1, ..., and each is told as
// it is made: a boundary node by `made_boundary(n)`; interior nodes (four glued cells, no
// boundary step) by `made_interior(first, count, left, quad, below)`, for a run of `count`
// nodes side by side in a row from node `first` on. Node first + j is the lower left corner of
// quad `quad + j` and the upper left one of the quad whose corners are `below[j]`, in the row
// below, its lower left corner (one step along -k) made before; that row is not yet in
// mesh.quads (a row of quads goes in once the lattice row above it is made), and `below`
// holds only during the call. `left` is the node one step along -i of the first, made before
// it too (`no_node` in a periodic lattice, whose rows may run round without meeting the
// boundary); elsewhere a run is all the interior nodes between two boundary nodes of a row,
// `left` the first of them.
// The fill meshes the real lattice with it; the interval stage runs it on a compressed one, so
// that it finds an overlapping embedding before the fill does.
// \throws Not_submappable (overlap_error, at `location(i, k)`) if the loops bound no valid region.
template <class K, class Loops, class Location, class MadeBoundary, class MadeInterior>
void lattice_topology(const Loops& loops, int period, Quad_mesh_2<K>& mesh, Location location,
                      MadeBoundary made_boundary, MadeInterior made_interior)
{
  const Logical_lattice L = rasterize(loops, period, location);
  const int W = L.width, H = L.height;
  // Quads are numbered before the nodes are made, row by row, so that each node is written into
  // the corners of its cells' quads at once.
  std::vector<std::int32_t> quad_of, row_first(std::size_t(H) + 1); // a row's first quad; the count last
  reserve_in_huge_pages(quad_of, std::size_t(W) * H);
  std::int32_t cells = 0;
  for(int k = 0; k < H; ++k) {
    row_first[std::size_t(k)] = cells;
    const std::uint8_t* in = &L.inside[L.cell(0, k)];
    append_generated(quad_of, std::uint32_t(W), [in, &cells](std::uint32_t i) { return in[i] ? cells++ : std::int32_t(-1); });
  }
  row_first[std::size_t(H)] = cells;
  std::size_t steps = 0;
  for(const auto& loop : loops) steps += loop.size();
  // The quads of two rows of cells: row k, whose lower corners are the nodes of lattice row k,
  // and row k - 1, whose upper ones are. Row k - 1 is complete once lattice row k is made, and
  // goes into mesh.quads in one copy: writing the corners there would zero the array first,
  // and spread four small stores a node over memory, not over a row that stays in cache.
  using Quad = typename Quad_mesh_2<K>::Quad;
  std::vector<Quad> pending[2] = {std::vector<Quad>(std::size_t(W)), std::vector<Quad>(std::size_t(W))};
  reserve_in_huge_pages(mesh.quads, std::size_t(cells));
  const auto quad_at = [&](int i, int k) -> Quad& { // every corner is written by the node at it
    return pending[k & 1][std::size_t(quad_of[L.cell(i, k)] - row_first[std::size_t(k)])];
  };
  const auto corner = [&](int i, int k, int slot) -> std::uint32_t& { return quad_at(i, k)[slot]; };

  // Nodes: at each lattice point, one per group of inside cells glued around it. Its four
  // cells, counter-clockwise from the one above right, and whether each is glued to the next
  // across the lattice edge between them:
  struct Around { bool in[4], glue[4]; };
  const auto around_point = [&L, W, H](int i, int k) {
    Around a{{L.in(i, k), L.in(i - 1, k), L.in(i - 1, k - 1), L.in(i, k - 1)}, {}};
    const bool edge_free[4] = {k < H && !L.v_boundary(i, k), (L.periodic || i > 0) && !L.h_boundary(i - 1, k),
                               k > 0 && !L.v_boundary(i, k - 1), (L.periodic || i < W) && !L.h_boundary(i, k)};
    for(int c = 0; c < 4; ++c) a.glue[c] = a.in[c] && a.in[(c + 1) % 4] && edge_free[c];
    return a;
  };
  // A point glued all round has one node, interior; every other node is a boundary node.
  const auto interior = [&around_point](int i, int k) {
    const Around a = around_point(i, k);
    return a.glue[0] && a.glue[1] && a.glue[2] && a.glue[3];
  };
  reserve_in_huge_pages(mesh.logical, std::size_t(cells) + steps);
  std::size_t boundary_nodes = 0;
  std::vector<std::uint8_t> fast(std::size_t(W) + 1, 0);
  const int last_i = L.periodic ? W - 1 : W; // lattice points per row: a period, or W + 1
  for(int k = 0; k <= H; ++k) {
    // Most lattice points are inside four cells with no boundary step around them: one
    // interior node, found for a whole row at once from the rows' arrays.
    if(k > 0 && k < H) {
      const std::uint8_t *in = &L.inside[L.cell(0, k)], *in_below = in - W;
      const std::uint8_t *hp = &L.h_plus[L.h_edge(0, k)], *hm = &L.h_minus[L.h_edge(0, k)];
      const std::uint8_t *vp = &L.v_plus[L.v_edge(0, k)], *vm = &L.v_minus[L.v_edge(0, k)];
      const std::uint8_t *vp_below = vp - (W + 1), *vm_below = vm - (W + 1);
      for(int i = 1; i < W; ++i)
        fast[std::size_t(i)] = in[i] & in[i - 1] & in_below[i - 1] & in_below[i] &
                               ((vp[i] | vm[i] | vp_below[i] | vm_below[i] | hp[i] | hm[i] | hp[i - 1] | hm[i - 1]) == 0);
    } else
      std::fill(fast.begin(), fast.end(), std::uint8_t(0));
    for(int i = 0; i <= last_i; ++i) {
      if(fast[std::size_t(i)]) { // a run of them: consecutive nodes, corners of consecutive quads
        const int end = run_end(fast, i); // fast[W] is 0
        const std::uint32_t first = static_cast<std::uint32_t>(mesh.logical.size()), count = std::uint32_t(end - i);
        const std::size_t c = std::size_t(k) * W + i; // 0 < i < W: no wrap
        const std::int32_t q = quad_of[c];
        append_generated(mesh.logical, count, [i, k, &L](std::uint32_t j) { return std::array<int, 2>{{i + int(j) + L.min_i, k + L.min_k}}; });
        Quad *above = &quad_at(i, k), *below = &quad_at(i, k - 1);
        for(std::uint32_t j = 0; j < count; ++j) {
          const std::uint32_t n = first + j;
          above[j][0] = n; above[std::ptrdiff_t(j) - 1][1] = n; below[std::ptrdiff_t(j) - 1][2] = n; below[j][3] = n;
        }
        made_interior(first, count, L.periodic ? no_node : above[-1][0], std::uint32_t(q), below);
        i = end - 1;
        continue;
      }
      const auto new_node = [&] {
        mesh.logical.push_back({{i + L.min_i, k + L.min_k}});
        return static_cast<std::uint32_t>(mesh.logical.size() - 1);
      };
      const Around a = around_point(i, k);
      if(!(a.in[0] || a.in[1] || a.in[2] || a.in[3])) continue;
      const std::array<std::array<int, 2>, 4> cell{{{i, k}, {i - 1, k}, {i - 1, k - 1}, {i, k - 1}}};
      if(a.glue[0] && a.glue[1] && a.glue[2] && a.glue[3]) {
        const std::uint32_t n = new_node();
        for(int c = 0; c < 4; ++c) corner(cell[c][0], cell[c][1], c) = n;
        made_interior(n, 1, L.periodic ? no_node : corner(i - 1, k, 0), std::uint32_t(quad_of[L.cell(i, k)]),
                      &quad_at(i, k - 1));
        continue;
      }
      int start = 0;
      while(!(a.in[start] && !a.glue[(start + 3) % 4])) ++start; // a cell that begins a group
      std::uint32_t current = 0;
      for(int c = start, seen = 0; seen < 4; ++seen, c = (c + 1) % 4) {
        if(!a.in[c]) continue;
        if(c == start || !a.glue[(c + 3) % 4]) {
          current = new_node();
          ++boundary_nodes;
          made_boundary(current);
        }
        corner(cell[c][0], cell[c][1], c) = current;
      }
    }
    if(k > 0) {
      const auto& done = pending[(k - 1) & 1];
      mesh.quads.insert(mesh.quads.end(), done.begin(), done.begin() + (row_first[std::size_t(k)] - row_first[std::size_t(k) - 1]));
    }
  }
  const std::size_t n_nodes = mesh.logical.size();

  // Neighbours, in the quads' order. Most cells have four inside neighbours and no boundary
  // step around them, found for a whole row at once as above.
  reserve_in_huge_pages(mesh.neighbors, mesh.quads.size());
  for(int k = 0; k < H; ++k) {
    std::fill(fast.begin(), fast.end(), std::uint8_t(0));
    if(k > 0 && k + 1 < H) {
      const std::uint8_t *in = &L.inside[L.cell(0, k)], *hp = &L.h_plus[L.h_edge(0, k)], *hm = &L.h_minus[L.h_edge(0, k)];
      const std::uint8_t *vp = &L.v_plus[L.v_edge(0, k)], *vm = &L.v_minus[L.v_edge(0, k)];
      for(int i = 1; i + 1 < W; ++i)
        fast[std::size_t(i)] = in[i - W] & in[i + W] & in[i - 1] & in[i + 1] &
                               ((hp[i] | hm[i] | hp[i + W] | hm[i + W] | vp[i] | vm[i] | vp[i + 1] | vm[i + 1]) == 0);
    }
    for(int i = 0; i < W; ++i) {
      const std::size_t c = L.cell(i, k);
      const std::int32_t q = quad_of[c];
      if(q < 0) continue;
      if(fast[std::size_t(i)]) { // a run of them: no wrap, and the cells of a row are consecutive quads
        const int end = run_end(fast, i); // fast[W - 1] is 0
        const std::int32_t count = end - i, qb = quad_of[c - W], qa = quad_of[c + W];
        CGAL_assertion(mesh.neighbors.size() == std::size_t(q)); // every earlier quad has its entry
        append_generated(mesh.neighbors, std::uint32_t(count), [q, qb, qa](std::uint32_t u) {
          const std::int32_t j = std::int32_t(u);
          return std::array<std::int32_t, 4>{{qb + j, q + j + 1, qa + j, q + j - 1}};
        });
        i = end - 1;
        continue;
      }
      auto& across = mesh.neighbors.emplace_back(); // entry by entry: a 16-byte temporary would stall the store
      const auto quad_across = [&](int ci, int ck, bool boundary) {
        return L.in(ci, ck) && !boundary ? quad_of[L.cell(ci, ck)] : Quad_mesh_2<K>::no_neighbor;
      };
      across[0] = quad_across(i, k - 1, L.h_boundary(i, k)); across[1] = quad_across(i + 1, k, L.v_boundary(i + 1, k));
      across[2] = quad_across(i, k + 1, L.h_boundary(i, k + 1)); across[3] = quad_across(i - 1, k, L.v_boundary(i, k));
    }
  }

  // Boundary nodes, from the walk of every loop: each step must leave the node the previous one
  // reached, and no node may be walked twice or be interior.
  assign_in_huge_pages(mesh.on_boundary, n_nodes, std::uint8_t(0));
  std::size_t walked = 0;
  for(const auto& loop : loops) {
    std::vector<std::uint32_t> ids;
    std::uint32_t expected = 0;
    for(std::size_t s = 0; s < loop.size(); ++s) {
      const auto [i, k] = L.local(logical_of(loop[s]));
      const int d = step_direction(L.step(logical_of(loop[s]), logical_of(loop[(s + 1) % loop.size()])));
      const auto left = left_cell(i, k, d);
      const auto& cell_corners = mesh.quads[quad_of[L.cell(left[0], left[1])]];
      const std::uint32_t n = cell_corners[left[2]];
      if((s > 0 && n != expected) || mesh.on_boundary[n] || interior(i, k)) throw location(logical_of(loop[s]));
      expected = cell_corners[(left[2] + 1) % 4];
      mesh.on_boundary[n] = 1;
      ids.push_back(n);
    }
    if(expected != ids.front()) throw location(logical_of(loop[0]));
    walked += ids.size();
    mesh.boundary_loops.push_back(std::move(ids));
  }
  // Walked nodes are distinct and not interior: all others are walked if their counts agree.
  if(walked != boundary_nodes)
    for(std::size_t n = 0; n < n_nodes; ++n) {
      const auto [i, k] = L.local(mesh.logical[n]);
      if(!mesh.on_boundary[n] && !interior(i, k)) throw location(mesh.logical[n]);
    }
}

} // namespace internal

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_LOGICAL_LATTICE_H
