// SPDX-License-Identifier: GPL-3.0-or-later
// Faces that the first versions refused (issue 9): smooth runs that are no circles, corner
// assignments whose sides do not close, virtual CORNERs in straight edges, opposite arcs of
// different length, arcs that meet, and marks on rings given the other way round.
#include "test_support.h"

#include <CGAL/Submap_2/IO/read_curve_WKT.h>

#include <random>

using namespace submap_test;

namespace {

S2::Submap_result_2<K> mesh_wkt(const std::string& name, double size)
{
  S2::Curve_polygon_2<K> face;
  S2::IO::read_curve_polygon_WKT_file(std::string(SUBMAP_TEST_CORPUS) + "/" + name + ".wkt", face);
  const auto np = SP::element_size(size).corner_attempts(1); // the best assignment must mesh
  return face.has_arcs() ? S2::submap_2(face, np) : S2::submap_2(S2::polygon_with_holes(face), np);
}

int loop_sum(const Boundary& b, std::size_t l)
{
  int sum = 0;
  for(std::size_t v = b.loop_begin[l]; v < b.loop_begin[l + 1]; ++v) sum += b.vertices[v].type;
  return sum;
}

// Points of an ellipse (semi-axes a, b) from angle t0 to t1 (degrees), n pieces, both ends.
void ellipse_arc(Polygon& p, double a, double b, double t0, double t1, int n)
{
  for(int j = 0; j <= n; ++j) {
    const double t = (t0 + (t1 - t0) * j / n) * CGAL_PI / 180;
    p.push_back(Point(a * std::cos(t), b * std::sin(t)));
  }
}

// Stages 0 to 2 of a polygon: validated, classified, its features matched (and placed) by the
// built-in templates.
S2::Submap_result_2<K> with_features(const Polygon_with_holes& p, const S2::internal::Options& options)
{
  S2::Submap_result_2<K> r;
  r.boundary = S2::validate_polygon(p, r.warnings);
  S2::internal::classify_and_match(r, options, options);
  return r;
}

} // namespace

TEST(Realize, AnEllipseAsAPolylineGetsFourCornersFromItsTurning)
{
  const auto r = mesh_wkt("ellipse_96", 0.3);
  expect_valid_structured_mesh(r);
  ASSERT_EQ(r.features.size(), 1u);
  EXPECT_EQ(r.features[0].source, "smooth run template");
  EXPECT_TRUE(r.features[0].whole_loop);
  EXPECT_EQ(r.features[0].corners, 4);
  // The corners where the turning reaches 45, 135, 225 and 315 degrees: one per quadrant.
  std::set<int> quadrants;
  for(const auto& v : r.boundary.vertices)
    if(v.type == 1) quadrants.insert((v.point.x() > 0) * 2 + (v.point.y() > 0));
  EXPECT_EQ(quadrants.size(), 4u);
}

TEST(Realize, ParallelSmoothRunsAreTheTwoSidesOfARing)
{
  // A C of two ellipse arcs (not circles: no arc template), the ends cut straight: the convex
  // and the concave run are a ring, so the C is one strip with its four corners at the cuts.
  Polygon c;
  ellipse_arc(c, 5, 4, 45, 315, 30);
  ellipse_arc(c, 4, 3, 315, 45, 30);
  ASSERT_TRUE(c.is_simple());
  const auto r = S2::submap_2(c, SP::element_size(0.4));
  expect_valid_structured_mesh(r);
  ASSERT_EQ(r.features.size(), 2u);
  for(const auto& f : r.features) EXPECT_EQ(f.kind, S2::Feature_kind::RING);
  EXPECT_EQ(r.number_of_sides, 4u);
  EXPECT_GT(r.quality.min, 0.5);
}

