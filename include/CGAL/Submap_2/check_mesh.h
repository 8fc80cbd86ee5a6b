// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 7: the self-check every returned mesh has passed.
#ifndef CGAL_SUBMAP_2_CHECK_MESH_H
#define CGAL_SUBMAP_2_CHECK_MESH_H

#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/internal/huge_pages.h>
#include <CGAL/Submap_2/measure_quality.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// What the self-check found: every count is 0 in a mesh that `submap_2()` returns.
struct Mesh_check
{
  std::size_t inverted = 0;                  ///< quads with a corner Jacobian <= 0
  std::size_t irregular_interior_nodes = 0;  ///< interior nodes not shared by exactly 4 quads
  std::size_t wrong_vertex_types = 0;        ///< boundary nodes whose quad count is not 2 - alpha
  std::size_t nonconforming_edges = 0;       ///< boundary steps not matching exactly one free quad side
  std::size_t nodes_off_boundary = 0;        ///< boundary nodes off their polygon edge
  double area_relative_error = 0;            ///< |mesh area - polygon area| / polygon area

  /// Every interior node in 4 quads, every boundary node in 2 - alpha.
  bool structured() const { return irregular_interior_nodes == 0 && wrong_vertex_types == 0; }
  /// Structured, with no inverted quad, conforming to the polygon and covering its area.
  bool valid() const
  {
    return inverted == 0 && structured() && nonconforming_edges == 0 && nodes_off_boundary == 0 &&
           area_relative_error <= 1e-9;
  }
  /// What failed, as text ("3 inverted quads; ..."); empty for a valid mesh.
  std::string failures() const
  {
    std::string s;
    const auto add = [&](std::size_t n, const char* what) { if(n) s += (s.empty() ? "" : "; ") + std::to_string(n) + " " + what; };
    add(inverted, "inverted quads");
    add(irregular_interior_nodes, "interior nodes not shared by 4 quads");
    add(wrong_vertex_types, "boundary nodes whose quad count does not match their type");
    add(nonconforming_edges, "boundary edges not matching the quads");
    add(nodes_off_boundary, "boundary nodes off the polygon");
    if(area_relative_error > 1e-9) s += (s.empty() ? "" : "; ") + std::string("mesh area differs from polygon area by ") + std::to_string(area_relative_error);
    return s;
  }
};

/// \ingroup PkgSubmap2Stages
/// Checks `mesh` against `boundary` without trusting the stages that made it: all quads
/// counter-clockwise and not inverted, every interior node in exactly 4 quads, every polygon
/// vertex in `2 - alpha` quads and every other boundary node in 2, each free quad side a
/// boundary step and each boundary step the free side of exactly one quad, boundary nodes on
/// their edges (on their circle, for the chords of a sampled arc) (to `1e-12` of the polygon's
/// size, plus four units of rounding at the polygon's coordinates), and the mesh area equal to
/// the polygon area (to `1e-9`, relative), or, where chords of circles carry nodes, the area
/// inside the boundary nodes. Positive quads whose areas add up to the face's, with a
/// conforming boundary, cannot overlap. The quads' inversions and their area are read from
/// `quality`, which `measure_quality()` measured on `mesh` as it is: `submap_2()` measures it
/// anyway, and the pass that loads every corner of every quad is most of the check's work.
template <class K>
Mesh_check check_mesh(const Quad_mesh_2<K>& mesh, const Submap_boundary_2<K>& boundary, const Quality_report& quality);

/// \ingroup PkgSubmap2Stages
/// The same check, with the quads' scaled Jacobians measured here.
template <class K>
Mesh_check check_mesh(const Quad_mesh_2<K>& mesh, const Submap_boundary_2<K>& boundary)
{
  return check_mesh(mesh, boundary, measure_quality(mesh));
}

