// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 2: feature templates on polyline boundaries, their treatment, and the meshes they give.
#include "test_support.h"

#include <random>

using namespace submap_test;

namespace {

using Kind = S2::Feature_kind;

S2::Submap_result_2<K> mesh(const Polygon_with_holes& p, double size, bool templates = true,
                            S2::Corner_classifier classifier = S2::Corner_classifier::OPTIMAL)
{
  return S2::submap_2(p, SP::element_size(size).use_feature_templates(templates).classifier(classifier));
}

std::vector<Kind> kinds(const S2::Submap_result_2<K>& r)
{
  std::vector<Kind> k;
  for(const auto& f : r.features) k.push_back(f.kind);
  return k;
}

// Appends the arc from angle a0 to a1 (degrees) around c, m segments, endpoints included.
void arc(Polygon& p, double cx, double cy, double r, double a0, double a1, int m, bool with_first = true)
{
  for(int j = with_first ? 0 : 1; j <= m; ++j) {
    const double a = (a0 + (a1 - a0) * j / m) * CGAL_PI / 180;
    p.push_back(Point(cx + r * std::cos(a), cy + r * std::sin(a)));
  }
}

// An L whose reflex corner is a concave quarter arc of radius 1 in m segments.
Polygon filleted_L(int m)
{
  Polygon p;
  p.push_back(Point(0, 0)); p.push_back(Point(6, 0)); p.push_back(Point(6, 2));
  arc(p, 3, 3, 1, 270, 180, m); // from (3, 2) to (2, 3), clockwise: concave
  p.push_back(Point(2, 8)); p.push_back(Point(0, 8));
  return p;
}

// A user's model of SubmapFeatureTemplate_2: vertices 3 to 11 of ring 0, a concave quarter.
struct Marker
{
  template <class Kernel, class Traits>
  void detect(const S2::Submap_boundary_2<Kernel>&, std::vector<S2::Feature_2>& out, const Traits&) const
  {
    S2::Feature_2 f;
    f.source = "marker";
    for(std::size_t v = 3; v <= 11; ++v) f.chain.push_back(v);
    f.turning_deg = -90;
    f.corners = 1;
    f.kind = Kind::FILLET;
    out.push_back(f);
  }
};

} // namespace

TEST(MatchFeatures, PublicCorpusTemplateCases)
{
  const auto fq = mesh(read_corpus("fillet_quarter"), 0.4);
  expect_valid_structured_mesh(fq);
  ASSERT_EQ(kinds(fq), (std::vector<Kind>{Kind::FILLET}));
  ASSERT_EQ(fq.features[0].virtual_vertices.size(), 1u);
  EXPECT_EQ(fq.features[0].virtual_vertices[0], fq.features[0].chain[2]); // the middle of 5
  EXPECT_EQ(fq.boundary.vertices[fq.features[0].virtual_vertices[0]].type, -1);

  const auto fo = mesh(read_corpus("fillet_outer"), 0.4);
  expect_valid_structured_mesh(fo);
  EXPECT_EQ(kinds(fo), (std::vector<Kind>{Kind::ROUND, Kind::ROUND}));
  for(const auto& f : fo.features) EXPECT_EQ(fo.boundary.vertices[f.virtual_vertices.at(0)].type, 1);

  const auto half = mesh(read_corpus("half_circle_end"), 0.4);
  expect_valid_structured_mesh(half);
  ASSERT_EQ(kinds(half), (std::vector<Kind>{Kind::ROUND}));
  EXPECT_EQ(half.features[0].corners, 2);
  EXPECT_NEAR(half.features[0].turning_deg, 180, 1e-9);

  const auto three = mesh(read_corpus("three_quarter_round"), 0.3);
  expect_valid_structured_mesh(three);
  ASSERT_EQ(kinds(three), (std::vector<Kind>{Kind::ROUND}));
  EXPECT_EQ(three.features[0].corners, 3);

  const auto disk = mesh(read_corpus("disk"), 0.4);
  expect_valid_structured_mesh(disk);
  ASSERT_EQ(kinds(disk), (std::vector<Kind>{Kind::ROUND}));
  EXPECT_TRUE(disk.features[0].whole_loop);
  const auto& vv = disk.features[0].virtual_vertices;
  ASSERT_EQ(vv.size(), 4u);
  const std::size_t n = disk.boundary.vertices.size();
  for(std::size_t j = 0; j < 4; ++j) EXPECT_EQ((vv[(j + 1) % 4] + n - vv[j]) % n, n / 4); // equally spaced

  const auto chamfer = mesh(read_corpus("chamfer"), 0.4);
  expect_valid_structured_mesh(chamfer);
  ASSERT_EQ(kinds(chamfer), (std::vector<Kind>{Kind::CHAMFER}));
  const auto& c = chamfer.features[0].chain;
  EXPECT_EQ(chamfer.boundary.vertices[c[0]].type + chamfer.boundary.vertices[c[1]].type, 1); // one END, one SIDE

  for(const char* ring : {"ring_25", "ring_50", "ring_75"}) {
    const auto r = mesh(read_corpus(ring), 0.4);
    expect_valid_structured_mesh(r);
    EXPECT_EQ(kinds(r), (std::vector<Kind>{Kind::RING, Kind::RING})) << ring;
    for(const auto& f : r.features) EXPECT_TRUE(f.virtual_vertices.empty()) << ring;
    EXPECT_GT(r.quality.min, 0.9) << ring;
  }
}

