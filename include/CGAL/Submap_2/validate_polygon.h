// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 0: check the input polygon and turn it into the boundary loops of the pipeline.
#ifndef CGAL_SUBMAP_2_VALIDATE_POLYGON_H
#define CGAL_SUBMAP_2_VALIDATE_POLYGON_H

#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/Submap_traits_2.h>
#include <CGAL/Submap_2/internal/limits.h>
#include <CGAL/Submap_2/internal/point_text.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

inline std::string ring_name(std::size_t loop)
{
  return loop == 0 ? std::string("outer boundary") : "hole " + std::to_string(loop);
}

// The distinct points of one ring, with repeated consecutive points merged (and reported).
template <class Traits, class InputIterator>
std::vector<std::pair<typename Traits::Point_2, std::size_t>>
clean_ring(InputIterator begin, InputIterator end, std::size_t loop, std::vector<std::string>& warnings)
{
  using Point = typename Traits::Point_2;
  std::vector<std::pair<Point, std::size_t>> ring;
  std::size_t index = 0;
  for(InputIterator it = begin; it != end; ++it, ++index) {
    const double x = CGAL::to_double(it->x()), y = CGAL::to_double(it->y());
    if(!std::isfinite(x) || !std::isfinite(y))
      throw Invalid_input(ring_name(loop) + ": vertex " + std::to_string(index) +
                          " has a non-finite coordinate " + point_text(*it));
    if(std::max(std::abs(x), std::abs(y)) > max_coordinate)
      throw Invalid_input(ring_name(loop) + ": vertex " + std::to_string(index) + " " + point_text(*it) +
                          " is outside the supported range [-1e100, 1e100]; rescale the input");
    if(!ring.empty() && ring.back().first == *it) {
      warnings.push_back(ring_name(loop) + ": vertex " + std::to_string(index) + " repeats vertex " +
                         std::to_string(ring.back().second) + " " + point_text(*it) + "; merged");
      continue;
    }
    ring.emplace_back(*it, index);
  }
  while(ring.size() > 1 && ring.back().first == ring.front().first) {
    warnings.push_back(ring_name(loop) + ": last vertex " + std::to_string(ring.back().second) +
                       " repeats the first " + point_text(ring.front().first) + "; merged");
    ring.pop_back();
  }
  return ring;
}

template <class Traits>
bool edges_overlap_or_cross(const typename Traits::Segment_2& a, const typename Traits::Segment_2& b,
                            bool adjacent, const Traits& traits)
{
  if(!adjacent)
    return traits.do_intersect_2_object()(a, b);
  // a.target() == b.source(): they meet there; they only touch elsewhere when they fold back
  // on each other, i.e. the vertex is a spike of angle 0 or 360 degrees.
  return traits.collinear_2_object()(a.source(), a.target(), b.target()) &&
         !traits.collinear_are_strictly_ordered_along_line_2_object()(a.source(), a.target(), b.target());
}

// Edge `index` of ring `ring`: from vertex `index` to the next.
struct Edge_ref
{
  std::size_t ring, index;
};

template <class Traits>
using Clean_rings = std::vector<std::vector<std::pair<typename Traits::Point_2, std::size_t>>>;

template <class Traits>
typename Traits::Segment_2 ring_edge(const Clean_rings<Traits>& rings, const Edge_ref& e, const Traits& traits)
{
  const auto& ring = rings[e.ring];
  return traits.construct_segment_2_object()(ring[e.index].first, ring[(e.index + 1) % ring.size()].first);
}

// Whether edges a and b (of `rings`, a before b) touch or cross other than where consecutive
// edges of a ring meet.
template <class Traits>
bool edges_meet(const Clean_rings<Traits>& rings, const Edge_ref& a, const Edge_ref& b, const Traits& traits)
{
  auto sa = ring_edge(rings, a, traits), sb = ring_edge(rings, b, traits);
  const std::size_t n = rings[a.ring].size();
  bool adjacent = false;
  if(a.ring == b.ring && b.index == a.index + 1) adjacent = true;
  else if(a.ring == b.ring && a.index == 0 && b.index + 1 == n) { adjacent = true; std::swap(sa, sb); }
  return edges_overlap_or_cross(sa, sb, adjacent, traits);
}

