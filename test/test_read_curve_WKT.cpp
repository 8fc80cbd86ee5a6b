// SPDX-License-Identifier: GPL-3.0-or-later
// Reading curved faces from SQL/MM curve WKT: each accepted form, and the exact message for
// each rejected one.
#include "test_support.h"

#include <CGAL/Submap_2/IO/read_curve_WKT.h>

#include <cstdio>
#include <fstream>

using namespace submap_test;

namespace {

using Curve_polygon = S2::Curve_polygon_2<K>;

Curve_polygon read(const std::string& wkt)
{
  Curve_polygon p;
  S2::IO::read_curve_polygon_WKT_text(wkt, p);
  return p;
}

std::vector<Curve_polygon> read_all(const std::string& wkt)
{
  std::vector<Curve_polygon> out;
  S2::IO::read_curve_polygons_WKT_text(wkt, out);
  return out;
}

// The message with which `read_text` rejects `wkt`.
template <class Read>
std::string error_of(Read read_text, const std::string& wkt)
{
  try {
    read_text(wkt);
  } catch(const S2::Invalid_input& e) {
    return e.what();
  }
  return "no error";
}

std::string error(const std::string& wkt) { return error_of(read, wkt); }
std::string all_error(const std::string& wkt) { return error_of(read_all, wkt); }

std::vector<bool> arc_flags(const S2::Curve_ring_2<K>& ring)
{
  std::vector<bool> flags;
  for(const auto& s : ring) flags.push_back(s.is_arc);
  return flags;
}

// The invariant of Curve_ring_2: each segment starts where the previous one ends, cyclically.
void expect_closed_chains(const Curve_polygon& p)
{
  for(const auto& ring : p.rings)
    for(std::size_t i = 0; i < ring.size(); ++i)
      EXPECT_EQ(ring[i].target, ring[(i + 1) % ring.size()].source) << "segment " << i;
}

void expect_circle(const S2::Curve_segment_2<K>& arc, const Point& center, double squared_radius)
{
  const auto [c, r2] = S2::circle_center_and_radius(arc);
  EXPECT_DOUBLE_EQ(c.x(), center.x());
  EXPECT_DOUBLE_EQ(c.y(), center.y());
  EXPECT_DOUBLE_EQ(r2, squared_radius);
}

} // namespace

TEST(ReadCurveWKT, PolygonWithHole)
{
  const Curve_polygon p = read("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 2, 2 2, 2 1, 1 1))");
  ASSERT_EQ(p.rings.size(), 2u);
  ASSERT_EQ(p.rings[0].size(), 4u);
  ASSERT_EQ(p.rings[1].size(), 4u);
  EXPECT_EQ(arc_flags(p.rings[0]), std::vector<bool>(4, false));
  EXPECT_EQ(arc_flags(p.rings[1]), std::vector<bool>(4, false));
  EXPECT_EQ(p.rings[0][1].source, Point(4, 0));
  EXPECT_EQ(p.rings[0][1].target, Point(4, 4));
  EXPECT_EQ(p.rings[1][3].source, Point(2, 1));
  EXPECT_EQ(p.rings[1][3].target, Point(1, 1));
  expect_closed_chains(p);
}

// A single arc from (1, 0) back to (1, 0) is the full circle through its middle point.
TEST(ReadCurveWKT, FullCircleFromOneArc)
{
  const Curve_polygon p = read("CURVEPOLYGON (CIRCULARSTRING (1 0, -1 0, 1 0))");
  ASSERT_EQ(p.rings.size(), 1u);
  ASSERT_EQ(p.rings[0].size(), 1u);
  const auto& circle = p.rings[0][0];
  EXPECT_TRUE(circle.is_arc);
  EXPECT_EQ(circle.source, Point(1, 0));
  EXPECT_EQ(circle.target, Point(1, 0));
  EXPECT_EQ(circle.through, Point(-1, 0));
  expect_circle(circle, Point(0, 0), 1);
  EXPECT_TRUE(S2::arc_is_counterclockwise(circle));
}

