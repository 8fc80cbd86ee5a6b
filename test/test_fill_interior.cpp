// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 5-7: fill, untangling, smoothing and the self-check, on every kind of shape.
#include "test_support.h"

#include <CGAL/Exact_rational.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cstring>
#include <limits>
#include <random>

using namespace submap_test;

namespace {

S2::Submap_result_2<K> mesh(const Polygon_with_holes& p, double size, bool smooth = true)
{
  return S2::submap_2(p, SP::element_size(size).do_smooth(smooth));
}

Polygon_with_holes scaled(const Polygon_with_holes& p, double s)
{
  Polygon q;
  for(const auto& v : p.outer_boundary()) q.push_back(Point(v.x() * s, v.y() * s));
  return Polygon_with_holes(q);
}

} // namespace

TEST(FillInterior, EveryCorpusShapeIsValidAndStructured)
{
  const std::vector<std::pair<const char*, double>> cases{
    {"rect", 0.5}, {"letter_L", 0.5}, {"letter_E", 0.5}, {"letter_F", 0.5}, {"letter_U", 0.5}, {"stair4", 0.25},
    {"hexagon", 0.5}, {"trapezoid", 0.4}, {"skewed_L", 0.4}, {"v_notch_20", 0.4}, {"v_notch_50", 0.4}};
  for(const auto& [name, size] : cases)
    for(bool smooth : {false, true}) {
      SCOPED_TRACE(std::string(name) + (smooth ? " smoothed" : " unsmoothed"));
      expect_valid_structured_mesh(mesh(read_corpus(name), size, smooth));
    }
}

TEST(FillInterior, CountsOfAMap)
{
  const auto r = mesh(read_corpus("rect"), 0.5); // 6 x 4
  EXPECT_EQ(r.mesh.number_of_quads(), 12u * 8u);
  EXPECT_EQ(r.mesh.number_of_nodes(), 13u * 9u);
  EXPECT_EQ(r.quality.min, 1.0);
  for(std::size_t v = 0; v < r.mesh.number_of_nodes(); ++v) {
    const auto& ik = r.mesh.logical[v];
    EXPECT_NEAR(r.mesh.points[v].x(), 0.5 * ik[0], 1e-12);
    EXPECT_NEAR(r.mesh.points[v].y(), 0.5 * ik[1], 1e-12);
  }
}

TEST(FillInterior, ReversalVertexIsSharedByFourQuadsAndTheSlitStaysOpen)
{
  const auto r = mesh(read_corpus("v_notch_20"), 0.4);
  expect_valid_structured_mesh(r);
  long tip = -1;
  for(std::size_t v = 0; v < r.boundary.vertices.size(); ++v) if(r.boundary.vertices[v].type == -2) tip = static_cast<long>(v);
  ASSERT_GE(tip, 0);
  std::size_t tip_node = 0, quads_at_tip = 0;
  for(std::size_t n = 0; n < r.mesh.number_of_nodes(); ++n) if(r.mesh.boundary_vertex[n] == tip) tip_node = n;
  for(const auto& q : r.mesh.quads) quads_at_tip += std::count(q.begin(), q.end(), tip_node);
  EXPECT_EQ(quads_at_tip, 4u);
  // Both walls of the slit have the same logical coordinates but distinct nodes.
  const auto& loop = r.mesh.boundary_loops[0];
  std::set<std::uint32_t> distinct(loop.begin(), loop.end());
  EXPECT_EQ(distinct.size(), loop.size());
  std::map<std::array<int, 2>, int> at;
  for(std::uint32_t n : loop) ++at[r.mesh.logical[n]];
  EXPECT_TRUE(std::any_of(at.begin(), at.end(), [](const auto& kv) { return kv.second == 2; }));
}