TEST(Realize, ATriangularHoleGetsAVirtualCornerAndItsSidesClose)
{
  // The hole's vertices (about 300 degrees from the face) would sum to -4 with one REVERSAL and
  // two CORNERs, but then one axis has a single side: no such loop closes. A CORNER in the
  // middle of an edge (180 degrees, deviation 90) gives it four sides, at beta 90 against 112.6
  // for the best closing assignment without it and 124 for an O-grid.
  const auto r = mesh_wkt("plate_triangle_hole", 0.3);
  expect_valid_structured_mesh(r);
  EXPECT_EQ(r.boundary.embedding, S2::Map_embedding::LOGICAL_HOLES);
  EXPECT_NEAR(r.corners.max_deviation_deg, 90, 1e-9);
  std::size_t virtual_corners = 0;
  for(const auto& v : r.boundary.vertices)
    if(v.is_virtual) {
      EXPECT_EQ(v.type, -1);
      EXPECT_EQ(v.loop, 1u);
      ++virtual_corners;
    }
  EXPECT_EQ(virtual_corners, 1u); // the others, left SIDE, were removed
  EXPECT_EQ(loop_sum(r.boundary, 0), 4);
  EXPECT_EQ(loop_sum(r.boundary, 1), -4);
  EXPECT_GT(r.quality.min, 0.5);
}

