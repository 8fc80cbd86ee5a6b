// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2, before stage 0: a face with circular arcs, turned into the polygon the pipeline
// meshes, with its boundary nodes on the circles.
#ifndef CGAL_SUBMAP_2_SAMPLE_ARCS_H
#define CGAL_SUBMAP_2_SAMPLE_ARCS_H

#include <CGAL/Submap_2/Feature_2.h>
#include <CGAL/Submap_2/IO/read_curve_WKT.h>
#include <CGAL/Submap_2/Submap_parameters.h>

#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// A curved face as the pipeline takes it: every arc replaced by points on its circle, each
/// chord between them fixed to one interval (so that every boundary node lies on the circle),
/// and each arc marked as a feature (so that its template treatment does not depend on
/// recognition).
template <class K>
struct Sampled_curve_polygon_2
{
  CGAL::Polygon_with_holes_2<K> polygon;
  std::vector<Feature_mark> arcs;
  std::map<Loop_index, int> chord_intervals;
  struct Circle { std::size_t ring; double cx, cy, r; };
  std::vector<Circle> circles; ///< the circle of each arc, for checking the nodes
  std::vector<bool> widened;   ///< per arc: its corner chords were widened (`corner_spans_deg`)
};

/// \ingroup PkgSubmap2Stages
/// Samples the arcs of `face` for the element size `size`: an arc of radius r turning by
/// sweep gets n = max(2, round(r |sweep| / size), |sweep| / 45 degrees) segments, rounded up to
/// a multiple of 2k with k = max(1, round(|sweep| / 90 degrees)), so that the template's virtual
/// vertices (at arc-length fractions (2j-1)/(2k)) fall on sample points; when the outer ring is
/// a full circle, every full-circle ring gets the largest of their counts, so that an O-grid
/// can join them node to node. Points are placed by
/// arc length on the circle; vertex indices of the result count the sampled points. With
/// `corner_span_deg` > 0, the two chords at each of those corners span that angle instead (at
/// most the angle whose chord stays within a quarter of `size` of the circle), so that the quad
/// there has a corner of 180 - span degrees rather than nearly 180. `corner_spans_deg` gives
/// that angle per arc, in ring order (missing entries: 0, uniform sampling).
template <class K>
Sampled_curve_polygon_2<K> sample_arcs(const Curve_polygon_2<K>& face, double size,
                                       const std::vector<double>& corner_spans_deg = {})
{
  using Point = typename K::Point_2;
  Sampled_curve_polygon_2<K> out;
  const auto chords_for = [&](double r, double sweep) {
    const int k = std::max(1, static_cast<int>(std::lround(std::abs(sweep) / (CGAL_PI / 2))));
    const int n = std::max({2, static_cast<int>(std::lround(r * std::abs(sweep) / size)),
                            static_cast<int>(std::ceil(std::abs(sweep) / (CGAL_PI / 4)))});
    return (n + 2 * k - 1) / (2 * k) * (2 * k);
  };
  // A round face with round holes: every circle gets the chords of the largest, so that an
  // O-grid can join them node to node (each chord is one interval).
  const auto is_circle = [&](std::size_t ring) {
    return face.rings[ring].size() == 1 && face.rings[ring][0].is_arc;
  };
  int circle_chords = 0;
  for(std::size_t ring = 0; !face.rings.empty() && is_circle(0) && ring < face.rings.size(); ++ring)
    if(is_circle(ring))
      circle_chords = std::max(circle_chords, chords_for(std::sqrt(CGAL::to_double(circle_center_and_radius(face.rings[ring][0]).second)), 2 * CGAL_PI));
  for(std::size_t ring = 0; ring < face.rings.size(); ++ring) {
    CGAL::Polygon_2<K> polygon;
    std::vector<std::pair<std::size_t, std::size_t>> arc_ranges; // first sample, chord count
    for(const auto& segment : face.rings[ring]) {
      const std::size_t first = polygon.size();
      polygon.push_back(segment.source);
      if(!segment.is_arc) continue;
      const auto [center, squared_radius] = circle_center_and_radius(segment);
      const double cx = CGAL::to_double(center.x()), cy = CGAL::to_double(center.y());
      const double r = std::sqrt(CGAL::to_double(squared_radius));
      const double a0 = std::atan2(CGAL::to_double(segment.source.y()) - cy, CGAL::to_double(segment.source.x()) - cx);
      const double a1 = std::atan2(CGAL::to_double(segment.target.y()) - cy, CGAL::to_double(segment.target.x()) - cx);
      const bool ccw = arc_is_counterclockwise(segment);
      double sweep = 2 * CGAL_PI;
      if(!(segment.source == segment.target)) {
        sweep = std::fmod(ccw ? a1 - a0 : a0 - a1, 2 * CGAL_PI);
        if(sweep <= 0) sweep += 2 * CGAL_PI;
      }
      if(!ccw) sweep = -sweep;
      const int k = std::max(1, static_cast<int>(std::lround(std::abs(sweep) / (CGAL_PI / 2))));
      const int n = circle_chords > 0 && is_circle(ring) ? circle_chords : chords_for(r, sweep);
      // Fractions of the sweep: uniform, or with the chords on both sides of each template
      // corner (2j-1)/(2k) widened to `corner_span_deg`.
      std::vector<double> t;
      // No wider than what keeps the chord within a quarter of the size of the circle.
      const double max_span = 2 * std::acos(std::max(-1.0, 1 - 0.25 * size / r));
      const std::size_t arc = out.widened.size();
      const double corner_span_deg = arc < corner_spans_deg.size() ? corner_spans_deg[arc] : 0.0;
      const double span = std::min(corner_span_deg * CGAL_PI / 180, max_span) / std::abs(sweep);
      const bool widen = corner_span_deg > 0 && span > 1.0 / n && span < 0.45 / k;
      out.widened.push_back(widen);
      for(int j = 1; j < n; ++j) {
        bool near_corner = false;
        for(int c = 1; widen && c <= k; ++c) near_corner |= std::abs(double(j) / n - (2.0 * c - 1) / (2 * k)) < span + 0.5 / n;
        if(!near_corner) t.push_back(double(j) / n);
      }
      for(int c = 1; widen && c <= k; ++c)
        for(double d : {-span, 0.0, span}) t.push_back((2.0 * c - 1) / (2 * k) + d);
      std::sort(t.begin(), t.end());
      for(double f : t) {
        const double a = a0 + sweep * f;
        polygon.push_back(Point(cx + r * std::cos(a), cy + r * std::sin(a)));
      }
      arc_ranges.emplace_back(first, t.size() + 1);
      out.circles.push_back({ring, cx, cy, r});
    }
    for(const auto& [first, chords] : arc_ranges) {
      out.arcs.push_back({ring, first, (first + chords) % polygon.size()});
      for(std::size_t c = 0; c < chords; ++c) out.chord_intervals[{ring, first + c}] = 1;
    }
    if(ring == 0) out.polygon = CGAL::Polygon_with_holes_2<K>(polygon);
    else out.polygon.add_hole(polygon);
  }
  return out;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_SAMPLE_ARCS_H