template <class K>
Mesh_check check_mesh(const Quad_mesh_2<K>& mesh, const Submap_boundary_2<K>& boundary, const Quality_report& quality)
{
  CGAL_precondition(mesh.has_consistent_arrays() && boundary.has_consistent_loops() &&
                    quality.scaled_jacobian.size() == mesh.number_of_quads());
  Mesh_check r;
  const std::size_t n = mesh.number_of_nodes();
  constexpr std::uint32_t none = UINT32_MAX;
  std::vector<std::uint32_t> count, next_on_boundary;
  std::vector<std::uint8_t> used;
  internal::assign_in_huge_pages(count, n, std::uint32_t(0));
  internal::assign_in_huge_pages(next_on_boundary, n, none);
  internal::assign_in_huge_pages(used, n, std::uint8_t(0));
  for(const auto& loop : mesh.boundary_loops)
    for(std::size_t s = 0; s < loop.size(); ++s) next_on_boundary[loop[s]] = loop[(s + 1) % loop.size()];

  r.inverted = quality.inverted;
  // Each free side must be a boundary step, and each boundary step the free side of one quad.
  // A side with a neighbour is not looked up on the boundary (most of this loop's loads until
  // session 30): were it a boundary step, either no free side takes that step (found below) or
  // two quads overlap along it.
  for(std::size_t q = 0; q < mesh.number_of_quads(); ++q) {
    const auto& quad = mesh.quads[q];
    const auto& neighbors = mesh.neighbors[q];
    for(int c = 0; c < 4; ++c) ++count[quad[c]];
    for(int c = 0; c < 4; ++c) {
      if(neighbors[c] != Quad_mesh_2<K>::no_neighbor) continue;
      const std::uint32_t a = quad[c], b = quad[(c + 1) % 4];
      if(next_on_boundary[a] == b) { if(used[a]++) ++r.nonconforming_edges; }
      else ++r.nonconforming_edges;
    }
  }
  for(const auto& loop : mesh.boundary_loops)
    for(std::uint32_t a : loop) if(!used[a]) ++r.nonconforming_edges;

  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for(const auto& vertex : boundary.vertices) {
    const double px = CGAL::to_double(vertex.point.x()), py = CGAL::to_double(vertex.point.y());
    xmin = std::min(xmin, px); xmax = std::max(xmax, px); ymin = std::min(ymin, py); ymax = std::max(ymax, py);
  }
  // The area the mesh must have: the polygon's, or where chords of circles are split by nodes
  // on the circle, that of the polygon of the boundary nodes (all on the boundary, checked below).
  double polygon_area = boundary.signed_area();
  if(!boundary.circles.empty()) {
    polygon_area = 0;
    const auto& o = mesh.points[mesh.boundary_loops.front().front()];
    const double ox = CGAL::to_double(o.x()), oy = CGAL::to_double(o.y());
    for(const auto& loop : mesh.boundary_loops)
      for(std::size_t k = 0; k < loop.size(); ++k) {
        const auto& p = mesh.points[loop[k]];
        const auto& q = mesh.points[loop[(k + 1) % loop.size()]];
        polygon_area += 0.5 * ((CGAL::to_double(p.x()) - ox) * (CGAL::to_double(q.y()) - oy) -
                               (CGAL::to_double(q.x()) - ox) * (CGAL::to_double(p.y()) - oy));
      }
  }
  // Relative to the face, plus the rounding of coordinates of the face's magnitude: far from
  // the origin a node on an edge is only as close to it as the spacing of doubles there.
  const double magnitude = std::max({std::abs(xmin), std::abs(xmax), std::abs(ymin), std::abs(ymax)});
  const double tolerance = 1e-12 * std::max(xmax - xmin, ymax - ymin) + 4 * magnitude * std::numeric_limits<double>::epsilon();
  for(std::size_t v = 0; v < n; ++v) {
    if(!mesh.on_boundary[v]) { if(count[v] != 4) ++r.irregular_interior_nodes; continue; }
    const long b = mesh.boundary_vertex[v];
    if(count[v] != static_cast<std::uint32_t>(2 - (b >= 0 ? boundary.vertices[b].type : 0))) ++r.wrong_vertex_types;
  }
  for(const auto& loop : mesh.boundary_loops) {
    // Between consecutive polygon vertices, each node must lie on that edge.
    std::size_t s0 = 0;
    while(s0 < loop.size() && mesh.boundary_vertex[loop[s0]] < 0) ++s0;
    if(s0 == loop.size()) { r.nodes_off_boundary += loop.size(); continue; }
    long e = -1;
    for(std::size_t k = 0; k < loop.size(); ++k) {
      const std::uint32_t node = loop[(s0 + k) % loop.size()];
      if(mesh.boundary_vertex[node] >= 0) {
        e = mesh.boundary_vertex[node];
        if(!(mesh.points[node] == boundary.vertices[e].point)) ++r.nodes_off_boundary;
        continue;
      }
      const auto& p = boundary.vertices[e].point;
      const auto& q = boundary.vertices[boundary.next(e)].point;
      const auto& m = mesh.points[node];
      const double ax = CGAL::to_double(q.x()) - CGAL::to_double(p.x()), ay = CGAL::to_double(q.y()) - CGAL::to_double(p.y());
      const double mx = CGAL::to_double(m.x()) - CGAL::to_double(p.x()), my = CGAL::to_double(m.y()) - CGAL::to_double(p.y());
      const double len = std::hypot(ax, ay), t = (mx * ax + my * ay) / (len * len);
      const long c = boundary.vertices[e].circle;
      const double off = c < 0 ? std::abs(ax * my - ay * mx) / len // from the edge, or from its circle
                               : std::abs(std::hypot(CGAL::to_double(m.x()) - boundary.circles[c].cx,
                                                     CGAL::to_double(m.y()) - boundary.circles[c].cy) - boundary.circles[c].r);
      if(t < 0 || t > 1 || off > tolerance + (c < 0 ? 0.0 : 1e-12 * boundary.circles[c].r)) ++r.nodes_off_boundary;
    }
  }
  r.area_relative_error = polygon_area > 0 ? std::abs(quality.area - polygon_area) / polygon_area : 1.0;
  return r;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_CHECK_MESH_H
