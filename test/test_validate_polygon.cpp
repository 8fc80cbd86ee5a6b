// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 0: every bad input gets its own clear error; good input is normalised.
#include "test_support.h"

#include <limits>

using namespace submap_test;

namespace {

std::string validation_error(const Polygon_with_holes& p)
{
  std::vector<std::string> warnings;
  try {
    S2::validate_polygon(p, warnings);
  } catch(const S2::Invalid_input& e) {
    return e.what();
  }
  return "";
}

std::string wkt_error(const std::string& text)
{
  Polygon_with_holes p;
  try {
    S2::IO::read_polygon_WKT_text(text, p);
  } catch(const S2::Invalid_input& e) {
    return e.what();
  }
  return "";
}

Polygon_with_holes with_holes(const Polygon& outer, const std::vector<Polygon>& holes)
{
  Polygon_with_holes p(outer);
  for(const auto& h : holes) p.add_hole(h);
  return p;
}

const Polygon square10 = polygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}});

} // namespace

TEST(ValidatePolygon, FewerThanThreeDistinctVertices)
{
  EXPECT_EQ(validation_error(Polygon_with_holes(polygon({{0, 0}, {1, 0}, {1, 0}, {0, 0}}))),
            "outer boundary has 2 distinct vertices; a polygon needs at least 3");
}

TEST(ValidatePolygon, NonFiniteCoordinates)
{
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(validation_error(Polygon_with_holes(polygon({{0, 0}, {inf, 0}, {1, 1}}))),
            "outer boundary: vertex 1 has a non-finite coordinate (inf, 0)");
  EXPECT_EQ(validation_error(Polygon_with_holes(polygon({{0, 0}, {1, 0}, {1, nan}}))),
            "outer boundary: vertex 2 has a non-finite coordinate (1, nan)");
}

TEST(ValidatePolygon, CoordinatesOutOfRange)
{
  EXPECT_NE(validation_error(Polygon_with_holes(polygon({{0, 0}, {1e200, 0}, {1, 1}}))).find("vertex 1"), std::string::npos);
}

TEST(ValidatePolygon, ZeroArea)
{
  EXPECT_EQ(validation_error(Polygon_with_holes(polygon({{0, 0}, {1, 0}, {3, 0}}))),
            "outer boundary has zero area: all its vertices lie on one line");
}

TEST(ValidatePolygon, SelfIntersectionNamesThePlace)
{
  EXPECT_EQ(validation_error(Polygon_with_holes(polygon({{0, 0}, {4, 4}, {4, 0}, {0, 4}}))),
            "self-intersection: outer boundary edge 0 (0, 0)-(4, 4) crosses outer boundary edge 2 (4, 0)-(0, 4) at (2, 2)");
}

TEST(ValidatePolygon, SelfTouchingNamesThePlace)
{
  // vertex 3 (2, 0) lies on edge 0
  EXPECT_EQ(validation_error(Polygon_with_holes(polygon({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}))),
            "self-intersection: outer boundary edge 0 (0, 0)-(4, 0) touches outer boundary edge 2 (4, 4)-(2, 0) at (2, 0)");
}

TEST(ValidatePolygon, ZeroWidthSpikeIsSelfTouching)
{
  const std::string e = validation_error(Polygon_with_holes(polygon({{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 2}, {2, 4}, {0, 4}})));
  EXPECT_EQ(e.rfind("self-intersection: ", 0), 0u) << e;
  EXPECT_NE(e.find("touches"), std::string::npos) << e;
}

TEST(ValidatePolygon, RepeatedVerticesAreMergedWithAWarning)
{
  std::vector<std::string> warnings;
  const Boundary b = S2::validate_polygon(Polygon_with_holes(polygon({{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}})), warnings);
  ASSERT_EQ(b.vertices.size(), 4u);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0], "outer boundary: vertex 2 repeats vertex 1 (1, 0); merged");
  EXPECT_EQ(warnings[1], "outer boundary: last vertex 5 repeats the first (0, 0); merged");
}

