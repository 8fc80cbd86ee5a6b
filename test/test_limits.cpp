// SPDX-License-Identifier: GPL-3.0-or-later
// Limits of a run (issue 8): the MIP solver's status, the time limit, and meshing in local
// coordinates so that a face far from the origin meshes as it does at the origin; the progress
// callback and its cancel, the work count and the solver's work limit (issue 12).
#include "test_support.h"

#include <CGAL/Submap_2/submap_model_2.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <optional>
#include <thread>

using namespace submap_test;

TEST(GLPKTraits, AnIntegerInfeasibleProgramIsInfeasible)
{
  // 2x = 1 with x integer: the relaxation (x = 0.5) is feasible, the program is not. CGAL 5.5's
  // GLPK model returns true here, with the values of no solution.
  MIP program;
  auto* x = program.create_variable(MIP::Variable::INTEGER, 0, 1, "x");
  auto* row = program.create_constraint(1, 1);
  row->add_coefficient(x, 2.0);
  program.create_objective(MIP::Linear_objective::MINIMIZE)->add_coefficient(x, 1.0);
  EXPECT_FALSE(program.solve());
  EXPECT_EQ(program.status(), S2::Program_status::INFEASIBLE);
}

TEST(GLPKTraits, OptimalProgramsAreSolved)
{
  MIP program; // max x + y, x + 2y <= 4, 3x + y <= 6, x, y >= 0 integer: (2, 0) or (1, 1), value 2
  auto* x = program.create_variable(MIP::Variable::INTEGER, 0, 10, "x");
  auto* y = program.create_variable(MIP::Variable::INTEGER, 0, 10, "y");
  auto* a = program.create_constraint(-MIP::Variable::infinity(), 4);
  a->add_coefficient(x, 1.0); a->add_coefficient(y, 2.0);
  auto* b = program.create_constraint(-MIP::Variable::infinity(), 6);
  b->add_coefficient(x, 3.0); b->add_coefficient(y, 1.0);
  auto* objective = program.create_objective(MIP::Linear_objective::MAXIMIZE);
  objective->add_coefficient(x, 1.0); objective->add_coefficient(y, 1.0);
  ASSERT_TRUE(program.solve());
  EXPECT_EQ(program.status(), S2::Program_status::OPTIMAL);
  EXPECT_EQ(x->solution_value() + y->solution_value(), 2.0);
  // The same as an LP: (1.6, 1.2), value 2.8.
  MIP lp;
  auto* u = lp.create_variable(MIP::Variable::CONTINUOUS, 0, 10, "u");
  auto* v = lp.create_variable(MIP::Variable::CONTINUOUS, 0, 10, "v");
  auto* c = lp.create_constraint(-MIP::Variable::infinity(), 4);
  c->add_coefficient(u, 1.0); c->add_coefficient(v, 2.0);
  auto* d = lp.create_constraint(-MIP::Variable::infinity(), 6);
  d->add_coefficient(u, 3.0); d->add_coefficient(v, 1.0);
  auto* o = lp.create_objective(MIP::Linear_objective::MAXIMIZE);
  o->add_coefficient(u, 1.0); o->add_coefficient(v, 1.0);
  ASSERT_TRUE(lp.solve());
  EXPECT_NEAR(u->solution_value(), 1.6, 1e-9);
  EXPECT_NEAR(v->solution_value(), 1.2, 1e-9);
}

// A knapsack of 40 items whose relaxation is fractional: branch and bound takes many subproblems.
static void knapsack(MIP& program)
{
  auto* weight = program.create_constraint(-MIP::Variable::infinity(), 401);
  auto* value = program.create_objective(MIP::Linear_objective::MAXIMIZE);
  for(int i = 0; i < 40; ++i) {
    auto* x = program.create_variable(MIP::Variable::BINARY, 0, 1, "x" + std::to_string(i));
    const int w = 20 + (i * 37) % 31;
    weight->add_coefficient(x, w);
    value->add_coefficient(x, w + (i * 17) % 13);
  }
}

