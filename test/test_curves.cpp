// SPDX-License-Identifier: GPL-3.0-or-later
// Faces with true circular arcs (curve WKT): every boundary node on its circle, the same
// checks as for polygons, and the area within the discretization error of the curved face's.
#include "test_support.h"

#include <CGAL/Submap_2/IO/read_curve_WKT.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Gps_circle_segment_traits_2.h>

#include <sstream>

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
    // A quarter concentric ring (Fig. 7a): its arcs are a ring, with no virtual vertex, and get
    // the same chords, so that they can face each other.
    {"CURVEPOLYGON (COMPOUNDCURVE (CIRCULARSTRING (4 0, 2.8284271247461903 2.8284271247461903, 0 4), (0 4, 0 2), "
     "CIRCULARSTRING (0 2, 1.4142135623730951 1.4142135623730951, 2 0), (2 0, 4 0)))", 0.4, 3 * pi, 2},
  };
  for(const auto& c : cases) {
    SCOPED_TRACE(c.wkt);
    const auto face = curve(c.wkt);
    const auto r = S2::submap_2(face, SP::element_size(c.size));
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
  const auto params = SP::element_size(0.4);
  const auto arc = S2::submap_2(curve("CURVEPOLYGON (COMPOUNDCURVE ((0 0, 8 0), CIRCULARSTRING (8 0, 10 2, 8 4), (8 4, 0 4, 0 0)))"), params);
  const auto poly = S2::submap_2(read_corpus("half_circle_end"), params);
  expect_valid_structured_mesh(arc);
  expect_valid_structured_mesh(poly);
  const auto ends = [](const S2::Submap_result_2<K>& r) {
    return std::count_if(r.boundary.vertices.begin(), r.boundary.vertices.end(), [](const auto& v) { return v.type == 1; });
  };
  EXPECT_EQ(ends(arc), ends(poly));
}

