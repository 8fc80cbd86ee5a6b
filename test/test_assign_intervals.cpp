// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 4a-4c: logical directions, the interval MIP with its embedding constraints, nodes.
#include "test_support.h"

#include <random>

using namespace submap_test;

namespace {

using D = S2::Logical_direction;

template <class NamedParameters = SP::Default_named_parameters>
Boundary parameterized(const Polygon_with_holes& p, const NamedParameters& np = SP::default_values())
{
  Boundary b = classified(p, np);
  S2::assign_corners<MIP>(b, np);
  S2::parameterize_sides(b);
  return b;
}

void expect_closed(const Boundary& b)
{
  int di = 0, dk = 0;
  for(const auto& e : b.edges) {
    const auto s = S2::logical_step(e.direction);
    di += s[0] * e.intervals;
    dk += s[1] * e.intervals;
    EXPECT_GE(e.intervals, 1);
  }
  EXPECT_EQ(di, 0);
  EXPECT_EQ(dk, 0);
}

// A comb: a back of height `base`, `teeth` teeth of height `tooth` and width 1, gaps of 1.
Polygon comb(int teeth, double base, double tooth)
{
  const double width = 2.0 * teeth - 1, top = base + tooth;
  Polygon p;
  p.push_back(Point(0, 0));
  p.push_back(Point(width, 0));
  for(int t = teeth - 1; t >= 0; --t) {
    p.push_back(Point(2.0 * t + 1, top));
    p.push_back(Point(2.0 * t, top));
    if(t > 0) { p.push_back(Point(2.0 * t, base)); p.push_back(Point(2.0 * t - 1, base)); }
  }
  return p;
}

} // namespace

TEST(ParameterizeSides, LetterL)
{
  Boundary b = parameterized(read_corpus("letter_L"));
  std::vector<D> d;
  for(const auto& e : b.edges) d.push_back(e.direction);
  EXPECT_EQ(d, (std::vector<D>{D::PLUS_I, D::PLUS_K, D::MINUS_I, D::PLUS_K, D::MINUS_I, D::MINUS_K}));
  EXPECT_EQ(S2::parameterize_sides(b), 6u);
}

TEST(ParameterizeSides, SideVerticesJoinEdgesIntoOneSide)
{
  Boundary b = parameterized(Polygon_with_holes(polygon({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}})));
  EXPECT_EQ(S2::parameterize_sides(b), 4u);
  EXPECT_EQ(b.edges[0].side, b.edges[1].side);
  EXPECT_EQ(b.edges[0].direction, b.edges[1].direction);
}

TEST(AssignIntervals, GoalsAreMetWhenCompatible)
{
  const auto params = SP::element_size(0.5);
  Boundary b = parameterized(read_corpus("letter_E"), params);
  const auto report = S2::assign_intervals<MIP>(b, params);
  expect_closed(b);
  EXPECT_EQ(report.max_relative_deviation, 0.0);
  for(const auto& e : b.edges) EXPECT_EQ(e.intervals, static_cast<int>(std::lround(e.length / 0.5)));
  EXPECT_EQ(report.embedding_constraints, 0);
}

TEST(AssignIntervals, OppositeSidesMatchOnATrapezoid)
{
  const auto params = SP::element_size(0.4);
  Boundary b = parameterized(read_corpus("trapezoid"), params);
  S2::assign_intervals<MIP>(b, params);
  expect_closed(b);
  EXPECT_EQ(b.edges[0].intervals, b.edges[2].intervals); // bottom 8, top 4: a compromise
  EXPECT_EQ(b.edges[1].intervals, b.edges[3].intervals);
  EXPECT_GT(b.edges[0].intervals, 10);
  EXPECT_LT(b.edges[0].intervals, 20);
}

TEST(AssignIntervals, FixedIntervalsAreHonoured)
{
  const auto params = SP::element_size(0.5).fixed_intervals(S2::Fixed_intervals{{{0, 0}, 7}});
  Boundary b = parameterized(read_corpus("rect"), params);
  S2::assign_intervals<MIP>(b, params);
  EXPECT_EQ(b.edges[0].intervals, 7);
  EXPECT_EQ(b.edges[2].intervals, 7);
  EXPECT_TRUE(b.edges[0].user_fixed);

  const auto opposite = SP::element_size(0.5).fixed_intervals(S2::Fixed_intervals{{{0, 0}, 7}, {{0, 2}, 5}}); // cannot close
  Boundary c = parameterized(read_corpus("rect"), opposite);
  try {
    S2::assign_intervals<MIP>(c, opposite);
    FAIL();
  } catch(const S2::Not_submappable& e) {
    EXPECT_EQ(std::string(e.what()).rfind("interval assignment is infeasible: no positive interval counts make opposite sides match with the fixed intervals", 0), 0u) << e.what();
  }
  const auto zero = SP::element_size(0.5).fixed_intervals(S2::Fixed_intervals{{{0, 1}, 0}});
  Boundary d = parameterized(read_corpus("rect"), zero);
  EXPECT_THROW(S2::assign_intervals<MIP>(d, zero), S2::Invalid_input);
}

