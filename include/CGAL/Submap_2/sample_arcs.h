// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2, before stage 0: a face with circular arcs, turned into the polygon the pipeline
// meshes, with its boundary nodes on the circles.
#ifndef CGAL_SUBMAP_2_SAMPLE_ARCS_H
#define CGAL_SUBMAP_2_SAMPLE_ARCS_H

#include <CGAL/Submap_2/Feature_2.h>
#include <CGAL/Submap_2/Curve_polygon_2.h>
#include <CGAL/Submap_2/Named_function_parameters.h>
#include <CGAL/Submap_2/internal/resolution.h>

#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// A curved face as the pipeline takes it: every arc replaced by points on its circle, the
/// nodes inside its chords placed on the circle too (`Boundary_vertex_2::circle`), and each arc
/// marked as a feature (so that its template treatment does not depend on recognition). A chord
/// widened at a template corner is fixed to one interval, so that it stays that wide.
template <class K>
struct Sampled_curve_polygon_2
{
  CGAL::Polygon_with_holes_2<K> polygon; ///< the face with its arcs sampled
  std::vector<Feature_mark> arcs;        ///< each arc's samples, marked as a feature
  /// Per arc: its ring, its first sample (the arc's source) and its number of chords.
  struct Chords
  {
    std::size_t ring;  ///< the ring of the arc
    std::size_t first; ///< the input index of its first sample, the arc's source
    std::size_t count; ///< its number of chords
  };
  std::vector<Chords> chords;            ///< per arc, in ring order
  std::map<Loop_index, int> chord_intervals; ///< the widened chords, one interval each
  /// A circle that chords of a ring lie on.
  struct Circle
  {
    std::size_t ring; ///< the ring of the arc
    double cx;        ///< the centre's x
    double cy;        ///< the centre's y
    double r;         ///< the radius
  };
  std::vector<Circle> circles; ///< the circle of each arc
  std::vector<bool> widened;   ///< per arc: its corner chords were widened (`corner_spans_deg`)
};

