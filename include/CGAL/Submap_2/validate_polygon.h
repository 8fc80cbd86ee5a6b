// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 0: check the input polygon and turn it into the boundary loops of the pipeline.
#ifndef CGAL_SUBMAP_2_VALIDATE_POLYGON_H
#define CGAL_SUBMAP_2_VALIDATE_POLYGON_H

#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Submap_error.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// Coordinates are squared and multiplied by the later stages in double precision; beyond this
// range that would overflow or underflow, so it is refused rather than meshed wrongly.
constexpr double max_coordinate = 1e100;
constexpr double min_nonzero_coordinate = 1e-100;

inline std::string ring_name(std::size_t loop)
{
  return loop == 0 ? std::string("outer boundary") : "hole " + std::to_string(loop);
}

template <class Point>
std::string point_text(const Point& p)
{
  std::ostringstream s;
  s.precision(17);
  s << "(" << CGAL::to_double(p.x()) << ", " << CGAL::to_double(p.y()) << ")";
  return s.str();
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
    for(double c : {x, y})
      if(std::abs(c) > max_coordinate || (c != 0 && std::abs(c) < min_nonzero_coordinate))
        throw Invalid_input(ring_name(loop) + ": vertex " + std::to_string(index) + " " + point_text(*it) +
                            " is outside the supported coordinate range [1e-100, 1e100]; rescale the input");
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
                            bool adjacent)
{
  if(!adjacent)
    return CGAL::do_intersect(a, b);
  // a.target() == b.source(): they meet there; they only touch elsewhere when they fold back
  // on each other, i.e. the vertex is a spike of angle 0 or 360 degrees.
  return CGAL::collinear(a.source(), a.target(), b.target()) &&
         !CGAL::collinear_are_strictly_ordered_along_line(a.source(), a.target(), b.target());
}