TEST(MatchFeatures, ArcsOf2To32SegmentsPerQuarter)
{
  for(int m : {2, 3, 4, 8, 16, 32}) {
    SCOPED_TRACE(m);
    const auto r = mesh(Polygon_with_holes(filleted_L(m)), 0.25);
    expect_valid_structured_mesh(r);
    ASSERT_EQ(kinds(r), (std::vector<Kind>{Kind::FILLET}));
    EXPECT_EQ(r.features[0].chain.size(), static_cast<std::size_t>(m + 1));
    EXPECT_NEAR(r.features[0].radius, 1.0, 1e-9);
  }
}

TEST(MatchFeatures, NearMissesAreNotFeatures)
{
  Polygon sixty; // a 60-degree arc, tangent to both its edges
  sixty.push_back(Point(0, 0));
  arc(sixty, 6, 1, 1, -90, -30, 3);
  sixty.push_back(Point(6.8660254 + 1.5, 0.5 + 1.5 * std::sqrt(3.0)));
  sixty.push_back(Point(0, 0.5 + 1.5 * std::sqrt(3.0)));
  ASSERT_TRUE(sixty.is_simple());
  EXPECT_TRUE(mesh(Polygon_with_holes(sixty), 0.4).features.empty());

  Polygon bumpy = filleted_L(8); // push the arc's points off the circle by up to 5 %
  Polygon moved;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> off(-0.05, 0.05);
  for(std::size_t i = 0; i < bumpy.size(); ++i) {
    const Point& p = bumpy[i];
    const bool inside_arc = i > 3 && i < 11; // the arc is vertices 3 to 11
    const double s = inside_arc ? 1 + off(rng) : 1;
    moved.push_back(Point(3 + (p.x() - 3) * s, 3 + (p.y() - 3) * s));
  }
  std::vector<std::string> warnings;
  Boundary b = classified(Polygon_with_holes(moved));
  EXPECT_TRUE(S2::match_features(b, warnings).empty());
}

TEST(MatchFeatures, TemplatesBeatAngleOnlyOnTheFigure10Knob)
{
  // Angle-only types (Eq. 1) call the knob's vertices SIDE and do not sum to 4; with the
  // template the same classifier gets three ENDs on the knob.
  EXPECT_THROW(mesh(read_corpus("three_quarter_round"), 0.3, false, S2::Corner_classifier::ANGLE), S2::Not_submappable);
  const auto with = mesh(read_corpus("three_quarter_round"), 0.3, true, S2::Corner_classifier::ANGLE);
  expect_valid_structured_mesh(with);
  EXPECT_GE(with.quality.min, 0.5 - 1e-9);
  // The same for every filleted, rounded or chamfered face of the corpus.
  for(const auto& [name, size] : std::vector<std::pair<const char*, double>>{
        {"fillet_quarter", 0.4}, {"fillet_outer", 0.4}, {"half_circle_end", 0.4}, {"disk", 0.4}, {"chamfer", 0.4}}) {
    SCOPED_TRACE(name);
    EXPECT_THROW(mesh(read_corpus(name), size, false, S2::Corner_classifier::ANGLE), S2::Not_submappable);
    expect_valid_structured_mesh(mesh(read_corpus(name), size, true, S2::Corner_classifier::ANGLE));
  }
}

TEST(MatchFeatures, RoundedRectanglesWithRandomRadii)
{
  // The templates' corners are kept although the face's own, two on the coarsest round and
  // none on the finest, can deviate less: they would shear the mesh (submap_validated()).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> radius(0.3, 1.5);
  std::uniform_int_distribution<int> segments(3, 8);
  for(int trial = 0; trial < 10; ++trial) {
    SCOPED_TRACE(trial);
    Polygon p;
    const double w = 8, h = 5;
    const double r[4] = {radius(rng), radius(rng), radius(rng), radius(rng)};
    arc(p, w - r[0], r[0], r[0], -90, 0, segments(rng));
    arc(p, w - r[1], h - r[1], r[1], 0, 90, segments(rng));
    arc(p, r[2], h - r[2], r[2], 90, 180, segments(rng));
    arc(p, r[3], r[3], r[3], 180, 270, segments(rng));
    const auto result = mesh(Polygon_with_holes(p), 0.25);
    expect_valid_structured_mesh(result);
    EXPECT_EQ(kinds(result), (std::vector<Kind>{Kind::ROUND, Kind::ROUND, Kind::ROUND, Kind::ROUND}));
  }
}

