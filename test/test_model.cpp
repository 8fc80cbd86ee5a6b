// SPDX-License-Identifier: GPL-3.0-or-later
// Models: polygons and faces with arcs that share edges, their arrangement, one interval
// program, one mesh.
#include "test_support.h"

#include <CGAL/Submap_2/IO/read_curve_WKT.h>
#include <CGAL/Submap_2/IO/write_MSH.h>
#include <CGAL/Submap_2/IO/write_model_report.h>
#include <CGAL/Submap_2/submap_model_2.h>

#include <CGAL/Arr_circle_segment_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <boost/property_map/function_property_map.hpp>

#include <array>
#include <atomic>
#include <cmath>
#include <set>
#include <sstream>

using namespace submap_test;

namespace {

using Mesh = CGAL::Surface_mesh<K::Point_3>;

Polygon_with_holes rectangle(double x0, double y0, double x1, double y1)
{
  return Polygon_with_holes(polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}));
}

// The mesh is one conforming surface: every edge has one or two quads, the border is the
// model's outer boundary alone (its length in intervals), and the quads cover the area.
void expect_conforming(const Mesh& sm, int border_intervals, double area)
{
  EXPECT_TRUE(sm.is_valid(false));
  int border = 0;
  for(auto h : sm.halfedges()) border += sm.is_border(h);
  EXPECT_EQ(border, border_intervals);
  double sum = 0;
  for(auto f : sm.faces()) {
    std::vector<K::Point_3> p;
    for(auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) p.push_back(sm.point(v));
    ASSERT_EQ(p.size(), 4u);
    for(int i = 0; i < 4; ++i) sum += 0.5 * (p[i].x() * p[(i + 1) % 4].y() - p[(i + 1) % 4].x() * p[i].y());
  }
  EXPECT_NEAR(sum, area, 1e-9 * area);
}

std::set<std::pair<long, long>> points(const Mesh& sm)
{
  std::set<std::pair<long, long>> s;
  for(auto v : sm.vertices()) s.emplace(std::lround(sm.point(v).x() * 1e6), std::lround(sm.point(v).y() * 1e6));
  return s;
}

} // namespace

// A plate cut into a square and two rectangles: the square's right edge meets the rectangles'
// common edge at a T-junction, which the arrangement makes a vertex of all three.
TEST(Model, PartitionedPlateIsOneConformingMesh)
{
  const std::vector<Polygon_with_holes> parts{rectangle(0, 0, 2, 2), rectangle(2, 0, 4, 1), rectangle(2, 1, 4, 2)};
  Mesh sm;
  const auto r = S2::submap_model_2(parts, sm, SP::element_size(0.25));
  ASSERT_EQ(r.model.faces.size(), 3u);
  EXPECT_EQ(r.model.faces[0].polygon.outer_boundary().size(), 5u); // the T-junction (2, 1) is its vertex
  for(std::size_t f = 0; f < 3; ++f) EXPECT_EQ(r.model.faces[f].region, f);
  std::size_t shared = 0;
  for(const auto& e : r.model.edges) shared += e.faces.size() == 2;
  EXPECT_EQ(shared, 3u); // (2,0)-(2,1), (2,1)-(2,2), (2,1)-(4,1)
  EXPECT_EQ(sm.number_of_faces(), 64u + 32 + 32);
  EXPECT_EQ(sm.number_of_vertices(), 17u * 9);
  expect_conforming(sm, 2 * (16 + 8), 8.0);
  const auto region = sm.property_map<Mesh::Face_index, std::size_t>("f:region").first;
  std::vector<int> per_region(3, 0);
  for(auto f : sm.faces()) ++per_region[region[f]];
  EXPECT_EQ(per_region, (std::vector<int>{64, 32, 32}));
  // Curves: the outer boundary of each part and the shared edges, each with its count.
  int total = 0;
  for(int n : r.curve_intervals) total += n;
  EXPECT_EQ(total, 2 * (16 + 8) + 4 + 4 + 8);
  for(std::size_t c = 0; c < r.curve_intervals.size(); ++c) EXPECT_NEAR(r.curve_intervals[c], r.curve_length[c] / 0.25, 1e-9);
}