// Every pair of edges of the rings in `which` that touch or cross (`edges_meet()`), each pair
// ordered (ring, index) and the list sorted so, that is, in the order a quadratic search would
// meet them. Candidates come from CGAL::box_intersection_d on the edges' boxes, so the work is
// O(n log^2 n) plus the pairs of overlapping boxes.
template <class Traits>
std::vector<std::pair<Edge_ref, Edge_ref>> meeting_edges(const Clean_rings<Traits>& rings,
                                                         const std::vector<std::size_t>& which, const Traits& traits)
{
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, Edge_ref>;
  std::vector<Box> boxes;
  for(std::size_t r : which)
    for(std::size_t i = 0; i < rings[r].size(); ++i) boxes.emplace_back(ring_edge(rings, {r, i}, traits).bbox(), Edge_ref{r, i});
  const auto before = [](const Edge_ref& a, const Edge_ref& b) { return a.ring != b.ring ? a.ring < b.ring : a.index < b.index; };
  std::vector<std::pair<Edge_ref, Edge_ref>> found;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
    Edge_ref a = x.info(), b = y.info();
    if(before(b, a)) std::swap(a, b);
    if(edges_meet(rings, a, b, traits)) found.emplace_back(a, b);
  });
  std::sort(found.begin(), found.end(), [&](const auto& p, const auto& q) {
    return before(p.first, q.first) || (!before(q.first, p.first) && before(p.second, q.second));
  });
  return found;
}