TEST(Realize, EveryCornerAssignmentCloses)
{
  // Random stars and plates with a triangular hole: on every loop, every direction of an edge
  // has its opposite, so the interval program can close it.
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> angle(0, 2 * CGAL_PI), radius(0.3, 1.0);
  int checked = 0;
  for(int trial = 0; trial < 200; ++trial) {
    std::vector<double> a(5 + trial % 9);
    for(double& t : a) t = angle(rng);
    std::sort(a.begin(), a.end());
    Polygon star;
    for(double t : a) { const double r = radius(rng); star.push_back(Point(r * std::cos(t), r * std::sin(t))); }
    if(!star.is_simple()) continue;
    Boundary b = classified(Polygon_with_holes(star));
    try {
      S2::assign_corners<MIP>(b);
    } catch(const S2::Not_submappable&) {
      continue;
    }
    std::vector<int> type;
    for(const auto& v : b.vertices) type.push_back(v.type);
    EXPECT_TRUE(S2::internal::closable(S2::internal::loop_directions(b, 0, type), false)) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(Realize, OppositeArcsOfDifferentLengthMatch)
{
  // Two arcs across from each other (sagittas 0.3 and 0.6): each chord of a sampled arc may take
  // several intervals, their nodes on the circle, so the two sides match.
  const auto r = mesh_wkt("bone_arcs", 0.2);
  expect_valid_structured_mesh(r);
  EXPECT_EQ(r.boundary.circles.size(), 2u);
  std::size_t on_chords = 0;
  for(std::size_t l = 0; l < r.mesh.boundary_loops.size(); ++l)
    for(std::uint32_t n : r.mesh.boundary_loops[l]) {
      const auto& p = r.mesh.points[n];
      for(const auto& c : r.boundary.circles)
        if(std::abs(std::hypot(p.x() - c.cx, p.y() - c.cy) - c.r) <= 1e-9 * c.r) { ++on_chords; break; }
    }
  EXPECT_GT(on_chords, 20u);
  // The shorter arc's chords took more than one interval each, where it had to match the longer.
  int chords[2] = {0, 0}, intervals[2] = {0, 0};
  for(std::size_t e = 0; e < r.boundary.edges.size(); ++e)
    if(const long c = r.boundary.vertices[e].circle; c >= 0) { ++chords[c]; intervals[c] += r.boundary.edges[e].intervals; }
  EXPECT_GT(std::max(intervals[0] - chords[0], intervals[1] - chords[1]), 0);
}

TEST(Realize, ArcsThatMeetAreBothArcsAndMarksFollowReversedRings)
{
  // A slot hole of two half circles joined by lines, given counterclockwise (validation reverses
  // it): each mark covers its own half circle, not the rest of the ring.
  const auto r = mesh_wkt("plate_slot_hole_arcs", 0.3);
  expect_valid_structured_mesh(r);
  ASSERT_EQ(r.features.size(), 2u);
  for(const auto& f : r.features) {
    EXPECT_EQ(f.kind, S2::Feature_kind::FILLET);
    EXPECT_NEAR(std::abs(f.turning_deg), 180, 1e-6);
  }
  EXPECT_NEAR(r.corners.max_deviation_deg, 0, 1e-9);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
}

TEST(Realize, ARealCornerAtAnArcsEndKeepsItsClassification)
{
  // A wall meets an arched top at about 140 degrees, a corner, not a tangent join: it may be an
  // END, and the face reaches its type sum of 4.
  const auto r = mesh_wkt("tomb_arc", 0.2);
  expect_valid_structured_mesh(r);
  int ends = 0;
  for(const auto& v : r.boundary.vertices) ends += v.type == 1;
  EXPECT_EQ(ends, 4);
}

TEST(Realize, RefinedCountsAreTheSameLogicalPolygonTwiceAsFine)
{
  // A map, a map with a logical hole and an O-grid (whose period doubles too): twice the
  // counts fill to four times the quads, and the mesh is as valid as at the program's counts.
  bool o_grid = false;
  for(const char* name : {"letter_E", "plate_square_hole", "ring_100"}) {
    const auto r = S2::submap_2(read_corpus(name), SP::element_size(0.5));
    auto b = r.boundary;
    auto report = r.intervals;
    S2::refine_intervals(b, 2, report);
    EXPECT_EQ(report.refinement, 2) << name;
    EXPECT_EQ(report.total_intervals, 2 * r.intervals.total_intervals) << name;
    EXPECT_EQ(b.period, 2 * r.boundary.period) << name;
    o_grid |= b.period > 0;
    for(std::size_t e = 0; e < b.edges.size(); ++e) EXPECT_EQ(b.edges[e].intervals, 2 * r.boundary.edges[e].intervals) << name;
    auto m = S2::fill_interior(S2::discretize_boundary(b), b.period);
    EXPECT_EQ(m.number_of_quads(), 4 * r.mesh.number_of_quads()) << name;
    S2::untangle_mesh(m);
    EXPECT_TRUE(S2::check_mesh(m, b).valid()) << name << ": " << S2::check_mesh(m, b).failures();
  }
  EXPECT_TRUE(o_grid);
}

TEST(Realize, AFoldPinnedByTheBoundaryMeshesAtTwiceTheCountsWithTheSameCorners)
{
  // FreeMono's "S" (test/real): the fill of its best corner assignment has an inverted quad
  // corner whose three nodes are boundary nodes, at a stroke end one interval across, which no
  // interior node can repair. The same corners at twice the counts mesh; it used to be refused.
  const auto r = mesh_wkt("../real/free_mono_S", 20);
  expect_valid_structured_mesh(r);
  EXPECT_EQ(r.corners.status, S2::Corner_status::OPTIMAL);
  EXPECT_EQ(r.intervals.refinement, 2);
  for(const auto& e : r.boundary.edges) EXPECT_EQ(e.intervals % 2, 0);
  EXPECT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return w.rfind("the fill at the assigned interval counts folded (", 0) == 0 &&
           w.find("; an inverted corner has three boundary nodes); meshed with every count 2 times as large, the same corners") != std::string::npos;
  }));
  const auto folded = std::find_if(r.seconds.begin(), r.seconds.end(), [](const auto& s) { return s.first == "folded_fills"; });
  ASSERT_NE(folded, r.seconds.end());
  EXPECT_LT(folded - r.seconds.begin(), std::find_if(r.seconds.begin(), r.seconds.end(), [](const auto& s) { return s.first == "fill"; }) - r.seconds.begin());
}

