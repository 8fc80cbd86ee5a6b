// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 3: the corner MIP against brute force, the baselines, and the paper's Fig. 9.
#include "test_support.h"

#include <random>

using namespace submap_test;

namespace {

constexpr int E = 1, S = 0, C = -1, R = -2;

S2::Corner_assignment_report corners(Boundary& b, S2::Corner_classifier c = S2::Corner_classifier::OPTIMAL)
{
  return S2::assign_corners<MIP>(b, SP::classifier(c));
}

// Exhaustive optimum: (min beta, then min sum of deviations) over all admissible assignments
// for which `allowed` holds.
template <class Allowed>
std::pair<double, double> brute_force(const Boundary& b, bool restricted, Allowed allowed)
{
  const std::size_t n = b.vertices.size();
  std::vector<int> lo(n), hi(n), a(n);
  for(std::size_t i = 0; i < n; ++i) {
    lo[i] = b.vertices[i].min_type; hi[i] = b.vertices[i].max_type;
    if(restricted) { lo[i] = std::max(lo[i], b.vertices[i].angle_type - 1); hi[i] = std::min(hi[i], b.vertices[i].angle_type + 1); }
    a[i] = lo[i];
  }
  std::pair<double, double> best{1e300, 1e300};
  while(true) {
    int sum = 0;
    double beta = 0, total = 0;
    for(std::size_t i = 0; i < n; ++i) {
      sum += a[i];
      const double d = S2::angle_deviation_deg(b.vertices[i].angle_deg, a[i]);
      beta = std::max(beta, d);
      total += d;
    }
    if(sum == b.required_type_sum() && allowed(a) && (beta < best.first - 1e-9 || (beta < best.first + 1e-9 && total < best.second)))
      best = {beta, total};
    std::size_t i = 0;
    while(i < n && a[i] == hi[i]) { a[i] = lo[i]; ++i; }
    if(i == n) break;
    ++a[i];
  }
  return best;
}

std::pair<double, double> brute_force(const Boundary& b, bool restricted)
{
  return brute_force(b, restricted, [](const std::vector<int>&) { return true; });
}

// A random star-shaped polygon: sorted random directions, random radii.
Polygon random_polygon(std::mt19937& rng, int n)
{
  std::uniform_real_distribution<double> angle(0, 2 * CGAL_PI), radius(0.3, 1.0);
  std::vector<double> a(n);
  for(double& x : a) x = angle(rng);
  std::sort(a.begin(), a.end());
  Polygon p;
  for(double t : a) { const double r = radius(rng); p.push_back(Point(r * std::cos(t), r * std::sin(t))); }
  return p;
}

} // namespace

TEST(AssignCorners, OptimalAgainstBruteForceOnRandomPolygons)
{
  std::mt19937 rng(12345);
  int checked = 0, infeasible = 0;
  for(int trial = 0; trial < 300; ++trial) {
    const Polygon p = random_polygon(rng, 4 + trial % 6);
    if(!p.is_simple()) continue;
    for(bool restricted : {false, true}) {
      Boundary b = classified(Polygon_with_holes(p));
      const auto expected = brute_force(b, restricted);
      const auto classifier = restricted ? S2::Corner_classifier::RESTRICTED : S2::Corner_classifier::OPTIMAL;
      if(expected.first > 1e299) {
        EXPECT_THROW(corners(b, classifier), S2::Not_submappable);
        ++infeasible;
        continue;
      }
      const auto report = corners(b, classifier);
      EXPECT_NEAR(report.max_deviation_deg, expected.first, 1e-6) << "trial " << trial;
      EXPECT_NEAR(report.sum_deviation_deg, expected.second, 1e-6) << "trial " << trial;
      int sum = 0;
      for(const auto& v : b.vertices) {
        sum += v.type;
        EXPECT_GE(v.type, v.min_type);
        EXPECT_LE(v.type, v.max_type);
      }
      EXPECT_EQ(sum, 4);
      ++checked;
    }
  }
  EXPECT_GT(checked, 400);
  EXPECT_GT(infeasible, 0); // the restricted program fails on some of them
}

