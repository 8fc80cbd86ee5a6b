// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 0 for curved faces: check the true curves (not their sampling) for
// intersections and for holes outside the face or inside each other, exactly.
#ifndef CGAL_SUBMAP_2_VALIDATE_CURVE_POLYGON_H
#define CGAL_SUBMAP_2_VALIDATE_CURVE_POLYGON_H

#include <CGAL/Submap_2/Curve_polygon_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/Submap_traits_2.h>
#include <CGAL/Submap_2/internal/limits.h>
#include <CGAL/Submap_2/internal/point_text.h>
#include <CGAL/Submap_2/validate_polygon.h>

#include <CGAL/Arr_circle_segment_traits_2.h>
#include <CGAL/box_intersection_d.h>

#include <boost/variant/get.hpp>

#include <algorithm>
#include <iterator>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// The curves are decided in the rational kernel of the traits, where the circle through three
// input points has a rational center and squared radius; the traits of CGAL's 2D arrangements
// then intersect them exactly (intersection points are one-root numbers).
using Exact_kernel = CGAL::Simple_cartesian<CGAL::Exact_rational>;
using Exact_circle_traits = CGAL::Arr_circle_segment_traits_2<Exact_kernel>;

struct Curve_piece
{
  Exact_circle_traits::X_monotone_curve_2 curve;
  std::size_t ring, edge;
};

template <class K>
std::string curve_edge_text(const Curve_polygon_2<K>& face, std::size_t ring, std::size_t edge)
{
  const Curve_segment_2<K>& s = face.rings[ring][edge];
  return ring_name(ring) + " edge " + std::to_string(edge) + " (" + (s.is_arc ? "arc " : "segment ") +
         point_text(s.source) + "-" + point_text(s.target) + ")";
}

template <class K>
std::vector<Curve_piece> x_monotone_pieces(const Curve_polygon_2<K>& face)
{
  using EK = Exact_kernel;
  const CGAL::Cartesian_converter<K, EK> to_exact;
  const Exact_circle_traits traits;
  std::vector<Curve_piece> pieces;
  for(std::size_t r = 0; r < face.rings.size(); ++r)
    for(std::size_t e = 0; e < face.rings[r].size(); ++e) {
      const Curve_segment_2<K>& s = face.rings[r][e];
      const typename EK::Point_2 p = to_exact(s.source), q = to_exact(s.target), t = to_exact(s.through);
      Exact_circle_traits::Curve_2 curve;
      if(!s.is_arc)
        curve = Exact_circle_traits::Curve_2(typename EK::Segment_2(p, q));
      else if(p == q)
        curve = Exact_circle_traits::Curve_2(typename EK::Circle_2(CGAL::midpoint(p, t), CGAL::squared_distance(p, t) / 4));
      else
        curve = Exact_circle_traits::Curve_2(p, t, q);
      std::vector<boost::variant<Exact_circle_traits::Point_2, Exact_circle_traits::X_monotone_curve_2>> parts;
      traits.make_x_monotone_2_object()(curve, std::back_inserter(parts));
      for(const auto& part : parts)
        if(const auto* xc = boost::get<Exact_circle_traits::X_monotone_curve_2>(&part))
          pieces.push_back({*xc, r, e});
    }
  return pieces;
}

// Whether the two pieces may meet at `p`: only where consecutive edges of a ring, or two
// x-monotone parts of one edge, join.
template <class K>
bool is_joint(const Curve_polygon_2<K>& face, const Curve_piece& a, const Curve_piece& b,
              const Exact_circle_traits::Point_2& p)
{
  if(a.ring != b.ring) return false;
  const auto is_end = [&](const Curve_piece& c) { return p == c.curve.source() || p == c.curve.target(); };
  if(!is_end(a) || !is_end(b)) return false;
  const std::size_t n = face.rings[a.ring].size();
  return a.edge == b.edge || (a.edge + 1) % n == b.edge || (b.edge + 1) % n == a.edge;
}