TEST(Realize, AFoldPinnedByTheBoundaryIsNeitherUntangledNorSmoothed)
{
  // FreeMono's "S" again, at the program's counts: the refined boundary of its mesh with every
  // count halved. Smoothing a pinned fold used to push the inverted corner's free nodes far away
  // (other faces' refusals quoted relative area errors above 1e35) before the self-check refused
  // it anyway; now the fill is left as it is, and the refusal names only the fold.
  S2::Curve_polygon_2<K> face;
  S2::IO::read_curve_polygon_WKT_file(std::string(SUBMAP_TEST_CORPUS) + "/../real/free_mono_S.wkt", face);
  const auto params = SP::element_size(20).corner_attempts(1);
  const auto meshed = S2::submap_2(S2::polygon_with_holes(face), params);
  ASSERT_EQ(meshed.intervals.refinement, 2);
  S2::Submap_result_2<K> r;
  r.boundary = meshed.boundary;
  for(auto& e : r.boundary.edges) {
    e.intervals /= 2;
    for(int& c : e.logical_source) c /= 2;
  }
  for(auto& origin : r.boundary.loop_origin)
    for(int& c : origin) c /= 2;
  r.boundary.period /= 2;
  const auto options = S2::internal::options(params);
  ASSERT_TRUE(options.do_smooth);
  std::vector<std::pair<std::string, double>> seconds;
  S2::internal::mesh_at_counts(r, options, seconds);

  EXPECT_TRUE(r.untangling.pinned_by_boundary);
  EXPECT_EQ(r.smoothing.sweeps, 0);
  EXPECT_TRUE(std::none_of(seconds.begin(), seconds.end(), [](const auto& s) { return s.first == "smooth"; }));
  const auto fill = S2::fill_interior(S2::discretize_boundary(r.boundary), r.boundary.period);
  ASSERT_EQ(r.mesh.points.size(), fill.points.size());
  EXPECT_TRUE(std::equal(fill.points.begin(), fill.points.end(), r.mesh.points.begin())); // no node moved
  const auto sj = S2::measure_quality(fill).scaled_jacobian;
  const auto inverted = std::size_t(std::count_if(sj.begin(), sj.end(), [](double j) { return j <= 0; }));
  EXPECT_GT(inverted, 0u);
  EXPECT_EQ(r.check.failures(), std::to_string(inverted) + " inverted quads"); // and no area error
}