TEST(GLPKTraits, TheWorkIsTheSameEachTimeAndItsLimitStopsTheSolve)
{
  MIP first, again, limited;
  knapsack(first);
  knapsack(again);
  ASSERT_TRUE(first.solve());
  ASSERT_TRUE(again.solve());
  EXPECT_GT(first.work(), 0);
  EXPECT_EQ(first.work(), again.work());
  // Half the work it took: stopped, neither optimal nor infeasible.
  knapsack(limited);
  limited.set_work_limit(first.work() / 2);
  EXPECT_FALSE(limited.solve());
  EXPECT_EQ(limited.status(), S2::Program_status::LIMIT_REACHED);
  EXPECT_EQ(limited.error_message(), "GLPK reached the work limit");
  EXPECT_LE(limited.work(), first.work());
}

TEST(WorkCount, ARunsWorkIsTheSameEachTime)
{
  // Not the clock: the solver's iterations and subproblems, the fill's nodes, the smoother's
  // sweeps, each at a fixed weight, so the package's budgets decide alike under any load.
  const auto once = [] { return S2::submap_2(read_corpus("plate_square_hole"), SP::element_size(0.25)).work; };
  const double work = once();
  EXPECT_GT(work, 0);
  EXPECT_EQ(once(), work);
}

TEST(TimeLimit, ReachedBeforeAnyMeshIsARefusalNamingTheStage)
{
  try {
    S2::submap_2(read_corpus("letter_E"), SP::element_size(0.5).time_limit(1e-9));
    FAIL();
  } catch(const S2::Time_limit_reached& e) {
    EXPECT_EQ(std::string(e.what()),
              "the time limit of 1e-09 s was reached in the corner assignment; allow more time (--time-limit) or use a larger size");
    EXPECT_EQ(e.code(), S2::Error_code::TIME_LIMIT_REACHED);
  }
}

// The limit reached after the feature templates' mesh is made, while the face's own corners are
// assigned, or meshed, to compare with it: the templates' mesh passed the self-check and is
// returned, with a warning, not dropped for a refusal. A cancel there still ends the run as
// Cancelled. The callback sleeps past the limit once the run is there (well within the limit).
TEST(TimeLimit, ReachedComparingWithTheOwnCornersKeepsTheTemplatesMesh)
{
  struct Case { const char* face; double size; const char* stage; double fraction; const char* warning; };
  for(const Case& c : {Case{"fillet_quarter", 0.4, "mesh_with_templates", 1,
                            "the time limit was reached before the face's own corners were compared with the feature templates'"},
                       Case{"../real/gmsh_simple3_s1", 1, "mesh_without_templates", 0,
                            "the time limit was reached meshing with the face's own corners, to compare with the feature templates'"}}) {
    const Polygon_with_holes face = read_corpus(c.face);
    const auto limit = std::chrono::seconds(2);
    std::optional<std::chrono::steady_clock::time_point> start;
    const auto r = S2::submap_2(face, SP::element_size(c.size).time_limit(double(limit.count())).progress([&](const std::string& stage, double fraction) {
      if(!start) start = std::chrono::steady_clock::now(); // after the deadline's start
      if(stage == c.stage && fraction == c.fraction) std::this_thread::sleep_until(*start + limit + std::chrono::milliseconds(50));
      return true;
    }));
    EXPECT_TRUE(r.templates_used) << c.face;
    EXPECT_TRUE(r.check.valid()) << c.face << ": " << r.check.failures();
    ASSERT_FALSE(r.warnings.empty()) << c.face;
    EXPECT_EQ(r.warnings.back(), c.warning);
    // The mesh the run without a limit keeps: the templates' here.
    const auto unlimited = S2::submap_2(face, SP::element_size(c.size));
    EXPECT_TRUE(unlimited.templates_used) << c.face;
    EXPECT_EQ(r.mesh.points, unlimited.mesh.points) << c.face;
    EXPECT_EQ(r.mesh.quads, unlimited.mesh.quads) << c.face;
  }
  int classified = 0;
  try {
    S2::submap_2(read_corpus("fillet_quarter"), SP::element_size(0.4).progress([&](const std::string& stage, double) {
      return !(stage == "classify" && ++classified == 2); // the face's own classification
    }));
    FAIL();
  } catch(const S2::Cancelled& e) {
    EXPECT_EQ(std::string(e.what()), "the run was cancelled by its progress callback in classify");
  }
}