namespace internal {

// Where an arc is: its circle, the angle of its source, its signed sweep (radians), and its
// template corners k = max(1, round(|sweep| / 90 degrees)).
struct Arc_geometry
{
  double cx, cy, r, a0, sweep;
  int corners;
};

template <class K>
Arc_geometry arc_geometry(const Curve_segment_2<K>& segment)
{
  const auto [center, squared_radius] = circle_center_and_radius(segment);
  Arc_geometry g;
  g.cx = CGAL::to_double(center.x());
  g.cy = CGAL::to_double(center.y());
  g.r = std::sqrt(CGAL::to_double(squared_radius));
  g.a0 = std::atan2(CGAL::to_double(segment.source.y()) - g.cy, CGAL::to_double(segment.source.x()) - g.cx);
  const double a1 = std::atan2(CGAL::to_double(segment.target.y()) - g.cy, CGAL::to_double(segment.target.x()) - g.cx);
  const bool ccw = arc_is_counterclockwise(segment);
  g.sweep = 2 * CGAL_PI;
  if(!(segment.source == segment.target)) {
    g.sweep = std::fmod(ccw ? a1 - g.a0 : g.a0 - a1, 2 * CGAL_PI);
    if(g.sweep <= 0) g.sweep += 2 * CGAL_PI;
  }
  if(!ccw) g.sweep = -g.sweep;
  g.corners = std::max(1, static_cast<int>(std::lround(std::abs(g.sweep) / (CGAL_PI / 2))));
  return g;
}

// The chords an arc gets at element size `size` (sample_arcs()).
inline int arc_chords(const Arc_geometry& g, double size)
{
  const double turn = std::abs(g.sweep);
  const int k = g.corners;
  const int n = std::max({2, static_cast<int>(std::lround(quantize(g.r * turn / size, goal_quantum))),
                          static_cast<int>(std::ceil(turn / (CGAL_PI / 4)))});
  return (n + 2 * k - 1) / (2 * k) * (2 * k);
}

// Curved faces: the chord angle at widened template corners.
constexpr double widened_corner_span_deg = 30;

// The widest span of a widened chord (radians): no wider than what keeps the chord within a
// quarter of the size of the circle, and the chord at most twice the size (each chord is one
// interval: longer ones would coarsen the mesh across from them).
inline double widest_corner_span(const Arc_geometry& g, double size)
{
  return std::min(2 * std::acos(std::max(-1.0, 1 - 0.25 * size / g.r)), 2 * std::asin(std::min(1.0, size / g.r)));
}

// The fractions of an arc's sweep where its `n` chords meet (0 and 1 aside): uniform, or with
// the chords on both sides of each template corner (2c-1)/(2k) widened to `corner_span_deg`
// (0: none). `widened` gets the indices of the chords that were, two per corner.
inline std::vector<double> arc_fractions(const Arc_geometry& g, int n, double size, double corner_span_deg,
                                         std::vector<std::size_t>& widened)
{
  const int k = g.corners;
  std::vector<double> t;
  const double span = std::min(corner_span_deg * CGAL_PI / 180, widest_corner_span(g, size)) / std::abs(g.sweep);
  const bool widen = corner_span_deg > 0 && span > 1.0 / n && span < 0.45 / k;
  for(int j = 1; j < n; ++j) {
    bool near_corner = false;
    for(int c = 1; widen && c <= k; ++c) near_corner |= std::abs(double(j) / n - (2.0 * c - 1) / (2 * k)) < span + 0.5 / n;
    if(!near_corner) t.push_back(double(j) / n);
  }
  for(int c = 1; widen && c <= k; ++c)
    for(double d : {-span, 0.0, span}) t.push_back((2.0 * c - 1) / (2 * k) + d);
  std::sort(t.begin(), t.end());
  for(std::size_t j = 0; widen && j < t.size(); ++j) // the two chords at each template corner
    for(int c = 1; c <= k; ++c)
      if(t[j] == (2.0 * c - 1) / (2 * k)) { widened.push_back(j); widened.push_back(j + 1); }
  return t;
}

// Whether two arcs are the opposite sides of a ring: concentric, and of equal sweep.
inline bool concentric_equal_sweep(const Arc_geometry& x, const Arc_geometry& y)
{
  const double scale = std::max(x.r, y.r);
  return std::hypot(x.cx - y.cx, x.cy - y.cy) <= relative_tie * scale && std::abs(std::abs(x.sweep) - std::abs(y.sweep)) <= relative_tie;
}

// The point of an arc at fraction `f` of its sweep.
template <class K>
typename K::Point_2 arc_point(const Arc_geometry& g, double f)
{
  const double a = g.a0 + g.sweep * f;
  return typename K::Point_2(g.cx + g.r * std::cos(a), g.cy + g.r * std::sin(a));
}

// The signed area of a ring of segments and arcs: its chords' polygon with each arc's
// circular segment (positive counterclockwise; a full circle counts as counterclockwise).
template <class K>
double curve_ring_signed_area(const Curve_ring_2<K>& ring)
{
  double area = 0;
  const auto& o = ring.front().source;
  for(const auto& s : ring) {
    const double ax = CGAL::to_double(s.source.x()) - CGAL::to_double(o.x()), ay = CGAL::to_double(s.source.y()) - CGAL::to_double(o.y());
    const double bx = CGAL::to_double(s.target.x()) - CGAL::to_double(o.x()), by = CGAL::to_double(s.target.y()) - CGAL::to_double(o.y());
    area += 0.5 * (ax * by - bx * ay);
    if(!s.is_arc) continue;
    const Arc_geometry g = arc_geometry(s);
    area += std::copysign(0.5 * g.r * g.r * (std::abs(g.sweep) - std::sin(std::abs(g.sweep))), g.sweep);
  }
  return area;
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Samples the arcs of `face` for the element size `size`: an arc of radius r turning by
/// sweep gets n = max(2, round(r |sweep| / size), |sweep| / 45 degrees) segments, rounded up to
/// a multiple of 2k with k = max(1, round(|sweep| / 90 degrees)), so that the template's virtual
/// vertices (at arc-length fractions (2j-1)/(2k)) fall on sample points. Concentric arcs of
/// equal sweep (the sides of a ring) get the largest of their counts, and so does every
/// full-circle ring when the outer ring is one, so that the map can join them node to node.
/// Points are placed by
/// arc length on the circle; vertex indices of the result count the sampled points. With
/// `corner_span_deg` > 0, the two chords at each of those corners span that angle instead (at
/// most the angle whose chord stays within a quarter of `size` of the circle), so that the quad
/// there has a corner of 180 - span degrees rather than nearly 180 (at most the angle whose
/// chord is twice `size`). `corner_spans_deg` gives
/// that angle per arc, in ring order (missing entries: 0, uniform sampling).
template <class K>
Sampled_curve_polygon_2<K> sample_arcs(const Curve_polygon_2<K>& face, double size,
                                       const std::vector<double>& corner_spans_deg = {})
{
  Sampled_curve_polygon_2<K> out;
  // Every arc, in ring order, with its number of chords.
  std::vector<internal::Arc_geometry> geometry;
  std::vector<std::size_t> ring_of;
  std::vector<int> chords;
  for(std::size_t ring = 0; ring < face.rings.size(); ++ring)
    for(const auto& segment : face.rings[ring]) {
      if(!segment.is_arc) continue;
      const internal::Arc_geometry g = internal::arc_geometry(segment);
      geometry.push_back(g);
      ring_of.push_back(ring);
      chords.push_back(internal::arc_chords(g, size));
    }
  // Arcs that a map would make opposite sides get the same chords (the most of them), since
  // each chord is one interval: concentric arcs of equal sweep (the two sides of a ring), and,
  // when the outer ring is one full circle, every full-circle ring (so an O-grid can join
  // them node to node).
  const auto is_circle = [&](std::size_t ring) { return face.rings[ring].size() == 1 && face.rings[ring][0].is_arc; };
  const bool round_face = !face.rings.empty() && is_circle(0);
  std::vector<int> shared = chords;
  for(std::size_t a = 0; a < geometry.size(); ++a)
    for(std::size_t b = 0; b < geometry.size(); ++b) {
      const bool concentric = internal::concentric_equal_sweep(geometry[a], geometry[b]);
      const bool circles = round_face && is_circle(ring_of[a]) && is_circle(ring_of[b]);
      if(concentric || circles) shared[a] = std::max(shared[a], chords[b]);
    }
  std::size_t arc = 0;
  for(std::size_t ring = 0; ring < face.rings.size(); ++ring) {
    CGAL::Polygon_2<K> polygon;
    std::vector<std::pair<std::size_t, std::size_t>> arc_ranges; // first sample, chord count
    std::vector<std::size_t> widened_chords; // their first samples
    for(const auto& segment : face.rings[ring]) {
      const std::size_t first = polygon.size();
      polygon.push_back(segment.source);
      if(!segment.is_arc) continue;
      const auto& g = geometry[arc];
      const int n = shared[arc];
      const double corner_span_deg = arc < corner_spans_deg.size() ? corner_spans_deg[arc] : 0.0;
      std::vector<std::size_t> wide;
      const std::vector<double> t = internal::arc_fractions(g, n, size, corner_span_deg, wide);
      out.widened.push_back(!wide.empty());
      for(std::size_t j : wide) widened_chords.push_back(first + j);
      for(double f : t) polygon.push_back(internal::arc_point<K>(g, f));
      arc_ranges.emplace_back(first, t.size() + 1);
      out.circles.push_back({ring, g.cx, g.cy, g.r});
      ++arc;
    }
    for(const auto& [first, count] : arc_ranges) {
      out.arcs.push_back({ring, first, (first + count) % polygon.size()});
      out.chords.push_back({ring, first, count});
    }
    for(std::size_t c : widened_chords) out.chord_intervals[{ring, c}] = 1;
    if(ring == 0) out.polygon = CGAL::Polygon_with_holes_2<K>(polygon);
    else out.polygon.add_hole(polygon);
  }
  return out;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_SAMPLE_ARCS_H
