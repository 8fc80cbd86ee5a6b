// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 8: the output face graph. A Surface_mesh gets its connectivity written directly
// from the structured grid; any other MutableFaceGraph is built with CGAL's Euler operations.
#ifndef CGAL_SUBMAP_2_BUILD_FACE_GRAPH_H
#define CGAL_SUBMAP_2_BUILD_FACE_GRAPH_H

#include <CGAL/Submap_2/Named_function_parameters.h>
#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/Vertex_type.h>
#include <CGAL/Submap_2/measure_quality.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Surface_mesh.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

template <class FaceGraph> struct is_surface_mesh : std::false_type {};
template <class Point_3> struct is_surface_mesh<CGAL::Surface_mesh<Point_3>> : std::true_type {};

// The empty graph the output needs: the maps given may be its own, so it is never cleared.
template <class FaceGraph>
void require_empty(const FaceGraph& g)
{
  if(!CGAL::is_empty(g))
    throw Invalid_input("the output graph must be empty; it has " + std::to_string(num_vertices(g)) + " vertices");
}

// The graph's descriptor of every node and quad, by index.
template <class FaceGraph>
struct Graph_descriptors
{
  std::vector<typename boost::graph_traits<FaceGraph>::vertex_descriptor> vertices;
  std::vector<typename boost::graph_traits<FaceGraph>::face_descriptor> faces;
  auto vertex(std::size_t v) const { return vertices[v]; }
  auto face(std::size_t q) const { return faces[q]; }
};

// A Surface_mesh's descriptors are the indices themselves.
template <class Point_3>
struct Surface_mesh_descriptors
{
  using SM = CGAL::Surface_mesh<Point_3>;
  auto vertex(std::size_t v) const { return typename SM::Vertex_index(static_cast<typename SM::size_type>(v)); }
  auto face(std::size_t q) const { return typename SM::Face_index(static_cast<typename SM::size_type>(q)); }
};

// Any MutableFaceGraph: a vertex per node, then each quad by Euler::add_face(), which finds the
// edges its neighbours already made.
template <class K, class FaceGraph, class VertexPointMap>
Graph_descriptors<FaceGraph> connect_by_Euler(const Quad_mesh_2<K>& mesh, FaceGraph& g, VertexPointMap vpm)
{
  using Point_3 = typename boost::property_traits<VertexPointMap>::value_type;
  Graph_descriptors<FaceGraph> d;
  d.vertices.reserve(mesh.number_of_nodes());
  d.faces.reserve(mesh.number_of_quads());
  for(const auto& p : mesh.points) {
    d.vertices.push_back(add_vertex(g));
    put(vpm, d.vertices.back(), Point_3(p.x(), p.y(), 0));
  }
  for(std::size_t q = 0; q < mesh.number_of_quads(); ++q) {
    const std::array<typename boost::graph_traits<FaceGraph>::vertex_descriptor, 4> corners{
      d.vertices[mesh.quads[q][0]], d.vertices[mesh.quads[q][1]], d.vertices[mesh.quads[q][2]], d.vertices[mesh.quads[q][3]]};
    d.faces.push_back(CGAL::Euler::add_face(corners, g));
    if(d.faces.back() == boost::graph_traits<FaceGraph>::null_face())
      throw Not_submappable("the output graph refused quad " + std::to_string(q) + " (Euler::add_face)");
  }
  return d;
}

