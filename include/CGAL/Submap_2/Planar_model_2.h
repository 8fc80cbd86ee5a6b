// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 model stage 0: faces that share edges (segments and circular arcs), as the faces,
// edges and curves of their arrangement.
#ifndef CGAL_SUBMAP_2_PLANAR_MODEL_2_H
#define CGAL_SUBMAP_2_PLANAR_MODEL_2_H

#include <CGAL/Submap_2/Curve_polygon_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/internal/point_text.h>
#include <CGAL/Submap_2/sample_arcs.h>
#include <CGAL/Submap_2/validate_curve_polygon.h>

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// A planar model: the bounded faces of the arrangement of some polygons with holes (or faces
/// with circular arcs), each the part of one input face that no other face covers, with the
/// edges they share and the curves those edges form. A face's rings list the arrangement's
/// vertices in order, so a vertex where another face's edge ends (a T-junction) is a vertex of
/// both faces. An edge is a segment or a circular arc, which may be a whole circle (`source`
/// equals `target`).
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
    bool is_arc = false;            ///< a circular arc (else a segment)
    double center_x = 0;            ///< an arc's centre, x
    double center_y = 0;            ///< an arc's centre, y
    double radius = 0;              ///< an arc's radius
    double sweep = 0;               ///< the angle an arc turns through from source to target (radians, counterclockwise positive)
  };
  /// A face to mesh, with, for edge `i` of each ring (from vertex `i` to `i+1`), the model edge
  /// it is and whether it runs the edge's way.
  struct Face
  {
    /// Outer ring counter-clockwise, holes clockwise; for a face with arcs, the ends of its
    /// edges only (the model samples its arcs at the element size, the same for both faces).
    CGAL::Polygon_with_holes_2<K> polygon;
    bool has_arcs = false;                 ///< whether an edge of a ring is an arc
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

// The arrangement's edges as the model's: consecutive pieces of one circle that meet where no
// other curve passes (where the arrangement split an arc into x-monotone pieces, or where two
// arcs continue on one circle) are one model edge, so that a face's rings have no vertex there
// and the arc is sampled as one. Each chain runs its canonical way: a segment left to right, an
// arc counterclockwise, a whole circle from its lexicographically smallest vertex.
template <class Arrangement>
struct Edge_chains
{
  using Halfedge = typename Arrangement::Halfedge_const_handle;
  std::vector<std::vector<Halfedge>> chains;
  std::map<const void*, std::pair<std::size_t, bool>> of; // halfedge -> its chain, and whether it runs the chain's way

  static bool left_to_right(Halfedge h) { return h->direction() == CGAL::ARR_LEFT_TO_RIGHT; }
  static constexpr bool may_have_arcs = has_is_linear<typename Arrangement::X_monotone_curve_2>::value;
  static bool is_arc(Halfedge h)
  {
    if constexpr(may_have_arcs) return !h->curve().is_linear();
    else return false;
  }
  static bool counterclockwise(Halfedge h) // an arc's halfedge
  {
    if constexpr(may_have_arcs) {
      const auto& c = h->curve();
      return (c.orientation() == CGAL::COUNTERCLOCKWISE) == (left_to_right(h) == c.is_directed_right());
    } else return false;
  }
  // A vertex inside an arc: two edges, pieces of one circle.
  static bool continues_circle(typename Arrangement::Vertex_const_handle v)
  {
    if(v->degree() != 2) return false;
    const Halfedge a = v->incident_halfedges(), b = a->next()->twin();
    if(!is_arc(a) || !is_arc(b)) return false;
    if constexpr(may_have_arcs) {
      const auto x = a->curve().supporting_circle(), y = b->curve().supporting_circle();
      return x.center() == y.center() && x.squared_radius() == y.squared_radius();
    } else return false;
  }

  explicit Edge_chains(const Arrangement& arrangement)
  {
    const auto add = [&](std::vector<Halfedge> chain) {
      if(is_arc(chain.front()) ? !counterclockwise(chain.front()) : !left_to_right(chain.front())) {
        std::reverse(chain.begin(), chain.end());
        for(auto& h : chain) h = h->twin();
      }
      for(Halfedge h : chain) {
        of[&*h] = {chains.size(), true};
        of[&*h->twin()] = {chains.size(), false};
      }
      chains.push_back(std::move(chain));
    };
    for(auto e = arrangement.edges_begin(); e != arrangement.edges_end(); ++e)
      for(Halfedge h : {Halfedge(e), Halfedge(e)->twin()}) {
        if(of.count(&*h) || continues_circle(h->source())) continue;
        std::vector<Halfedge> chain{h};
        while(continues_circle(chain.back()->target())) chain.push_back(chain.back()->next());
        add(chain);
      }
    // Whole circles that no other curve touches: from their smallest vertex.
    const auto less_xy = arrangement.geometry_traits()->compare_xy_2_object();
    for(auto e = arrangement.edges_begin(); e != arrangement.edges_end(); ++e) {
      if(of.count(&*e)) continue;
      std::vector<Halfedge> chain{Halfedge(e)};
      while(chain.back()->target() != chain.front()->source()) chain.push_back(chain.back()->next());
      std::size_t first = 0;
      for(std::size_t i = 1; i < chain.size(); ++i)
        if(less_xy(chain[i]->source()->point(), chain[first]->source()->point()) == CGAL::SMALLER) first = i;
      std::rotate(chain.begin(), chain.begin() + long(first), chain.end());
      add(chain); // turned counterclockwise, it still starts there
    }
  }

  // Whether `h` is the first halfedge of its chain, run its way.
  bool starts(Halfedge h) const
  {
    const auto [c, along] = of.at(&*h);
    return along ? chains[c].front() == h : chains[c].back()->twin() == h;
  }

  // An arc chain's circle and counterclockwise sweep, in doubles: each piece's from its rounded
  // ends, at most a half turn, which decides the angle where the ends make it ambiguous.
  template <class Edge>
  void set_arc(Edge& e, std::size_t c) const
  {
    if constexpr(may_have_arcs) {
      const auto circle = chains[c].front()->curve().supporting_circle();
      e.is_arc = true;
      e.center_x = CGAL::to_double(circle.center().x());
      e.center_y = CGAL::to_double(circle.center().y());
      e.radius = std::sqrt(CGAL::to_double(circle.squared_radius()));
      e.sweep = 0;
      for(Halfedge h : chains[c]) {
        const auto& p = h->source()->point();
        const auto& q = h->target()->point();
        const double ux = CGAL::to_double(p.x()) - e.center_x, uy = CGAL::to_double(p.y()) - e.center_y;
        const double vx = CGAL::to_double(q.x()) - e.center_x, vy = CGAL::to_double(q.y()) - e.center_y;
        const double angle = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy); // in [-pi, pi]
        e.sweep += angle < -CGAL_PI / 2 ? angle + 2 * CGAL_PI : std::abs(angle);
      }
    }
  }
};

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Builds the planar model of `arrangement`, a `CGAL::Arrangement_2` of segment traits over any
/// kernel, or of circle-segment traits (`CGAL::Arr_circle_segment_traits_2`): each bounded face
/// that `region` maps to a region is a face to mesh, in that region; a face it maps to
/// `no_region` is a hole of the model. Points are rounded to `K`'s doubles. Isolated vertices
/// are not nodes. Pieces of one circle that meet where no other curve passes are one arc edge
/// (the arrangement splits arcs into x-monotone pieces), whose circle and sweep are rounded to
/// doubles once, so that both its faces sample it alike. A model curve is a maximal chain of
/// edges whose inner vertices have two edges and the same faces on both sides.
/// \tparam RegionMap a `ReadablePropertyMap` from `Arrangement::Face_const_handle` to `std::size_t`
template <class K, class Arrangement, class RegionMap>
Planar_model_2<K> build_planar_model(const Arrangement& arrangement, const RegionMap& region)
{
  using Halfedge = typename Arrangement::Halfedge_const_handle;
  const auto point = [](const auto& p) { return typename K::Point_2(CGAL::to_double(p.x()), CGAL::to_double(p.y())); };
  const internal::Edge_chains<Arrangement> chains(arrangement);
  Planar_model_2<K> model;
  std::map<const void*, std::size_t> vertex_index;
  std::vector<std::size_t> edge_index(chains.chains.size(), no_region); // per chain: its model edge, once a face has it
  const auto vertex_of = [&](Halfedge h) {
    const auto [it, added] = vertex_index.emplace(&*h->source(), model.vertices.size());
    if(added) model.vertices.push_back(point(h->source()->point()));
    return it->second;
  };
  const auto edge_of = [&](Halfedge h) { // and whether h runs its way
    const auto [c, along] = chains.of.at(&*h);
    if(edge_index[c] == no_region) {
      edge_index[c] = model.edges.size();
      typename Planar_model_2<K>::Edge e;
      e.source = vertex_of(chains.chains[c].front());
      e.target = vertex_of(chains.chains[c].back()->twin());
      if(chains.is_arc(chains.chains[c].front())) chains.set_arc(e, c);
      model.edges.push_back(e);
    }
    return std::make_pair(edge_index[c], along);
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
        if(!chains.starts(h)) continue; // inside an arc
        ring.push_back(point(h->source()->point()));
        vertices.push_back(vertex_of(h));
        const auto [e, along] = edge_of(h);
        face.has_arcs = face.has_arcs || model.edges[e].is_arc;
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

namespace internal {

// The input face of each bounded face of an arrangement whose curves carry 2 * face + (1 if
// the face is left of the curve when it runs left to right): the faces whose edges bound it
// from inside. A face inside two is an overlap.
template <class Arrangement>
std::map<const void*, std::size_t> input_face_of(const Arrangement& arrangement)
{
  using Halfedge = typename Arrangement::Halfedge_const_handle;
  const auto left_to_right = [](Halfedge h) { return h->direction() == CGAL::ARR_LEFT_TO_RIGHT; };
  std::map<const void*, std::size_t> region;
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
  return region;
}

template <class K, class Arrangement>
Planar_model_2<K> build_planar_model_of(const Arrangement& arrangement)
{
  const std::map<const void*, std::size_t> region = input_face_of(arrangement);
  return build_planar_model<K>(arrangement, boost::make_function_property_map<typename Arrangement::Face_const_handle>(
                                              [&](typename Arrangement::Face_const_handle f) {
                                                const auto it = region.find(&*f);
                                                return it == region.end() ? no_region : it->second;
                                              }));
}

template <class K, class PolygonRange>
Planar_model_2<K> build_straight_planar_model(const PolygonRange& polygons)
{
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  using Traits = CGAL::Arr_consolidated_curve_data_traits_2<CGAL::Arr_segment_traits_2<EK>, std::size_t>;
  using Arrangement = CGAL::Arrangement_2<Traits>;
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

  return build_planar_model_of<K>(arrangement);
}

// Faces with arcs: every ring's x-monotone pieces, exactly (as `validate_curve_polygon()` makes
// them), into one arrangement of circle-segment traits over rationals. An edge two faces share
// is inserted by each, and the arrangement's overlap merges their data.
template <class K, class CurvePolygonRange>
Planar_model_2<K> build_curved_planar_model(const CurvePolygonRange& faces)
{
  using Traits = CGAL::Arr_consolidated_curve_data_traits_2<Exact_circle_traits, std::size_t>;
  std::vector<typename Traits::X_monotone_curve_2> curves;
  std::size_t index = 0;
  for(const Curve_polygon_2<K>& face : faces) {
    std::vector<bool> turned; // per ring: the face is on its right
    for(std::size_t r = 0; r < face.rings.size(); ++r) turned.push_back((curve_ring_signed_area(face.rings[r]) > 0) != (r == 0));
    for(const Curve_piece& piece : x_monotone_pieces(face)) {
      typename Traits::Data_container data;
      data.insert(2 * index + (piece.curve.is_directed_right() != turned[piece.ring] ? 1 : 0));
      curves.emplace_back(piece.curve, data);
    }
    ++index;
  }
  CGAL::Arrangement_2<Traits> arrangement;
  CGAL::insert(arrangement, curves.begin(), curves.end());
  return build_planar_model_of<K>(arrangement);
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Builds the planar model of `polygons`, a range of `CGAL::Polygon_with_holes_2<K>` or of
/// `Curve_polygon_2<K>`: every ring's edges go into one `CGAL::Arrangement_2` (of segments with
/// exact constructions, or, if an edge is an arc, of circle segments over rationals), which
/// finds the edges that polygons share, splits collinear overlaps and makes T-junctions
/// vertices of both sides. Each bounded face inside exactly one input polygon is a face to mesh,
/// in the region of that polygon; a face inside none is a hole of the model and is not meshed.
/// A polygon that lies inside another without being one of its holes is cut out of it, as
/// Gmsh's `BooleanFragments` do. A model curve is a maximal chain of edges whose inner vertices
/// have two edges and the same faces on both sides.
/// \pre every polygon passed `validate_polygon()` or `validate_curve_polygon()` (`submap_model_2()`
///      checks them first).
/// \throws Invalid_input if two input polygons overlap (a face inside both), naming them, or if
///         a polygon has fewer than 3 vertices.
template <class K, class PolygonRange>
Planar_model_2<K> build_planar_model(const PolygonRange& polygons)
{
  using Face = std::decay_t<decltype(*std::begin(polygons))>;
  if constexpr(std::is_same_v<Face, Curve_polygon_2<K>>) {
    if(std::any_of(std::begin(polygons), std::end(polygons), [](const Face& f) { return f.has_arcs(); }))
      return internal::build_curved_planar_model<K>(polygons);
    std::vector<CGAL::Polygon_with_holes_2<K>> straight;
    for(const Face& f : polygons) straight.push_back(polygon_with_holes(f));
    return internal::build_straight_planar_model<K>(straight);
  } else {
    return internal::build_straight_planar_model<K>(polygons);
  }
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_PLANAR_MODEL_2_H
