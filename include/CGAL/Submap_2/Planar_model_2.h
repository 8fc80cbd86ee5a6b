// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 model stage 0: polygons that share edges, as the faces, edges and curves of their
// arrangement.
#ifndef CGAL_SUBMAP_2_PLANAR_MODEL_2_H
#define CGAL_SUBMAP_2_PLANAR_MODEL_2_H

#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/internal/point_text.h>

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// A planar model: the bounded faces of the arrangement of some polygons with holes, each the
/// part of one input polygon that no other polygon covers, with the edges they share and the
/// curves those edges form. A face's rings list the arrangement's vertices in order, so a
/// vertex where another face's edge ends (a T-junction) is a vertex of both faces.
template <class K>
struct Planar_model_2
{
  /// An edge of the arrangement, from `source` to `target` (indices into `vertices`).
  struct Edge
  {
    std::size_t source = 0; ///< the vertex it starts at (the lexicographically smaller end)
    std::size_t target = 0; ///< the vertex it ends at
    std::vector<std::size_t> faces; ///< the meshed faces on its sides: one or two
    std::size_t curve = 0;          ///< the model curve it is part of
  };
  /// A face to mesh, with, for edge `i` of each ring (from vertex `i` to `i+1`), the model edge
  /// it is and whether it runs the edge's way.
  struct Face
  {
    CGAL::Polygon_with_holes_2<K> polygon; ///< outer ring counter-clockwise, holes clockwise
    std::size_t region = 0;                ///< the input polygon it is part of
    std::vector<std::vector<std::size_t>> edge;   ///< [ring][i]: the model edge
    std::vector<std::vector<bool>> forward;       ///< [ring][i]: whether it runs source to target
    std::vector<std::vector<std::size_t>> vertex; ///< [ring][i]: the model vertex
  };
  std::vector<typename K::Point_2> vertices; ///< every vertex of the arrangement that a face has
  std::vector<Edge> edges;                   ///< every edge that a face has
  std::vector<Face> faces;                   ///< the faces to mesh, by region
  std::size_t number_of_curves = 0;          ///< curves: maximal chains of edges between the same faces
};

/// \ingroup PkgSubmap2Ref
/// The region of an arrangement's face that is not meshed: a hole of the model.
constexpr std::size_t no_region = std::numeric_limits<std::size_t>::max();

