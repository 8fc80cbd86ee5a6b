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
    if(v.input_index == 1) EXPECT_EQ(v.point, Point(0, 1));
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
  EXPECT_EQ(wkt_error(""), "unreadable input: the WKT text is empty");
  EXPECT_EQ(wkt_error("this is not wkt"), "not a POLYGON: the input is a THIS (only POLYGON is meshed)");
  EXPECT_EQ(wkt_error("LINESTRING (0 0, 1 1)"), "not a POLYGON: the input is a LINESTRING (only POLYGON is meshed)");
  EXPECT_EQ(wkt_error("POLYGON EMPTY"), "the POLYGON is empty");
  EXPECT_EQ(wkt_error("42"), "unreadable input: expected WKT starting with POLYGON, got '42'");
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 1 0, x y))").rfind("unreadable WKT: ", 0), 0u);
}

TEST(ReadWKT, MultiLineAndLowerCaseAreRead)
{
  Polygon_with_holes p;
  S2::IO::read_polygon_WKT_text("polygon ((0 0, 2 0,\n 2 1, 0 1, 0 0))\n", p);
  EXPECT_EQ(p.outer_boundary().size(), 4u);
}

TEST(Parameters, BadValuesAreRefused)
{
  S2::Submap_parameters p;
  for(double size : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    p.size = size;
    EXPECT_THROW(S2::submap_2(read_corpus("rect"), p), S2::Invalid_input);
  }
  p.size = 1e-6; // 2.4e13 quads
  try {
    S2::submap_2(read_corpus("rect"), p);
    FAIL();
  } catch(const S2::Invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("the limit is 2e8"), std::string::npos);
  }
}