TEST(ReadCurveWKT, CircularStringOfTwoArcs)
{
  const Curve_polygon clockwise = read("CURVEPOLYGON (CIRCULARSTRING (0 0, 1 1, 2 0, 1 -1, 0 0))");
  ASSERT_EQ(clockwise.rings.size(), 1u);
  ASSERT_EQ(clockwise.rings[0].size(), 2u);
  EXPECT_EQ(arc_flags(clockwise.rings[0]), std::vector<bool>(2, true));
  EXPECT_EQ(clockwise.rings[0][1].source, Point(2, 0));
  EXPECT_EQ(clockwise.rings[0][1].through, Point(1, -1));
  EXPECT_EQ(clockwise.rings[0][1].target, Point(0, 0));
  for(const auto& arc : clockwise.rings[0]) {
    expect_circle(arc, Point(1, 0), 1);
    EXPECT_FALSE(S2::arc_is_counterclockwise(arc));
  }
  expect_closed_chains(clockwise);

  const Curve_polygon counterclockwise = read("CURVEPOLYGON (CIRCULARSTRING (0 0, 1 -1, 2 0, 1 1, 0 0))");
  ASSERT_EQ(counterclockwise.rings[0].size(), 2u);
  for(const auto& arc : counterclockwise.rings[0]) EXPECT_TRUE(S2::arc_is_counterclockwise(arc));
}

// A 10 x 6 rectangle whose top right corner is rounded with radius 5 about (5, 1), with a
// square hole and a circular one.
TEST(ReadCurveWKT, CompoundCurveWithRoundedCorner)
{
  const Curve_polygon p = read("CURVEPOLYGON (COMPOUNDCURVE ((0 0, 10 0, 10 1), CIRCULARSTRING (10 1, 9 4, 5 6), "
                               "(5 6, 0 6, 0 0)), (1 1, 1 2, 2 2, 2 1, 1 1), CIRCULARSTRING (6 3, 4 3, 6 3))");
  ASSERT_EQ(p.rings.size(), 3u);
  ASSERT_EQ(p.rings[0].size(), 5u);
  EXPECT_EQ(arc_flags(p.rings[0]), std::vector<bool>({false, false, true, false, false}));
  const auto& corner = p.rings[0][2];
  EXPECT_EQ(corner.source, Point(10, 1));
  EXPECT_EQ(corner.through, Point(9, 4));
  EXPECT_EQ(corner.target, Point(5, 6));
  expect_circle(corner, Point(5, 1), 25);
  EXPECT_TRUE(S2::arc_is_counterclockwise(corner));
  EXPECT_EQ(p.rings[0][4].target, Point(0, 0));
  EXPECT_EQ(arc_flags(p.rings[1]), std::vector<bool>(4, false));
  ASSERT_EQ(p.rings[2].size(), 1u);
  expect_circle(p.rings[2][0], Point(5, 3), 1);
  expect_closed_chains(p);
}

TEST(ReadCurveWKT, MultiLineLowerCaseText)
{
  const Curve_polygon p = read("\n  curvepolygon\t(\n    CompoundCurve (\n      circularstring (0 0, 1e0 -1, 2 0),\r\n"
                               "      (2 0, +2 2.5E0, -0.5 2, 0 0)\n    )\n  )\n\n");
  ASSERT_EQ(p.rings.size(), 1u);
  ASSERT_EQ(p.rings[0].size(), 4u);
  EXPECT_EQ(arc_flags(p.rings[0]), std::vector<bool>({true, false, false, false}));
  EXPECT_EQ(p.rings[0][0].through, Point(1, -1));
  EXPECT_EQ(p.rings[0][2].source, Point(2, 2.5));
  EXPECT_EQ(p.rings[0][2].target, Point(-0.5, 2));
  expect_closed_chains(p);

  const Curve_polygon compact = read("polygon((0 0,1 0,1 1,0 0))");
  ASSERT_EQ(compact.rings.size(), 1u);
  EXPECT_EQ(compact.rings[0].size(), 3u);
}