TEST(LocalFrame, AFaceFarFromTheOriginMeshesAsAtTheOrigin)
{
  // Integer coordinates plus 2^27 are exact, so the moved face is the same face.
  const double offset = 134217728.0;
  const Polygon_with_holes at_origin = read_corpus("letter_E");
  Polygon moved;
  for(const Point& p : at_origin.outer_boundary()) moved.push_back(Point(p.x() + offset, p.y() + 0.5 * offset));
  const auto a = S2::submap_2(at_origin, SP::element_size(0.5));
  const auto b = S2::submap_2(moved, SP::element_size(0.5));
  expect_valid_structured_mesh(b);
  ASSERT_EQ(a.mesh.quads, b.mesh.quads);
  EXPECT_EQ(types(a.boundary), types(b.boundary));
  for(std::size_t v = 0; v < b.boundary.vertices.size(); ++v) // the input's vertices, bit for bit
    EXPECT_EQ(b.boundary.vertices[v].point, moved.vertex(b.boundary.vertices[v].input_index));
  double worst = 0;
  for(std::size_t n = 0; n < a.mesh.number_of_nodes(); ++n)
    worst = std::max({worst, std::abs(a.mesh.points[n].x() + offset - b.mesh.points[n].x()),
                      std::abs(a.mesh.points[n].y() + 0.5 * offset - b.mesh.points[n].y())});
  EXPECT_LT(worst, 1e-7); // the rounding of coordinates of 1e8
  EXPECT_TRUE(b.check.valid()) << b.check.failures();
}

// The progress callback hears every stage the result times, each started before it ends, with
// fractions from 0 to 1 that never go back within a stage (issue 12).
TEST(Progress, EveryStageIsReportedInOrder)
{
  std::vector<std::pair<std::string, double>> calls;
  const auto r = S2::submap_2(read_corpus("letter_E"), SP::element_size(0.05).progress([&](const std::string& stage, double fraction) {
    calls.emplace_back(stage, fraction);
    return true;
  }));
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.front(), std::make_pair(std::string("validate"), 0.0));
  std::map<std::string, double> last; // each stage's last fraction
  for(const auto& [stage, fraction] : calls) {
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    if(last.count(stage) && last[stage] < 1) { EXPECT_GE(fraction, last[stage]) << stage; } // a stage may run again after it ended
    last[stage] = fraction;
  }
  for(const auto& [stage, seconds] : r.seconds) {
    ASSERT_TRUE(last.count(stage)) << stage << " was not reported";
    EXPECT_EQ(last[stage], 1.0) << stage;
  }
}

// Returning false stops the run at once with Cancelled, naming the stage; nothing more is
// reported after it.
TEST(Progress, FalseCancelsTheRun)
{
  for(const char* at : {"assign_corners", "fill", "smooth"}) {
    int after = 0;
    bool stopped = false;
    try {
      S2::submap_2(read_corpus("letter_E"), SP::element_size(0.05).progress([&](const std::string& stage, double) {
        if(stopped) ++after;
        return !(stopped = stopped || stage == at);
      }));
      FAIL() << at;
    } catch(const S2::Cancelled& e) {
      EXPECT_EQ(std::string(e.what()), std::string("the run was cancelled by its progress callback in ") + at);
      EXPECT_EQ(e.code(), S2::Error_code::CANCELLED);
    }
    EXPECT_EQ(after, 0) << at;
  }
  // A model's faces run on threads of their own: the cancel reaches them too, and names the face.
  std::vector<Polygon_with_holes> faces{Polygon_with_holes(polygon({{0, 0}, {2, 0}, {2, 1}, {0, 1}})),
                                        Polygon_with_holes(polygon({{2, 0}, {4, 0}, {4, 1}, {2, 1}}))};
  CGAL::Surface_mesh<K::Point_3> sm;
  try {
    S2::submap_model_2(faces, sm, SP::element_size(0.1).number_of_threads(2).progress([](const std::string& stage, double) { return stage != "fill"; }));
    FAIL();
  } catch(const S2::Cancelled& e) {
    EXPECT_NE(std::string(e.what()).find("the run was cancelled by its progress callback in "), std::string::npos) << e.what();
    EXPECT_EQ(e.code(), S2::Error_code::CANCELLED);
  }
}