namespace {

// A real outline of test/real, at its corpus size unless `np` says otherwise.
template <class NamedParameters = SP::Default_named_parameters>
S2::Submap_result_2<K> mesh_real(const std::string& name, const NamedParameters& np = SP::default_values())
{
  S2::Curve_polygon_2<K> face;
  S2::IO::read_curve_polygon_WKT_file(std::string(SUBMAP_TEST_CORPUS) + "/../real/" + name + ".wkt", face);
  return S2::submap_2(S2::polygon_with_holes(face), np.element_size(20));
}

// The warning that starts with `start`, or an empty string.
std::string warning_starting(const S2::Submap_result_2<K>& r, const std::string& start)
{
  for(const auto& w : r.warnings)
    if(w.rfind(start, 0) == 0) return w;
  return {};
}

// The mesh quality a warning quotes after `after`: "min scaled Jacobian X, mean Y".
std::pair<double, double> quoted_quality(const std::string& w, const std::string& after)
{
  const auto at = w.find(after + "min scaled Jacobian ");
  EXPECT_NE(at, std::string::npos) << w;
  if(at == std::string::npos) return {0, 0};
  std::size_t read = 0;
  const std::string rest = w.substr(at + after.size() + 20);
  const double min = std::stod(rest, &read);
  EXPECT_EQ(rest.compare(read, 7, ", mean "), 0) << w;
  return {min, std::stod(rest.substr(read + 7))};
}

bool ends_with(const std::string& s, const std::string& end)
{
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

bool has_stage(const S2::Submap_result_2<K>& r, const std::string& name)
{
  return std::any_of(r.seconds.begin(), r.seconds.end(), [&](const auto& s) { return s.first == name; });
}

} // namespace

TEST(Realize, AFoldedBestAssignmentRefinedIsKeptWhereItsMeshIsBetterThanTheLaterOne)
{
  // FreeMono's "U": the best assignment's fill folds at a stroke end one interval across; the
  // 2nd best meshes at the program's counts, min scaled Jacobian 0.115. The best at twice the
  // counts has a better worst quad (0.138) and mean, so it is kept, with its optimal corners.
  const auto r = mesh_real("free_mono_U");
  expect_valid_structured_mesh(r);
  EXPECT_EQ(r.corners.status, S2::Corner_status::OPTIMAL);
  EXPECT_EQ(r.intervals.refinement, 2);
  const auto best = mesh_real("free_mono_U", SP::corner_attempts(1)); // the best alone, refined
  EXPECT_EQ(r.mesh.quads, best.mesh.quads);
  EXPECT_EQ(r.quality.min, best.quality.min);
  EXPECT_EQ(types(r.boundary), types(best.boundary));

  const std::string w = warning_starting(r, "the 2nd best corner assignment meshed at the interval program's counts, with ");
  ASSERT_FALSE(w.empty());
  EXPECT_TRUE(ends_with(w, ", and was not kept")) << w;
  const auto later = quoted_quality(w, "counts, with ");
  EXPECT_LT(later.first, r.quality.min); // the later mesh is not the better: its worst quad is worse
  EXPECT_TRUE(has_stage(r, "later_assignment_not_kept"));
  EXPECT_TRUE(has_stage(r, "folded_fills"));
}

TEST(Realize, ALaterAssignmentIsKeptWhereItsMeshIsBetterThanTheFoldedBestRefined)
{
  // FreeSans' "3" without the templates (with them it gets these corners too, by stage 3's
  // choice between the ways): the best assignment's fill folds; refined 2x it meshes with min
  // scaled Jacobian 0.16, where the 2nd best at the program's counts gives 0.70, and a better mean.
  const auto r = mesh_real("free_sans_3", SP::use_feature_templates(false));
  expect_valid_structured_mesh(r);
  EXPECT_EQ(r.corners.status, S2::Corner_status::OPTIMAL_AMONG_NOT_EXCLUDED);
  EXPECT_EQ(r.intervals.refinement, 1);
  const auto best = mesh_real("free_sans_3", SP::use_feature_templates(false).corner_attempts(1));
  ASSERT_EQ(best.intervals.refinement, 2);
  EXPECT_GT(r.corners.max_deviation_deg, best.corners.max_deviation_deg + 1);

  const std::string w = warning_starting(r, "the best corner assignment did not mesh (the structured mesh failed the self-check (");
  ASSERT_FALSE(w.empty());
  EXPECT_NE(w.find("); meshed with the 2nd best (beta "), std::string::npos) << w;
  const auto refined = quoted_quality(w, "; the best refined 2 times meshed too, with ");
  EXPECT_TRUE(ends_with(w, ", and was not kept")) << w;
  EXPECT_NEAR(refined.first, best.quality.min, 5e-4); // what the warning quotes is that mesh's
  EXPECT_NEAR(refined.second, best.quality.mean, 5e-4);
  EXPECT_TRUE(S2::internal::better_mesh(r, best));
  EXPECT_TRUE(has_stage(r, "refinement_not_kept"));
  EXPECT_EQ(types(mesh_real("free_sans_3").boundary), types(r.boundary));
}

TEST(Realize, TheMeanScaledJacobianDecidesOnlyBetweenMeshesAtTheSameRefinement)
{
  // Liberation Sans "d"'s two ways (measured 2026-12-24): its own corners at the program's
  // counts against its templates' best at 4 times the counts, whose mean the interior quads lift.
  S2::Submap_result_2<K> own, with;
  own.quality.min = 0.140;
  own.quality.mean = 0.703;
  with.quality.min = 0.058;
  with.quality.mean = 0.761;
  with.intervals.refinement = 4;
  EXPECT_TRUE(S2::internal::better_mesh(own, with));
  EXPECT_FALSE(S2::internal::better_mesh(with, own)); // the worst quad decides first
  with.intervals.refinement = 1;
  EXPECT_FALSE(S2::internal::better_mesh(own, with)); // at the same counts the mean is 0.058 lower
  with.quality.mean = 0.75;
  EXPECT_TRUE(S2::internal::better_mesh(own, with));
}

TEST(Realize, AFaceWhoseTemplateCornersDoNotMeshMeshesWithItsOwnCorners)
{
  // A circular segment of 150 degrees in 5 chords: the run turns too little for a second
  // template corner, so with the templates the types sum to at most 3 (two base corners and
  // one template END); the face's own corners put two ENDs on the run's 150-degree vertices.
  Polygon_with_holes segment;
  S2::IO::read_polygon_WKT_text("POLYGON ((-1 0, 1 0, 0.732050808 0.464101615, 0.267949192 0.732050808, "
                                "-0.267949192 0.732050808, -0.732050808 0.464101615, -1 0))", segment);
  const auto params = SP::element_size(0.2);
  const auto templated = with_features(segment, S2::internal::options(params));
  ASSERT_EQ(templated.features.size(), 1u);
  EXPECT_EQ(templated.features[0].source, "smooth run template");
  EXPECT_THROW(S2::internal::submap_with_retries<MIP>(templated, S2::internal::options(params), S2::Submap_traits_2<K>()), S2::Not_submappable);

  const auto r = S2::submap_2(segment, params);
  expect_valid_structured_mesh(r);
  EXPECT_TRUE(r.features.empty());
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_EQ(r.warnings.back().rfind("meshed without the feature templates, whose corners did not mesh (corner assignment (optimal): "
                                    "the admissible types (Eqs. 6-8, eps = 10.000000 deg) can sum to at most 3", 0), 0u)
    << r.warnings.back();
  const auto own = S2::submap_2(segment, params.use_feature_templates(false));
  const auto t = types(r.boundary);
  EXPECT_EQ(t, types(own.boundary));
  EXPECT_EQ(std::count(t.begin(), t.end(), 1), 4);
}

TEST(Realize, TheFaceOwnCornersWinWhereTheTemplatesCornersAreFlatter)
{
  // A square whose top is a 90-degree arc in 9 chords, bulging up: the arc template puts an
  // END on the middle chord vertex (170 degrees), so one of the 135-degree corners where the arc
  // meets the walls must be SIDE (realized beta 80). The face's own corners are the four real
  // ones (beta 40: the first chord leaves 5 degrees inside the tangent), and their mesh is better.
  Polygon p = polygon({{0, 0}, {4, 0}});
  const double r = 2 * std::sqrt(2.0);
  for(int j = 0; j <= 9; ++j) {
    const double t = (45 + 10 * j) * CGAL_PI / 180;
    p.push_back(Point(2 + r * std::cos(t), 2 + r * std::sin(t)));
  }
  const auto params = SP::element_size(0.3);
  const auto templated = with_features(Polygon_with_holes(p), S2::internal::options(params));
  ASSERT_EQ(templated.features.size(), 1u);
  EXPECT_EQ(templated.features[0].kind, S2::Feature_kind::ROUND);
  const auto with = S2::internal::best_corners<MIP>(templated.boundary, S2::internal::options(params), S2::Submap_traits_2<K>());
  ASSERT_TRUE(with.has_value());
  EXPECT_NEAR(S2::internal::realized_deviation_deg(*with), 80, 1e-6);

  const auto mesh = S2::submap_2(Polygon_with_holes(p), params);
  expect_valid_structured_mesh(mesh);
  EXPECT_FALSE(mesh.templates_used);
  EXPECT_TRUE(mesh.features.empty());
  EXPECT_NEAR(S2::internal::realized_deviation_deg(mesh.boundary), 40, 1e-6);
  const auto t = types(mesh.boundary);
  EXPECT_EQ(std::count(t.begin(), t.end(), 1), 4);
  EXPECT_EQ(std::count(t.begin(), t.end(), 0), long(t.size()) - 4);
  EXPECT_GT(mesh.quality.min, 0.7);
}

namespace {

// A tomb: a 4 x 2 base under a half circle of radius 2 in 10-degree chords, tangent to the walls,
// so that its only sharp vertices are the two at the base.
Polygon tangent_tomb()
{
  Polygon p = polygon({{0, 0}, {4, 0}, {4, 2}});
  for(int j = 1; j < 18; ++j) p.push_back(Point(2 + 2 * std::cos(j * CGAL_PI / 18), 2 + 2 * std::sin(j * CGAL_PI / 18)));
  p.push_back(Point(0, 2));
  return p;
}

// Distance from p to the segment ab.
double segment_distance(const Point& p, const Point& a, const Point& b)
{
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, K::Segment_2(a, b))));
}

} // namespace