// A Surface_mesh, written by index in one pass over the quads: each quad knows its neighbours,
// which avoids add_face()'s search, and one resize replaces the one-element growth of every
// property array (doc/benchmarks.md).
template <class K, class Point_3, class VertexPointMap>
Surface_mesh_descriptors<Point_3> connect_surface_mesh(const Quad_mesh_2<K>& mesh, CGAL::Surface_mesh<Point_3>& sm, VertexPointMap vpm)
{
  using SM = CGAL::Surface_mesh<Point_3>;
  using V = typename SM::Vertex_index;
  using H = typename SM::Halfedge_index;
  using F = typename SM::Face_index;
  using size_type = typename SM::size_type;
  using Point = typename boost::property_traits<VertexPointMap>::value_type;
  const std::size_t nv = mesh.number_of_nodes(), nq = mesh.number_of_quads();
  std::size_t n_border = 0;
  for(const auto& loop : mesh.boundary_loops) n_border += loop.size();
  const std::size_t ne = (4 * nq + n_border) / 2;
  sm.clear_without_removing_property_maps(); // no garbage left: indices start at 0
  sm.resize(static_cast<size_type>(nv), static_cast<size_type>(ne), static_cast<size_type>(nq));
  for(std::size_t v = 0; v < nv; ++v) put(vpm, V(static_cast<size_type>(v)), Point(mesh.points[v].x(), mesh.points[v].y(), 0));

  // Halfedge of side s of quad q; a side shared with an earlier quad reuses that edge.
  std::vector<std::array<H, 4>> side(nq);
  std::vector<H> border_from(nv); // the border halfedge leaving each border vertex
  size_type edges = 0;
  for(std::size_t q = 0; q < nq; ++q) {
    const F f(static_cast<size_type>(q));
    for(int s = 0; s < 4; ++s) {
      const std::int32_t nb = mesh.neighbors[q][s];
      const V from(static_cast<size_type>(mesh.quads[q][s]));
      const V to(static_cast<size_type>(mesh.quads[q][(s + 1) % 4]));
      H h;
      if(nb != Quad_mesh_2<K>::no_neighbor && static_cast<std::size_t>(nb) < q) {
        h = sm.opposite(side[nb][(s + 2) % 4]); // the neighbour's opposite side
      } else {
        h = H(2 * edges++);
        sm.set_target(h, to);
        sm.set_target(sm.opposite(h), from);
        if(nb == Quad_mesh_2<K>::no_neighbor) {
          sm.set_face(sm.opposite(h), SM::null_face());
          border_from[to] = sm.opposite(h);
          sm.set_halfedge(from, sm.opposite(h)); // border vertices keep an incoming border halfedge
        }
      }
      sm.set_face(h, f);
      side[q][s] = h;
      if(!mesh.on_boundary[to]) sm.set_halfedge(to, h);
    }
    for(int s = 0; s < 4; ++s) sm.set_next(side[q][s], side[q][(s + 1) % 4]);
    sm.set_halfedge(f, side[q][0]);
  }
  for(const auto& loop : mesh.boundary_loops)
    for(std::uint32_t v : loop) {
      const H b = border_from[V(v)];
      sm.set_next(b, border_from[sm.target(b)]);
    }
  return Surface_mesh_descriptors<Point_3>();
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Writes `mesh` into the empty graph `g`: a vertex per node at z = 0, a face per quad,
/// counter-clockwise seen from +z, and into the property maps given, each node's type and
/// logical coordinates and each quad's scaled Jacobian. A `CGAL::Surface_mesh` gets its
/// connectivity written directly from the structured grid (each quad knows its neighbours);
/// any other graph is built with `CGAL::Euler::add_face()` (doc/benchmarks.md compares them).
///
/// \tparam FaceGraph a model of `MutableFaceGraph` (`Surface_mesh`, `Polyhedron_3`, ...).
/// \submap_named_parameters{vertex_point_map vertex_type_map logical_coordinates_map face_quality_map}
/// \throws Invalid_input if `g` has a vertex: the maps given may belong to it, so it is not
///         cleared here.
template <class K, class FaceGraph, class NamedParameters = parameters::Default_named_parameters>
void build_face_graph(const Quad_mesh_2<K>& mesh, const Submap_boundary_2<K>& boundary, FaceGraph& g,
                      const NamedParameters& np = parameters::default_values())
{
  internal::require_empty(g);
  const auto vpm = CGAL::parameters::choose_parameter(internal::lookup(np, CGAL::internal_np::vertex_point),
                                                      get_property_map(CGAL::vertex_point, g));
  const auto d = [&] {
    if constexpr(internal::is_surface_mesh<FaceGraph>::value) return internal::connect_surface_mesh(mesh, g, vpm);
    else return internal::connect_by_Euler(mesh, g, vpm);
  }();
  if constexpr(internal::is_given_v<NamedParameters, internal_np::vertex_type_map_t>) {
    auto types = internal::lookup(np, internal_np::vertex_type_map);
    for(std::size_t v = 0; v < mesh.number_of_nodes(); ++v)
      put(types, d.vertex(v), !mesh.on_boundary[v] ? Vertex_type::INTERIOR
                              : mesh.boundary_vertex[v] >= 0 ? boundary.vertices[mesh.boundary_vertex[v]].vertex_type()
                                                             : Vertex_type::SIDE);
  }
  if constexpr(internal::is_given_v<NamedParameters, internal_np::logical_coordinates_map_t>) {
    auto logical = internal::lookup(np, internal_np::logical_coordinates_map);
    for(std::size_t v = 0; v < mesh.number_of_nodes(); ++v) put(logical, d.vertex(v), mesh.logical[v]);
  }
  if constexpr(internal::is_given_v<NamedParameters, internal_np::face_quality_map_t>) {
    auto quality = internal::lookup(np, internal_np::face_quality_map);
    const std::vector<double> sj = measure_quality(mesh).scaled_jacobian;
    for(std::size_t q = 0; q < sj.size(); ++q) put(quality, d.face(q), sj[q]);
  }
}

/// \ingroup PkgSubmap2Stages
/// `build_face_graph()` into a `Surface_mesh`, with the type and logical coordinates in its own
/// property maps:
/// - `"v:logical"` (`std::array<int,2>`): the (i,k) of every vertex;
/// - `"v:vertex_type"` (`Vertex_type`): END, SIDE, CORNER or REVERSAL on border vertices,
///   `INTERIOR` elsewhere.
template <class K, class Point_3>
void build_surface_mesh(const Quad_mesh_2<K>& mesh, const Submap_boundary_2<K>& boundary, CGAL::Surface_mesh<Point_3>& sm)
{
  using V = typename CGAL::Surface_mesh<Point_3>::Vertex_index;
  sm.clear();
  auto logical = sm.template add_property_map<V, std::array<int, 2>>("v:logical", {{0, 0}}).first;
  auto type = sm.template add_property_map<V, Vertex_type>("v:vertex_type", Vertex_type::INTERIOR).first;
  build_face_graph(mesh, boundary, sm, parameters::vertex_type_map(type).logical_coordinates_map(logical));
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_BUILD_FACE_GRAPH_H