TEST(MatchFeatures, Figure14MixOfChamferFilletAndRound)
{
  // Also the case for measuring both ways: the face's own corners deviate less and give a better
  // worst quad, but map the L to a distorted rectangle (mean SJ 0.895 against 0.984).
  Polygon p;
  p.push_back(Point(0, 0)); p.push_back(Point(9.5, 0)); p.push_back(Point(10, 0.5)); // chamfer
  p.push_back(Point(10, 3));
  arc(p, 5, 4, 1, 270, 180, 6); // concave fillet from (5, 3) to (4, 4)
  p.push_back(Point(4, 6));
  arc(p, 2, 6, 2, 0, 90, 6, false); // convex round from (4, 6) to (2, 8)
  p.push_back(Point(0, 8));
  ASSERT_TRUE(p.is_simple());
  const auto r = mesh(Polygon_with_holes(p), 0.25);
  expect_valid_structured_mesh(r);
  auto k = kinds(r);
  std::sort(k.begin(), k.end());
  EXPECT_EQ(k, (std::vector<Kind>{Kind::ROUND, Kind::FILLET, Kind::CHAMFER}));
}

TEST(MatchFeatures, ChamferAcrossAReflexCornerMayBeCornerOrSide)
{
  // An L whose reflex corner is cut by a short edge: its two vertices (about 225 degrees) may
  // be CORNER or SIDE, not END; the face meshes with one CORNER there.
  const Polygon p = polygon({{0, 0}, {6, 0}, {6, 2}, {2.5, 2}, {2, 2.5}, {2, 6}, {0, 6}});
  const auto r = mesh(Polygon_with_holes(p), 0.25);
  expect_valid_structured_mesh(r);
  ASSERT_EQ(kinds(r), std::vector<Kind>{Kind::CHAMFER});
  int corners = 0;
  for(std::size_t v : r.features[0].chain) {
    EXPECT_EQ(r.boundary.vertices[v].min_type, -1);
    EXPECT_EQ(r.boundary.vertices[v].max_type, 0);
    corners += r.boundary.vertices[v].type == -1;
  }
  EXPECT_EQ(corners, 1);
}

TEST(MatchFeatures, MarkedByHandAndUserTemplates)
{
  // Templates off: a hand mark on the fillet's chain still gets its treatment.
  const auto r = S2::submap_2(Polygon_with_holes(filleted_L(8)),
                              SP::element_size(0.25).use_feature_templates(false).marked_features(S2::Feature_marks{{0, 3, 11}}));
  ASSERT_EQ(r.features.size(), 1u);
  EXPECT_EQ(r.features[0].source, "user");
  EXPECT_EQ(r.features[0].kind, Kind::FILLET);
  EXPECT_EQ(r.boundary.vertices[r.features[0].virtual_vertices.at(0)].input_index, 7u);
  expect_valid_structured_mesh(r);

  // A user's model of SubmapFeatureTemplate_2 (Marker, above), in place of the built-in ones:
  // in stage 2 alone, and from the entry point.
  std::vector<std::string> warnings;
  Boundary b = classified(Polygon_with_holes(filleted_L(8)));
  const auto features = S2::match_features(b, warnings, SP::feature_templates(std::make_tuple(Marker())));
  ASSERT_EQ(features.size(), 1u);
  EXPECT_EQ(features[0].source, "marker");
  EXPECT_TRUE(b.vertices[7].template_corner);
  const auto marked = S2::submap_2(Polygon_with_holes(filleted_L(8)), SP::feature_templates(std::make_tuple(Marker())).element_size(0.25));
  ASSERT_EQ(marked.features.size(), 1u);
  EXPECT_EQ(marked.features[0].source, "marker");
  EXPECT_TRUE(marked.templates_used);
  EXPECT_EQ(marked.boundary.vertices[marked.features[0].virtual_vertices.at(0)].input_index, 7u);
  expect_valid_structured_mesh(marked);

  EXPECT_THROW(S2::submap_2(Polygon_with_holes(filleted_L(8)), SP::element_size(0.25).marked_features(S2::Feature_marks{{0, 3, 99}})),
               S2::Invalid_input);
}