TEST(CompositeSmoothRuns, DropsOnlySmoothVerticesEachWithinTheToleranceOfItsNewEdge)
{
  std::vector<std::string> warnings;
  const Polygon p = tangent_tomb();
  const Boundary b = S2::validate_polygon(Polygon_with_holes(p), warnings);
  const auto c = S2::composite_smooth_runs(b, 0.1, {{0, 10}});
  const auto& ring = c.polygon.outer_boundary();
  ASSERT_EQ(ring.size(), c.input_index[0].size());
  for(std::size_t k = 0; k < ring.size(); ++k) EXPECT_EQ(ring[k], p[c.input_index[0][k]]); // the index map is right
  const auto& kept = c.input_index[0];
  EXPECT_NE(std::find(kept.begin(), kept.end(), 0u), kept.end()); // the sharp base corners stay
  EXPECT_NE(std::find(kept.begin(), kept.end(), 1u), kept.end());
  EXPECT_NE(std::find(kept.begin(), kept.end(), 10u), kept.end()); // so does the vertex to keep
  ASSERT_EQ(c.dropped.size() + kept.size(), p.size());
  EXPECT_GE(c.dropped.size(), 8u);
  // Every dropped vertex lies within the tolerance of the edge between the kept vertices around it.
  double deviation = 0;
  for(const auto& [ring_index, i] : c.dropped) {
    EXPECT_EQ(ring_index, 0u);
    std::size_t a = i, z = i;
    while(std::find(kept.begin(), kept.end(), a) == kept.end()) a = (a + p.size() - 1) % p.size();
    while(std::find(kept.begin(), kept.end(), z) == kept.end()) z = (z + 1) % p.size();
    deviation = std::max(deviation, segment_distance(p[i], p[a], p[z]));
  }
  EXPECT_LE(deviation, 0.1);
  EXPECT_NEAR(deviation, c.max_deviation, 1e-12);
  // Chords of a circle all deviate: a tolerance below the smallest sagitta drops nothing.
  EXPECT_TRUE(S2::composite_smooth_runs(b, 1e-3, {}).dropped.empty());
}