TEST(FillInterior, SmoothingNeverInvertsAndUntanglingRepairsFolds)
{
  std::mt19937 rng(7);
  for(const char* name : {"letter_E", "skewed_L", "v_notch_50", "hexagon"}) {
    auto r = mesh(read_corpus(name), 0.4, false);
    // Fold the mesh on purpose: move interior nodes by up to two element sizes.
    std::uniform_real_distribution<double> jitter(-0.8, 0.8);
    for(std::size_t v = 0; v < r.mesh.number_of_nodes(); ++v)
      if(!r.mesh.on_boundary[v]) r.mesh.points[v] = Point(r.mesh.points[v].x() + jitter(rng), r.mesh.points[v].y() + jitter(rng));
    const auto folded = S2::check_mesh(r.mesh, r.boundary);
    ASSERT_GT(folded.inverted, 0u) << name;
    // The overloads that take the quality measured on the mesh find the same.
    const auto quality = S2::measure_quality(r.mesh);
    const auto from_quality = S2::check_mesh(r.mesh, r.boundary, quality);
    EXPECT_EQ(from_quality.inverted, folded.inverted) << name;
    EXPECT_EQ(from_quality.failures(), folded.failures()) << name;
    auto copy = r.mesh;
    const auto u = S2::untangle_mesh(r.mesh);
    const auto u_from_quality = S2::untangle_mesh(copy, quality);
    EXPECT_EQ(u_from_quality.inverted_before, u.inverted_before) << name;
    EXPECT_EQ(u_from_quality.inverted_after, u.inverted_after) << name;
    EXPECT_EQ(copy.points, r.mesh.points) << name; // the same untangling
    EXPECT_EQ(u.inverted_before, folded.inverted);
    EXPECT_FALSE(u.pinned_by_boundary) << name; // only interior nodes moved
    EXPECT_EQ(u.inverted_after, 0u) << name;
    const double before = S2::measure_quality(r.mesh).min;
    S2::smooth_mesh(r.mesh, SP::element_size(0.4));
    EXPECT_TRUE(S2::check_mesh(r.mesh, r.boundary).valid()) << name;
    EXPECT_GE(S2::measure_quality(r.mesh).min, std::min(before, S2::poor_quality)) << name;
  }
}

TEST(FillInterior, TheSelfCheckFindsABrokenNeighbourhood)
{
  // The check trusts no stage: a mesh whose neighbours lie about the boundary, or with a quad
  // laid over another, fails it, whatever the quality says. Letter E at size 0.4, unsmoothed.
  const auto r = mesh(read_corpus("letter_E"), 0.4, false);
  ASSERT_TRUE(r.check.valid());
  using Mesh = S2::Quad_mesh_2<K>;
  const auto check = [&](const Mesh& m) { return S2::check_mesh(m, r.boundary); };
  // The first quad with a free side (side `free_side`), and the first with none.
  const std::size_t none = r.mesh.number_of_quads();
  std::size_t on_boundary = none, inside = none;
  int free_side = 0;
  for(std::size_t q = 0; q < r.mesh.number_of_quads(); ++q) {
    const auto& n = r.mesh.neighbors[q];
    const auto side = std::find(n.begin(), n.end(), Mesh::no_neighbor);
    if(side != n.end() && on_boundary == none) { on_boundary = q; free_side = int(side - n.begin()); }
    if(side == n.end() && inside == none) inside = q;
  }
  ASSERT_LT(on_boundary, r.mesh.number_of_quads());
  ASSERT_LT(inside, r.mesh.number_of_quads());
  {
    Mesh m = r.mesh; // a side on the boundary given a neighbour
    m.neighbors[on_boundary][free_side] = std::uint32_t(inside);
    const auto c = check(m);
    EXPECT_FALSE(c.valid());
    EXPECT_GE(c.nonconforming_edges, 1u);
  }
  {
    Mesh m = r.mesh; // an inner side said to be on the boundary
    m.neighbors[inside][0] = Mesh::no_neighbor;
    const auto c = check(m);
    EXPECT_FALSE(c.valid());
    EXPECT_GE(c.nonconforming_edges, 1u);
  }
  {
    Mesh m = r.mesh; // the boundary quad laid over the inner one, with its neighbours
    m.quads[inside] = m.quads[on_boundary];
    m.neighbors[inside] = m.neighbors[on_boundary];
    const auto c = check(m);
    EXPECT_FALSE(c.valid());
    EXPECT_GE(c.nonconforming_edges, 1u); // its boundary side taken twice
    EXPECT_GE(c.irregular_interior_nodes + c.wrong_vertex_types, 1u);
  }
}