TEST(AssignIntervals, CombTeethDoNotGoThroughTheBack)
{
  // Teeth 4.8 long on a back 0.2 thick, size 1: by goals alone, each tooth gets 5 intervals up
  // and 5 down, which puts the gaps on the back's bottom edge (logical overlap).
  const auto params = SP::element_size(1.0);
  const Polygon p = comb(4, 0.2, 4.8);
  ASSERT_TRUE(p.is_simple());
  Boundary b = parameterized(Polygon_with_holes(p), params);
  const auto report = S2::assign_intervals<MIP>(b, params);
  expect_closed(b);
  EXPECT_GT(report.embedding_constraints, 0);
  EXPECT_GT(report.rounds, 1);
  for(std::size_t v = 0; v < b.vertices.size(); ++v)
    if(b.vertices[v].point.y() == 0.2) { EXPECT_GE(b.edges[v].logical_source[1], 1) << "gap vertex " << v; }
  const auto r = S2::submap_2(Polygon_with_holes(p), params);
  expect_valid_structured_mesh(r);
}

TEST(DiscretizeBoundary, NodesByArcLengthWithEveryVertex)
{
  const auto params = SP::element_size(0.5);
  Boundary b = parameterized(read_corpus("letter_L"), params);
  S2::assign_intervals<MIP>(b, params);
  const auto loops = S2::discretize_boundary(b);
  ASSERT_EQ(loops.size(), 1u);
  int total = 0;
  for(const auto& e : b.edges) total += e.intervals;
  ASSERT_EQ(static_cast<int>(loops[0].size()), total);
  int vertices = 0;
  for(std::size_t s = 0; s < loops[0].size(); ++s) {
    const auto& n = loops[0][s];
    const auto& m = loops[0][(s + 1) % loops[0].size()];
    EXPECT_EQ(std::abs(n.logical[0] - m.logical[0]) + std::abs(n.logical[1] - m.logical[1]), 1);
    EXPECT_NEAR(std::sqrt(CGAL::to_double(CGAL::squared_distance(n.point, m.point))), 0.5, 1e-12);
    if(n.vertex >= 0) { ++vertices; EXPECT_EQ(n.point, b.vertices[n.vertex].point); }
  }
  EXPECT_EQ(vertices, 6);
}