// Parity of the pieces in [begin, end) (one ring) strictly above `p` (vertical ray upward,
// half-open in x so that a joint under the ray counts once): odd when `p` is inside the ring.
// `p` is not on it.
template <class Iterator>
bool ring_contains(Iterator begin, Iterator end, const Exact_circle_traits::Point_2& p)
{
  const Exact_circle_traits traits;
  const auto compare_x = traits.compare_x_2_object();
  const auto compare_y_at_x = traits.compare_y_at_x_2_object();
  bool inside = false;
  for(Iterator c = begin; c != end; ++c) {
    if(c->curve.is_vertical()) continue;
    if(compare_x(c->curve.left(), p) != CGAL::LARGER && compare_x(p, c->curve.right()) == CGAL::SMALLER &&
       compare_y_at_x(p, c->curve) == CGAL::SMALLER)
      inside = !inside;
  }
  return inside;
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Checks a face bounded by segments and circular arcs on its true curves, exactly: no edge
/// crosses or touches another edge (of its ring or of another) other than where consecutive
/// edges join, every hole is inside the outer boundary and no hole is inside another.
/// Decided with `CGAL::Arr_circle_segment_traits_2` over rationals, so tangencies are found;
/// only pieces whose boxes overlap (`CGAL::box_self_intersection_d`) are intersected.
///
/// \throws Invalid_input for a non-finite coordinate or a magnitude above 1e100, or naming the
///         ring, the edges (indices in `face.rings[r]`, with their
///         end points) and the point where they meet, or the hole that is misplaced.
template <class K>
void validate_curve_polygon(const Curve_polygon_2<K>& face)
{
  using internal::ring_name;
  using Point = internal::Exact_circle_traits::Point_2;
  if(face.rings.empty()) throw Invalid_input("the face has no boundary");
  for(std::size_t r = 0; r < face.rings.size(); ++r) {
    if(face.rings[r].empty()) throw Invalid_input(ring_name(r) + " has no edges");
    for(std::size_t e = 0; e < face.rings[r].size(); ++e) {
      const Curve_segment_2<K>& s = face.rings[r][e];
      for(const auto& p : {s.source, s.target, s.through}) {
        const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
        if(!std::isfinite(x) || !std::isfinite(y))
          throw Invalid_input(ring_name(r) + " edge " + std::to_string(e) + ": a point has a non-finite coordinate");
        if(std::max(std::abs(x), std::abs(y)) > internal::max_coordinate)
          throw Invalid_input(ring_name(r) + " edge " + std::to_string(e) + ": its point " + internal::point_text(p) +
                              " is outside the supported range [-1e100, 1e100]; rescale the input");
      }
    }
  }
  const std::vector<internal::Curve_piece> pieces = internal::x_monotone_pieces(face);
  const internal::Exact_circle_traits traits;
  const auto intersect = traits.intersect_2_object();
  using Intersection = boost::variant<std::pair<Point, unsigned int>, internal::Exact_circle_traits::X_monotone_curve_2>;
  // Candidate pairs from the pieces' boxes (CGAL::box_intersection_d), met in the order of a
  // quadratic search so the first meeting reported does not depend on the sweep.
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<Box> boxes;
  std::vector<CGAL::Bbox_2> ring_box(face.rings.size());
  std::vector<std::size_t> ring_begin(face.rings.size() + 1, pieces.size()); // pieces come ring by ring
  for(std::size_t i = pieces.size(); i-- > 0;) ring_begin[pieces[i].ring] = i;
  for(std::size_t i = 0; i < pieces.size(); ++i) {
    boxes.emplace_back(pieces[i].curve.bbox(), i);
    ring_box[pieces[i].ring] += boxes.back().bbox();
  }
  std::vector<std::pair<std::size_t, std::size_t>> candidates;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
    candidates.emplace_back(std::min(x.info(), y.info()), std::max(x.info(), y.info()));
  });
  std::sort(candidates.begin(), candidates.end());
  for(const auto& [i, j] : candidates) {
    const internal::Curve_piece& a = pieces[i];
    const internal::Curve_piece& b = pieces[j];
    std::vector<Intersection> meets;
    intersect(a.curve, b.curve, std::back_inserter(meets));
    for(const Intersection& m : meets) {
      std::string where;
      if(const auto* point = boost::get<std::pair<Point, unsigned int>>(&m)) {
        if(internal::is_joint(face, a, b, point->first)) continue;
        where = " at (" + internal::shortest_text(CGAL::to_double(point->first.x())) + ", " +
                internal::shortest_text(CGAL::to_double(point->first.y())) + ")";
      } else {
        where = " along a common stretch";
      }
      const std::string what = internal::curve_edge_text(face, a.ring, a.edge) + " meets " +
                               internal::curve_edge_text(face, b.ring, b.edge) + where;
      if(a.ring == b.ring) throw Invalid_input("self-intersection: " + what);
      if(a.ring == 0) throw Invalid_input(ring_name(b.ring) + " is not strictly inside the outer boundary: " + what);
      throw Invalid_input("holes " + std::to_string(a.ring) + " and " + std::to_string(b.ring) + " overlap: " + what);
    }
  }
  // No two rings meet, so one point of a ring tells on which side of another ring it lies.
  const auto inside = [&](std::size_t ring, const Point& p) {
    const CGAL::Bbox_2& box = ring_box[ring];
    if(CGAL::to_double(p.x()) < box.xmin() || CGAL::to_double(p.x()) > box.xmax() ||
       CGAL::to_double(p.y()) < box.ymin() || CGAL::to_double(p.y()) > box.ymax())
      return false;
    return internal::ring_contains(pieces.begin() + ring_begin[ring], pieces.begin() + ring_begin[ring + 1], p);
  };
  for(std::size_t r = 1; r < face.rings.size(); ++r) {
    const Point p = pieces[ring_begin[r]].curve.source();
    if(!inside(0, p))
      throw Invalid_input(ring_name(r) + " lies outside the outer boundary (its point (" +
                          internal::shortest_text(CGAL::to_double(p.x())) + ", " +
                          internal::shortest_text(CGAL::to_double(p.y())) + ") is not inside)");
    for(std::size_t q = 1; q < face.rings.size(); ++q)
      if(q != r && inside(q, p))
        throw Invalid_input("hole " + std::to_string(r) + " is nested inside hole " + std::to_string(q));
  }
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_VALIDATE_CURVE_POLYGON_H