TEST(CompositeSmoothRuns, KeepsTheRingsApart)
{
  // A small hole under the top of the arc, nearer to it than the tolerance: the outer ring
  // simplified without the hole cuts it, so with the hole other vertices are kept.
  std::vector<std::string> warnings;
  const Polygon hole = polygon({{1.95, 3.85}, {1.95, 3.9}, {2.05, 3.9}, {2.05, 3.85}});
  Polygon_with_holes holed(tangent_tomb());
  holed.add_hole(hole);
  const auto alone = S2::composite_smooth_runs(S2::validate_polygon(Polygon_with_holes(tangent_tomb()), warnings), 0.3, {});
  const auto with_hole = S2::composite_smooth_runs(S2::validate_polygon(holed, warnings), 0.3, {});
  Polygon_with_holes cut(alone.polygon.outer_boundary());
  cut.add_hole(hole);
  EXPECT_THROW(S2::validate_polygon(cut, warnings), S2::Invalid_input);
  EXPECT_NO_THROW(S2::validate_polygon(with_hole.polygon, warnings)); // simple rings, the hole inside
  EXPECT_LT(with_hole.input_index[0].size(), tangent_tomb().size()); // and the arc is still coarsened
  EXPECT_EQ(with_hole.input_index[1].size(), 4u); // the hole's corners are sharp
}