TEST(AssignCorners, BlamedVerticesExcludeEveryAssignmentThatAgreesOnThem)
{
  // An assignment that did not mesh, with the vertices its failure is put down to: the next
  // is the best of those that change a type there, by brute force.
  std::mt19937 rng(777);
  int checked = 0;
  for(int trial = 0; trial < 200; ++trial) {
    const Polygon p = random_polygon(rng, 5 + trial % 5);
    if(!p.is_simple()) continue;
    Boundary b = classified(Polygon_with_holes(p));
    if(brute_force(b, false).first > 1e299) continue;
    Boundary first = b;
    corners(first);
    S2::Corner_assignment failed = S2::corner_assignment_of(first);
    failed.blamed.assign(b.vertices.size(), 0);
    for(std::size_t i = 0; i < b.vertices.size(); i += 2) failed.blamed[i] = 1;
    const auto changes_a_blamed_type = [&](const std::vector<int>& a) {
      for(std::size_t i = 0; i < a.size(); ++i)
        if(failed.blamed[i] && a[i] != failed.types[i]) return true;
      return false;
    };
    const auto expected = brute_force(b, false, changes_a_blamed_type);
    const auto assign = [&] { return S2::internal::assign_corners<MIP>(b, S2::internal::Options(), {failed}, S2::Submap_traits_2<K>()); };
    if(expected.first > 1e299) {
      EXPECT_THROW(assign(), S2::Not_submappable) << "trial " << trial;
      continue;
    }
    const auto report = assign();
    EXPECT_TRUE(changes_a_blamed_type(types(b))) << "trial " << trial;
    EXPECT_NEAR(report.max_deviation_deg, expected.first, 1e-6) << "trial " << trial;
    EXPECT_NEAR(report.sum_deviation_deg, expected.second, 1e-6) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(AssignCorners, RectilinearLettersKeepTheirAngleTypes)
{
  for(const char* name : {"letter_E", "letter_F", "letter_L", "letter_U", "stair4"}) {
    Boundary b = classified(read_corpus(name));
    const auto report = corners(b);
    EXPECT_EQ(report.max_deviation_deg, 0.0) << name;
    for(const auto& v : b.vertices) EXPECT_EQ(v.type, v.angle_type) << name;
  }
  Boundary e = classified(read_corpus("letter_E"));
  corners(e);
  EXPECT_EQ(types(e), (std::vector<int>{E, E, E, C, C, E, E, C, C, E, E, E}));
}

TEST(AssignCorners, NonRightAngles)
{
  Boundary hex = classified(read_corpus("hexagon"));
  EXPECT_NEAR(corners(hex).max_deviation_deg, 60.0, 1e-9);
  const std::vector<int> t = types(hex);
  EXPECT_EQ(std::count(t.begin(), t.end(), E), 4);
  EXPECT_EQ(std::count(t.begin(), t.end(), S), 2);

  Boundary trap = classified(read_corpus("trapezoid"));
  EXPECT_NEAR(corners(trap).max_deviation_deg, 29.745, 1e-3);
  EXPECT_EQ(types(trap), (std::vector<int>{E, E, E, E}));

  // Fig. 4-like skewed L: the reflex vertex stays a CORNER, the others END
  Boundary skewed = classified(read_corpus("skewed_L"));
  corners(skewed);
  EXPECT_EQ(types(skewed), (std::vector<int>{E, E, E, C, E, E}));
}

TEST(AssignCorners, AngleOnlyFailsWhenTheSumIsWrong)
{
  Boundary hex = classified(read_corpus("hexagon"));
  try {
    corners(hex, S2::Corner_classifier::ANGLE);
    FAIL();
  } catch(const S2::Not_submappable& e) {
    EXPECT_EQ(std::string(e.what()), "corner assignment (angle): the angle-based vertex types sum to 6, but a face with 0 hole(s) "
                                     "needs 4; the optimal classifier (--classifier optimal) can repair this");
  }
  Boundary l = classified(read_corpus("letter_L"));
  const auto angle = corners(l, S2::Corner_classifier::ANGLE);
  EXPECT_EQ(angle.status, S2::Corner_status::ANGLE_BASED_TYPES);
  EXPECT_EQ(S2::status_text(angle), "angle-based types are valid");
}

TEST(AssignCorners, TriangleIsInfeasibleWithAnExplanation)
{
  Boundary b = classified(read_corpus("triangle"));
  try {
    corners(b);
    FAIL();
  } catch(const S2::Not_submappable& e) {
    EXPECT_NE(std::string(e.what()).find("can sum to at most 3 over 3 vertices, but a face with 0 hole(s) needs 4"), std::string::npos);
  }
}

// The paper's Fig. 9: a slot tip classified REVERSAL, the rest of the turning spread over
// vertices within eps of 180 degrees (which cannot become END). The types sum to 2; only
// turning the tip into a SIDE (a change of two) makes the face submappable.
TEST(AssignCorners, Figure9RestrictedFailsOptimalSucceeds)
{
  Polygon p;
  p.push_back(Point(0, 0)); p.push_back(Point(10, 0)); p.push_back(Point(10, 6));
  // right mouth: a rounded turn of 80 degrees in 10 steps of 8 degrees (172 > 180 - eps)
  const double wall = 10 * CGAL_PI / 180; // the slot walls lean 10 degrees off vertical
  const double r = 1.0;
  const double cx = 5.6 + r, cy = 6 - r; // centre of the right rounding, tangent to the top edge
  for(int k = 0; k <= 10; ++k) {
    const double t = CGAL_PI / 2 + k * (CGAL_PI / 2 - wall) / 10; // from straight up to the wall normal
    p.push_back(Point(cx + r * std::cos(t), cy + r * std::sin(t)));
  }
  p.push_back(Point(5, 1)); // the slot tip, 340 degrees
  for(int k = 10; k >= 0; --k) {
    const double t = CGAL_PI / 2 - k * (CGAL_PI / 2 - wall) / 10;
    p.push_back(Point(10 - cx + r * std::cos(t), cy + r * std::sin(t)));
  }
  p.push_back(Point(0, 6));
  ASSERT_TRUE(p.is_simple());

  Boundary b = classified(Polygon_with_holes(p));
  std::size_t tip = 0;
  for(std::size_t i = 0; i < b.vertices.size(); ++i) if(b.vertices[i].point == Point(5, 1)) tip = i;
  ASSERT_EQ(b.vertices[tip].angle_type, R);
  int angle_sum = 0;
  for(const auto& v : b.vertices) angle_sum += v.angle_type;
  EXPECT_EQ(angle_sum, 2);

  Boundary restricted = b;
  try {
    corners(restricted, S2::Corner_classifier::RESTRICTED);
    FAIL() << "the restricted program should be infeasible";
  } catch(const S2::Not_submappable& e) {
    EXPECT_NE(std::string(e.what()).find("types within one of the angle-based type can sum to at most 3"), std::string::npos) << e.what();
  }
  corners(b);
  EXPECT_EQ(b.vertices[tip].type, S);
  int sum = 0;
  for(const auto& v : b.vertices) sum += v.type;
  EXPECT_EQ(sum, 4);
}

TEST(AssignCorners, ReversalAtAThinNotch)
{
  Boundary b = classified(read_corpus("v_notch_20"));
  corners(b);
  EXPECT_EQ(types(b), (std::vector<int>{E, E, E, E, R, E, E}));
  // a wider notch (angle types sum to 3): one mouth becomes END, deviating 50 degrees
  Boundary w = classified(read_corpus("v_notch_50"));
  const auto report = corners(w);
  EXPECT_NEAR(report.max_deviation_deg, 50.0, 1e-9);
}

TEST(AssignCorners, UserFixedTypeIsHonoured)
{
  Boundary b = classified(read_corpus("hexagon"), SP::fixed_vertex_types(S2::Fixed_vertex_types{{{0, 0}, S2::Vertex_type::SIDE}}));
  S2::assign_corners<MIP>(b);
  EXPECT_EQ(types_by_input_index(b).at(0), S);
  // Then 5 ENDs can reach only 4.
  Boundary c = classified(read_corpus("hexagon"), SP::fixed_vertex_types(S2::Fixed_vertex_types{{{0, 0}, S2::Vertex_type::CORNER}}));
  const auto report = S2::assign_corners<MIP>(c);
  EXPECT_EQ(types_by_input_index(c).at(0), C);
  EXPECT_NEAR(report.max_deviation_deg, 150.0, 1e-9); // the CORNER at 120 deg: |120 - 270|
}
