// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2, after stage 0: a polygon's smooth runs as composite curves (Cubit's term), whose
// vertices need not be mesh nodes, within a chord error the user gives.
#ifndef CGAL_SUBMAP_2_COMPOSITE_SMOOTH_RUNS_H
#define CGAL_SUBMAP_2_COMPOSITE_SMOOTH_RUNS_H

#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Named_function_parameters.h>
#include <CGAL/Submap_2/classify_vertices.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Polyline_simplification_2/simplify.h>
#include <CGAL/squared_distance_2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// A face whose smooth runs were coarsened: the polygon of the vertices kept, and for each of
/// its vertices the index it had in its input ring.
template <class K>
struct Composite_polygon_2
{
  CGAL::Polygon_with_holes_2<K> polygon;              ///< the face with the vertices kept
  std::vector<std::vector<std::size_t>> input_index; ///< per ring, per vertex of `polygon`
  std::vector<Loop_index> dropped;                    ///< the input vertices that are no longer vertices
  double max_deviation = 0; ///< largest distance of a dropped vertex from the edge that replaced it
};

/// \ingroup PkgSubmap2Stages
/// Drops the vertices of the smooth runs of a validated boundary while every dropped vertex
/// stays within `tolerance` of the edge that replaces it, with CGAL's
/// `Polyline_simplification_2` (squared-distance cost, stopped above `tolerance` squared): it
/// removes a vertex only if the rings stay simple and apart. A vertex is on a smooth run when
/// its interior angle is a SIDE's by Eq. 1 (it turns by less than 45 degrees): the corners the
/// paper reads off angles never need a node there. The others, and those in `keep` (named by
/// the user's parameters), stay. Each ring starts at its sharpest vertex, which the simplification never removes.
/// \pre `b` passed `validate_polygon()`, `tolerance > 0`.
///
/// \submap_named_parameters{geom_traits}
template <class K, class NamedParameters = parameters::Default_named_parameters>
Composite_polygon_2<K> composite_smooth_runs(const Submap_boundary_2<K>& b, double tolerance, const std::set<Loop_index>& keep,
                                             const NamedParameters& np = parameters::default_values())
{
  CGAL_precondition(tolerance > 0 && b.has_consistent_loops());
  const auto traits = internal::geom_traits<K>(np);
  namespace PS = CGAL::Polyline_simplification_2;
  using Vb = PS::Vertex_base_2<K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Ct = CGAL::Constrained_triangulation_plus_2<CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>>;

  const auto turn = [&](std::size_t v) { // |turning| at vertex v, in degrees, from stage 1's angle
    return std::abs(180 - internal::interior_angle_deg(b.vertices[b.prev(v)].point, b.vertices[v].point,
                                                       b.vertices[b.next(v)].point, traits));
  };
  Ct ct;
  std::vector<typename Ct::Constraint_id> rings;
  std::map<typename Ct::Vertex_handle, std::size_t> vertex_of; // triangulation vertex -> boundary vertex
  for(std::size_t l = 0; l < b.number_of_loops(); ++l) {
    std::size_t start = b.loop_begin[l];
    for(std::size_t v = b.loop_begin[l]; v < b.loop_begin[l + 1]; ++v)
      if(turn(v) > turn(start)) start = v;
    std::vector<typename K::Point_2> points;
    for(std::size_t v = start;; v = b.next(v)) {
      points.push_back(b.vertices[v].point);
      if(b.next(v) == start) break;
    }
    rings.push_back(ct.insert_constraint(points.begin(), points.end(), true));
    std::size_t v = start;
    for(auto it = ct.vertices_in_constraint_begin(rings.back()); it != ct.vertices_in_constraint_end(rings.back()); ++it) {
      vertex_of.emplace(*it, v);
      if(!(turn(v) < 45) || keep.count({b.vertices[v].loop, b.vertices[v].input_index}))
        (*it)->set_removable(false);
      v = b.next(v);
    }
  }
  PS::simplify(ct, PS::Squared_distance_cost(), PS::Stop_above_cost_threshold(tolerance * tolerance), false);

  Composite_polygon_2<K> out;
  std::vector<typename CGAL::Polygon_with_holes_2<K>::Polygon_2> polygons;
  for(std::size_t l = 0; l < rings.size(); ++l) {
    std::vector<std::size_t> kept;
    for(auto it = ct.vertices_in_constraint_begin(rings[l]); it != ct.vertices_in_constraint_end(rings[l]); ++it)
      kept.push_back(vertex_of.at(*it));
    kept.pop_back(); // the closing repetition of the first vertex
    polygons.emplace_back();
    out.input_index.emplace_back();
    for(std::size_t k = 0; k < kept.size(); ++k) {
      const std::size_t u = kept[k], w = kept[(k + 1) % kept.size()];
      polygons.back().push_back(b.vertices[u].point);
      out.input_index.back().push_back(b.vertices[u].input_index);
      for(std::size_t v = b.next(u); v != w; v = b.next(v)) {
        out.dropped.push_back({l, b.vertices[v].input_index});
        const auto edge = traits.construct_segment_2_object()(b.vertices[u].point, b.vertices[w].point);
        const double deviation = std::sqrt(CGAL::to_double(traits.compute_squared_distance_2_object()(b.vertices[v].point, edge)));
        out.max_deviation = std::max(out.max_deviation, deviation);
      }
    }
  }
  std::sort(out.dropped.begin(), out.dropped.end());
  out.polygon = CGAL::Polygon_with_holes_2<K>(polygons[0], polygons.begin() + 1, polygons.end());
  return out;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_COMPOSITE_SMOOTH_RUNS_H