TEST(FillInterior, UntanglingEndsWhereNoInteriorNodeCanHelp)
{
  // A 4 x 4 square with a strip one quad wide: the strip's quads have boundary nodes only.
  // Folding its last quad by moving a boundary node leaves the untangler nothing to move
  // there; it must end, leave the fold, and not touch the square's interior nodes, which no
  // ring round the fold reaches.
  Polygon_with_holes p;
  S2::IO::read_polygon_WKT_text("POLYGON ((0 0, 8 0, 8 1, 4 1, 4 4, 0 4, 0 0))", p);
  auto r = mesh(p, 1, false);
  ASSERT_EQ(r.mesh.number_of_quads(), 20u);
  std::size_t corner = r.mesh.number_of_nodes();
  for(std::size_t v = 0; v < r.mesh.number_of_nodes(); ++v)
    if(r.mesh.points[v] == Point(8, 1)) corner = v;
  ASSERT_LT(corner, r.mesh.number_of_nodes());
  r.mesh.points[corner] = Point(6.5, -0.5);
  const auto before = r.mesh.points;
  const auto u = S2::untangle_mesh(r.mesh);
  EXPECT_EQ(u.inverted_before, 1u);
  EXPECT_EQ(u.inverted_after, 1u);
  EXPECT_TRUE(u.pinned_by_boundary); // its corner at (8, 0) has three boundary nodes
  EXPECT_EQ(u.newton_steps, 0);
  EXPECT_EQ(r.mesh.points, before);
}