namespace {

using Gps_traits = CGAL::Gps_circle_segment_traits_2<CGAL::Epeck>;
using EPoint = CGAL::Epeck::Point_2;

Gps_traits::Polygon_2 gps_ring(const std::vector<Gps_traits::Curve_2>& curves)
{
  Gps_traits::Polygon_2 ring;
  const Gps_traits traits;
  for(const auto& c : curves) {
    std::vector<boost::variant<Gps_traits::Point_2, Gps_traits::X_monotone_curve_2>> parts;
    traits.make_x_monotone_2_object()(c, std::back_inserter(parts));
    for(const auto& part : parts) ring.push_back(boost::get<Gps_traits::X_monotone_curve_2>(part));
  }
  return ring;
}

Gps_traits::Curve_2 line(double x0, double y0, double x1, double y1)
{
  return Gps_traits::Curve_2(CGAL::Epeck::Segment_2(EPoint(x0, y0), EPoint(x1, y1)));
}

std::string validation_error(const std::string& wkt)
{
  try {
    S2::validate_curve_polygon(curve(wkt));
  } catch(const S2::Invalid_input& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(Curves, BooleanSetOperationFacesMeshLikeTheirCurveWKT)
{
  // The plate with a round hole and the half-circle end, built as Gps_circle_segment_traits_2
  // faces: the arcs come split in x-monotone pieces, and are joined back into one feature each.
  Gps_traits::Polygon_with_holes_2 plate(gps_ring({line(0, 0, 10, 0), line(10, 0, 10, 6), line(10, 6, 0, 6), line(0, 6, 0, 0)}));
  plate.add_hole(gps_ring({Gps_traits::Curve_2(CGAL::Epeck::Circle_2(EPoint(5, 3), 2.25, CGAL::CLOCKWISE))}));
  Gps_traits::Polygon_with_holes_2 end(gps_ring({line(0, 0, 8, 0), Gps_traits::Curve_2(EPoint(8, 0), EPoint(10, 2), EPoint(8, 4)),
                                                 line(8, 4, 0, 4), line(0, 4, 0, 0)}));
  const std::vector<std::pair<const Gps_traits::Polygon_with_holes_2*, std::string>> cases{
    {&plate, "CURVEPOLYGON ((0 0, 10 0, 10 6, 0 6, 0 0), CIRCULARSTRING (6.5 3, 3.5 3, 6.5 3))"},
    {&end, "CURVEPOLYGON (COMPOUNDCURVE ((0 0, 8 0), CIRCULARSTRING (8 0, 10 2, 8 4), (8 4, 0 4, 0 0)))"}};
  for(const auto& [face, wkt] : cases) {
    SCOPED_TRACE(wkt);
    const S2::Curve_polygon_2<K> converted = S2::curve_polygon_from_circle_segments<K>(*face);
    std::size_t arcs = 0;
    for(const auto& ring : converted.rings)
      arcs += std::count_if(ring.begin(), ring.end(), [](const auto& s) { return s.is_arc; });
    EXPECT_EQ(arcs, 1u);
    const auto params = SP::element_size(0.4);
    const auto gps = S2::submap_2(*face, params);
    const auto text = S2::submap_2(curve(wkt), params);
    expect_valid_structured_mesh(gps);
    EXPECT_EQ(gps.features.size(), 1u);
    // The converted circle starts elsewhere (at an x-monotone split), so its samples and the
    // counts the interval program gives them differ a little.
    EXPECT_NEAR(double(gps.mesh.number_of_quads()), double(text.mesh.number_of_quads()), 0.05 * text.mesh.number_of_quads());
    EXPECT_NEAR(polygon_area(gps.boundary), polygon_area(text.boundary), 0.01 * polygon_area(text.boundary));
  }
}

TEST(Curves, ValidationOnTheTrueCurves)
{
  // Tangency of a round hole with a straight edge, found exactly at the tangent point.
  EXPECT_EQ(validation_error("CURVEPOLYGON ((0 0, 10 0, 10 6, 0 6, 0 0), CIRCULARSTRING (3 2, 7 2, 3 2))"),
            "hole 1 is not strictly inside the outer boundary: outer boundary edge 0 (segment (0, 0)-(10, 0)) "
            "meets hole 1 edge 0 (arc (3, 2)-(3, 2)) at (5, 0)");
  // An arc that bulges across the opposite edge.
  EXPECT_EQ(validation_error("CURVEPOLYGON (COMPOUNDCURVE ((0 0, 10 0, 10 1), CIRCULARSTRING (10 1, 5 -1, 0 1), (0 1, 0 0)))"),
            "self-intersection: outer boundary edge 0 (segment (0, 0)-(10, 0)) meets outer boundary edge 2 "
            "(arc (10, 1)-(0, 1)) at (1.3257653858252327, 0)");
  // Two arcs of one circle running back over each other.
  EXPECT_EQ(validation_error("CURVEPOLYGON (COMPOUNDCURVE (CIRCULARSTRING (0 0, 1 1, 2 0), CIRCULARSTRING (2 0, 1.7071067811865475 0.7071067811865476, 1 1), (1 1, 0 0)))")
              .rfind("self-intersection: outer boundary edge 0 (arc (0, 0)-(2, 0)) meets outer boundary edge 1", 0),
            0u);
  EXPECT_EQ(validation_error("CURVEPOLYGON (CIRCULARSTRING (2 0, -2 0, 2 0), CIRCULARSTRING (6 0, 4 0, 6 0))"),
            "hole 1 lies outside the outer boundary (its point (4, 0) is not inside)");
  EXPECT_EQ(validation_error("CURVEPOLYGON (CIRCULARSTRING (9 0, -9 0, 9 0), CIRCULARSTRING (5 0, -5 0, 5 0), "
                             "CIRCULARSTRING (1 0, -1 0, 1 0))"),
            "hole 2 is nested inside hole 1");
  EXPECT_EQ(validation_error("CURVEPOLYGON (CIRCULARSTRING (9 0, -9 0, 9 0), CIRCULARSTRING (5 0, -5 0, 5 0), "
                             "CIRCULARSTRING (6 0, -4 0, 6 0))").rfind("holes 1 and 2 overlap: hole 1 edge 0 (arc", 0),
            0u);
  EXPECT_EQ(validation_error("CURVEPOLYGON ((0 0, 10 0, 10 6, 0 6, 0 0), CIRCULARSTRING (6.5 3, 3.5 3, 6.5 3))"), "");
}

TEST(Curves, HoleBetweenAnArcAndItsChordsIsRefusedAtThatSize)
{
  // A small square hole inside the disk but outside the chords that sample it at size 4: valid
  // input, not submappable at that size, and the message says why.
  const double a = CGAL_PI / 16, r = 9.9, h = 0.02;
  const double x = r * std::cos(a), y = r * std::sin(a);
  std::ostringstream wkt;
  wkt.precision(17);
  wkt << "CURVEPOLYGON (CIRCULARSTRING (10 0, -10 0, 10 0), (" << x - h << ' ' << y - h << ", " << x - h << ' ' << y + h
      << ", " << x + h << ' ' << y + h << ", " << x + h << ' ' << y - h << ", " << x - h << ' ' << y - h << "))";
  EXPECT_EQ(validation_error(wkt.str()), "");
  const auto params = SP::element_size(4);
  try {
    S2::submap_2(curve(wkt.str()), params);
    FAIL() << "meshed a hole that crosses the chords";
  } catch(const S2::Not_submappable& e) {
    EXPECT_NE(std::string(e.what()).find("the chords that sample the arcs do not bound a valid polygon"), std::string::npos)
      << e.what();
  }
}

TEST(Curves, TreatmentChosenPerArc)
{
  // A plate with a rounded corner and a round hole: the corner's chords widened, the hole's
  // not; better than both treatments for all arcs. A stadium: both half-circle ends widened.
  const auto quality = [](const S2::Curve_polygon_2<K>& face, double size, const std::vector<double>& spans) {
    const auto s = S2::sample_arcs(face, size, spans);
    return S2::submap_2(s.polygon, SP::element_size(size).marked_features(s.arcs).fixed_intervals(s.chord_intervals)).quality.min;
  };
  const auto params = SP::element_size(0.4);
  const auto plate = curve("CURVEPOLYGON (COMPOUNDCURVE ((0 0, 8 0), CIRCULARSTRING (8 0, 9.414213562373096 0.5857864376269049, 10 2), "
                           "(10 2, 10 6, 0 6, 0 0)), CIRCULARSTRING (6 3, 3 3, 6 3))");
  const auto r = S2::submap_2(plate, params);
  expect_valid_structured_mesh(r);
  EXPECT_EQ(r.arc_corner_spans_deg, (std::vector<double>{30, 0}));
  EXPECT_GT(r.quality.min, quality(plate, 0.4, {0, 0}) + 0.15);
  EXPECT_GE(r.quality.min, quality(plate, 0.4, {30, 30}));
  const auto stadium = S2::submap_2(curve("CURVEPOLYGON (COMPOUNDCURVE ((2 0, 8 0), CIRCULARSTRING (8 0, 10 2, 8 4), (8 4, 2 4), "
                                          "CIRCULARSTRING (2 4, 0 2, 2 0)))"), params);
  expect_valid_structured_mesh(stadium);
  EXPECT_EQ(stadium.arc_corner_spans_deg, (std::vector<double>{30, 30}));
  EXPECT_GT(stadium.quality.min, 0.35);
}

TEST(Curves, ConcentricRingAndThreeQuarterKnobAsTrueArcs)
{
  const auto params = SP::element_size(0.4);
  const auto ring = S2::submap_2(curve("CURVEPOLYGON (COMPOUNDCURVE (CIRCULARSTRING (4 0, 2.8284271247461903 2.8284271247461903, 0 4), "
                                       "(0 4, 0 2), CIRCULARSTRING (0 2, 1.4142135623730951 1.4142135623730951, 2 0), (2 0, 4 0)))"),
                                 params);
  ASSERT_EQ(ring.features.size(), 2u);
  for(const auto& f : ring.features) {
    EXPECT_EQ(f.kind, S2::Feature_kind::RING);
    EXPECT_TRUE(f.virtual_vertices.empty());
    EXPECT_NEAR(std::abs(f.turning_deg), 90, 1e-9); // the arc's sweep, not the corners at its ends
  }
  EXPECT_GT(ring.quality.min, 0.95);
  // The Fig. 10 knob (three quarters of a circle of radius 2): three virtual vertices, at 1/6,
  // 1/2 and 5/6 of the arc.
  const auto knob = S2::submap_2(curve("CURVEPOLYGON (COMPOUNDCURVE ((0 0, 6 0, 6 4), "
                                       "CIRCULARSTRING (6 4, 7.414213562373095 7.414213562373095, 4 6), (4 6, 0 6, 0 0)))"),
                                 SP::element_size(0.3));
  expect_valid_structured_mesh(knob);
  ASSERT_EQ(knob.features.size(), 1u);
  EXPECT_EQ(knob.features[0].virtual_vertices.size(), 3u);
  EXPECT_NEAR(knob.features[0].turning_deg, 270, 1e-9);
  EXPECT_NEAR(polygon_area(knob.boundary), 36 + 3 * CGAL_PI, 0.05 * (36 + 3 * CGAL_PI));
}
