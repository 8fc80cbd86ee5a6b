// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1: angles decided on the input points, Eq. 1 types with their ties, Eqs. 6-8.
#include "test_support.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

using namespace submap_test;

namespace {

constexpr int E = 1, S = 0, C = -1, R = -2;

std::vector<int> angle_types(const Polygon_with_holes& p)
{
  std::vector<int> t;
  const Boundary b = classified(p);
  for(const auto& v : b.vertices) t.push_back(v.angle_type);
  return t;
}

const S2::Boundary_vertex_2<K>& vertex(const Boundary& b, std::size_t input_index)
{
  for(const auto& v : b.vertices) if(v.input_index == input_index) return v;
  throw std::logic_error("no such vertex");
}

} // namespace

TEST(ClassifyVertices, RectilinearLetters)
{
  EXPECT_EQ(angle_types(read_corpus("letter_E")), (std::vector<int>{E, E, E, C, C, E, E, C, C, E, E, E}));
  EXPECT_EQ(angle_types(read_corpus("letter_F")), (std::vector<int>{E, E, C, E, E, C, C, E, E, E}));
  EXPECT_EQ(angle_types(read_corpus("letter_L")), (std::vector<int>{E, E, E, C, E, E}));
  EXPECT_EQ(angle_types(read_corpus("letter_U")), (std::vector<int>{E, E, E, E, C, C, E, E}));
  EXPECT_EQ(angle_types(read_corpus("stair4")), (std::vector<int>{E, E, E, C, E, C, E, C, E, E}));
}

TEST(ClassifyVertices, AnglesOfNonRectilinearShapes)
{
  const Boundary hex = classified(read_corpus("hexagon"));
  for(const auto& v : hex.vertices) { EXPECT_NEAR(v.angle_deg, 120.0, 1e-9); EXPECT_EQ(v.angle_type, E); }
  const Boundary trap = classified(read_corpus("trapezoid"));
  EXPECT_NEAR(vertex(trap, 0).angle_deg, 60.255, 1e-3);
  EXPECT_NEAR(vertex(trap, 2).angle_deg, 119.745, 1e-3);
}

TEST(ClassifyVertices, TiesGoTowardTheLessSingularType)
{
  // exactly 135 degrees at vertex 2: SIDE, not END
  const Boundary b135 = classified(Polygon_with_holes(polygon({{0, 0}, {2, 0}, {2, 1}, {1, 2}, {0, 2}})));
  EXPECT_EQ(vertex(b135, 2).angle_deg, 135.0);
  EXPECT_EQ(vertex(b135, 2).angle_type, S);
  // exactly 225 degrees at vertex 3: SIDE, not CORNER
  const Boundary b225 = classified(Polygon_with_holes(polygon({{0, 0}, {4, 0}, {4, 4}, {2, 2}, {0, 2}})));
  EXPECT_EQ(vertex(b225, 3).angle_deg, 225.0);
  EXPECT_EQ(vertex(b225, 3).angle_type, S);
  // exactly 315 degrees at vertex 3: CORNER, not REVERSAL
  const Boundary b315 = classified(Polygon_with_holes(polygon({{0, 0}, {4, 0}, {4, 4}, {2, 2}, {2, 4}, {0, 4}})));
  EXPECT_EQ(vertex(b315, 3).angle_deg, 315.0);
  EXPECT_EQ(vertex(b315, 3).angle_type, C);
  // a hair off the tie, the exact predicate decides the side
  const Boundary below = classified(Polygon_with_holes(polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1.999999999999}, {0, 1.999999999999}})));
  EXPECT_EQ(vertex(below, 2).angle_type, E);
}

TEST(ClassifyVertices, DegenerateAnglesAreDecidedExactly)
{
  const Boundary flat = classified(Polygon_with_holes(polygon({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}})));
  EXPECT_EQ(vertex(flat, 1).angle_deg, 180.0);
  EXPECT_EQ(vertex(flat, 1).angle_type, S);
  EXPECT_EQ(vertex(flat, 1).max_type, S);
  const Boundary convex = classified(Polygon_with_holes(polygon({{0, 0}, {1, -1e-9}, {2, 0}, {2, 1}, {0, 1}})));
  EXPECT_LT(vertex(convex, 1).angle_deg, 180.0);
  EXPECT_GT(vertex(convex, 1).angle_deg, 179.9999);
  const Boundary reflex = classified(Polygon_with_holes(polygon({{0, 0}, {1, 1e-9}, {2, 0}, {2, 1}, {0, 1}})));
  EXPECT_GT(vertex(reflex, 1).angle_deg, 180.0);
  EXPECT_LT(vertex(reflex, 1).angle_deg, 180.0001);
  EXPECT_EQ(vertex(reflex, 1).angle_type, S);
  // 360 - epsilon: a hair-thin slot; Eq. 7 rules out SIDE
  const Boundary slot = classified(Polygon_with_holes(polygon({{0, 0}, {4, 0}, {4, 4}, {2.000001, 4}, {2, 1}, {1.999999, 4}, {0, 4}})));
  EXPECT_GT(vertex(slot, 4).angle_deg, 359.9999);
  EXPECT_EQ(vertex(slot, 4).angle_type, R);
  EXPECT_EQ(vertex(slot, 4).max_type, C);
  // a near-0 spike is an END (Eq. 1 clamped)
  const Boundary spike = classified(Polygon_with_holes(polygon({{0, 0}, {1, 0}, {1000, 0.001}, {0, 1}})));
  EXPECT_LT(vertex(spike, 2).angle_deg, 0.06);
  EXPECT_EQ(vertex(spike, 2).angle_type, E);
}

