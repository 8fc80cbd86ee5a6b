// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: a face bounded by straight segments and circular arcs.
#ifndef CGAL_SUBMAP_2_CURVE_POLYGON_2_H
#define CGAL_SUBMAP_2_CURVE_POLYGON_2_H

#include <CGAL/Origin.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/assertions.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// One piece of a curved boundary: the straight segment from `source` to `target` or, if
/// `is_arc`, the circular arc from `source` to `target` that passes through `through`.
/// An arc whose `source` equals its `target` is a full circle, and `through` is the point
/// diametrically opposite them; it is then the single segment of its ring.
/// \tparam K a CGAL kernel
template <class K>
struct Curve_segment_2
{
  typename K::Point_2 source; ///< where the segment starts
  typename K::Point_2 target; ///< where it ends: the next segment's source
  bool is_arc = false;        ///< a circular arc rather than a straight segment
  /// For an arc: a point on the arc strictly between `source` and `target`.
  /// The origin for a straight segment, which has no use for it.
  typename K::Point_2 through = typename K::Point_2(CGAL::ORIGIN);
};

/// \ingroup PkgSubmap2Ref
/// A closed boundary curve: the target of segment `i` is the source of segment `i + 1`, and
/// the target of the last segment is the source of the first.
template <class K>
using Curve_ring_2 = std::vector<Curve_segment_2<K>>;

/// \ingroup PkgSubmap2Ref
/// A face whose boundary may contain circular arcs: `rings[0]` is the outer boundary, the
/// others are holes, each in the orientation of the input.
template <class K>
struct Curve_polygon_2
{
  std::vector<Curve_ring_2<K>> rings; ///< the outer boundary, then the holes

  /// Whether any segment of any ring is an arc.
  bool has_arcs() const
  {
    return std::any_of(rings.begin(), rings.end(), [](const Curve_ring_2<K>& ring) {
      return std::any_of(ring.begin(), ring.end(), [](const Curve_segment_2<K>& s) { return s.is_arc; });
    });
  }
};

/// \ingroup PkgSubmap2Ref
/// The straight face as a polygon with holes: the sources of each ring's segments.
/// \pre `!face.has_arcs()` and `!face.rings.empty()`
template <class K, class Container = std::vector<typename K::Point_2>>
CGAL::Polygon_with_holes_2<K, Container> polygon_with_holes(const Curve_polygon_2<K>& face)
{
  CGAL_precondition(!face.has_arcs() && !face.rings.empty());
  const auto ring_polygon = [](const Curve_ring_2<K>& ring) {
    CGAL::Polygon_2<K, Container> p;
    for(const Curve_segment_2<K>& s : ring) p.push_back(s.source);
    return p;
  };
  CGAL::Polygon_with_holes_2<K, Container> out(ring_polygon(face.rings[0]));
  for(std::size_t r = 1; r < face.rings.size(); ++r) out.add_hole(ring_polygon(face.rings[r]));
  return out;
}

/// \ingroup PkgSubmap2Ref
/// The circle that carries an arc.
/// \param arc a segment with `is_arc` set
/// \returns its center and its squared radius, computed from the three input points of the
///          arc (from `source` and `through` alone for a full circle), so the radius does not
///          inherit the rounding of the constructed center.
template <class K>
std::pair<typename K::Point_2, typename K::FT> circle_center_and_radius(const Curve_segment_2<K>& arc)
{
  CGAL_precondition(arc.is_arc);
  const K k;
  if(arc.source == arc.target)
    return {k.construct_midpoint_2_object()(arc.source, arc.through),
            k.compute_squared_radius_2_object()(arc.source, arc.through)};
  return {k.construct_circumcenter_2_object()(arc.source, arc.through, arc.target),
          k.compute_squared_radius_2_object()(arc.source, arc.through, arc.target)};
}

/// \ingroup PkgSubmap2Ref
/// Whether an arc runs counterclockwise around its center, decided exactly on its input points.
/// \param arc a segment with `is_arc` set
/// \returns `true` if `source`, `through`, `target` make a left turn. Three points do not give a
///          full circle a direction: it counts as counterclockwise.
template <class K>
bool arc_is_counterclockwise(const Curve_segment_2<K>& arc)
{
  CGAL_precondition(arc.is_arc);
  return arc.source == arc.target ||
         K().orientation_2_object()(arc.source, arc.through, arc.target) == CGAL::LEFT_TURN;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_CURVE_POLYGON_2_H