TEST(Realize, CompositeSmoothRunsLetTheCornersLeaveTheArcsNearly180DegreeVertices)
{
  // As given, two ENDs sit on 170-degree chord vertices of the arc (min SJ sin 170 = 0.17). With
  // a tolerance of 0.1 (5 % of the radius), the arc's vertices need not be nodes: the face is
  // meshed with fewer, sharper ones too, and that mesh is kept.
  const auto params = SP::element_size(0.25);
  const Polygon p = tangent_tomb();
  const auto given = S2::submap_2(p, params);
  expect_valid_structured_mesh(given);
  EXPECT_LT(given.quality.min, 0.18);
  EXPECT_TRUE(given.composite_dropped.empty());
  const auto r = S2::submap_2(p, params.composite_tolerance(0.1));
  expect_valid_structured_mesh(r);
  EXPECT_GT(r.quality.min, given.quality.min + 0.2);
  ASSERT_FALSE(r.composite_dropped.empty());
  EXPECT_EQ(r.boundary.vertices.size() + r.composite_dropped.size(), p.size());
  EXPECT_LE(r.composite_deviation, 0.1);
  // Every input vertex is a node or within the tolerance of the mesh's boundary.
  std::vector<std::pair<Point, Point>> edges;
  std::map<std::size_t, int> uses;
  for(const auto& q : r.mesh.quads)
    for(int k = 0; k < 4; ++k) ++uses[std::min(q[k], q[(k + 1) % 4]) * r.mesh.points.size() + std::max(q[k], q[(k + 1) % 4])];
  for(const auto& [key, n] : uses)
    if(n == 1) edges.push_back({r.mesh.points[key / r.mesh.points.size()], r.mesh.points[key % r.mesh.points.size()]});
  for(const auto& v : p) {
    double d = std::numeric_limits<double>::infinity();
    for(const auto& [a, b] : edges) d = std::min(d, segment_distance(v, a, b));
    EXPECT_LE(d, 0.1 * (1 + 1e-9)) << v;
  }
  // The user's types are read on input indices: a fixed vertex stays a node with its type.
  const auto fixed = S2::submap_2(p, params.composite_tolerance(0.1).fixed_vertex_types(S2::Fixed_vertex_types{{{0, 9}, S2::Vertex_type::SIDE}}));
  EXPECT_TRUE(std::none_of(fixed.composite_dropped.begin(), fixed.composite_dropped.end(),
                           [](const S2::Loop_index& i) { return i == S2::Loop_index{0, 9}; }));
}

TEST(Realize, TheCompositeToleranceIsForPolygons)
{
  try {
    S2::submap_2(tangent_tomb(), SP::element_size(0.25).composite_tolerance(-1));
    FAIL();
  } catch(const S2::Invalid_input& e) {
    EXPECT_EQ(std::string(e.what()), "the composite tolerance must be a finite distance, at least 0 (0: off), got -1");
  }
  S2::Curve_polygon_2<K> face;
  S2::IO::read_curve_polygon_WKT_file(std::string(SUBMAP_TEST_CORPUS) + "/tomb_arc.wkt", face);
  try {
    S2::submap_2(face, SP::element_size(0.25).composite_tolerance(0.1));
    FAIL();
  } catch(const S2::Invalid_input& e) {
    EXPECT_EQ(std::string(e.what()), "the composite tolerance applies to polygons; a face with arcs is meshed on its arcs");
  }
}