TEST(AssignIntervals, WhatFacesAcrossTheExteriorStaysOutside)
{
  // A U whose right prong has a vertex at mid-height on its inner wall. Put on the logical line
  // of the left prong's inner wall, that vertex sees the wall across the slot: the exterior
  // separation keeps it at least one interval outside; the face-side one does not apply.
  const Polygon p = polygon({{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1.5}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  Boundary b = parameterized(Polygon_with_holes(p));
  const auto at = [&](double x, double y) {
    for(std::size_t v = 0; v < b.vertices.size(); ++v)
      if(b.vertices[v].point == Point(x, y)) return v;
    ADD_FAILURE() << "no vertex at " << x << ", " << y;
    return std::size_t(0);
  };
  const std::size_t middle = at(2, 1.5), wall = at(1, 1); // the wall: the edge from (1, 1) to (1, 2)
  for(std::size_t e = 0; e < b.edges.size(); ++e)
    b.edges[e].intervals = int(std::lround(2 * std::sqrt(CGAL::squared_distance(b.vertices[e].point, b.vertices[b.next(e)].point))));
  b.loop_origin = {{{0, 0}}};
  auto ik = S2::internal::logical_coordinates(b); // the drawing, two intervals a unit
  const int across = S2::logical_step(b.edges[wall].direction)[0] != 0 ? 1 : 0;
  const auto holds = [&](const S2::internal::Separation& s) { return ik[s.a][s.axis] - ik[s.b][s.axis] >= 1; };
  const auto separation = [&](const std::vector<S2::internal::Embedding_constraint>& found) {
    for(const auto& c : found) {
      const auto& s = c.alternatives.front();
      if(s.axis == across && ((s.a == middle && s.b == wall) || (s.a == wall && s.b == middle))) return std::optional(s);
    }
    return std::optional<S2::internal::Separation>();
  };
  EXPECT_FALSE(separation(S2::internal::find_overlaps(b, ik, 0, S2::Submap_traits_2<K>(), S2::internal::Edge_side::EXTERIOR)));
  const auto drawn = ik;
  for(std::size_t v : {at(2, 2), middle, at(2, 1)}) ik[v][across] = ik[wall][across]; // the slot closed
  const auto found = separation(S2::internal::find_overlaps(b, ik, 0, S2::Submap_traits_2<K>(), S2::internal::Edge_side::EXTERIOR));
  ASSERT_TRUE(found);
  EXPECT_FALSE(holds(*found));
  ik = drawn;
  EXPECT_TRUE(holds(*found)); // the drawing meets it
  ik[middle][across] = ik[wall][across];
  EXPECT_FALSE(separation(S2::internal::find_overlaps(b, ik, 0, S2::Submap_traits_2<K>())));
}

TEST(AssignIntervals, ConstraintsFoundAtAFinerSizeWhereTheGivenOneFindsNone)
{
  // FreeSerif's "L" at em/50: its serifs and the sampled curves into them are one interval
  // thick, and parting what overlaps "across" at that size leaves no solution; at half the size
  // the overlaps are the drawing's own, and an embedding there guides the choices back here.
  const auto params = SP::element_size(20);
  Boundary b = parameterized(read_corpus("../real/free_serif_L"), params);
  const auto report = S2::assign_intervals<MIP>(b, params);
  EXPECT_EQ(report.status, S2::Interval_status::OPTIMAL_FROM_FINER_SIZE);
  EXPECT_EQ(report.finer_size_factor, 2);
  EXPECT_EQ(S2::status_text(report), "optimal, embedding constraints found at 1/2 of the size");
  expect_closed(b);
  EXPECT_FALSE(S2::internal::embedding_overlap(b, S2::internal::logical_coordinates(b), 0));
  for(const auto& e : b.edges) EXPECT_EQ(e.goal, std::max(1.0, S2::internal::quantize(e.length / 20, S2::internal::goal_quantum)));
  int total = 0;
  double deviation = 0;
  for(const auto& e : b.edges) {
    total += e.intervals;
    deviation = std::max(deviation, std::abs(e.intervals - e.goal) / e.goal);
  }
  EXPECT_EQ(report.total_intervals, total); // of the mesh at the given size, not the finer one too
  EXPECT_DOUBLE_EQ(report.max_relative_deviation, deviation);
  EXPECT_LT(report.max_relative_deviation, 1.5);
}

// A face's first program (no embedding constraint) is solved without GLPK: its feasibility by
// sums per loop and axis (closes()), its optimum by the greedy (solve_closure()). Both against
// GLPK's program over the same random bounds, on faces with one loop, with holes, and as
// O-grids, whose period ties two loops and places the holes.
TEST(AssignIntervals, ClosureOnlyProgramAgreesWithGLPK)
{
  namespace I = S2::internal;
  const S2::Submap_traits_2<K> traits;
  std::mt19937 random(7);
  int feasible = 0, infeasible = 0, o_grids = 0, o_grid_feasible = 0;
  const auto o_grid = SP::embedding(S2::Embedding_choice::O_GRID);
  const std::pair<const char*, bool> faces[] = {{"letter_E", false}, {"letter_U", false}, {"stair4", false}, {"plate_square_hole", false},
                                                {"plate_triangle_hole", false}, {"lug", false}, {"plate_round_hole", true},
                                                {"plate_square_hole", true}, {"ring_100", true}};
  for(const auto& [name, as_o_grid] : faces) {
    Boundary b = as_o_grid ? parameterized(read_corpus(name), o_grid) : parameterized(read_corpus(name));
    ASSERT_EQ(b.embedding == S2::Map_embedding::O_GRID, as_o_grid) << name;
    o_grids += as_o_grid;
    I::measure_edges(b, traits);
    for(double size : {0.13, 0.5, 1.7}) {
      I::set_goals(b, size);
      I::Interval_system<K> system(b);
      system.estimate[0] = I::estimate_origins(b, size, traits);
      ASSERT_TRUE(I::closure_only(system));
      std::vector<double> goals;
      for(const auto& e : b.edges) goals.push_back(e.goal);
      for(int trial = 0; trial < 30; ++trial) {
        // Half an O-grid's trials with goals halfway between integers: the counts then cost the
        // same over a range of periods, and the holes' placement chooses among them.
        for(std::size_t e = 0; e < b.edges.size(); ++e) b.edges[e].goal = as_o_grid && trial % 2 ? std::floor(goals[e]) + 0.5 : goals[e];
        std::vector<int> lo, hi;
        for(const auto& e : b.edges) {
          lo.push_back(std::max(1, int(std::round(e.goal)) - int(random() % 3)));
          hi.push_back(lo.back() + int(random() % 4));
        }
        S2::Interval_assignment_report report;
        const bool closes = I::closes(system, lo, hi);
        ASSERT_EQ(closes, I::solve_interval_program<MIP>(system, lo, hi, 0, false, report)) << name << " at " << size;
        if(!closes) { ++infeasible; continue; }
        ++feasible;
        o_grid_feasible += as_o_grid;
        const auto objective = [&] { // the program's: relative deviations, then the holes' placement
          double total = 0;
          for(std::size_t e = 0; e < b.edges.size(); ++e) {
            EXPECT_GE(b.edges[e].intervals, lo[e]);
            EXPECT_LE(b.edges[e].intervals, hi[e]);
            total += std::abs(b.edges[e].intervals - b.edges[e].goal) / b.edges[e].goal;
          }
          for(std::size_t l = 1; l < b.number_of_loops(); ++l)
            for(int axis = 0; axis < 2; ++axis) {
              const double estimate = system.estimate[0][l][axis] * (as_o_grid && axis == 0 ? b.period : 1);
              total += 1e-3 * std::abs(b.loop_origin[l][axis] - estimate);
            }
          return total;
        };
        I::solve_closure(system, lo, hi);
        const double greedy = objective();
        for(std::size_t l = 0; l < b.number_of_loops(); ++l) {
          int di = 0, dk = 0;
          for(std::size_t e = b.loop_begin[l]; e < b.loop_begin[l + 1]; ++e) {
            di += S2::logical_step(b.edges[e].direction)[0] * b.edges[e].intervals;
            dk += S2::logical_step(b.edges[e].direction)[1] * b.edges[e].intervals;
          }
          EXPECT_EQ(di, b.is_periodic_loop(l) ? (l == 0 ? b.period : -b.period) : 0) << name;
          EXPECT_EQ(dk, 0);
        }
        EXPECT_EQ(b.period > 0, as_o_grid);
        ASSERT_TRUE(I::solve_interval_program<MIP>(system, lo, hi, 0, true, report));
        EXPECT_NEAR(greedy, objective(), 1e-9) << name << " at " << size;
      }
    }
  }
  EXPECT_EQ(o_grids, 3);
  EXPECT_GT(o_grid_feasible, 20);
  EXPECT_GT(feasible, 80);
  EXPECT_GT(infeasible, 10);
}

// A staircase of many steps against short sides: the counts that close it are far beyond twice
// their goals, where the candidate deviations end, and the search goes on past them (it used to
// stop at 1,000 times the goals, and a longer staircase was called infeasible).
TEST(AssignIntervals, CountsFarBeyondTheirGoalsAreFound)
{
  Polygon p; // 40 steps down 0.1 and right 0.1, closed by a side 4 high and a top 4 wide
  for(int s = 0; s < 40; ++s) { p.push_back(Point(0.1 * s, -0.1 * s)); p.push_back(Point(0.1 * (s + 1), -0.1 * s)); }
  p.push_back(Point(4, 1));
  p.push_back(Point(0, 1));
  Boundary b = parameterized(Polygon_with_holes(p), SP::element_size(1));
  const auto report = S2::assign_intervals<MIP>(b, SP::element_size(1));
  expect_closed(b);
  EXPECT_EQ(report.solver_calls, 0); // sums and the greedy: no embedding constraint was needed
  double most = 0;
  for(const auto& e : b.edges) most = std::max(most, std::abs(e.intervals - e.goal) / e.goal);
  EXPECT_NEAR(report.max_relative_deviation, 9, 1e-9); // the top: 40 intervals for a goal of 4
  EXPECT_DOUBLE_EQ(report.max_relative_deviation, most);
}

// The embedding check's shortcut: a logical polygon of one loop that is simple and
// counter-clockwise needs no lattice. On random closed rectilinear walks (slits, pinches, runs
// along one line, crossings, both orientations), wherever the sweep says simple the compressed
// lattice finds no overlap; and it does say so, for some of them and for a staircase of 4,000
// steps, whose lattice would be 8 x 10^6 cells.
TEST(AssignIntervals, ASimpleCounterclockwiseLogicalPolygonNeedsNoLattice)
{
  namespace I = S2::internal;
  const auto boundary_of = [](const std::vector<std::pair<D, int>>& steps) {
    Boundary b;
    b.vertices.resize(steps.size());
    b.edges.resize(steps.size());
    b.loop_begin = {0, steps.size()};
    b.loop_origin = {{{0, 0}}};
    for(std::size_t e = 0; e < steps.size(); ++e) {
      b.edges[e].direction = steps[e].first;
      b.edges[e].intervals = steps[e].second;
    }
    return b;
  };
  std::mt19937 random(3);
  int simple = 0, not_simple = 0;
  for(int trial = 0; trial < 20000; ++trial) {
    std::vector<std::pair<D, int>> steps;
    int di = 0, dk = 0;
    const int moves = 2 + int(random() % 5);
    for(int m = 0; m < moves; ++m) {
      const int a = int(random() % 7) - 3, c = int(random() % 7) - 3;
      if(a != 0) steps.emplace_back(a > 0 ? D::PLUS_I : D::MINUS_I, std::abs(a));
      if(c != 0) steps.emplace_back(c > 0 ? D::PLUS_K : D::MINUS_K, std::abs(c));
      di += a;
      dk += c;
    }
    if(di != 0) steps.emplace_back(di < 0 ? D::PLUS_I : D::MINUS_I, std::abs(di));
    if(dk != 0) steps.emplace_back(dk < 0 ? D::PLUS_K : D::MINUS_K, std::abs(dk));
    if(steps.size() < 4) continue;
    const Boundary b = boundary_of(steps);
    const auto ik = I::logical_coordinates(b);
    if(I::is_simple_counterclockwise(b, ik)) {
      ++simple;
      EXPECT_FALSE(I::compressed_lattice_overlap(b, ik, 0)) << "trial " << trial;
    } else {
      ++not_simple;
    }
  }
  EXPECT_GT(simple, 500);
  EXPECT_GT(not_simple, 500);
  std::vector<std::pair<D, int>> stairs; // down and right 4,000 times, up the right side, back along the top
  for(int s = 0; s < 4000; ++s) { stairs.emplace_back(D::MINUS_K, 1); stairs.emplace_back(D::PLUS_I, 1); }
  stairs.emplace_back(D::PLUS_K, 4001);
  stairs.emplace_back(D::MINUS_I, 4000);
  stairs.emplace_back(D::MINUS_K, 1);
  const Boundary b = boundary_of(stairs);
  EXPECT_TRUE(I::is_simple_counterclockwise(b, I::logical_coordinates(b)));
}

// Changes of one cost are shared evenly: two bottom edges of equal goals against a fixed top
// take the same counts, as a symmetric face's equal edges must.
TEST(AssignIntervals, TiedChangesAreSharedEvenly)
{
  namespace I = S2::internal;
  Boundary b; // bottom +i, +i (goals 10), right +k, top -i (26, fixed), left -k
  const std::vector<std::pair<D, double>> edges{{D::PLUS_I, 10}, {D::PLUS_I, 10}, {D::PLUS_K, 1}, {D::MINUS_I, 26}, {D::MINUS_K, 1}};
  b.vertices.resize(edges.size());
  b.edges.resize(edges.size());
  b.loop_begin = {0, edges.size()};
  for(std::size_t e = 0; e < edges.size(); ++e) {
    b.edges[e].direction = edges[e].first;
    b.edges[e].goal = edges[e].second;
  }
  I::Interval_system<K> system(b);
  system.estimate[0].assign(1, {{0, 0}});
  const std::vector<int> lo{1, 1, 1, 26, 1}, hi{100, 100, 100, 26, 100};
  for(int top : {26, 27}) {
    std::vector<int> h = hi, l = lo;
    l[3] = h[3] = top;
    ASSERT_TRUE(I::closes(system, l, h));
    I::solve_closure(system, l, h);
    EXPECT_EQ(b.edges[0].intervals + b.edges[1].intervals, top);
    EXPECT_EQ(b.edges[0].intervals, (top + 1) / 2); // the odd one to the lower edge
    EXPECT_EQ(b.edges[1].intervals, top / 2);
  }
}
