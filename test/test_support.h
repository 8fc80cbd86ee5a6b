// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the stage tests (and their precompiled header): polygons from coordinates, the
// pipeline run stage by stage, and mesh checks that do not trust the package's own.
#ifndef SUBMAP_2_TEST_SUPPORT_H
#define SUBMAP_2_TEST_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Submap_2.h>
#include <CGAL/Submap_2/IO/read_WKT.h>

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace submap_test {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Polygon = CGAL::Polygon_2<K>;
using Polygon_with_holes = CGAL::Polygon_with_holes_2<K>;
using MIP = CGAL::Submap_2::GLPK_mixed_integer_program_traits<>;
using Boundary = CGAL::Submap_2::Submap_boundary_2<K>;
namespace S2 = CGAL::Submap_2;
namespace SP = CGAL::Submap_2::parameters;

inline Polygon polygon(const std::vector<std::pair<double, double>>& xy)
{
  Polygon p;
  for(const auto& [x, y] : xy) p.push_back(Point(x, y));
  return p;
}

inline Polygon_with_holes read_corpus(const std::string& name)
{
  Polygon_with_holes p;
  S2::IO::read_polygon_WKT_file(std::string(SUBMAP_TEST_CORPUS) + "/" + name + ".wkt", p);
  return p;
}

template <class NamedParameters = SP::Default_named_parameters>
Boundary classified(const Polygon_with_holes& p, const NamedParameters& np = SP::default_values())
{
  std::vector<std::string> warnings;
  Boundary b = S2::validate_polygon(p, warnings);
  S2::classify_vertices(b, np);
  return b;
}

inline std::vector<int> types(const Boundary& b)
{
  std::vector<int> t;
  for(const auto& v : b.vertices) t.push_back(v.type);
  return t;
}

// Types in input order of the outer ring, so expectations read like the WKT.
inline std::map<std::size_t, int> types_by_input_index(const Boundary& b)
{
  std::map<std::size_t, int> t;
  for(const auto& v : b.vertices) if(v.loop == 0 && !v.is_virtual) t[v.input_index] = v.type;
  return t;
}

inline double polygon_area(const Boundary& b)
{
  double a = 0;
  for(std::size_t v = 0; v < b.vertices.size(); ++v) {
    const Point& p = b.vertices[v].point; const Point& q = b.vertices[b.next(v)].point;
    a += 0.5 * (p.x() * q.y() - q.x() * p.y());
  }
  return a;
}

// Independent of check_mesh(): counts quads per node, orientation and area directly.
inline void expect_valid_structured_mesh(const S2::Submap_result_2<K>& r)
{
  const auto& m = r.mesh;
  ASSERT_GT(m.number_of_quads(), 0u);
  std::vector<int> count(m.number_of_nodes(), 0);
  double area = 0;
  for(const auto& q : m.quads) {
    for(int c = 0; c < 4; ++c) {
      ++count[q[c]];
      const Point& a = m.points[q[(c + 3) % 4]]; const Point& p = m.points[q[c]]; const Point& b = m.points[q[(c + 1) % 4]];
      EXPECT_EQ(CGAL::orientation(a, p, b), CGAL::LEFT_TURN) << "non-convex or inverted corner";
    }
    const Point& p0 = m.points[q[0]]; const Point& p1 = m.points[q[1]]; const Point& p2 = m.points[q[2]]; const Point& p3 = m.points[q[3]];
    area += 0.5 * ((p0.x() - p2.x()) * (p1.y() - p3.y()) - (p1.x() - p3.x()) * (p0.y() - p2.y()));
  }
  for(std::size_t v = 0; v < m.number_of_nodes(); ++v) {
    if(!m.on_boundary[v]) { EXPECT_EQ(count[v], 4) << "interior node " << v; continue; }
    const long b = m.boundary_vertex[v];
    EXPECT_EQ(count[v], 2 - (b >= 0 ? r.boundary.vertices[b].type : 0)) << "boundary node " << v;
  }
  for(const auto& v : r.boundary.vertices) {
    bool found = false;
    for(std::size_t n = 0; n < m.number_of_nodes() && !found; ++n) found = m.points[n] == v.point;
    EXPECT_TRUE(found) << "polygon vertex " << v.input_index << " is no mesh node";
  }
  // The polygon's area, or where chords of arcs carry nodes on their circle, the area inside the
  // boundary nodes.
  double expected = polygon_area(r.boundary);
  if(!r.boundary.circles.empty()) {
    expected = 0;
    for(const auto& loop : m.boundary_loops)
      for(std::size_t k = 0; k < loop.size(); ++k) {
        const Point& p = m.points[loop[k]]; const Point& q = m.points[loop[(k + 1) % loop.size()]];
        expected += 0.5 * (p.x() * q.y() - q.x() * p.y());
      }
  }
  EXPECT_NEAR(area, expected, 1e-9 * std::abs(expected));
  EXPECT_TRUE(r.check.valid()) << r.check.failures();
  EXPECT_GT(r.quality.min, 0.0);
}

} // namespace submap_test

#endif // SUBMAP_2_TEST_SUPPORT_H
