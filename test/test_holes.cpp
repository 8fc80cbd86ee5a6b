// SPDX-License-Identifier: GPL-3.0-or-later
// Multiply-connected faces: every stage over several loops, each hole a hole of the logical map
// or, for one hole, the periodic O-grid around it.
#include "test_support.h"

#include <CGAL/Submap_2/IO/read_curve_WKT.h>

#include <climits>

using namespace submap_test;

namespace {

Polygon rectangle(double x0, double y0, double x1, double y1, bool clockwise = true)
{
  Polygon p = polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  if(clockwise) p.reverse_orientation();
  return p;
}

Polygon circle(double cx, double cy, double r, int n)
{
  Polygon p;
  for(int j = 0; j < n; ++j) p.push_back(Point(cx + r * std::cos(2 * CGAL_PI * j / n), cy + r * std::sin(2 * CGAL_PI * j / n)));
  return p;
}

S2::Submap_result_2<K> mesh(const Polygon& outer, const std::vector<Polygon>& holes, double size,
                            S2::Embedding_choice embedding = S2::Embedding_choice::AUTOMATIC)
{
  Polygon_with_holes p(outer);
  for(const auto& h : holes) p.add_hole(h);
  return S2::submap_2(p, SP::element_size(size).embedding(embedding));
}

S2::Submap_result_2<K> mesh(const Polygon_with_holes& p, double size, S2::Embedding_choice embedding)
{
  return S2::submap_2(p, SP::element_size(size).embedding(embedding));
}

// An O-grid has no seam: P columns of nodes around the hole, no two nodes at one place.
void expect_seamless_o_grid(const S2::Submap_result_2<K>& r)
{
  ASSERT_EQ(r.boundary.embedding, S2::Map_embedding::O_GRID);
  ASSERT_GE(r.boundary.period, 3);
  std::set<std::pair<double, double>> places;
  for(const auto& p : r.mesh.points) places.emplace(p.x(), p.y());
  EXPECT_EQ(places.size(), r.mesh.number_of_nodes());
  // Euler characteristic 0 (an annulus): V - E + F = 0, with E = 2F + (boundary steps) / 2.
  std::size_t steps = 0;
  for(const auto& loop : r.mesh.boundary_loops) steps += loop.size();
  EXPECT_EQ(2 * r.mesh.number_of_nodes(), 2 * r.mesh.number_of_quads() + steps);
}

void expect_loops(const S2::Submap_result_2<K>& r)
{
  ASSERT_EQ(r.mesh.boundary_loops.size(), r.boundary.number_of_loops()); // each hole a boundary loop of the mesh
  for(std::size_t l = 0; l < r.boundary.number_of_loops(); ++l) {
    int sum = 0;
    for(std::size_t v = r.boundary.loop_begin[l]; v < r.boundary.loop_begin[l + 1]; ++v) sum += r.boundary.vertices[v].type;
    const bool o_grid = r.boundary.embedding == S2::Map_embedding::O_GRID;
    EXPECT_EQ(sum, o_grid ? 0 : l == 0 ? 4 : -4) << "loop " << l;
  }
}

} // namespace

TEST(Holes, PublicCorpusCases)
{
  for(const auto& [name, size] : std::vector<std::pair<const char*, double>>{
        {"plate_square_hole", 0.5}, {"plate_round_hole", 0.5}, {"lug", 0.4}, {"ring_100", 0.4}}) {
    SCOPED_TRACE(name);
    const auto r = S2::submap_2(read_corpus(name), SP::element_size(size));
    expect_valid_structured_mesh(r);
    expect_loops(r);
  }
  const auto square = S2::submap_2(read_corpus("plate_square_hole"), SP::element_size(0.5));
  EXPECT_EQ(square.mesh.number_of_quads(), 20u * 12u - 8u * 4u);
  EXPECT_EQ(square.quality.min, 1.0);
  EXPECT_EQ(square.boundary.loop_origin[1], (std::array<int, 2>{{6, 8}})); // (3, 4) at size 0.5
}

TEST(Holes, FramesWithOneAndSeveralRectangularHoles)
{
  const auto one = mesh(rectangle(0, 0, 10, 6, false), {rectangle(2, 2, 8, 4)}, 0.5);
  expect_valid_structured_mesh(one);
  expect_loops(one);
  EXPECT_EQ(one.quality.min, 1.0);
  const auto three = mesh(rectangle(0, 0, 14, 6, false), {rectangle(1, 1, 4, 5), rectangle(5, 2, 9, 4), rectangle(10, 1, 13, 3)}, 0.5);
  expect_valid_structured_mesh(three);
  expect_loops(three);
  EXPECT_EQ(three.quality.min, 1.0);
}

TEST(Holes, TwoHolesOfDifferentKinds)
{
  const auto r = mesh(rectangle(0, 0, 12, 6, false), {rectangle(1.5, 1.5, 4.5, 4.5), circle(8.5, 3, 1.5, 24)}, 0.4);
  expect_valid_structured_mesh(r);
  expect_loops(r);
  ASSERT_EQ(r.features.size(), 1u); // the round hole, a whole concave circle with 4 CORNERs
  EXPECT_TRUE(r.features[0].whole_loop);
  EXPECT_EQ(r.features[0].kind, S2::Feature_kind::FILLET);
}

