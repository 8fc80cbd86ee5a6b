// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 2b: virtual vertices inside straight edges, offered to the corner program as
// CORNERs and removed again where it leaves them SIDE.
#ifndef CGAL_SUBMAP_2_PLACE_VIRTUAL_VERTICES_H
#define CGAL_SUBMAP_2_PLACE_VIRTUAL_VERTICES_H

#include <CGAL/Submap_2/Feature_2.h>
#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Submap_traits_2.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// The boundary with the vertices for which `keep(old index)` holds, and `extra(old index)`
// (a vertex, or nothing) after each; features' vertex indices follow. Returns the new index of
// every old vertex, -1 for those dropped.
template <class K, class Keep, class Extra>
std::vector<long> rebuild_boundary(Submap_boundary_2<K>& b, std::vector<Feature_2>& features, Keep keep, Extra extra)
{
  Submap_boundary_2<K> out = b;
  out.vertices.clear();
  out.loop_begin.clear();
  std::vector<long> moved(b.vertices.size(), -1);
  for(std::size_t l = 0; l < b.number_of_loops(); ++l) {
    out.loop_begin.push_back(out.vertices.size());
    for(std::size_t v = b.loop_begin[l]; v < b.loop_begin[l + 1]; ++v) {
      if(keep(v)) {
        moved[v] = static_cast<long>(out.vertices.size());
        out.vertices.push_back(b.vertices[v]);
      }
      Boundary_vertex_2<K> x;
      if(extra(v, x)) out.vertices.push_back(x);
    }
  }
  out.loop_begin.push_back(out.vertices.size());
  out.edges.assign(out.vertices.size(), Boundary_edge_2());
  for(auto& f : features) {
    std::vector<std::size_t> chain, corners;
    for(std::size_t v : f.chain) if(moved[v] >= 0) chain.push_back(std::size_t(moved[v]));
    for(std::size_t v : f.virtual_vertices) if(moved[v] >= 0) corners.push_back(std::size_t(moved[v]));
    f.chain = chain;
    f.virtual_vertices = corners;
  }
  b = std::move(out);
  return moved;
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Offers the corner program a virtual vertex in the middle of every straight edge at least
/// twice `size` long that no feature runs along: a point at 180 degrees that may only be SIDE
/// (free: it is then removed by `remove_unused_virtual_vertices()`) or CORNER (three quads,
/// deviation 90 degrees; an END there would be a degenerate quad). A loop that cannot reach its
/// type sum or close its sides without a degenerate quad (a triangular hole needs a fourth
/// CORNER) gets one this way, at a cost in the corner objective, so it is used only where it wins.
/// Features' vertex indices are renumbered.
///
/// \submap_named_parameters{geom_traits}
template <class K, class NamedParameters = parameters::Default_named_parameters>
void place_virtual_vertices(Submap_boundary_2<K>& b, std::vector<Feature_2>& features, double size,
                            const NamedParameters& np = parameters::default_values())
{
  CGAL_precondition(size > 0 && b.has_consistent_loops());
  const auto traits = internal::geom_traits<K>(np);
  std::vector<std::uint8_t> along_feature(b.vertices.size(), 0); // the edge from v runs along a feature
  for(const auto& f : features)
    for(std::size_t j = 0; j + (f.whole_loop ? 0 : 1) < f.chain.size(); ++j) along_feature[f.chain[j]] = 1;
  internal::rebuild_boundary(
    b, features, [](std::size_t) { return true; },
    [&](std::size_t v, Boundary_vertex_2<K>& x) {
      const auto& p = b.vertices[v].point;
      const auto& q = b.vertices[b.next(v)].point;
      if(along_feature[v] || !(std::sqrt(CGAL::to_double(traits.compute_squared_distance_2_object()(p, q))) >= 2 * size)) return false;
      x = Boundary_vertex_2<K>();
      x.point = traits.construct_midpoint_2_object()(p, q);
      x.loop = b.vertices[v].loop;
      x.input_index = b.vertices[v].input_index;
      x.is_virtual = true;
      x.angle_deg = x.effective_angle_deg = 180;
      x.angle_type = 0;
      x.min_type = -1;
      x.max_type = 0;
      return true;
    });
}

/// \ingroup PkgSubmap2Stages
/// Removes the virtual vertices of `place_virtual_vertices()` that the corner assignment left
/// SIDE; features' vertex indices are renumbered. Call it after `assign_corners()`. Returns the
/// new index of every vertex before, -1 for those removed.
template <class K>
std::vector<long> remove_unused_virtual_vertices(Submap_boundary_2<K>& b, std::vector<Feature_2>& features)
{
  return internal::rebuild_boundary(
    b, features, [&](std::size_t v) { return !(b.vertices[v].is_virtual && b.vertices[v].type == 0 && b.vertices[v].feature < 0); },
    [](std::size_t, Boundary_vertex_2<K>&) { return false; });
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_PLACE_VIRTUAL_VERTICES_H