TEST(FillInterior, CornerAssignmentThatDoesNotMeshGivesWayToTheNextBest)
{
  // A V with serifs whose best corner assignment has no embedding of its intervals (the
  // logical polygon overlaps itself): with one attempt it is refused, by default a later
  // assignment meshes, and a warning says so.
  Polygon_with_holes star;
  S2::IO::read_polygon_WKT_text("POLYGON ((0 10, 3 10, 3 9.5, 2.2 9.5, 5 2.5, 7.8 9.5, 7 9.5, 7 10, 10 10, 10 9.5, 9.3 9.5, "
                                "5.6 0, 4.6 0, 0.8 9.5, 0 9.5, 0 10))", star);
  try {
    S2::submap_2(star, SP::element_size(0.5).corner_attempts(1));
    FAIL() << "the best assignment meshed: the test shape no longer tests the retry";
  } catch(const S2::Not_submappable& e) {
    // The interval stage refuses it, with the overlap or as infeasible: the fill never sees it.
    EXPECT_EQ(std::string(e.what()).rfind("interval assignment", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
  }
  const auto r = S2::submap_2(star, SP::element_size(0.5).corner_attempts(6));
  expect_valid_structured_mesh(r);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_EQ(r.warnings.back().rfind("the best corner assignment did not mesh (interval assignment", 0), 0u)
    << r.warnings.back();
  // The failed attempts' time is reported, before the stages of the one that meshed, and
  // counted in the meshing time.
  const auto stage = [&](const char* name) {
    return std::find_if(r.seconds.begin(), r.seconds.end(), [&](const auto& s) { return s.first == name; });
  };
  const auto failed = stage("failed_corner_attempts");
  ASSERT_NE(failed, r.seconds.end());
  EXPECT_GT(failed->second, 0);
  EXPECT_LT(failed, stage("fill"));
  EXPECT_GE(r.meshing_seconds(), failed->second);
  EXPECT_THROW(S2::submap_2(star, SP::element_size(0.5).corner_attempts(0)), S2::Invalid_input);
}

TEST(FillInterior, AFoldIsPutDownToTheVerticesAroundIt)
{
  // The letter L at size 0.5 (logical 0..12 by 0..16), as if the quad at its foot's tip, next
  // to (6, 0) and (6, 2), stayed inverted: the later assignments must change a type there (four
  // cells round the quad), not at the top of the stem.
  auto r = S2::submap_2(read_corpus("letter_L"), SP::element_size(0.5));
  std::size_t tip = r.mesh.number_of_quads(); // the cell [11, 12] x [0, 1]
  for(std::size_t q = 0; q < r.mesh.number_of_quads(); ++q)
    if(r.mesh.logical[r.mesh.quads[q][0]] == std::array<int, 2>{{11, 0}}) tip = q;
  ASSERT_LT(tip, r.mesh.number_of_quads());
  r.quality.scaled_jacobian[tip] = -0.5;
  std::vector<long> kept(r.boundary.vertices.size());
  for(std::size_t v = 0; v < kept.size(); ++v) kept[v] = long(v);
  const auto blamed = S2::internal::blamed_for_folds(r, kept);
  ASSERT_EQ(blamed.size(), r.boundary.vertices.size());
  const auto at = [&](double x, double y) {
    for(std::size_t v = 0; v < r.boundary.vertices.size(); ++v)
      if(r.boundary.vertices[v].point == Point(x, y)) return blamed[v];
    ADD_FAILURE() << "no vertex at " << x << " " << y;
    return std::uint8_t(0);
  };
  EXPECT_EQ(at(6, 0), 1);
  EXPECT_EQ(at(6, 2), 1);
  EXPECT_EQ(at(0, 8), 0);
  EXPECT_EQ(at(2, 8), 0);
  // No inverted quad: nothing to put it down to, every vertex counts.
  r.quality.scaled_jacobian[tip] = 1;
  EXPECT_TRUE(S2::internal::blamed_for_folds(r, kept).empty());
}

TEST(FillInterior, OverlappingLogicalPolygonIsRefused)
{
  // A figure-eight walk in the lattice: no quad mesh has it as boundary.
  std::vector<S2::Boundary_node_2<K>> loop;
  const std::vector<std::array<int, 2>> ik{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 0}, {1, -1}, {0, -1}};
  for(std::size_t s = 0; s < ik.size(); ++s) loop.push_back({Point(ik[s][0], ik[s][1]), ik[s], -1, 0});
  try {
    S2::fill_interior(std::vector<std::vector<S2::Boundary_node_2<K>>>{loop});
    FAIL();
  } catch(const S2::Not_submappable& e) {
    EXPECT_NE(std::string(e.what()).find("the logical polygon overlaps itself"), std::string::npos) << e.what();
  }
}

TEST(FillInterior, PeriodicLatticeIsACylinderWithNoSeam)
{
  // Period 8: the outer loop at k = 0 in +i, the hole at k = 3 in -i, both round the cylinder,
  // placed on circles of radius 4 and 2. 8 x 3 quads, 8 x 4 nodes, none duplicated at the seam.
  std::vector<std::vector<S2::Boundary_node_2<K>>> loops(2);
  const int P = 8;
  for(int j = 0; j < P; ++j) {
    const double a = 2 * CGAL_PI * j / P;
    loops[0].push_back({Point(4 * std::cos(a), 4 * std::sin(a)), {{j, 0}}, -1, 0});
    const double b = -2 * CGAL_PI * j / P;
    loops[1].push_back({Point(2 * std::cos(b), 2 * std::sin(b)), {{-j, 3}}, -1, 0});
  }
  const auto m = S2::fill_interior(loops, P);
  EXPECT_EQ(m.number_of_quads(), 24u);
  EXPECT_EQ(m.number_of_nodes(), 32u);
  const auto none = S2::Quad_mesh_2<K>::no_neighbor;
  for(std::size_t q = 0; q < m.number_of_quads(); ++q) { // east and west always; south and north inside
    const int k = m.logical[m.quads[q][0]][1];
    EXPECT_NE(m.neighbors[q][1], none);
    EXPECT_NE(m.neighbors[q][3], none);
    EXPECT_EQ(m.neighbors[q][0] == none, k == 0);
    EXPECT_EQ(m.neighbors[q][2] == none, k == 2);
  }
  std::size_t glued_across_the_seam = 0; // quads of column P-1 whose east neighbour is in column 0
  for(std::size_t q = 0; q < m.number_of_quads(); ++q)
    if(m.logical[m.quads[q][0]][0] == P - 1) glued_across_the_seam += m.logical[m.quads[q][1]][0] == 0;
  EXPECT_EQ(glued_across_the_seam, 3u);
  // Column interpolation: the middle nodes of each column lie on the radial segment between the loops.
  for(std::size_t n = 0; n < m.number_of_nodes(); ++n) {
    if(m.on_boundary[n]) continue;
    const double a = 2 * CGAL_PI * m.logical[n][0] / P, r = 4 - 2.0 * m.logical[n][1] / 3;
    EXPECT_NEAR(m.points[n].x(), r * std::cos(a), 1e-12);
    EXPECT_NEAR(m.points[n].y(), r * std::sin(a), 1e-12);
  }
  // The same loops without the period are no planar region: refused, not meshed.
  EXPECT_THROW(S2::fill_interior(loops), S2::Not_submappable);
}

TEST(FillInterior, TinyAndHugeCoordinates)
{
  for(double s : {1e-9, 1e-30, 1e9, 1e30}) {
    SCOPED_TRACE(s);
    const auto r = mesh(scaled(read_corpus("letter_E"), s), 0.5 * s);
    expect_valid_structured_mesh(r);
    EXPECT_EQ(r.mesh.number_of_quads(), 224u);
  }
}

TEST(FillInterior, CollinearRunsAndNearlyStraightVertices)
{
  const auto runs = mesh(Polygon_with_holes(polygon({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {0, 2}, {0, 1}})), 0.25);
  expect_valid_structured_mesh(runs);
  EXPECT_EQ(runs.mesh.number_of_quads(), 12u * 8u);
  for(double d : {1e-9, -1e-9}) {
    const auto r = mesh(Polygon_with_holes(polygon({{0, 0}, {1, d}, {2, 0}, {2, 1}, {0, 1}})), 0.25);
    expect_valid_structured_mesh(r);
    EXPECT_EQ(r.boundary.vertices[1].type, 0);
  }
}

TEST(FillInterior, TheUntanglersCornerHessianIsTheClampedSecondDerivative)
{
  // corner_energy() projects a corner's Hessian onto the positive semi-definite matrices in
  // closed form. Against central differences of its own gradient and energy, and Eigen's
  // eigensolver clamping that difference quotient's eigenvalues, on random corners and on the
  // special ones: a square corner (u on one of the determinant's eigenspaces), a mirrored one
  // (on the other), a flat one, an inverted one.
  using Untangler = S2::internal::Foldover_free_untangler<K>;
  using V4 = Eigen::Matrix<double, 4, 1>;
  using M4 = Eigen::Matrix<double, 4, 4>;
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0, 1);
  std::vector<V4> corners{V4(1, 0, 0, 1), V4(1, 0, 0, -1), V4(1, 0, 2, 0), V4(0.3, 0.9, 1.1, -0.2), V4(2, 0.5, 0.5, 2)};
  for(int t = 0; t < 200; ++t) corners.push_back(V4(normal(rng), normal(rng), normal(rng), normal(rng)));
  double worst_h = 0, worst_g = 0, most_negative = 0;
  for(const V4& u : corners)
    for(double eps : {1.0, 0.3, 0.1}) {
      V4 g;
      M4 H;
      Untangler::corner_energy(u, eps, g, H);
      const double step = 1e-5;
      M4 second;
      for(int k = 0; k < 4; ++k) {
        V4 up = u, down = u, g_up, g_down;
        up[k] += step;
        down[k] -= step;
        M4 ignored;
        const double e_up = Untangler::corner_energy(up, eps, g_up, ignored), e_down = Untangler::corner_energy(down, eps, g_down, ignored);
        worst_g = std::max(worst_g, std::abs((e_up - e_down) / (2 * step) - g[k]) / (1 + g.norm()));
        second.col(k) = (g_up - g_down) / (2 * step);
      }
      const Eigen::SelfAdjointEigenSolver<M4> eigen(0.5 * (second + second.transpose()));
      const M4 clamped = eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).asDiagonal() * eigen.eigenvectors().transpose();
      worst_h = std::max(worst_h, (clamped - H).norm() / (1 + clamped.norm()));
      EXPECT_LT((H - H.transpose()).norm(), 1e-12 * (1 + H.norm()));
      most_negative = std::min(most_negative, Eigen::SelfAdjointEigenSolver<M4>(H).eigenvalues().minCoeff() / (1 + H.norm()));
    }
  EXPECT_LT(worst_g, 1e-6);
  EXPECT_LT(worst_h, 1e-5);
  EXPECT_GT(most_negative, -1e-12);
}