TEST(Holes, SlotShapedHole)
{
  Polygon slot; // a stadium: two half circles joined by straight edges
  for(int j = 0; j <= 8; ++j) slot.push_back(Point(7 + std::cos(-CGAL_PI / 2 + CGAL_PI * j / 8), 3 + std::sin(-CGAL_PI / 2 + CGAL_PI * j / 8)));
  for(int j = 0; j <= 8; ++j) slot.push_back(Point(3 + std::cos(CGAL_PI / 2 + CGAL_PI * j / 8), 3 + std::sin(CGAL_PI / 2 + CGAL_PI * j / 8)));
  slot.reverse_orientation();
  const auto r = mesh(rectangle(0, 0, 10, 6, false), {slot}, 0.4);
  expect_valid_structured_mesh(r);
  expect_loops(r);
  EXPECT_EQ(r.features.size(), 2u);
}

TEST(Holes, HoleSizesFrom5To80PercentOfThePlate)
{
  for(double fraction : {0.05, 0.2, 0.4, 0.6, 0.8}) {
    SCOPED_TRACE(fraction);
    const double half = 5 * std::sqrt(fraction); // a square hole of `fraction` of the 10 x 10 plate's area
    for(bool round : {false, true}) {
      if(round && fraction > 0.6) continue; // a round hole of 80 % of a square does not fit in it
      const Polygon hole = round ? circle(5, 5, std::sqrt(100 * fraction / CGAL_PI), 32) : rectangle(5 - half, 5 - half, 5 + half, 5 + half);
      Polygon h = hole;
      if(round) h.reverse_orientation();
      const auto r = mesh(rectangle(0, 0, 10, 10, false), {h}, 0.4);
      expect_valid_structured_mesh(r);
      expect_loops(r);
    }
  }
}

TEST(Holes, GearWithABoreIsAnOGrid)
{
  Polygon gear; // 12 trapezoidal teeth on a disk, with a round bore
  const int teeth = 12;
  for(int t = 0; t < teeth; ++t) {
    const double a = 2 * CGAL_PI * t / teeth, w = 2 * CGAL_PI / teeth;
    for(const auto& [da, r] : std::vector<std::pair<double, double>>{{0.0, 4}, {0.3, 5}, {0.55, 5}, {0.85, 4}})
      gear.push_back(Point(r * std::cos(a + da * w), r * std::sin(a + da * w)));
  }
  Polygon bore = circle(0, 0, 1.5, 24);
  bore.reverse_orientation();
  // Its teeth turn the outer loop by 0 (two ENDs and two CORNERs each), like the bore: an O-grid
  // (beta 42 degrees), where a map with a logical hole needs 4 more quarter turns (beta 48).
  const auto r = mesh(gear, {bore}, 0.3);
  expect_valid_structured_mesh(r);
  expect_loops(r);
  expect_seamless_o_grid(r);
  EXPECT_NEAR(r.corners.max_deviation_deg, 42.06, 0.01);
  EXPECT_EQ(r.corners.alternative.rfind("logical holes: beta 47.9", 0), 0u) << r.corners.alternative;
}

TEST(Holes, AnnulusIsASeamlessOGrid)
{
  // ring_100 (concentric circles), an eccentric annulus, and the curved annulus of two circles.
  Polygon hole = circle(0.6, 0.3, 1.2, 24);
  hole.reverse_orientation();
  Polygon_with_holes eccentric(circle(0, 0, 3, 40));
  eccentric.add_hole(hole);
  for(const auto& [name, face, size] : std::vector<std::tuple<std::string, Polygon_with_holes, double>>{
        {"ring_100", read_corpus("ring_100"), 0.4}, {"eccentric", eccentric, 0.3}}) {
    SCOPED_TRACE(name);
    const auto r = mesh(face, size, S2::Embedding_choice::AUTOMATIC);
    expect_valid_structured_mesh(r);
    expect_loops(r);
    expect_seamless_o_grid(r);
    EXPECT_EQ(r.corners.corners, 0);
    for(const auto& f : r.features) EXPECT_TRUE(f.virtual_vertices.empty()); // round loops: no template corners
    // The same face as a map with a logical hole: 8 template corners, and a worse worst quad.
    const auto holes = mesh(face, size, S2::Embedding_choice::LOGICAL_HOLES);
    expect_valid_structured_mesh(holes);
    EXPECT_EQ(holes.corners.corners, 8);
    EXPECT_GT(r.quality.min, holes.quality.min + 0.2);
    EXPECT_EQ(r.corners.alternative.rfind("logical holes: beta 0.0 deg, sum 0.0 deg, 8 corners", 0), 0u) << r.corners.alternative;
  }
  S2::Curve_polygon_2<K> curved;
  S2::IO::read_curve_polygon_WKT_text("CURVEPOLYGON (CIRCULARSTRING (4 0, -4 0, 4 0), CIRCULARSTRING (2 0, -2 0, 2 0))", curved);
  const auto r = S2::submap_2(curved, SP::element_size(0.4));
  expect_valid_structured_mesh(r);
  expect_seamless_o_grid(r);
  EXPECT_GT(r.quality.min, 0.95);
}