namespace internal {

// Whether an arrangement's curves may be arcs that say so (circle-segment traits' `is_linear()`).
template <class Curve, class = void>
struct has_is_linear : std::false_type {};
template <class Curve>
struct has_is_linear<Curve, std::void_t<decltype(std::declval<const Curve&>().is_linear())>> : std::true_type {};

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Builds the planar model of `arrangement`, a `CGAL::Arrangement_2` whose edges are straight
/// (segment traits over any kernel, or circle-segment traits without arcs): each bounded face
/// that `region` maps to a region is a face to mesh, in that region; a face it maps to
/// `no_region` is a hole of the model. Points are rounded to `K`'s doubles. Isolated vertices
/// are not nodes. A model curve is a maximal chain of edges whose inner vertices have two edges
/// and the same faces on both sides.
/// \tparam RegionMap a `ReadablePropertyMap` from `Arrangement::Face_const_handle` to `std::size_t`
/// \throws Invalid_input for an arc, naming its ends.
template <class K, class Arrangement, class RegionMap>
Planar_model_2<K> build_planar_model(const Arrangement& arrangement, const RegionMap& region)
{
  using Halfedge = typename Arrangement::Halfedge_const_handle;
  const auto point = [](const auto& p) { return typename K::Point_2(CGAL::to_double(p.x()), CGAL::to_double(p.y())); };
  const auto left_to_right = [](Halfedge h) { return h->direction() == CGAL::ARR_LEFT_TO_RIGHT; };
  Planar_model_2<K> model;
  std::map<const void*, std::size_t> vertex_index, edge_index;
  const auto vertex_of = [&](Halfedge h) {
    const auto [it, added] = vertex_index.emplace(&*h->source(), model.vertices.size());
    if(added) model.vertices.push_back(point(h->source()->point()));
    return it->second;
  };
  const auto edge_of = [&](Halfedge h) { // and whether h runs its way
    const Halfedge canonical = left_to_right(h) ? h : h->twin();
    const auto [it, added] = edge_index.emplace(&*canonical, model.edges.size());
    if(added) {
      if constexpr(internal::has_is_linear<typename Arrangement::X_monotone_curve_2>::value) {
        if(!canonical->curve().is_linear())
          throw Invalid_input("the arrangement's edge from " + internal::point_text(canonical->source()->point()) +
                              " is a circular arc; a model's faces are polygons so far");
      }
      typename Planar_model_2<K>::Edge e;
      e.source = vertex_of(canonical);
      e.target = vertex_of(canonical->twin());
      model.edges.push_back(e);
    }
    return std::make_pair(it->second, h == canonical);
  };
  for(auto f = arrangement.faces_begin(); f != arrangement.faces_end(); ++f) {
    if(f->is_unbounded() || !f->has_outer_ccb()) continue;
    const std::size_t r = get(region, typename Arrangement::Face_const_handle(f));
    if(r == no_region) continue;
    typename Planar_model_2<K>::Face face;
    face.region = r;
    const std::size_t me = model.faces.size();
    const auto add_ring = [&](auto ccb, bool outer) {
      CGAL::Polygon_2<K> ring;
      std::vector<std::size_t> edges, vertices;
      std::vector<bool> forward;
      auto h = ccb;
      do {
        ring.push_back(point(h->source()->point()));
        vertices.push_back(vertex_of(h));
        const auto [e, along] = edge_of(h);
        edges.push_back(e);
        forward.push_back(along);
        auto& sides = model.edges[e].faces;
        if(std::find(sides.begin(), sides.end(), me) == sides.end()) sides.push_back(me);
      } while(++h != ccb);
      if(outer) face.polygon = CGAL::Polygon_with_holes_2<K>(ring);
      else face.polygon.add_hole(ring);
      face.edge.push_back(edges);
      face.forward.push_back(forward);
      face.vertex.push_back(vertices);
    };
    add_ring(f->outer_ccb(), true);
    for(auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) add_ring(*h, false);
    model.faces.push_back(face);
  }
  // Faces by region (the arrangement's order within one), so that a model's faces keep their
  // input order.
  std::vector<std::size_t> order(model.faces.size()), rank(model.faces.size());
  for(std::size_t f = 0; f < order.size(); ++f) order[f] = f;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return model.faces[a].region < model.faces[b].region; });
  std::vector<typename Planar_model_2<K>::Face> sorted;
  for(std::size_t k = 0; k < order.size(); ++k) { rank[order[k]] = k; sorted.push_back(std::move(model.faces[order[k]])); }
  model.faces = std::move(sorted);
  for(auto& e : model.edges)
    for(auto& f : e.faces) f = rank[f];
  // Curves: chains through vertices with two edges between the same faces.
  std::vector<std::vector<std::size_t>> edges_at(model.vertices.size());
  for(std::size_t e = 0; e < model.edges.size(); ++e) {
    edges_at[model.edges[e].source].push_back(e);
    edges_at[model.edges[e].target].push_back(e);
  }
  const auto same_faces = [&](std::size_t a, std::size_t b) {
    auto x = model.edges[a].faces, y = model.edges[b].faces;
    std::sort(x.begin(), x.end());
    std::sort(y.begin(), y.end());
    return x == y;
  };
  std::vector<bool> done(model.edges.size(), false);
  for(std::size_t start = 0; start < model.edges.size(); ++start) {
    if(done[start]) continue;
    std::vector<std::size_t> stack{start};
    done[start] = true;
    while(!stack.empty()) {
      const std::size_t e = stack.back();
      stack.pop_back();
      model.edges[e].curve = model.number_of_curves;
      for(std::size_t v : {model.edges[e].source, model.edges[e].target}) {
        if(edges_at[v].size() != 2) continue;
        const std::size_t other = edges_at[v][0] == e ? edges_at[v][1] : edges_at[v][0];
        if(!done[other] && same_faces(e, other)) { done[other] = true; stack.push_back(other); }
      }
    }
    ++model.number_of_curves;
  }
  return model;
}

