// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2, before stage 0: a face of CGAL's 2D Boolean set operations over circle segments,
// turned into the curve polygon that `sample_arcs()` and `validate_curve_polygon()` take.
#ifndef CGAL_SUBMAP_2_CURVE_POLYGON_FROM_CIRCLE_SEGMENTS_H
#define CGAL_SUBMAP_2_CURVE_POLYGON_FROM_CIRCLE_SEGMENTS_H

#include <CGAL/Submap_2/Curve_polygon_2.h>

#include <CGAL/Arr_circle_segment_traits_2.h>
#include <CGAL/General_polygon_2.h>
#include <CGAL/General_polygon_with_holes_2.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

template <class K, class OneRootPoint>
typename K::Point_2 to_point(const OneRootPoint& p)
{
  return typename K::Point_2(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
}

// The ring of a general polygon: its x-monotone pieces joined back into the arcs they were
// split from (consecutive pieces on one supporting circle, in one orientation), lines kept.
template <class K, class ArrTraits>
Curve_ring_2<K> curve_ring(const CGAL::General_polygon_2<ArrTraits>& ring)
{
  using XCurve = typename ArrTraits::X_monotone_curve_2;
  const std::vector<XCurve> pieces(ring.curves_begin(), ring.curves_end());
  const std::size_t n = pieces.size();
  const auto same_arc = [&](const XCurve& a, const XCurve& b) {
    return a.is_circular() && b.is_circular() && a.orientation() == b.orientation() &&
           a.supporting_circle().center() == b.supporting_circle().center() &&
           a.supporting_circle().squared_radius() == b.supporting_circle().squared_radius();
  };
  Curve_ring_2<K> out;
  if(n == 0) return out;
  // Start at the first piece that does not continue the arc of the piece before it.
  std::size_t start = 0;
  while(start < n && same_arc(pieces[(start + n - 1) % n], pieces[start])) ++start;
  if(start == n) { // one whole circle
    const auto& c = pieces[0].supporting_circle().center();
    const typename K::Point_2 p = to_point<K>(pieces[0].source());
    out.push_back({p, p, true, typename K::Point_2(2 * CGAL::to_double(c.x()) - p.x(), 2 * CGAL::to_double(c.y()) - p.y())});
    return out;
  }
  for(std::size_t i = 0; i < n;) {
    const XCurve& first = pieces[(start + i) % n];
    std::size_t j = i + 1;
    while(j < n && same_arc(first, pieces[(start + j) % n])) ++j;
    Curve_segment_2<K> s;
    s.source = to_point<K>(first.source());
    s.target = to_point<K>(pieces[(start + j - 1) % n].target());
    s.is_arc = first.is_circular();
    if(s.is_arc && j > i + 1) {
      s.through = to_point<K>(first.target()); // a joint between two pieces of the arc
    } else if(s.is_arc) { // one x-monotone piece, at most half a circle: its middle
      const auto& circle = first.supporting_circle();
      const double cx = CGAL::to_double(circle.center().x()), cy = CGAL::to_double(circle.center().y());
      const double r = std::sqrt(CGAL::to_double(circle.squared_radius()));
      const double a0 = std::atan2(CGAL::to_double(s.source.y()) - cy, CGAL::to_double(s.source.x()) - cx);
      const double a1 = std::atan2(CGAL::to_double(s.target.y()) - cy, CGAL::to_double(s.target.x()) - cx);
      double sweep = std::fmod(a1 - a0 + 4 * CGAL_PI, 2 * CGAL_PI);
      if(first.orientation() == CGAL::CLOCKWISE) sweep -= 2 * CGAL_PI;
      s.through = typename K::Point_2(cx + r * std::cos(a0 + sweep / 2), cy + r * std::sin(a0 + sweep / 2));
    }
    out.push_back(s);
    i = j;
  }
  return out;
}

} // namespace internal

/// \ingroup PkgSubmap2Ref
/// Converts a face bounded by line segments and circular arcs, as CGAL's 2D regularized Boolean
/// set operations build it (`CGAL::Gps_circle_segment_traits_2<GpsKernel>::Polygon_with_holes_2`),
/// into a `Curve_polygon_2<K>`.
///
/// The x-monotone pieces of each ring are joined back into whole arcs, so that a round hole
/// is one full circle and a fillet one arc, whatever its position against the vertical.
/// Coordinates are rounded to `double` (the pieces' end points have one-root coordinates,
/// which a kernel point cannot hold), so the arcs are those through the rounded points.
template <class K, class ArrTraits>
Curve_polygon_2<K> curve_polygon_from_circle_segments(
  const CGAL::General_polygon_with_holes_2<CGAL::General_polygon_2<ArrTraits>>& face)
{
  Curve_polygon_2<K> out;
  out.rings.push_back(internal::curve_ring<K>(face.outer_boundary()));
  for(auto h = face.holes_begin(); h != face.holes_end(); ++h) out.rings.push_back(internal::curve_ring<K>(*h));
  return out;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_CURVE_POLYGON_FROM_CIRCLE_SEGMENTS_H