TEST(ReadCurveWKT, ReadsAFile)
{
  const std::string path = ::testing::TempDir() + "read_curve_WKT_test.wkt";
  {
    std::ofstream out(path);
    out << "CURVEPOLYGON (\n  CIRCULARSTRING (3 0, -1 0, 3 0)\n)\n";
  }
  Curve_polygon p;
  S2::IO::read_curve_polygon_WKT_file(path, p);
  std::remove(path.c_str());
  ASSERT_EQ(p.rings.size(), 1u);
  ASSERT_EQ(p.rings[0].size(), 1u);
  expect_circle(p.rings[0][0], Point(1, 0), 4);

  try {
    S2::IO::read_curve_polygon_WKT_file("/nonexistent/face.wkt", p);
    FAIL() << "no error";
  } catch(const S2::Invalid_input& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read '/nonexistent/face.wkt': No such file or directory");
  }
}

TEST(ReadCurveWKT, RejectedTextLeavesOutputUnchanged)
{
  Curve_polygon p = read("POLYGON ((0 0, 1 0, 1 1, 0 0))");
  EXPECT_THROW(S2::IO::read_curve_polygon_WKT_text("POLYGON ((0 0, 1 0, 1 1, 0 1))", p), S2::Invalid_input);
  ASSERT_EQ(p.rings.size(), 1u);
  EXPECT_EQ(p.rings[0].size(), 3u);
}

TEST(ReadCurveWKT, EmptyInput)
{
  EXPECT_EQ(error("CURVEPOLYGON EMPTY"), "WKT, line 1, column 14: the CURVEPOLYGON is empty");
  EXPECT_EQ(error("polygon empty"), "WKT, line 1, column 9: the POLYGON is empty");
  EXPECT_EQ(error(" \n\t"), "WKT: the text is empty");
}

TEST(ReadCurveWKT, OtherGeometryType)
{
  EXPECT_EQ(error("MULTICURVE ((0 0, 1 1))"), "WKT, line 1, column 1: the input is a MULTICURVE; only POLYGON and CURVEPOLYGON are read");
  EXPECT_EQ(error("linestring (0 0, 1 1)"), "WKT, line 1, column 1: the input is a LINESTRING; only POLYGON and CURVEPOLYGON are read");
  EXPECT_EQ(error("(0 0, 1 1)"), "WKT, line 1, column 1: expected POLYGON or CURVEPOLYGON, got '('");
}

TEST(ReadCurveWKT, ExpectedParenthesis)
{
  EXPECT_EQ(error("CURVEPOLYGON (COMPOUNDCURVE x)"), "WKT, line 1, column 29: expected '(', got 'x'");
  EXPECT_EQ(error("POLYGON ((0 0, 1 0, 1 1, 0 0)"),
            "WKT, line 1, column 30: expected ',' or ')', got the end of the text");
  EXPECT_EQ(error("POLYGON Z ((0 0 0, 1 0 0, 1 1 0, 0 0 0))"),
            "WKT, line 1, column 9: expected '(', got 'Z'; only x y coordinates are supported");
  EXPECT_EQ(error("POLYGON (CIRCULARSTRING (0 0, 1 1, 2 0, 1 -1, 0 0))"),
            "WKT, line 1, column 10: expected '(', got 'CIRCULARSTRING'; curved rings need a CURVEPOLYGON");
}

TEST(ReadCurveWKT, UnknownRingOrPiece)
{
  EXPECT_EQ(error("CURVEPOLYGON (LINESTRING (0 0, 1 0, 1 1, 0 0))"),
            "WKT, line 1, column 15: expected a ring ('(', CIRCULARSTRING or COMPOUNDCURVE), got 'LINESTRING'");
  EXPECT_EQ(error("CURVEPOLYGON (COMPOUNDCURVE ((0 0, 1 0), COMPOUNDCURVE ((1 0, 0 0))))"),
            "WKT, line 1, column 42: expected a piece ('(' or CIRCULARSTRING), got 'COMPOUNDCURVE'");
}

TEST(ReadCurveWKT, ExpectedNumber)
{
  EXPECT_EQ(error("POLYGON ((0 0, 1 x, 1 1, 0 0))"), "WKT, line 1, column 18: ring 0, point 1: expected its y coordinate, got 'x'");
  EXPECT_EQ(error("POLYGON ((0 0, 1.0.0 0, 1 1, 0 0))"), "WKT, line 1, column 16: ring 0, point 1: expected a number, got '1.0.0'");
}

