// SPDX-License-Identifier: GPL-3.0-or-later
// Faces with true circular arcs (curve WKT): every boundary node on its circle, the same
// checks as for polygons, and the area within the discretization error of the curved face's.
#include "test_support.h"

#include <CGAL/Submap_2/IO/read_curve_WKT.h>

using namespace submap_test;

namespace {

struct Case
{
  const char* wkt;
  double size;
  double true_area;
  std::size_t features;
};

S2::Curve_polygon_2<K> curve(const std::string& wkt)
{
  S2::Curve_polygon_2<K> c;
  S2::IO::read_curve_polygon_WKT_text(wkt, c);
  return c;
}

} // namespace

TEST(Curves, ArcsMeshWithTheirNodesOnTheCircles)
{
  const double pi = CGAL_PI;
  const std::vector<Case> cases{
    {"CURVEPOLYGON (COMPOUNDCURVE ((0 0, 8 0), CIRCULARSTRING (8 0, 10 2, 8 4), (8 4, 0 4, 0 0)))", 0.4, 32 + 2 * pi, 1},
    {"CURVEPOLYGON (CIRCULARSTRING (3 0, -3 0, 3 0))", 0.4, 9 * pi, 1},
    {"CURVEPOLYGON ((0 0, 10 0, 10 6, 0 6, 0 0), CIRCULARSTRING (6.5 3, 3.5 3, 6.5 3))", 0.4, 60 - 2.25 * pi, 1},
    {"CURVEPOLYGON (COMPOUNDCURVE ((0 0, 6 0, 6 2, 3 2), CIRCULARSTRING (3 2, 2.2928932188134525 2.2928932188134525, 2 3), "
     "(2 3, 2 8, 0 8, 0 0)))", 0.25, 24 + (1 - pi / 4), 1},
  };
  for(const auto& c : cases) {
    SCOPED_TRACE(c.wkt);
    const auto face = curve(c.wkt);
    S2::Submap_parameters params;
    params.size = c.size;
    const auto r = S2::submap_2(face, params);
    expect_valid_structured_mesh(r);
    EXPECT_EQ(r.features.size(), c.features);
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
    // Every boundary node is on the boundary of the curved face: on a circle of an arc, or on
    // a straight segment (which expect_valid_structured_mesh() has checked).
    const auto sampled = S2::sample_arcs(face, c.size);
    std::size_t on_circles = 0;
    for(const auto& loop : r.mesh.boundary_loops)
      for(std::uint32_t n : loop) {
        const auto& p = r.mesh.points[n];
        for(const auto& circle : sampled.circles)
          if(std::abs(std::hypot(p.x() - circle.cx, p.y() - circle.cy) - circle.r) <= 1e-12 * circle.r) { ++on_circles; break; }
      }
    EXPECT_GE(on_circles, 7u);
    // The chords differ from the arcs by their circular segments, and by no more.
    double segments = 0;
    for(const auto& loop : r.mesh.boundary_loops)
      for(std::size_t s = 0; s < loop.size(); ++s) {
        const auto& p = r.mesh.points[loop[s]];
        const auto& q = r.mesh.points[loop[(s + 1) % loop.size()]];
        for(const auto& circle : sampled.circles) {
          const auto on = [&](const Point& x) { return std::abs(std::hypot(x.x() - circle.cx, x.y() - circle.cy) - circle.r) <= 1e-9 * circle.r; };
          if(!on(p) || !on(q)) continue;
          const double phi = 2 * std::asin(std::min(1.0, std::hypot(p.x() - q.x(), p.y() - q.y()) / (2 * circle.r)));
          segments += circle.r * circle.r / 2 * (phi - std::sin(phi));
          break;
        }
      }
    EXPECT_GT(segments, 0.0);
    EXPECT_LE(std::abs(polygon_area(r.boundary) - c.true_area), 1.01 * segments + 1e-9);
    EXPECT_LT(std::abs(polygon_area(r.boundary) - c.true_area), 0.05 * c.true_area);
  }
}

TEST(Curves, SameShapesAsPolylines)
{
  // The corpus's half-circle end as a true arc and as its polyline: both meshes are valid, with
  // the same number of END corners.
  S2::Submap_parameters params;
  params.size = 0.4;
  const auto arc = S2::submap_2(curve("CURVEPOLYGON (COMPOUNDCURVE ((0 0, 8 0), CIRCULARSTRING (8 0, 10 2, 8 4), (8 4, 0 4, 0 0)))"), params);
  const auto poly = S2::submap_2(read_corpus("half_circle_end"), params);
  expect_valid_structured_mesh(arc);
  expect_valid_structured_mesh(poly);
  const auto ends = [](const S2::Submap_result_2<K>& r) {
    return std::count_if(r.boundary.vertices.begin(), r.boundary.vertices.end(), [](const auto& v) { return v.type == 1; });
  };
  EXPECT_EQ(ends(arc), ends(poly));
}