TEST(ClassifyVertices, EpsilonBoundsAdmissibleTypes)
{
  const Polygon_with_holes p(polygon({{0, 0}, {10, 0}, {10, 1}, {5, 1.5}, {0, 1}})); // vertex 3 at ~168.6 deg
  EXPECT_EQ(vertex(classified(p), 3).max_type, E);
  EXPECT_EQ(vertex(classified(p, SP::epsilon(20)), 3).max_type, S);
  EXPECT_EQ(vertex(classified(p, SP::epsilon(20)), 3).min_type, R);
}

TEST(ClassifyVertices, UserFixedTypes)
{
  S2::Fixed_vertex_types fixed{{{0, 2}, S2::Vertex_type::CORNER}};
  const Boundary b = classified(read_corpus("rect"), SP::fixed_vertex_types(fixed));
  EXPECT_TRUE(vertex(b, 2).user_fixed);
  EXPECT_EQ(vertex(b, 2).min_type, C);
  EXPECT_EQ(vertex(b, 2).max_type, C);
  fixed[{0, 9}] = S2::Vertex_type::SIDE;
  try {
    classified(read_corpus("rect"), SP::fixed_vertex_types(fixed));
    FAIL();
  } catch(const S2::Invalid_input& e) {
    EXPECT_EQ(std::string(e.what()), "fixed vertex type: ring 0 has no vertex 9");
  }
}

TEST(ClassifyVertices, ThresholdsAreACustomizationPoint)
{
  // The hexagon's 120-degree vertices are END by Eq. 1; with END below 100 degrees, SIDE.
  const Boundary paper = classified(read_corpus("hexagon"));
  const Boundary moved = classified(read_corpus("hexagon"), SP::vertex_classifier(S2::Threshold_classifier(100, 225, 315)));
  for(std::size_t v = 0; v < 6; ++v) {
    EXPECT_EQ(vertex(paper, v).angle_type, E);
    EXPECT_EQ(vertex(moved, v).angle_type, S);
    EXPECT_EQ(vertex(moved, v).max_type, E); // the admissible types stay the paper's
  }
  try {
    S2::Threshold_classifier(135, 100, 315);
    FAIL();
  } catch(const S2::Invalid_input& e) {
    EXPECT_EQ(std::string(e.what()), "the vertex type thresholds must increase within (0, 360) degrees, got 135, 100 and 315");
  }
  // A user's classifier whose range is empty is refused, naming the vertex.
  struct Empty_range : S2::Angle_rule_classifier
  {
    std::pair<int, int> admissible_types(double, int, double) const { return {1, 0}; }
  };
  try {
    classified(read_corpus("rect"), SP::vertex_classifier(Empty_range()));
    FAIL();
  } catch(const S2::Invalid_input& e) {
    EXPECT_EQ(std::string(e.what()), "the vertex classifier gave vertex 0 of ring 0 the type 1 and the admissible types 1 to 0; "
                                     "types run from -2 (REVERSAL) to 1 (END)");
  }
}

TEST(ClassifyVertices, GenericOverTheKernel)
{
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  CGAL::Polygon_2<EK> p;
  for(const auto& [x, y] : std::vector<std::pair<int, int>>{{0, 0}, {4, 0}, {4, 4}, {2, 2}, {2, 4}, {0, 4}}) p.push_back(EK::Point_2(x, y));
  std::vector<std::string> warnings;
  auto b = S2::validate_polygon(p, warnings);
  S2::classify_vertices(b);
  std::vector<int> t;
  for(const auto& v : b.vertices) t.push_back(v.angle_type);
  EXPECT_EQ(t, (std::vector<int>{E, E, E, C, E, E}));
}