TEST(ReadCurveWKT, MoreThanTwoCoordinates)
{
  EXPECT_EQ(error("POLYGON ((0 0 5, 1 0 5, 1 1 5, 0 0 5))"),
            "WKT, line 1, column 15: ring 0, point 0 has 3 coordinates; only x y is supported");
  EXPECT_EQ(error("POLYGON ((0 0, 4 0, 4 4, 0 0), (1 1, 2 1, 2 2 7 8, 1 1))"),
            "WKT, line 1, column 47: ring 1, point 2 has 4 coordinates; only x y is supported");
}

TEST(ReadCurveWKT, NonFiniteCoordinate)
{
  EXPECT_EQ(error("POLYGON ((0 0, 1 0, nan 1, 0 0))"), "WKT, line 1, column 21: ring 0, point 2: 'nan' is not a finite number");
  EXPECT_EQ(error("CURVEPOLYGON ((0 0, 1 0, 1 1, 0 0), (0 -inf, 1 0, 1 1, 0 0))"),
            "WKT, line 1, column 40: ring 1, point 0: '-inf' is not a finite number");
  // Points are counted across the pieces of a ring; 1e999 overflows to infinity.
  EXPECT_EQ(error("CURVEPOLYGON (COMPOUNDCURVE ((0 0, 1 0), CIRCULARSTRING (1 0, 1e999 1, 0 0)))"),
            "WKT, line 1, column 63: ring 0, point 3: '1e999' is out of the range of double precision");
}

TEST(ReadCurveWKT, CircularStringPointCount)
{
  EXPECT_EQ(error("CURVEPOLYGON (CIRCULARSTRING (0 0, 1 1, 2 0, 0 0))"),
            "WKT, line 1, column 15: the CIRCULARSTRING of ring 0 has 4 points; it needs an odd number, at least 3");
  EXPECT_EQ(error("CURVEPOLYGON (CIRCULARSTRING (0 0))"),
            "WKT, line 1, column 15: the CIRCULARSTRING of ring 0 has 1 point; it needs an odd number, at least 3");
  EXPECT_EQ(error("CURVEPOLYGON ((0 0, 4 0, 4 4, 0 0), COMPOUNDCURVE ((1 1, 2 1), CIRCULARSTRING (2 1, 1 1)))"),
            "WKT, line 1, column 64: the CIRCULARSTRING piece 1 of ring 1 has 2 points; it needs an odd number, at least 3");
}

TEST(ReadCurveWKT, TooFewPoints)
{
  EXPECT_EQ(error("POLYGON ((0 0, 1 0, 0 0))"), "WKT, line 1, column 10: ring 0 has 3 points; a closed linear ring needs at least 4");
  EXPECT_EQ(error("CURVEPOLYGON (COMPOUNDCURVE ((0 0), CIRCULARSTRING (0 0, 1 1, 0 0)))"),
            "WKT, line 1, column 30: piece 0 of ring 0 has 1 point; a line piece needs at least 2");
}

TEST(ReadCurveWKT, RingNotClosed)
{
  EXPECT_EQ(error("POLYGON ((0 0, 4 0, 4 4, 0 0), (0 0, 3 0, 3 3, 1 2))"),
            "WKT, line 1, column 32: ring 1 is not closed: it ends at (1, 2), not at its start (0, 0)");
  // Closure is exact, and the message shows the coordinates that differ as the text had them.
  EXPECT_EQ(error("CURVEPOLYGON (CIRCULARSTRING (0.1 0.3, 1 1, 2 0, 1 -1, 0.1 0.30000000000000004))"),
            "WKT, line 1, column 15: ring 0 is not closed: it ends at (0.1, 0.30000000000000004), not at its start (0.1, 0.3)");
}

TEST(ReadCurveWKT, PieceDoesNotContinue)
{
  EXPECT_EQ(error("CURVEPOLYGON (COMPOUNDCURVE ((0 0, 4 0, 4 1), CIRCULARSTRING (4 2, 3 3, 2 2), (2 2, 0 0)))"),
            "WKT, line 1, column 47: piece 1 of ring 0 starts at (4, 2), not where piece 0 ends (4, 1)");
}