TEST(ValidatePolygon, ClockwiseIsNormalisedAndKeepsInputIndices)
{
  std::vector<std::string> warnings;
  const Boundary b = S2::validate_polygon(Polygon_with_holes(polygon({{0, 0}, {0, 1}, {2, 1}, {2, 0}})), warnings);
  std::vector<Point> points;
  for(const auto& v : b.vertices) points.push_back(v.point);
  EXPECT_EQ(CGAL::orientation_2(points.begin(), points.end(), K()), CGAL::COUNTERCLOCKWISE);
  for(const auto& v : b.vertices)
    if(v.input_index == 1) { EXPECT_EQ(v.point, Point(0, 1)); }
}

TEST(ValidatePolygon, HoleErrorsNameTheHole)
{
  const Polygon far = polygon({{20, 20}, {21, 20}, {21, 21}, {20, 21}});
  EXPECT_EQ(validation_error(with_holes(square10, {far})), "hole 1 lies outside the outer boundary (its vertex 0 (20, 20) is not inside)");
  const Polygon crossing = polygon({{8, 8}, {12, 8}, {12, 9}, {8, 9}});
  EXPECT_EQ(validation_error(with_holes(square10, {crossing})).rfind("hole 1 is not strictly inside the outer boundary: ", 0), 0u);
  const Polygon touching = polygon({{5, 0}, {6, 1}, {4, 1}});
  EXPECT_NE(validation_error(with_holes(square10, {touching})).find("touches"), std::string::npos);
  const Polygon big = polygon({{1, 1}, {9, 1}, {9, 9}, {1, 9}}), small = polygon({{4, 4}, {5, 4}, {5, 5}, {4, 5}});
  EXPECT_EQ(validation_error(with_holes(square10, {big, small})), "hole 2 is nested inside hole 1");
  const Polygon a = polygon({{1, 1}, {5, 1}, {5, 5}, {1, 5}}), b = polygon({{4, 4}, {8, 4}, {8, 8}, {4, 8}});
  const std::string overlap = validation_error(with_holes(square10, {a, b}));
  EXPECT_EQ(overlap.rfind("holes 1 and 2 overlap: hole 1 edge ", 0), 0u) << overlap;
  EXPECT_NE(overlap.find(" crosses hole 2 edge "), std::string::npos) << overlap;
}

TEST(ReadWKT, ErrorsSayWhatIsWrong)
{
  EXPECT_EQ(wkt_error(""), "WKT: the text is empty");
  EXPECT_EQ(wkt_error("this is not wkt"), "WKT, line 1, column 1: the input is a THIS; only POLYGON is read");
  EXPECT_EQ(wkt_error("LINESTRING (0 0, 1 1)"), "WKT, line 1, column 1: the input is a LINESTRING; only POLYGON is read");
  EXPECT_EQ(wkt_error("POLYGON EMPTY"), "WKT, line 1, column 9: the POLYGON is empty");
  EXPECT_EQ(wkt_error("42"), "WKT, line 1, column 1: expected POLYGON, got '42'");
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 1 0, x y))"), "WKT, line 1, column 21: ring 0, point 2: expected its x coordinate, got 'x'");
  EXPECT_EQ(wkt_error("CURVEPOLYGON ((0 0, 1 0, 1 1, 0 0))"),
            "WKT, line 1, column 1: the input is a CURVEPOLYGON; read it with read_curve_polygon_WKT_text()");
}

TEST(ReadWKT, MultiLineAndLowerCaseAreRead)
{
  Polygon_with_holes p;
  S2::IO::read_polygon_WKT_text("polygon ((0 0, 2 0,\n 2 1, 0 1, 0 0))\n", p);
  EXPECT_EQ(p.outer_boundary().size(), 4u);
}

