// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary's vertices in a tree of tight boxes over their logical and physical coordinates,
// for the embedding check of the interval assignment (`find_overlaps()`).
#ifndef CGAL_SUBMAP_2_INTERNAL_OVERLAP_SEARCH_TREE_H
#define CGAL_SUBMAP_2_INTERNAL_OVERLAP_SEARCH_TREE_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// A boundary vertex as the search sees it: (i, modulo an O-grid's period; k; x; y).
struct Overlap_point
{
  std::array<double, 4> c;
  std::size_t v;
};

// The vertices an edge must check: those in its logical band, logically on its wrong side, and
// physically on the side it is seen from. Only the band is decided here, exactly: the other two
// only prune, the physical side with a margin, and the caller decides them exactly.
struct Overlap_query
{
  int along = 0;
  double bottom = 0, top = 0;         // the band: bottom <= c[along] <= top
  int across = 1;
  bool prune_across = true;           // false where c[across] is i, shifted by copies of the period
  double level = 0;                   // logically wrong side: wrong * (c[across] - level) <= 0
  int wrong = 1;
  std::array<double, 2> from{}, to{}; // the edge, physically
  int seen_from = 1;                  // +1: a vertex counts left of the edge's line, -1 right
  double margin = 0;                  // above the cross product's rounding error anywhere in the tree

  bool maybe_seen(double x, double y) const
  {
    return seen_from * ((to[0] - from[0]) * (y - from[1]) - (to[1] - from[1]) * (x - from[0])) >= -margin;
  }

  bool contains(const Overlap_point& p) const
  {
    return p.c[along] >= bottom && p.c[along] <= top && maybe_seen(p.c[2], p.c[3]);
  }

  // Whether the box [lo, hi] may hold a point the query contains or keeps.
  bool meets(const std::array<double, 4>& lo, const std::array<double, 4>& hi) const
  {
    if(hi[along] < bottom || lo[along] > top) return false;
    if(prune_across && (wrong > 0 ? lo[across] > level : hi[across] < level)) return false;
    // The box's corner furthest toward the side seen from.
    const double x = seen_from * (from[1] - to[1]) > 0 ? hi[2] : lo[2];
    const double y = seen_from * (to[0] - from[0]) > 0 ? hi[3] : lo[3];
    return maybe_seen(x, y);
  }
};

// A balanced tree over the points, split at the median of the wider logical coordinate, each node
// with the tight box of its points in all four coordinates. The tight boxes are why this is not
// CGAL's Kd_tree: its fuzzy search prunes by the cells of its splits, and a cell split on i and
// k keeps its parent's whole x and y range, so the physical side pruned little (a query visited
// about 100 nodes on a plate of 4,000 holes, as slow as scanning the band's column of holes).
// Here a query visits the nodes along its edge: O(log n) on a grid of holes.
class Overlap_search_tree
{
public:
  explicit Overlap_search_tree(std::vector<Overlap_point> points) : m_points(std::move(points))
  {
    if(m_points.empty()) return;
    std::size_t leaves = 1;
    while(leaves * leaf_size < m_points.size()) leaves *= 2;
    m_nodes.resize(2 * leaves - 1);
    build(0, 0, m_points.size());
  }

  // Calls f(p) for every point p that `q.contains()`, in no particular order.
  template <class F>
  void for_each(const Overlap_query& q, F f) const
  {
    if(m_points.empty()) return;
    std::array<std::size_t, 2 * 64> stack; // one sibling a level waits: the depth is under 64
    std::size_t size = 0;
    stack[size++] = 0;
    while(size > 0) {
      const std::size_t n = stack[--size];
      const Node& node = m_nodes[n];
      if(node.begin == node.end || !q.meets(node.lo, node.hi)) continue;
      if(2 * n + 1 >= m_nodes.size()) {
        for(std::size_t p = node.begin; p < node.end; ++p)
          if(q.contains(m_points[p])) f(m_points[p]);
        continue;
      }
      stack[size++] = 2 * n + 2;
      stack[size++] = 2 * n + 1;
    }
  }

private:
  static constexpr std::size_t leaf_size = 8;

  struct Node
  {
    std::array<double, 4> lo, hi;
    std::size_t begin = 0, end = 0;
  };

  void build(std::size_t n, std::size_t begin, std::size_t end)
  {
    Node& node = m_nodes[n];
    node.begin = begin;
    node.end = end;
    if(begin == end) return;
    node.lo = node.hi = m_points[begin].c;
    for(std::size_t p = begin + 1; p < end; ++p)
      for(int d = 0; d < 4; ++d) {
        node.lo[d] = std::min(node.lo[d], m_points[p].c[d]);
        node.hi[d] = std::max(node.hi[d], m_points[p].c[d]);
      }
    if(2 * n + 1 >= m_nodes.size()) return;
    const int d = node.hi[0] - node.lo[0] >= node.hi[1] - node.lo[1] ? 0 : 1;
    const std::size_t middle = begin + (end - begin) / 2;
    std::nth_element(m_points.begin() + begin, m_points.begin() + middle, m_points.begin() + end,
                     [d](const Overlap_point& a, const Overlap_point& b) { return a.c[d] < b.c[d]; });
    build(2 * n + 1, begin, middle);
    build(2 * n + 2, middle, end);
  }

  std::vector<Overlap_point> m_points;
  std::vector<Node> m_nodes;
};

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_OVERLAP_SEARCH_TREE_H