TEST(ReadCurveWKT, CollinearArc)
{
  EXPECT_EQ(error("CURVEPOLYGON (CIRCULARSTRING (0 0, 1 -1, 2 0, 3 -1, 4 0, 2 0, 0 0))"),
            "WKT, line 1, column 15: the three points of arc 2 of ring 0 are collinear");
  // Arcs are counted across the pieces of a ring.
  EXPECT_EQ(error("CURVEPOLYGON ((0 0, 9 0, 9 9, 0 0), COMPOUNDCURVE (CIRCULARSTRING (1 1, 2 2, 3 1), (3 1, 4 1), "
                  "CIRCULARSTRING (4 1, 2.5 1, 1 1)))"),
            "WKT, line 1, column 37: the three points of arc 1 of ring 1 are collinear");
  // A full circle needs a middle point apart from its ends.
  EXPECT_EQ(error("CURVEPOLYGON (CIRCULARSTRING (1 0, 1 0, 1 0))"),
            "WKT, line 1, column 15: the three points of arc 0 of ring 0 are collinear");
}

TEST(ReadCurveWKT, FullCircleInsideALongerRing)
{
  EXPECT_EQ(error("CURVEPOLYGON (COMPOUNDCURVE ((0 0, 2 0), CIRCULARSTRING (2 0, 3 0, 2 0), (2 0, 0 1, 0 0)))"),
            "WKT, line 1, column 15: arc 0 of ring 0 starts and ends at (2, 0); a full circle must be a ring of its own");
}

TEST(ReadCurveWKT, TextAfterThePolygon)
{
  EXPECT_EQ(error("POLYGON ((0 0, 1 0, 1 1, 0 0)) x"), "WKT, line 1, column 32: unexpected text after the polygon: 'x'");
  EXPECT_EQ(error("CURVEPOLYGON (CIRCULARSTRING (1 0, -1 0, 1 0)))\n"),
            "WKT, line 1, column 47: unexpected text after the polygon: ')'");
}

TEST(ReadCurveWKT, EmptyRings)
{
  EXPECT_EQ(error("POLYGON ()"), "WKT, line 1, column 10: the POLYGON has no rings");
  EXPECT_EQ(error("POLYGON (())"), "WKT, line 1, column 11: ring 0 is empty");
  EXPECT_EQ(error("POLYGON ((0 0, 6 0, 6 4, 0 4, 0 0), ())"), "WKT, line 1, column 38: ring 1 is empty");
  EXPECT_EQ(error("CURVEPOLYGON (CIRCULARSTRING ())"), "WKT, line 1, column 31: ring 0 is empty");
  EXPECT_EQ(error("CURVEPOLYGON (COMPOUNDCURVE ())"), "WKT, line 1, column 30: the COMPOUNDCURVE of ring 0 is empty");
}

TEST(ReadCurveWKT, MissingCoordinateIsNamed)
{
  EXPECT_EQ(error("POLYGON ((0 0, 8, 8 4, 0 4, 0 0))"), "WKT, line 1, column 17: ring 0, point 1: expected its y coordinate, got ','");
  EXPECT_EQ(error("POLYGON ((0 0, , 8 4, 0 4, 0 0))"), "WKT, line 1, column 16: ring 0, point 1: expected its x coordinate, got ','");
  // Lines are counted from 1, columns in bytes from 1, after CR LF as after LF.
  EXPECT_EQ(error("POLYGON (\r\n(0 0, 8 0, 8 4,\r\n0, 0 0))"), "WKT, line 3, column 2: ring 0, point 3: expected its y coordinate, got ','");
}

TEST(ReadCurveWKT, NumbersOutOfRange)
{
  EXPECT_EQ(error("POLYGON ((0 0, 1e-400 0, 1 1, 0 0))"), "WKT, line 1, column 16: ring 0, point 1: '1e-400' is out of the range of double precision");
  EXPECT_EQ(error("POLYGON ((0 0, -1e101 0, 1 1, 0 0))"),
            "WKT, line 1, column 16: ring 0, point 1: -1e101 is outside the supported range [-1e100, 1e100]; rescale the input");
  EXPECT_EQ(error("POLYGON ((0 0, 0x10 0, 1 1, 0 0))"), "WKT, line 1, column 16: ring 0, point 1: expected a number, got '0x10'");
}