// Names where edges a and b meet, e.g. "outer boundary edge 0 (0, 0)-(4, 4) crosses outer
// boundary edge 2 (4, 0)-(0, 4) at (2, 2)".
template <class Traits>
std::string meeting_text(const Clean_rings<Traits>& rings, const Edge_ref& ea, const Edge_ref& eb, const Traits& traits)
{
  using Segment = typename Traits::Segment_2;
  const Segment a = ring_edge(rings, ea, traits), b = ring_edge(rings, eb, traits);
  const std::size_t n = rings[ea.ring].size();
  const bool adjacent = ea.ring == eb.ring && (eb.index == ea.index + 1 || (ea.index == 0 && eb.index + 1 == n));
  std::string where;
  if(const auto result = traits.intersect_2_object()(a, b)) {
    if(const auto* p = boost::get<typename Traits::Point_2>(&*result))
      where = " at " + point_text(*p);
    else if(const auto* s = boost::get<Segment>(&*result))
      where = " along " + point_text(s->source()) + "-" + point_text(s->target());
  }
  const auto orientation = traits.orientation_2_object();
  const bool crossing = !adjacent && traits.do_intersect_2_object()(a, b) &&
                        orientation(a.source(), a.target(), b.source()) * orientation(a.source(), a.target(), b.target()) < 0 &&
                        orientation(b.source(), b.target(), a.source()) * orientation(b.source(), b.target(), a.target()) < 0;
  return ring_name(ea.ring) + " edge " + std::to_string(rings[ea.ring][ea.index].second) + " " + point_text(a.source()) +
         "-" + point_text(a.target()) + (crossing ? " crosses " : " touches ") + ring_name(eb.ring) + " edge " +
         std::to_string(rings[eb.ring][eb.index].second) + " " + point_text(b.source()) + "-" + point_text(b.target()) + where;
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Checks a polygon with holes and returns its boundary loops: the outer one counter-clockwise,
/// holes clockwise, repeated consecutive vertices merged (with a message in `warnings`).
///
/// \throws Invalid_input naming the ring, the vertex or edge and its coordinates, for fewer than
///         3 distinct vertices, non-finite coordinates or magnitudes above 1e100, zero area, an
///         outer ring that spans less than 1e-100, a ring that
///         touches or crosses itself or another ring, and a hole outside the outer boundary or
///         inside another hole.
///
/// \submap_named_parameters{geom_traits}
template <class K, class Container, class NamedParameters = parameters::Default_named_parameters>
Submap_boundary_2<K> validate_polygon(const CGAL::Polygon_with_holes_2<K, Container>& pwh, std::vector<std::string>& warnings,
                                      const NamedParameters& np = parameters::default_values())
{
  using Point = typename K::Point_2;
  const auto traits = internal::geom_traits<K>(np);
  std::vector<std::vector<std::pair<Point, std::size_t>>> rings;
  rings.push_back(internal::clean_ring<K>(pwh.outer_boundary().vertices_begin(),
                                         pwh.outer_boundary().vertices_end(), 0, warnings));
  for(auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h)
    rings.push_back(internal::clean_ring<K>(h->vertices_begin(), h->vertices_end(), rings.size(), warnings));

  for(std::size_t r = 0; r < rings.size(); ++r) {
    auto& ring = rings[r];
    if(ring.size() < 3)
      throw Invalid_input(internal::ring_name(r) + " has " + std::to_string(ring.size()) +
                          " distinct vertices; a polygon needs at least 3");
    bool all_collinear = true;
    for(std::size_t i = 2; i < ring.size() && all_collinear; ++i)
      all_collinear = traits.collinear_2_object()(ring[0].first, ring[1].first, ring[i].first);
    if(all_collinear)
      throw Invalid_input(internal::ring_name(r) + " has zero area: all its vertices lie on one line");
    CGAL::Bbox_2 box;
    for(const auto& p : ring) box += p.first.bbox();
    const double extent = std::max(box.xmax() - box.xmin(), box.ymax() - box.ymin());
    if(r == 0 && extent < internal::min_extent)
      throw Invalid_input("the outer boundary spans only " + internal::shortest_text(extent) +
                          "; faces smaller than 1e-100 are refused: rescale the input");
    std::vector<Point> points;
    for(const auto& p : ring) points.push_back(p.first);
    if(!CGAL::is_simple_2(points.begin(), points.end(), traits)) {
      const auto meets = internal::meeting_edges(rings, {r}, traits);
      throw Invalid_input("self-intersection: " + (meets.empty() ? internal::ring_name(r) + " is not simple"
                                                                 : internal::meeting_text(rings, meets[0].first, meets[0].second, traits)));
    }
    const CGAL::Orientation o = CGAL::orientation_2(points.begin(), points.end(), traits);
    if((r == 0) != (o == CGAL::COUNTERCLOCKWISE))
      std::reverse(ring.begin(), ring.end());
  }

  // Rings against each other: no two meet (one sweep over all their edges), each hole's first
  // vertex inside the outer ring and outside the other holes (boxes first).
  std::vector<std::size_t> all(rings.size());
  for(std::size_t r = 0; r < rings.size(); ++r) all[r] = r;
  std::vector<std::pair<internal::Edge_ref, internal::Edge_ref>> meets;
  if(rings.size() > 1)
    for(const auto& m : internal::meeting_edges(rings, all, traits))
      if(m.first.ring != m.second.ring) meets.push_back(m);
  // The first meeting of rings q < r, in the order of the checks below.
  const auto meeting_of = [&](std::size_t q, std::size_t r) -> std::string {
    for(const auto& m : meets)
      if(m.first.ring == q && m.second.ring == r) return internal::meeting_text(rings, m.first, m.second, traits);
    return std::string();
  };
  std::vector<std::vector<Point>> ring_points(rings.size());
  std::vector<CGAL::Bbox_2> ring_box(rings.size());
  for(std::size_t r = 0; r < rings.size(); ++r)
    for(const auto& p : rings[r]) { ring_points[r].push_back(p.first); ring_box[r] += p.first.bbox(); }
  for(std::size_t r = 1; r < rings.size(); ++r) {
    const std::string touch = meeting_of(0, r);
    if(!touch.empty())
      throw Invalid_input(internal::ring_name(r) + " is not strictly inside the outer boundary: " + touch);
    const auto& first = *std::min_element(rings[r].begin(), rings[r].end(),
                                          [](const auto& a, const auto& b) { return a.second < b.second; });
    if(CGAL::bounded_side_2(ring_points[0].begin(), ring_points[0].end(), first.first, traits) != CGAL::ON_BOUNDED_SIDE)
      throw Invalid_input(internal::ring_name(r) + " lies outside the outer boundary (its vertex " +
                          std::to_string(first.second) + " " + internal::point_text(first.first) + " is not inside)");
    for(std::size_t q = 1; q < r; ++q) {
      if(!CGAL::do_overlap(ring_box[q], ring_box[r])) continue;
      const std::string cross = meeting_of(q, r);
      if(!cross.empty())
        throw Invalid_input("holes " + std::to_string(q) + " and " + std::to_string(r) + " overlap: " + cross);
      for(const auto& [a, b] : {std::make_pair(q, r), std::make_pair(r, q)})
        if(CGAL::bounded_side_2(ring_points[a].begin(), ring_points[a].end(), rings[b][0].first, traits) == CGAL::ON_BOUNDED_SIDE)
          throw Invalid_input("hole " + std::to_string(b) + " is nested inside hole " + std::to_string(a));
    }
  }

  Submap_boundary_2<K> boundary;
  boundary.loop_begin.clear();
  for(std::size_t r = 0; r < rings.size(); ++r) {
    boundary.loop_begin.push_back(boundary.vertices.size());
    for(const auto& [p, index] : rings[r]) {
      Boundary_vertex_2<K> v;
      v.point = p;
      v.loop = r;
      v.input_index = index;
      boundary.vertices.push_back(v);
    }
  }
  boundary.loop_begin.push_back(boundary.vertices.size());
  boundary.edges.resize(boundary.vertices.size());
  return boundary;
}

/// \ingroup PkgSubmap2Stages
/// Same for a polygon without holes.
template <class K, class Container, class NamedParameters = parameters::Default_named_parameters>
Submap_boundary_2<K> validate_polygon(const CGAL::Polygon_2<K, Container>& polygon, std::vector<std::string>& warnings,
                                      const NamedParameters& np = parameters::default_values())
{
  return validate_polygon(CGAL::Polygon_with_holes_2<K, Container>(polygon), warnings, np);
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_VALIDATE_POLYGON_H
