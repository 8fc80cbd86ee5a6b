// SPDX-License-Identifier: GPL-3.0-or-later
// Multiply-connected faces: every stage over several loops, each hole a hole of the logical map.
#include "test_support.h"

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

S2::Submap_result_2<K> mesh(const Polygon& outer, const std::vector<Polygon>& holes, double size)
{
  Polygon_with_holes p(outer);
  for(const auto& h : holes) p.add_hole(h);
  S2::Submap_parameters params;
  params.size = size;
  return S2::submap_2(p, params);
}

void expect_loops(const S2::Submap_result_2<K>& r)
{
  ASSERT_EQ(r.mesh.boundary_loops.size(), r.boundary.number_of_loops()); // each hole a boundary loop of the mesh
  for(std::size_t l = 0; l < r.boundary.number_of_loops(); ++l) {
    int sum = 0;
    for(std::size_t v = r.boundary.loop_begin[l]; v < r.boundary.loop_begin[l + 1]; ++v) sum += r.boundary.vertices[v].type;
    EXPECT_EQ(sum, l == 0 ? 4 : -4) << "loop " << l;
  }
}

} // namespace

TEST(Holes, PublicCorpusCases)
{
  for(const auto& [name, size] : std::vector<std::pair<const char*, double>>{
        {"plate_square_hole", 0.5}, {"plate_round_hole", 0.5}, {"lug", 0.4}, {"ring_100", 0.4}}) {
    SCOPED_TRACE(name);
    const auto r = S2::submap_2(read_corpus(name), [&] { S2::Submap_parameters p; p.size = size; return p; }());
    expect_valid_structured_mesh(r);
    expect_loops(r);
  }
  const auto square = S2::submap_2(read_corpus("plate_square_hole"), [] { S2::Submap_parameters p; p.size = 0.5; return p; }());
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

TEST(Holes, GearWithABoreMeshesOrSaysWhy)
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
  try {
    const auto r = mesh(gear, {bore}, 0.3);
    expect_valid_structured_mesh(r);
    expect_loops(r);
  } catch(const S2::Not_submappable& e) {
    EXPECT_FALSE(std::string(e.what()).empty());
  }
}