TEST(ReadCurveWKT, ByteOrderMarkAndLineEnds)
{
  Curve_polygon p;
  S2::IO::read_curve_polygon_WKT_text("\xEF\xBB\xBFPOLYGON ((0 0, 1 0,\r\n 1 1, +0 1, 0 0))\r\n", p);
  ASSERT_EQ(p.rings.size(), 1u);
  EXPECT_EQ(p.rings[0].size(), 4u);
  // Positions count from after the mark.
  EXPECT_EQ(error("\xEF\xBB\xBFPOLYGON (x"), "WKT, line 1, column 10: expected '(', got 'x'");
  // Bytes that are not text are quoted, so the message stays one printable line.
  EXPECT_EQ(error(std::string("\x01\x02\xff", 3)), "WKT, line 1, column 1: expected POLYGON or CURVEPOLYGON, got '\\x01\\x02\\xff'");
}

TEST(ReadCurveWKT, FilesAreBounded)
{
  const std::string path = ::testing::TempDir() + "/long.wkt";
  { std::ofstream out(path); out << std::string(2048, ' ') << "POLYGON ((0 0, 1 0, 1 1, 0 0))"; }
  try {
    S2::internal::read_text_file(path, 1024);
    FAIL();
  } catch(const S2::Invalid_input& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read '" + path + "': it is longer than 1024 bytes, the limit of the WKT reader");
  }
  EXPECT_EQ(S2::internal::read_text_file(path, 4096).size(), 2048u + 30u);
}

// The faces of a model: a MULTIPOLYGON's polygons, a GEOMETRYCOLLECTION's members, in order; one
// POLYGON is a model of one face.
TEST(ReadCurveWKT, CollectionsAreTheFacesOfAModel)
{
  const auto multi = read_all("MULTIPOLYGON (((0 0, 1 0, 1 1, 0 0)), ((1 0, 2 0, 1 1, 1 0), (1.2 0.1, 1.4 0.1, 1.2 0.3, 1.2 0.1)))");
  ASSERT_EQ(multi.size(), 2u);
  EXPECT_EQ(multi[0].rings.size(), 1u);
  EXPECT_EQ(multi[1].rings.size(), 2u);
  EXPECT_EQ(multi[1].rings[0].front().source, K::Point_2(1, 0));
  const auto collection = read_all("geometrycollection (POLYGON ((0 0, 1 0, 1 1, 0 0)), CURVEPOLYGON (CIRCULARSTRING (3 0, 5 0, 3 0)))");
  ASSERT_EQ(collection.size(), 2u);
  EXPECT_FALSE(collection[0].has_arcs());
  EXPECT_TRUE(collection[1].has_arcs());
  EXPECT_EQ(read_all("POLYGON ((0 0, 1 0, 1 1, 0 0))").size(), 1u);
}

TEST(ReadCurveWKT, CollectionErrorsSayWhere)
{
  EXPECT_EQ(all_error("GEOMETRYCOLLECTION EMPTY"), "WKT, line 1, column 20: the GEOMETRYCOLLECTION is empty");
  EXPECT_EQ(all_error("GEOMETRYCOLLECTION (POLYGON ((0 0, 1 0, 1 1, 0 0)), LINESTRING (0 0, 1 1))"),
            "WKT, line 1, column 53: member 1 of the collection is a LINESTRING; only POLYGON and CURVEPOLYGON members are read");
  EXPECT_EQ(all_error("MULTICURVE ((0 0, 1 1))"),
            "WKT, line 1, column 1: the input is a MULTICURVE; only POLYGON, CURVEPOLYGON, MULTIPOLYGON and GEOMETRYCOLLECTION are read");
  EXPECT_EQ(all_error("MULTIPOLYGON (((0 0, 1 0, 1 1, 0 0)) x"), "WKT, line 1, column 38: expected ',' or ')', got 'x'");
  EXPECT_EQ(all_error("MULTIPOLYGON (((0 0, 1 0, 1 1, 0 0))) POLYGON"),
            "WKT, line 1, column 39: unexpected text after the MULTIPOLYGON: 'POLYGON'");
  EXPECT_EQ(all_error("MULTIPOLYGON ((CIRCULARSTRING (3 0, 5 0, 3 0)))"),
            "WKT, line 1, column 16: expected '(', got 'CIRCULARSTRING'; curved rings need a CURVEPOLYGON");
}