TEST(FillInterior, TheScaledJacobianIsTheSameBitsTwoCornersAndFourOrEightQuadsAtATime)
{
  // scaled_jacobian() works two corners at a time where SSE2 is there, and measure_quality()
  // four or eight quads at a time where AVX2 or AVX-512 is; every mesh's quality and every
  // smoothing move rest on them giving scaled_jacobian_by_corner()'s bits exactly. Random
  // quads at scales from 1e-150 to 1e150, inverted and bow-tied ones among them, and the
  // special ones: a side of no length, a flat corner, a corner whose cross product is -0.
  using Q = std::array<double, 4>;
  std::vector<std::pair<Q, Q>> quads{{{0, 1, 1, 0}, {0, 0, 1, 1}},          // the unit square: 1
                                     {{0, 1, 1.5, 0.5}, {0, 0, 0.8660254037844386, 0.8660254037844386}}, // a rhombus of 60 degrees
                                     {{0, 1, 1, 1}, {0, 0, 1, 1}},          // corners 2 and 3 coincide: -1
                                     {{0, 0, 0, 0}, {0, 0, 0, 0}},          // a point
                                     {{0, 1, 2, 1}, {0, 0, 0, 1}},          // corner 1 flat: 0
                                     {{0, 0, 1, 1}, {0, 1, 1, 0}},          // clockwise: -1
                                     {{-0.0, 1, 1, -0.0}, {0, -0.0, 1, 1}}, // signed zeros
                                     {{-1, 0, -1, 0}, {0, 0, 0, -0.0}},     // flat, corners -0, +0, +0, +0: the first, -0
                                     {{0, 1e6, 1e6, 0}, {0, 0, 1, 1}},      // a long rectangle: 1
                                     {{0, 2, 1.5, 0.5}, {0, 0, 1, 1}},      // a trapezoid
                                     {{0, 2, 0.5, 0}, {0, 0, 0.5, 2}}};     // a dart, reflex at corner 2: inverted
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coordinate(-1, 1);
  for(double scale : {1e-150, 1e-8, 1.0, 3e5, 1e150})
    for(int t = 0; t < 2000; ++t) {
      Q x, y;
      for(int c = 0; c < 4; ++c) { x[c] = scale * coordinate(rng); y[c] = scale * coordinate(rng); }
      quads.emplace_back(x, y);
    }
  std::size_t inverted = 0;
  for(const auto& [x, y] : quads) {
    const double fast = S2::internal::scaled_jacobian(x, y), reference = S2::internal::scaled_jacobian_by_corner(x, y);
    EXPECT_EQ(std::memcmp(&fast, &reference, sizeof(double)), 0) << fast << " against " << reference;
    EXPECT_GE(fast, -1.0);
    EXPECT_LE(fast, 1.0);
    inverted += fast <= 0;
  }
  EXPECT_EQ(S2::internal::scaled_jacobian(quads[0].first, quads[0].second), 1.0);
  EXPECT_NEAR(S2::internal::scaled_jacobian(quads[1].first, quads[1].second), std::sqrt(3.0) / 2, 1e-15);
  EXPECT_EQ(S2::internal::scaled_jacobian(quads[2].first, quads[2].second), -1.0);
  EXPECT_EQ(S2::internal::scaled_jacobian(quads[3].first, quads[3].second), -1.0);
  EXPECT_EQ(S2::internal::scaled_jacobian(quads[4].first, quads[4].second), 0.0);
  EXPECT_EQ(S2::internal::scaled_jacobian(quads[5].first, quads[5].second), -1.0);
  EXPECT_TRUE(std::signbit(S2::internal::scaled_jacobian_by_corner(quads[7].first, quads[7].second)));
  EXPECT_EQ(S2::internal::scaled_jacobian(quads[8].first, quads[8].second), 1.0);
  EXPECT_LT(S2::internal::scaled_jacobian(quads[10].first, quads[10].second), 0.0);
  EXPECT_GT(inverted, 1000u); // random corners: most quads have an inverted corner

  // The same quads as a mesh, each on four nodes of its own (10,011 of them: four or eight at a
  // time, and three one at a time after), measured by measure_quality(): the same bits for
  // each; the least, mean, histogram and inverted quads of a plain loop over the definition,
  // quad q into lane q mod 8 of the sums; and the area within a few roundings of the exact sum
  // of the quads' areas (rational).
  S2::Quad_mesh_2<K> mesh;
  for(const auto& [x, y] : quads) {
    const auto first = static_cast<std::uint32_t>(mesh.points.size());
    for(int c = 0; c < 4; ++c) mesh.points.emplace_back(x[c], y[c]);
    mesh.quads.push_back({{first, first + 1, first + 2, first + 3}});
  }
  mesh.logical.resize(mesh.points.size());
  mesh.on_boundary.assign(mesh.points.size(), 1);
  mesh.boundary_vertex.assign(mesh.points.size(), -1);
  mesh.neighbors.resize(mesh.quads.size());
  const S2::Quality_report quality = S2::measure_quality(mesh);
  ASSERT_EQ(quads.size() % 8, 3u);
  ASSERT_EQ(quality.scaled_jacobian.size(), quads.size());
  double least = 1;
  std::array<double, 8> sums{};
  std::array<std::size_t, 10> histogram{};
  CGAL::Exact_rational exact_area = 0;
  double magnitudes = 0;
  for(std::size_t q = 0; q < quads.size(); ++q) {
    const auto& [x, y] = quads[q];
    const double reference = S2::internal::scaled_jacobian_by_corner(x, y);
    EXPECT_EQ(std::memcmp(&quality.scaled_jacobian[q], &reference, sizeof(double)), 0) << q << ": " << quality.scaled_jacobian[q] << " against " << reference;
    least = std::min(least, reference);
    sums[q % 8] += reference;
    ++histogram[std::min<std::size_t>(9, static_cast<std::size_t>(std::max(0.0, reference) * 10))];
    const double a = 0.5 * S2::internal::twice_area(x, y);
    exact_area += a;
    magnitudes += std::abs(a);
  }
  double sum = 0;
  for(const double lane : sums) sum += lane;
  EXPECT_EQ(quality.min, least);
  EXPECT_EQ(quality.mean, sum / double(quads.size()));
  EXPECT_EQ(quality.histogram, histogram);
  EXPECT_EQ(quality.inverted, inverted);
  const double area = CGAL::to_double(exact_area);
  EXPECT_LE(std::abs(quality.area - area), 4 * std::numeric_limits<double>::epsilon() * std::abs(area) + 1e-25 * magnitudes)
      << quality.area << " against " << area;
#ifdef CGAL_SUBMAP_2_HAS_X86_SIMD_PATHS
  // measure_quality() takes the widest path the processor has; where it has AVX-512, the AVX2
  // path must give the same bits too, for the Jacobians, the area and the summary; and the
  // summary taken one quad at a time, the same.
  if(S2::internal::has_avx2()) {
    S2::Quality_report four;
    four.scaled_jacobian.assign(quads.size(), 2.0);
    S2::internal::Area_sum four_area;
    S2::internal::measure_quads_avx2(mesh, four, four_area);
    EXPECT_EQ(std::memcmp(four.scaled_jacobian.data(), quality.scaled_jacobian.data(), quads.size() * sizeof(double)), 0);
    const double by_four = four_area.area();
    EXPECT_EQ(std::memcmp(&by_four, &quality.area, sizeof(double)), 0) << by_four << " against " << quality.area;
    S2::internal::Quality_sums by_avx2, by_one;
    std::size_t q = S2::internal::summarize_avx2(quality.scaled_jacobian.data(), quads.size(), by_avx2);
    for(; q < quads.size(); ++q) by_avx2.add(q, quality.scaled_jacobian[q]);
    for(q = 0; q < quads.size(); ++q) by_one.add(q, quality.scaled_jacobian[q]);
    for(const auto* summed : {&by_avx2, &by_one}) {
      S2::Quality_report summary = quality;
      summed->summarize(summary);
      EXPECT_EQ(std::memcmp(&summary.min, &quality.min, sizeof(double)), 0);
      EXPECT_EQ(std::memcmp(&summary.mean, &quality.mean, sizeof(double)), 0);
      EXPECT_EQ(summary.histogram, quality.histogram);
      EXPECT_EQ(summary.inverted, quality.inverted);
    }
  }
#endif
}