TEST(Parameters, BadValuesAreRefused)
{
  for(double size : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW(S2::submap_2(read_corpus("rect"), SP::element_size(size)), S2::Invalid_input);
  try { // 6e8 intervals along an edge: more than an int-based program should take
    S2::submap_2(read_corpus("rect"), SP::element_size(1e-8));
    FAIL();
  } catch(const S2::Invalid_input& e) {
    EXPECT_EQ(std::string(e.what()), "at element size 1e-08 an edge would need 6e+08 intervals and the boundary 2e+09, "
                                     "more than the interval assignment counts (1e8 and 1e9); use a larger size");
  }
  try { // 2.4e7 quads, 5.3 GB: refused under a 1 GB limit before any work
    S2::submap_2(read_corpus("rect"), SP::element_size(1e-3).memory_limit(1e9));
    FAIL();
  } catch(const S2::Invalid_input& e) {
    EXPECT_EQ(std::string(e.what()), "at element size 0.001 the mesh would have about 2.4e+07 quads and 20000 boundary nodes, "
                                     "needing about 5.28 GB of memory; the memory limit is 1 GB: use a larger size");
  }
  for(double limit : {0.0, -1.0}) EXPECT_THROW(S2::submap_2(read_corpus("rect"), SP::time_limit(limit)), S2::Invalid_input);
}

namespace {

// The default traits, counting the exact angle ties it is asked to decide.
struct Counting_traits : S2::Submap_traits_2<K>
{
  int* ties;
  explicit Counting_traits(int* t) : ties(t) {}
  To_exact to_exact_object() const { ++*ties; return To_exact(); }
};

// The default traits, counting every predicate and construction of SubmapTraits_2 the stages
// ask it for, by name.
struct Counting_kernel_traits : S2::Submap_traits_2<K>
{
  std::map<std::string, int>* calls;
  explicit Counting_kernel_traits(std::map<std::string, int>* c) : calls(c) {}
  auto orientation_2_object() const { ++(*calls)["orientation"]; return K::orientation_2_object(); }
  auto collinear_2_object() const { ++(*calls)["collinear"]; return K::collinear_2_object(); }
  auto collinear_are_strictly_ordered_along_line_2_object() const
  {
    ++(*calls)["strictly ordered"];
    return K::collinear_are_strictly_ordered_along_line_2_object();
  }
  auto compute_squared_distance_2_object() const { ++(*calls)["squared distance"]; return K::compute_squared_distance_2_object(); }
  auto do_intersect_2_object() const { ++(*calls)["do intersect"]; return K::do_intersect_2_object(); }
  auto construct_segment_2_object() const { ++(*calls)["segment"]; return K::construct_segment_2_object(); }
  auto construct_midpoint_2_object() const { ++(*calls)["midpoint"]; return K::construct_midpoint_2_object(); }
};

// The paper's classifier, counting the vertices it classifies.
struct Counting_classifier : S2::Angle_rule_classifier
{
  int* calls;
  explicit Counting_classifier(int* c) : calls(c) {}
  template <class Traits>
  int angle_type(const typename Traits::Point_2& a, const typename Traits::Point_2& p, const typename Traits::Point_2& b,
                 double theta, const Traits& traits) const
  {
    ++*calls;
    return S2::Angle_rule_classifier::angle_type(a, p, b, theta, traits);
  }
};

// A feature template that finds nothing and counts the boundaries it is shown.
struct Counting_template
{
  int* calls;
  template <class Kernel, class Traits>
  void detect(const S2::Submap_boundary_2<Kernel>&, std::vector<S2::Feature_2>&, const Traits&) const { ++*calls; }
};

} // namespace

TEST(Parameters, UserTraitsClassifierAndTemplateAllReachTheEntryPoint)
{
  // A face with two exact 135-degree ties, meshed with the three user models at once.
  int ties = 0, classified = 0, detected = 0;
  const auto r = S2::submap_2(polygon({{0, 0}, {4, 0}, {4, 2}, {2, 4}, {0, 4}}),
                              SP::element_size(0.5)
                                .geom_traits(Counting_traits(&ties))
                                .vertex_classifier(Counting_classifier(&classified))
                                .feature_templates(std::make_tuple(Counting_template{&detected})));
  expect_valid_structured_mesh(r);
  EXPECT_GE(ties, 2);
  EXPECT_GE(classified, 5);
  EXPECT_GE(detected, 1);
  for(const auto& v : r.boundary.vertices)
    if(!v.is_virtual && v.input_index == 2) { EXPECT_EQ(v.angle_type, 0); } // the tie, decided by the user's traits: SIDE
}

TEST(Parameters, NamedParametersOfThisPackageAndOfCGAL)
{
  const Polygon_with_holes rect = read_corpus("rect"); // 6 x 4
  EXPECT_EQ(S2::submap_2(rect).mesh.number_of_quads(), 24u); // element_size defaults to 1
  // The last of a name given wins, as in CGAL's packs.
  EXPECT_EQ(S2::submap_2(rect, SP::element_size(2).element_size(0.5)).mesh.number_of_quads(), 96u);
  // CGAL's own pack and CGAL's own name, read by this package; and a chain that starts with it.
  const Polygon_with_holes e = read_corpus("letter_E");
  EXPECT_EQ(S2::submap_2(e, CGAL::parameters::number_of_iterations(0)).smoothing.sweeps, 0);
  const auto three = S2::submap_2(e, SP::number_of_iterations(3).element_size(0.4));
  EXPECT_LE(three.smoothing.sweeps, 3);
  EXPECT_GT(three.smoothing.sweeps, 0);
  // geom_traits reaches the classification: an L has no tie, a 135-degree corner has one.
  int ties = 0;
  std::vector<std::string> warnings;
  Boundary b = S2::validate_polygon(read_corpus("letter_L"), warnings);
  S2::classify_vertices(b, SP::geom_traits(Counting_traits(&ties)));
  EXPECT_EQ(ties, 0);
  Boundary t = S2::validate_polygon(Polygon_with_holes(polygon({{0, 0}, {4, 0}, {4, 2}, {2, 4}, {0, 4}})), warnings);
  S2::classify_vertices(t, SP::geom_traits(Counting_traits(&ties)));
  EXPECT_EQ(ties, 2);
  EXPECT_EQ(t.vertices[2].angle_type, 0); // 135 degrees exactly: SIDE
  // And from the entry point, to every classification it makes.
  ties = 0;
  const auto r = S2::submap_2(polygon({{0, 0}, {4, 0}, {4, 2}, {2, 4}, {0, 4}}), SP::element_size(0.5).geom_traits(Counting_traits(&ties)));
  expect_valid_structured_mesh(r);
  EXPECT_GE(ties, 2);
}

TEST(Parameters, EveryStageOnTheInputPointsDecidesThroughTheTraits)
{
  // Two faces staged by hand with counting traits: a plate with a round hole (an arc template's
  // feature, embedding constraints) and long straight edges (virtual vertices), and a regular
  // hexagon (ties of the corner program, broken by edge lengths). Every stage that applies a
  // predicate or construction to the boundary's points asks the traits for it.
  std::map<std::string, int> calls, asked; // functor -> calls; stage -> calls
  const auto np = SP::element_size(0.4).geom_traits(Counting_kernel_traits(&calls));
  const auto total = [&] {
    int n = 0;
    for(const auto& c : calls) n += c.second;
    return n;
  };
  const auto count = [&](const char* stage, const auto& run) {
    const int before = total();
    run();
    asked[stage] += total() - before;
  };
  for(const char* face : {"plate_round_hole", "hexagon"}) {
    std::vector<std::string> warnings;
    Boundary b;
    count("validate_polygon", [&] { b = S2::validate_polygon(read_corpus(face), warnings, np); });
    count("composite_smooth_runs", [&] { S2::composite_smooth_runs(b, 0.01, {}, np); });
    count("classify_vertices", [&] { S2::classify_vertices(b, np); });
    std::vector<S2::Feature_2> features;
    count("match_features", [&] { features = S2::match_features(b, warnings, np); });
    count("place_virtual_vertices", [&] { S2::place_virtual_vertices(b, features, 0.4, np); });
    count("assign_corners", [&] { S2::assign_corners<MIP>(b, np); });
    S2::remove_unused_virtual_vertices(b, features);
    count("parameterize_sides", [&] { S2::parameterize_sides(b, np); });
    count("assign_intervals", [&] { S2::assign_intervals<MIP>(b, np); });
  }
  EXPECT_EQ(asked.size(), 8u);
  for(const auto& [stage, n] : asked) EXPECT_GT(n, 0) << stage;
  for(const char* name : {"orientation", "collinear", "squared distance", "segment", "midpoint"}) EXPECT_GT(calls[name], 0) << name;
  // The entry point hands the traits to all of them, and they decide as the default ones do.
  calls.clear();
  const auto r = S2::submap_2(read_corpus("plate_round_hole"), np);
  EXPECT_GT(total(), 0);
  const auto d = S2::submap_2(read_corpus("plate_round_hole"), SP::element_size(0.4));
  EXPECT_EQ(r.mesh.points, d.mesh.points);
  EXPECT_EQ(r.mesh.quads, d.mesh.quads);
}