// Names the first place where ring r1 touches or crosses itself (r1 == r2) or ring r2, or
// returns "". Quadratic, so it only runs once a sweep has said that something is wrong, or
// between rings.
template <class Traits>
std::string find_intersection(const std::vector<std::vector<std::pair<typename Traits::Point_2, std::size_t>>>& rings,
                              std::size_t r1, std::size_t r2)
{
  using Segment = typename Traits::Segment_2;
  const auto& A = rings[r1];
  const auto& B = rings[r2];
  for(std::size_t i = 0; i < A.size(); ++i)
    for(std::size_t j = (r1 == r2 ? i + 1 : 0); j < B.size(); ++j) {
      const Segment a(A[i].first, A[(i + 1) % A.size()].first);
      const Segment b(B[j].first, B[(j + 1) % B.size()].first);
      bool adjacent = false;
      Segment aa = a, bb = b;
      if(r1 == r2 && j == i + 1) adjacent = true;
      else if(r1 == r2 && i == 0 && j + 1 == A.size()) { adjacent = true; std::swap(aa, bb); }
      if(!edges_overlap_or_cross<Traits>(aa, bb, adjacent))
        continue;
      std::string where;
      if(const auto result = CGAL::intersection(a, b)) {
        if(const auto* p = boost::get<typename Traits::Point_2>(&*result))
          where = " at " + point_text(*p);
        else if(const auto* s = boost::get<Segment>(&*result))
          where = " along " + point_text(s->source()) + "-" + point_text(s->target());
      }
      const bool crossing = !adjacent && CGAL::do_intersect(a, b) &&
                            CGAL::orientation(a.source(), a.target(), b.source()) *
                              CGAL::orientation(a.source(), a.target(), b.target()) < 0 &&
                            CGAL::orientation(b.source(), b.target(), a.source()) *
                              CGAL::orientation(b.source(), b.target(), a.target()) < 0;
      return ring_name(r1) + " edge " + std::to_string(A[i].second) + " " + point_text(a.source()) + "-" +
             point_text(a.target()) + (crossing ? " crosses " : " touches ") + ring_name(r2) + " edge " +
             std::to_string(B[j].second) + " " + point_text(b.source()) + "-" + point_text(b.target()) + where;
    }
  return std::string();
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Checks a polygon with holes and returns its boundary loops: the outer one counter-clockwise,
/// holes clockwise, repeated consecutive vertices merged (with a message in `warnings`).
///
/// \throws Invalid_input naming the ring, the vertex or edge and its coordinates, for fewer than
///         3 distinct vertices, non-finite or out-of-range coordinates, zero area, a ring that
///         touches or crosses itself or another ring, and a hole outside the outer boundary or
///         inside another hole.
template <class Traits, class Container>
Submap_boundary_2<Traits> validate_polygon(const CGAL::Polygon_with_holes_2<Traits, Container>& pwh,
                                           std::vector<std::string>& warnings)
{
  using Point = typename Traits::Point_2;
  std::vector<std::vector<std::pair<Point, std::size_t>>> rings;
  rings.push_back(internal::clean_ring<Traits>(pwh.outer_boundary().vertices_begin(),
                                              pwh.outer_boundary().vertices_end(), 0, warnings));
  for(auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h)
    rings.push_back(internal::clean_ring<Traits>(h->vertices_begin(), h->vertices_end(), rings.size(), warnings));

  for(std::size_t r = 0; r < rings.size(); ++r) {
    auto& ring = rings[r];
    if(ring.size() < 3)
      throw Invalid_input(internal::ring_name(r) + " has " + std::to_string(ring.size()) +
                          " distinct vertices; a polygon needs at least 3");
    bool all_collinear = true;
    for(std::size_t i = 2; i < ring.size() && all_collinear; ++i)
      all_collinear = CGAL::collinear(ring[0].first, ring[1].first, ring[i].first);
    if(all_collinear)
      throw Invalid_input(internal::ring_name(r) + " has zero area: all its vertices lie on one line");
    std::vector<Point> points;
    for(const auto& p : ring) points.push_back(p.first);
    if(!CGAL::is_simple_2(points.begin(), points.end(), Traits())) {
      const std::string where = internal::find_intersection<Traits>(rings, r, r);
      throw Invalid_input("self-intersection: " + (where.empty() ? internal::ring_name(r) + " is not simple" : where));
    }
    const CGAL::Orientation o = CGAL::orientation_2(points.begin(), points.end(), Traits());
    if((r == 0) != (o == CGAL::COUNTERCLOCKWISE))
      std::reverse(ring.begin(), ring.end());
  }

  for(std::size_t r = 1; r < rings.size(); ++r) {
    std::vector<Point> outer;
    for(const auto& p : rings[0]) outer.push_back(p.first);
    const std::string touch = internal::find_intersection<Traits>(rings, 0, r);
    if(!touch.empty())
      throw Invalid_input(internal::ring_name(r) + " is not strictly inside the outer boundary: " + touch);
    const auto& first = *std::min_element(rings[r].begin(), rings[r].end(),
                                          [](const auto& a, const auto& b) { return a.second < b.second; });
    if(CGAL::bounded_side_2(outer.begin(), outer.end(), first.first, Traits()) != CGAL::ON_BOUNDED_SIDE)
      throw Invalid_input(internal::ring_name(r) + " lies outside the outer boundary (its vertex " +
                          std::to_string(first.second) + " " + internal::point_text(first.first) + " is not inside)");
    for(std::size_t q = 1; q < r; ++q) {
      const std::string cross = internal::find_intersection<Traits>(rings, q, r);
      if(!cross.empty())
        throw Invalid_input("holes " + std::to_string(q) + " and " + std::to_string(r) + " overlap: " + cross);
      for(const auto& [a, b] : {std::make_pair(q, r), std::make_pair(r, q)}) {
        std::vector<Point> ha;
        for(const auto& p : rings[a]) ha.push_back(p.first);
        if(CGAL::bounded_side_2(ha.begin(), ha.end(), rings[b][0].first, Traits()) == CGAL::ON_BOUNDED_SIDE)
          throw Invalid_input("hole " + std::to_string(b) + " is nested inside hole " + std::to_string(a));
      }
    }
  }

  Submap_boundary_2<Traits> boundary;
  boundary.loop_begin.clear();
  for(std::size_t r = 0; r < rings.size(); ++r) {
    boundary.loop_begin.push_back(boundary.vertices.size());
    for(const auto& [p, index] : rings[r]) {
      Boundary_vertex_2<Traits> v;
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
template <class Traits, class Container>
Submap_boundary_2<Traits> validate_polygon(const CGAL::Polygon_2<Traits, Container>& polygon,
                                           std::vector<std::string>& warnings)
{
  return validate_polygon(CGAL::Polygon_with_holes_2<Traits, Container>(polygon), warnings);
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_VALIDATE_POLYGON_H