/// \ingroup PkgSubmap2Stages
/// Builds the planar model of `polygons` (a range of `CGAL::Polygon_with_holes_2<K>`): every
/// ring's edges go into one `CGAL::Arrangement_2` of segments with exact constructions, which
/// finds the edges that polygons share, splits collinear overlaps and makes T-junctions
/// vertices of both sides. Each bounded face inside exactly one input polygon is a face to mesh,
/// in the region of that polygon; a face inside none is a hole of the model and is not meshed.
/// A polygon that lies inside another without being one of its holes is cut out of it, as
/// Gmsh's `BooleanFragments` do. A model curve is a maximal chain of edges whose inner vertices
/// have two edges and the same faces on both sides.
/// \pre every polygon passed `validate_polygon()` (`submap_model_2()` checks them first).
/// \throws Invalid_input if two input polygons overlap (a face inside both), naming them, or if
///         a polygon has fewer than 3 vertices.
template <class K, class PolygonRange>
Planar_model_2<K> build_planar_model(const PolygonRange& polygons)
{
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  using Traits = CGAL::Arr_consolidated_curve_data_traits_2<CGAL::Arr_segment_traits_2<EK>, std::size_t>;
  using Arrangement = CGAL::Arrangement_2<Traits>;
  using Halfedge = typename Arrangement::Halfedge_const_handle;
  const CGAL::Cartesian_converter<K, EK> to_exact;

  // Each input edge carries 2 * polygon + (1 if it runs left to right): with every ring turned
  // so that its polygon is on its left, the face left of an arrangement halfedge that runs the
  // way of an input edge is inside that edge's polygon. An edge two polygons share is one
  // segment with both their data: the sweep then has half the segments of a tiled model.
  using Segment_key = std::pair<typename EK::Point_2, typename EK::Point_2>; // left to right
  const auto less_key = [](const Segment_key& a, const Segment_key& b) {
    const auto c = CGAL::compare_xy(a.first, b.first);
    return c != CGAL::EQUAL ? c == CGAL::SMALLER : CGAL::compare_xy(a.second, b.second) == CGAL::SMALLER;
  };
  std::map<Segment_key, typename Traits::Data_container, decltype(less_key)> segments(less_key);
  std::size_t index = 0;
  for(const auto& pwh : polygons) {
    const auto add_ring = [&](auto ring, bool outer) {
      if(ring.size() < 3)
        throw Invalid_input("polygon " + std::to_string(index) + " has a ring of " + std::to_string(ring.size()) + " vertices");
      if((ring.area() > 0) != outer) ring.reverse_orientation();
      for(std::size_t i = 0; i < ring.size(); ++i) {
        const auto p = to_exact(ring[i]), q = to_exact(ring[(i + 1) % ring.size()]);
        const auto c = CGAL::compare_xy(p, q);
        if(c == CGAL::EQUAL) continue;
        segments[c == CGAL::SMALLER ? Segment_key(p, q) : Segment_key(q, p)].insert(2 * index + (c == CGAL::SMALLER ? 1 : 0));
      }
    };
    add_ring(pwh.outer_boundary(), true);
    for(auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) add_ring(*h, false);
    ++index;
  }
  std::vector<typename Traits::X_monotone_curve_2> curves;
  curves.reserve(segments.size());
  for(const auto& [ends, data] : segments) curves.emplace_back(typename EK::Segment_2(ends.first, ends.second), data);
  Arrangement arrangement;
  CGAL::insert(arrangement, curves.begin(), curves.end());

  // The input polygon of each bounded face: the polygons whose edges bound it from inside.
  const auto left_to_right = [](Halfedge h) { return h->direction() == CGAL::ARR_LEFT_TO_RIGHT; };
  std::map<const void*, std::size_t> region; // bounded faces inside a polygon
  for(auto f = arrangement.faces_begin(); f != arrangement.faces_end(); ++f) {
    if(f->is_unbounded() || !f->has_outer_ccb()) continue;
    std::set<std::size_t> inside;
    const auto visit = [&](auto ccb) {
      auto h = ccb;
      do {
        for(auto d = h->curve().data().begin(); d != h->curve().data().end(); ++d)
          if(((*d % 2) == 1) == left_to_right(h)) inside.insert(*d / 2);
      } while(++h != ccb);
    };
    visit(f->outer_ccb());
    for(auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) visit(*h);
    if(inside.size() > 1)
      throw Invalid_input("polygons " + std::to_string(*inside.begin()) + " and " + std::to_string(*std::next(inside.begin())) +
                          " overlap; a model's polygons may share edges, not area");
    if(!inside.empty()) region.emplace(&*f, *inside.begin());
  }
  return build_planar_model<K>(arrangement, boost::make_function_property_map<typename Arrangement::Face_const_handle>(
                                                [&](typename Arrangement::Face_const_handle f) {
                                                  const auto it = region.find(&*f);
                                                  return it == region.end() ? no_region : it->second;
                                                }));
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_PLANAR_MODEL_2_H