// The letter E cut into its spine and three arms meshes as the E does alone: the same counts,
// so the same nodes and quads.
TEST(Model, LetterECutIntoRectanglesIsTheLetterMesh)
{
  const std::vector<Polygon_with_holes> parts{rectangle(0, 0, 2, 12), rectangle(2, 0, 8, 2), rectangle(2, 5, 6, 7),
                                              rectangle(2, 10, 8, 12)};
  Mesh model, single;
  const auto r = S2::submap_model_2(parts, model, SP::element_size(0.5));
  S2::submap_2(read_corpus("letter_E"), single, SP::element_size(0.5));
  EXPECT_EQ(r.model.faces[0].polygon.outer_boundary().size(), 8u); // the spine has the arms' corners
  EXPECT_EQ(model.number_of_faces(), single.number_of_faces());
  EXPECT_EQ(model.number_of_vertices(), single.number_of_vertices());
  EXPECT_EQ(points(model), points(single));
  expect_conforming(model, 2 * 60, 2 * 12 + 6 * 2 + 4 * 2 + 6 * 2); // the E is 60 long
}

// Each polygon is validated before the arrangement takes its rings: the error names it.
TEST(Model, ABadPolygonIsNamed)
{
  const auto error = [](const std::vector<Polygon_with_holes>& parts) {
    Mesh sm;
    try {
      S2::submap_model_2(parts, sm, SP::element_size(1));
    } catch(const S2::Invalid_input& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error({rectangle(0, 0, 2, 2), Polygon_with_holes(polygon({{9, 9}, {9, 9}, {9, 9}}))}),
            "polygon 1: outer boundary has 1 distinct vertices; a polygon needs at least 3");
  EXPECT_EQ(error({rectangle(0, 0, 2, 2), Polygon_with_holes(polygon({{2, 0}, {4, 0}, {2, 2}, {4, 2}}))}),
            "polygon 1: self-intersection: outer boundary edge 1 (4, 0)-(2, 2) crosses outer boundary edge 3 (4, 2)-(2, 0) at (3, 1)");
}

TEST(Model, OverlappingPolygonsAreRefused)
{
  const std::vector<Polygon_with_holes> parts{rectangle(0, 0, 2, 2), rectangle(1, 1, 3, 3)};
  Mesh sm;
  try {
    S2::submap_model_2(parts, sm, SP::element_size(0.5));
    FAIL() << "overlap accepted";
  } catch(const S2::Invalid_input& e) {
    EXPECT_STREQ(e.what(), "polygons 0 and 1 overlap; a model's polygons may share edges, not area");
  }
}

// A square and, on its right edge, a triangle whose admissible types sum to at most 3: the
// model is refused naming the triangle; with keep_going the square is meshed as it is alone,
// the edge it shared is on the border, and the triangle's reason is kept. With every face left
// out, the model is refused.
TEST(Model, KeepGoingLeavesOutAFaceThatCannotBeSubmapped)
{
  const Polygon_with_holes triangle(polygon({{2, 0}, {5, 1}, {2, 2}}));
  const std::vector<Polygon_with_holes> parts{rectangle(0, 0, 2, 2), triangle};
  const std::string reason = "corner assignment (optimal): the admissible types";
  Mesh sm;
  try {
    S2::submap_model_2(parts, sm, SP::element_size(0.25));
    FAIL() << "the triangle meshed";
  } catch(const S2::Not_submappable& e) {
    EXPECT_EQ(std::string(e.what()).rfind("face 1 (polygon 1): " + reason, 0), 0u) << e.what();
  }
  const auto r = S2::submap_model_2(parts, sm, SP::element_size(0.25).keep_going(true));
  ASSERT_EQ(r.left_out.size(), 2u);
  EXPECT_TRUE(r.left_out[0].empty());
  EXPECT_EQ(r.left_out[1].rfind(reason, 0), 0u) << r.left_out[1];
  EXPECT_EQ(sm.number_of_faces(), 64u);
  expect_conforming(sm, 32, 4.0);
  std::stringstream report;
  S2::IO::write_model_report_JSON(report, r, sm);
  EXPECT_NE(report.str().find("\"left_out\": 1,"), std::string::npos);
  EXPECT_NE(report.str().find("\"left_out\": \"" + reason), std::string::npos);
  try {
    S2::submap_model_2(std::vector<Polygon_with_holes>{triangle, Polygon_with_holes(polygon({{2, 0}, {2, 2}, {-1, 1}}))}, sm,
                       SP::element_size(0.25).keep_going(true));
    FAIL() << "a model of no face meshed";
  } catch(const S2::Not_submappable& e) {
    EXPECT_EQ(std::string(e.what()).rfind("every face of the model was left out; face 0 (polygon 0): " + reason, 0), 0u) << e.what();
  }
}

// The plate of two squares as a CGAL::Arrangement_2 of segments over an exact kernel, each
// face's region read off the face: the mesh of the two polygons' model; a face mapped to
// no_region is a hole of the model; an edge with the face on both sides is refused by name.
TEST(Model, ArrangementFacesAreTheModel)
{
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  using Arrangement = CGAL::Arrangement_2<CGAL::Arr_segment_traits_2<EK>>;
  const auto segments = [](std::vector<std::array<double, 4>> s) {
    std::vector<EK::Segment_2> out;
    for(const auto& x : s) out.emplace_back(EK::Point_2(x[0], x[1]), EK::Point_2(x[2], x[3]));
    return out;
  };
  Arrangement arrangement;
  const auto plate = segments({{0, 0, 4, 0}, {4, 0, 4, 2}, {4, 2, 0, 2}, {0, 2, 0, 0}, {2, 0, 2, 2}});
  CGAL::insert(arrangement, plate.begin(), plate.end());
  bool skip_right = false;
  const auto region = boost::make_function_property_map<Arrangement::Face_const_handle>([&](Arrangement::Face_const_handle f) {
    double x = 0;
    int n = 0;
    auto h = f->outer_ccb();
    do { x += CGAL::to_double(h->source()->point().x()); ++n; } while(++h != f->outer_ccb());
    return x / n < 2 ? std::size_t(0) : skip_right ? S2::no_region : std::size_t(1);
  });
  Mesh sm, expected;
  const auto r = S2::submap_model_2(arrangement, region, sm, SP::element_size(0.25));
  S2::submap_model_2(std::vector<Polygon_with_holes>{rectangle(0, 0, 2, 2), rectangle(2, 0, 4, 2)}, expected, SP::element_size(0.25));
  EXPECT_EQ(r.faces.size(), 2u);
  EXPECT_EQ(sm.number_of_faces(), expected.number_of_faces());
  EXPECT_EQ(points(sm), points(expected));
  expect_conforming(sm, 48, 8.0);
  skip_right = true;
  S2::submap_model_2(arrangement, region, sm, SP::element_size(0.25));
  EXPECT_EQ(sm.number_of_faces(), 64u);
  expect_conforming(sm, 32, 4.0);
  const auto antenna = segments({{4, 0, 3, 1}}); // into the right face, ending inside it
  CGAL::insert(arrangement, antenna.begin(), antenna.end());
  skip_right = false;
  try {
    S2::submap_model_2(arrangement, region, sm, SP::element_size(0.25));
    FAIL() << "a face with an antenna meshed";
  } catch(const S2::Invalid_input& e) {
    EXPECT_EQ(std::string(e.what()).rfind("face 1 (region 1): ", 0), 0u) << e.what();
  }
}

std::vector<S2::Curve_polygon_2<K>> curve_polygons(const std::string& wkt)
{
  std::vector<S2::Curve_polygon_2<K>> faces;
  S2::IO::read_curve_polygons_WKT_text(wkt, faces);
  return faces;
}

// Every border or curve node of `sm` on a circle of `circles` (centre x, y, radius) lies on it.
std::size_t nodes_on(const Mesh& sm, const std::vector<std::array<double, 3>>& circles)
{
  std::size_t n = 0;
  for(auto v : sm.vertices())
    for(const auto& c : circles)
      n += std::abs(std::hypot(sm.point(v).x() - c[0], sm.point(v).y() - c[1]) - c[2]) < 1e-12 * c[2];
  return n;
}

// A plate with a round hole that a disk fills: the circle is one edge of both faces (the
// arrangement's x-monotone halves joined again), sampled once, so the disk's boundary nodes are
// the hole's and the mesh has no border inside.
TEST(Model, DiskInAPlateSharesItsCircle)
{
  const auto faces = curve_polygons("GEOMETRYCOLLECTION (CURVEPOLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), "
                                    "CIRCULARSTRING (2 1, 3 2, 2 3, 1 2, 2 1)), CURVEPOLYGON (CIRCULARSTRING (2 1, 3 2, 2 3, 1 2, 2 1)))");
  Mesh sm;
  const auto r = S2::submap_model_2(faces, sm, SP::element_size(0.25));
  ASSERT_EQ(r.model.faces.size(), 2u);
  EXPECT_TRUE(r.model.faces[0].has_arcs);
  EXPECT_EQ(r.model.faces[1].polygon.outer_boundary().size(), 1u); // one vertex: the circle's start
  std::size_t arcs = 0;
  for(const auto& e : r.model.edges) {
    if(!e.is_arc) continue;
    ++arcs;
    EXPECT_EQ(e.faces.size(), 2u);
    EXPECT_EQ(e.source, e.target);
    EXPECT_NEAR(e.sweep, 2 * CGAL_PI, 1e-12);
    EXPECT_EQ(r.model.vertices[e.source], K::Point_2(1, 2)); // the smallest point of the circle
  }
  EXPECT_EQ(arcs, 1u);
  const std::size_t circle_intervals = r.curve_intervals[r.model.edges[r.model.faces[1].edge[0][0]].curve];
  EXPECT_EQ(circle_intervals % 8, 0u); // a whole circle's chords: a multiple of twice its four template corners
  EXPECT_EQ(nodes_on(sm, {{2, 2, 1}}), circle_intervals);
  // The disk's quads cover the polygon of the nodes on its circle (its chords, widened or not).
  std::vector<std::pair<double, K::Point_3>> on_circle;
  for(auto v : sm.vertices())
    if(std::abs(std::hypot(sm.point(v).x() - 2, sm.point(v).y() - 2) - 1) < 1e-12)
      on_circle.emplace_back(std::atan2(sm.point(v).y() - 2, sm.point(v).x() - 2), sm.point(v));
  std::sort(on_circle.begin(), on_circle.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  double chords_area = 0;
  for(std::size_t i = 0; i < on_circle.size(); ++i) {
    const auto& p = on_circle[i].second;
    const auto& q = on_circle[(i + 1) % on_circle.size()].second;
    chords_area += 0.5 * (p.x() * q.y() - q.x() * p.y());
  }
  expect_conforming(sm, 64, 16.0);
  const auto region = sm.property_map<Mesh::Face_index, std::size_t>("f:region").first;
  double disk = 0;
  for(auto f : sm.faces()) {
    if(region[f] != 1) continue;
    std::vector<K::Point_3> p;
    for(auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) p.push_back(sm.point(v));
    for(int i = 0; i < 4; ++i) disk += 0.5 * (p[i].x() * p[(i + 1) % 4].y() - p[(i + 1) % 4].x() * p[i].y());
  }
  EXPECT_NEAR(disk, chords_area, 1e-9);
  // The disk alone samples its circle by the same rule: the same number of nodes on it.
  Mesh alone;
  S2::submap_2(faces[1], alone, SP::element_size(0.25));
  EXPECT_EQ(nodes_on(alone, {{2, 2, 1}}), circle_intervals);
}

// A ring cut into four quarter sectors: each sector's arcs are its own, its radial edges shared;
// each is a map with its corners where the arcs meet the radial edges, and the quarter arcs of
// a sector share one count.
TEST(Model, RingOfSectorsIsOneConformingMesh)
{
  const auto faces = curve_polygons(
    "GEOMETRYCOLLECTION ("
    "CURVEPOLYGON (COMPOUNDCURVE ((1 0, 2 0), CIRCULARSTRING (2 0, 1.41421356237 1.41421356237, 0 2), (0 2, 0 1), CIRCULARSTRING (0 1, 0.707106781187 0.707106781187, 1 0))), "
    "CURVEPOLYGON (COMPOUNDCURVE ((0 1, 0 2), CIRCULARSTRING (0 2, -1.41421356237 1.41421356237, -2 0), (-2 0, -1 0), CIRCULARSTRING (-1 0, -0.707106781187 0.707106781187, 0 1))), "
    "CURVEPOLYGON (COMPOUNDCURVE ((-1 0, -2 0), CIRCULARSTRING (-2 0, -1.41421356237 -1.41421356237, 0 -2), (0 -2, 0 -1), CIRCULARSTRING (0 -1, -0.707106781187 -0.707106781187, -1 0))), "
    "CURVEPOLYGON (COMPOUNDCURVE ((0 -1, 0 -2), CIRCULARSTRING (0 -2, 1.41421356237 -1.41421356237, 2 0), (2 0, 1 0), CIRCULARSTRING (1 0, 0.707106781187 -0.707106781187, 0 -1))))");
  Mesh sm;
  const auto r = S2::submap_model_2(faces, sm, SP::element_size(0.2));
  ASSERT_EQ(r.model.faces.size(), 4u);
  std::size_t shared = 0;
  for(const auto& e : r.model.edges) shared += e.faces.size() == 2;
  EXPECT_EQ(shared, 4u); // the radial edges; an arc that ends where its circle is vertical is not split there
  for(const auto& face : r.faces) {
    EXPECT_EQ(face.boundary.vertices.size(), 2u + 2 * 16); // the arcs' 16 chords each, no virtual vertex
    int ends = 0;
    for(const auto& v : face.boundary.vertices) ends += v.vertex_type() == S2::Vertex_type::END;
    EXPECT_EQ(ends, 4);
  }
  EXPECT_EQ(sm.number_of_faces(), 4u * 16 * 5);
  EXPECT_EQ(sm.number_of_vertices(), 4u * 16 * 6);
  EXPECT_DOUBLE_EQ(r.intervals.max_relative_deviation, 0.0);
  EXPECT_TRUE(sm.is_valid(false));
  int border = 0;
  for(auto h : sm.halfedges()) border += sm.is_border(h);
  EXPECT_EQ(border, 2 * 4 * 16); // the two circles
}

// A plate with two disks at a coarse size: the model's LP-tight rounds end without an embedding
// of the plate, and, as for a face alone, the constraints found at half the size embed it.
TEST(Model, ProgramFallsBackToAFinerSizeAsAFaceAloneDoes)
{
  const auto faces = curve_polygons(
    "GEOMETRYCOLLECTION (CURVEPOLYGON ((0 0, 3.02664 0, 3.02664 2.07243, 0 2.07243, 0 0), "
    "CIRCULARSTRING (0.171206 1.03009, 2.06764 1.03009, 0.171206 1.03009), CIRCULARSTRING (2.12893 0.547342, 2.85693 0.547342, 2.12893 0.547342)), "
    "CURVEPOLYGON (CIRCULARSTRING (0.171206 1.03009, 2.06764 1.03009, 0.171206 1.03009)), "
    "CURVEPOLYGON (CIRCULARSTRING (2.12893 0.547342, 2.85693 0.547342, 2.12893 0.547342)))");
  Mesh sm;
  const auto r = S2::submap_model_2(faces, sm, SP::element_size(0.4));
  EXPECT_EQ(r.intervals.status, S2::Interval_status::OPTIMAL_FROM_FINER_SIZE);
  EXPECT_EQ(r.intervals.finer_size_factor, 2);
  for(const auto& face : r.faces) EXPECT_TRUE(face.check.valid()) << face.check.failures();
  EXPECT_TRUE(sm.is_valid(false));
  int border = 0;
  for(auto h : sm.halfedges()) border += sm.is_border(h);
  EXPECT_EQ(border, r.curve_intervals[r.model.edges[r.model.faces[0].edge[0][0]].curve]); // the plate's outline alone
}

// An arrangement of CGAL's circle-segment traits: a square with a circle inside, the disk in
// region 1, gives the mesh the curve polygons give.
TEST(Model, ArrangementOfCircleSegmentTraitsMeshesArcs)
{
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  using Traits = CGAL::Arr_circle_segment_traits_2<EK>;
  using Arrangement = CGAL::Arrangement_2<Traits>;
  Arrangement arrangement;
  std::vector<Traits::Curve_2> curves;
  for(const auto& [a, b] : std::vector<std::pair<EK::Point_2, EK::Point_2>>{
        {EK::Point_2(0, 0), EK::Point_2(4, 0)}, {EK::Point_2(4, 0), EK::Point_2(4, 4)}, {EK::Point_2(4, 4), EK::Point_2(0, 4)}, {EK::Point_2(0, 4), EK::Point_2(0, 0)}})
    curves.emplace_back(EK::Segment_2(a, b));
  curves.emplace_back(EK::Circle_2(EK::Point_2(2, 2), 1));
  CGAL::insert(arrangement, curves.begin(), curves.end());
  const auto region = boost::make_function_property_map<Arrangement::Face_const_handle>([](Arrangement::Face_const_handle f) {
    return f->number_of_inner_ccbs() > 0 ? std::size_t(0) : std::size_t(1); // the plate has the circle as a hole
  });
  Mesh sm, expected;
  const auto r = S2::submap_model_2(arrangement, region, sm, SP::element_size(0.25));
  S2::submap_model_2(curve_polygons("GEOMETRYCOLLECTION (CURVEPOLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), "
                                    "CIRCULARSTRING (2 1, 3 2, 2 3, 1 2, 2 1)), CURVEPOLYGON (CIRCULARSTRING (2 1, 3 2, 2 3, 1 2, 2 1)))"),
                     expected, SP::element_size(0.25));
  EXPECT_EQ(r.faces.size(), 2u);
  EXPECT_EQ(sm.number_of_faces(), expected.number_of_faces());
  EXPECT_EQ(points(sm), points(expected));
}

// A face's hole that another polygon fills: the hole's ring is one curve of both faces, and the
// MSH file has a physical surface per region and the curves, written once.
TEST(Model, FilledHoleIsASharedCurveInMSH)
{
  Polygon_with_holes plate = rectangle(0, 0, 6, 4);
  CGAL::Polygon_2<K> hole = polygon({{2, 1}, {2, 3}, {4, 3}, {4, 1}});
  plate.add_hole(hole);
  const std::vector<Polygon_with_holes> parts{plate, rectangle(2, 1, 4, 3)};
  Mesh sm;
  const auto r = S2::submap_model_2(parts, sm, SP::element_size(0.5));
  ASSERT_EQ(r.model.faces.size(), 2u);
  EXPECT_EQ(r.model.number_of_curves, 2u); // the plate's outer ring, and the ring both faces share
  expect_conforming(sm, 2 * (12 + 8), 24.0);
  std::ostringstream out;
  S2::IO::MSH_names names;
  names.regions = {"plate", "insert"};
  ASSERT_TRUE(S2::IO::write_MSH(out, sm, names));
  const std::string s = out.str();
  EXPECT_NE(s.find("$PhysicalNames\n4\n1 1 \"curve 0\"\n1 2 \"curve 1\"\n2 1 \"plate\"\n2 2 \"insert\"\n"), std::string::npos) << s.substr(0, 300);
  // 2 * (12 + 8) outer lines and 16 on the ring, each once.
  EXPECT_NE(s.find("$Elements\n4 " + std::to_string(40 + 16 + sm.number_of_faces()) + " "), std::string::npos);
}

// One count for the edge two faces share, chosen for both: a trapezoid whose sides 1.3 and 2
// long must match (6 intervals at size 0.25) next to a square that alone takes 8 on each side.
// In the model the square's sides take the trapezoid's 6, and the mesh conforms.
TEST(Model, SharedEdgeCountIsChosenForBothFaces)
{
  const Polygon_with_holes trapezoid(polygon({{0, 0}, {2, 0}, {2, 2}, {0, 1.3}})), square = rectangle(2, 0, 4, 2);
  Mesh sm, alone;
  const auto r = S2::submap_model_2(std::vector<Polygon_with_holes>{trapezoid, square}, sm, SP::element_size(0.25));
  const auto single = S2::submap_2(square, alone, SP::element_size(0.25));
  const auto counts = [](const S2::Submap_result_2<K>& x) {
    std::vector<int> n;
    for(const auto& e : x.boundary.edges) n.push_back(e.intervals);
    return n;
  };
  EXPECT_EQ(counts(single), (std::vector<int>{8, 8, 8, 8}));
  EXPECT_EQ(counts(r.faces[0]), (std::vector<int>{8, 6, 8, 6}));
  EXPECT_EQ(counts(r.faces[1]), (std::vector<int>{8, 6, 8, 6}));
  EXPECT_NEAR(r.intervals.max_relative_deviation, 0.25, 1e-12); // 6 for a goal of 8
  expect_conforming(sm, 2 * 8 + 2 * 8 + 6 + 6, 2 * 1.65 + 4);
}

// A model's faces are meshed on threads: the mesh is the same, point for point and quad for
// quad, on one thread or several. Cells with octagonal inclusions, so that the faces have holes
// and templates.
TEST(Model, SameMeshOnAnyNumberOfThreads)
{
  std::vector<Polygon_with_holes> parts;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 2; ++j) {
      std::vector<std::pair<double, double>> octagon;
      for(int k = 0; k < 8; ++k) octagon.emplace_back(i + 0.5 + 0.25 * std::cos(k * M_PI / 4), j + 0.5 + 0.25 * std::sin(k * M_PI / 4));
      Polygon_with_holes cell = rectangle(i, j, i + 1, j + 1);
      CGAL::Polygon_2<K> hole = polygon(octagon);
      hole.reverse_orientation();
      cell.add_hole(hole);
      parts.push_back(cell);
      parts.push_back(Polygon_with_holes(polygon(octagon)));
    }
  std::vector<Mesh> meshes(3);
  const std::vector<int> threads{1, 2, 5};
  for(std::size_t t = 0; t < threads.size(); ++t) {
    const auto r = S2::submap_model_2(parts, meshes[t], SP::element_size(0.1).number_of_threads(threads[t]));
    EXPECT_EQ(r.faces.size(), 12u);
  }
  for(std::size_t t = 1; t < threads.size(); ++t) {
    ASSERT_EQ(meshes[t].number_of_vertices(), meshes[0].number_of_vertices());
    ASSERT_EQ(meshes[t].number_of_faces(), meshes[0].number_of_faces());
    bool same = true;
    for(auto v : meshes[0].vertices()) same = same && meshes[t].point(v) == meshes[0].point(v);
    for(auto f : meshes[0].faces())
      same = same && std::equal(meshes[0].vertices_around_face(meshes[0].halfedge(f)).begin(),
                                meshes[0].vertices_around_face(meshes[0].halfedge(f)).end(),
                                meshes[t].vertices_around_face(meshes[t].halfedge(f)).begin());
    EXPECT_TRUE(same) << threads[t] << " threads";
  }
  expect_conforming(meshes[0], 2 * (30 + 20), 6.0);
}

// The tasks of parallel_for(): each index once, on any number of threads, and of those that
// throw the smallest index's error, as a loop would have thrown it; every thread ends with the
// hook that frees what a library kept for it.
TEST(Model, ParallelTasksRunOnceAndReportTheFirstError)
{
  for(unsigned threads : {1u, 2u, 7u}) {
    std::vector<std::atomic<int>> runs(50);
    std::atomic<unsigned> ended{0};
    S2::internal::parallel_for(runs.size(), threads, [&](std::size_t i) { ++runs[i]; }, [&] { ++ended; });
    EXPECT_TRUE(std::all_of(runs.begin(), runs.end(), [](const std::atomic<int>& n) { return n == 1; })) << threads;
    EXPECT_EQ(ended, threads);
    try {
      S2::internal::parallel_for(50, threads, [&](std::size_t i) {
        if(i == 17 || i == 30) throw S2::Not_submappable("task " + std::to_string(i));
      }, [] {});
      ADD_FAILURE() << "no error";
    } catch(const S2::Not_submappable& e) {
      EXPECT_STREQ(e.what(), "task 17");
    }
  }
}