TEST(Holes, FlangeIsAnOGridAroundItsBoreWithTheBoltHolesAsLogicalHoles)
{
  // A round flange (48-gon), a central bore (24-gon) and four bolt holes (12-gons): periodic
  // around the largest hole, each bolt hole a hole of the map inside the cylinder (four
  // template CORNERs each).
  Polygon_with_holes flange(circle(0, 0, 5, 48));
  Polygon bore = circle(0, 0, 1.5, 24);
  bore.reverse_orientation();
  flange.add_hole(bore);
  for(int b = 0; b < 4; ++b) {
    const double a = CGAL_PI / 4 + b * CGAL_PI / 2;
    Polygon bolt = circle(3.3 * std::cos(a), 3.3 * std::sin(a), 0.45, 12);
    bolt.reverse_orientation();
    flange.add_hole(bolt);
  }
  const auto r = mesh(flange, 0.25, S2::Embedding_choice::AUTOMATIC);
  expect_valid_structured_mesh(r);
  EXPECT_EQ(r.boundary.embedding, S2::Map_embedding::O_GRID) << (r.warnings.empty() ? r.corners.alternative : r.warnings[0]);
  EXPECT_EQ(r.boundary.o_grid_hole, 1u);
  ASSERT_EQ(r.mesh.boundary_loops.size(), 6u);
  for(std::size_t l = 0; l < r.boundary.number_of_loops(); ++l) {
    int sum = 0;
    for(std::size_t v = r.boundary.loop_begin[l]; v < r.boundary.loop_begin[l + 1]; ++v) sum += r.boundary.vertices[v].type;
    EXPECT_EQ(sum, l <= 1 ? 0 : -4) << "loop " << l;
  }
  std::set<std::pair<double, double>> places;
  for(const auto& p : r.mesh.points) places.emplace(p.x(), p.y());
  EXPECT_EQ(places.size(), r.mesh.number_of_nodes()); // no seam
}

TEST(Holes, HolesCloserThanTheSizeAreKeptApartInLogicalSpace)
{
  // Two square holes one above the other, 0.1 apart at size 0.5, with the same x range: the
  // top side of one and the bottom side of the other start and end at the same i, so no
  // vertex lies strictly inside the other's edge; touching counts, and they stay one interval apart.
  const auto r = mesh(rectangle(0, 0, 6, 4, false), {rectangle(2, 1, 4, 1.9), rectangle(2, 2, 4, 3)}, 0.5);
  expect_valid_structured_mesh(r);
  expect_loops(r);
  const auto k_range = [&](std::size_t l) {
    int lo = INT_MAX, hi = INT_MIN;
    for(std::size_t v = r.boundary.loop_begin[l]; v < r.boundary.loop_begin[l + 1]; ++v) {
      lo = std::min(lo, r.boundary.edges[v].logical_source[1]);
      hi = std::max(hi, r.boundary.edges[v].logical_source[1]);
    }
    return std::make_pair(lo, hi);
  };
  EXPECT_GE(k_range(2).first - k_range(1).second, 1); // the upper hole starts a row above the lower one's top
  EXPECT_GT(r.intervals.embedding_constraints, 0);
}

TEST(Holes, EmbeddingChosenByTheCornerObjective)
{
  // A square plate with a round hole: a logical hole (beta 0), not an O-grid, whose square
  // corners would have to be SIDE or pair up as END and CORNER.
  const auto plate = mesh(read_corpus("plate_round_hole"), 0.5, S2::Embedding_choice::AUTOMATIC);
  EXPECT_EQ(plate.boundary.embedding, S2::Map_embedding::LOGICAL_HOLES);
  EXPECT_NEAR(plate.corners.max_deviation_deg, 0.0, 1e-9);
  EXPECT_EQ(plate.corners.alternative.rfind("O-grid: beta 90.0 deg", 0), 0u) << plate.corners.alternative;
  // Forced, the O-grid meshes too: an honest alternative, scored as the report says.
  const auto forced = mesh(read_corpus("plate_round_hole"), 0.5, S2::Embedding_choice::O_GRID);
  expect_valid_structured_mesh(forced);
  expect_seamless_o_grid(forced);
  EXPECT_NEAR(forced.corners.max_deviation_deg, 90.0, 1e-9);
  // Only a face with a hole has an O-grid.
  try {
    mesh(rectangle(0, 0, 10, 4, false), {}, 0.5, S2::Embedding_choice::O_GRID);
    FAIL() << "an O-grid without a hole";
  } catch(const S2::Not_submappable& e) {
    EXPECT_STREQ(e.what(), "an O-grid needs a face with a hole; this one has none");
  }
}
