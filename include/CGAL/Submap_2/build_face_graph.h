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
#include <CGAL/Submap_2/internal/huge_pages.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Surface_mesh.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <cstdint>
#include <limits>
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

// The type of each node: of its boundary vertex, SIDE on a boundary edge, INTERIOR elsewhere.
template <class K>
Vertex_type node_type(const Quad_mesh_2<K>& mesh, const Submap_boundary_2<K>& boundary, std::size_t v)
{
  return !mesh.on_boundary[v] ? Vertex_type::INTERIOR
         : mesh.boundary_vertex[v] >= 0 ? boundary.vertices[std::size_t(mesh.boundary_vertex[v])].vertex_type()
                                        : Vertex_type::SIDE;
}

// Frees a vector's storage (clear() keeps it).
template <class T>
void release(std::vector<T>& v) { std::vector<T>().swap(v); }

// A Surface_mesh's halfedges and faces, by index in one pass over the quads: each quad knows
// its neighbours, which avoids add_face()'s search, and one resize replaces the one-element
// growth of every property array (doc/benchmarks.md). The vertices need not be there yet. The
// neighbours are overwritten as the pass goes: quad q's four entries become the halfedges of its
// sides, which a later quad across a side takes the opposite of.
// \throws Invalid_input if the halfedges are more than the Surface_mesh's indices count.
template <class K, class Point_3>
void connect_halfedges(const std::vector<typename Quad_mesh_2<K>::Quad>& quads, std::vector<std::array<std::int32_t, 4>>& neighbors,
                       std::size_t border_edges, CGAL::Surface_mesh<Point_3>& sm)
{
  using SM = CGAL::Surface_mesh<Point_3>;
  using V = typename SM::Vertex_index;
  using H = typename SM::Halfedge_index;
  using F = typename SM::Face_index;
  using size_type = typename SM::size_type;
  const std::size_t nq = quads.size(), ne = (4 * nq + border_edges) / 2;
  if(2 * ne > std::size_t((std::numeric_limits<size_type>::max)()))
    throw Invalid_input("the mesh has " + std::to_string(2 * ne) + " halfedges, more than a Surface_mesh's 32-bit indices hold; use a larger size");
  sm.resize(sm.num_vertices(), static_cast<size_type>(ne), static_cast<size_type>(nq));
  size_type edges = 0;
  for(std::size_t q = 0; q < nq; ++q) {
    const F f(static_cast<size_type>(q));
    std::array<H, 4> side;
    for(int s = 0; s < 4; ++s) {
      const std::int32_t nb = neighbors[q][s];
      if(nb != Quad_mesh_2<K>::no_neighbor && static_cast<std::size_t>(nb) < q) {
        side[s] = sm.opposite(H(static_cast<size_type>(static_cast<std::uint32_t>(neighbors[nb][(s + 2) % 4])))); // the neighbour's, done
      } else {
        side[s] = H(2 * edges++);
        sm.set_target(side[s], V(static_cast<size_type>(quads[q][(s + 1) % 4])));
        sm.set_target(sm.opposite(side[s]), V(static_cast<size_type>(quads[q][s])));
        if(nb == Quad_mesh_2<K>::no_neighbor) sm.set_face(sm.opposite(side[s]), SM::null_face());
      }
      sm.set_face(side[s], f);
    }
    for(int s = 0; s < 4; ++s) {
      sm.set_next(side[s], side[(s + 1) % 4]);
      neighbors[q][s] = static_cast<std::int32_t>(static_cast<std::uint32_t>(side[s].idx())); // all 32 bits
    }
    sm.set_halfedge(f, side[0]);
  }
  CGAL_assertion(edges == ne);
}

// Once the halfedges and vertices are there: each vertex's halfedge (an incoming border
// halfedge on the border, the last side of a quad into it elsewhere), and the border's links.
// Along a loop v0, v1, ... (the face on the left) the border runs backwards: after the border
// halfedge into v_i comes the one into v_{i-1}.
template <class Point_3>
void link_vertices(const std::vector<std::vector<std::uint32_t>>& boundary_loops, CGAL::Surface_mesh<Point_3>& sm)
{
  using V = typename CGAL::Surface_mesh<Point_3>::Vertex_index;
  for(auto f : sm.faces())
    for(auto h : CGAL::halfedges_around_face(sm.halfedge(f), sm)) sm.set_halfedge(sm.target(h), h);
  for(auto f : sm.faces())
    for(auto h : CGAL::halfedges_around_face(sm.halfedge(f), sm))
      if(sm.is_border(sm.opposite(h))) sm.set_halfedge(sm.source(h), sm.opposite(h));
  for(const auto& loop : boundary_loops)
    for(std::size_t i = 0; i < loop.size(); ++i)
      sm.set_next(sm.halfedge(V(loop[i])), sm.halfedge(V(loop[(i + loop.size() - 1) % loop.size()])));
}

template <class K>
std::size_t number_of_border_edges(const Quad_mesh_2<K>& mesh)
{
  std::size_t n = 0;
  for(const auto& loop : mesh.boundary_loops) n += loop.size();
  return n;
}

// The vertices of a Surface_mesh from `mesh`'s nodes, at z = 0, by index.
template <class K, class Point_3, class VertexPointMap>
void add_surface_mesh_vertices(const Quad_mesh_2<K>& mesh, CGAL::Surface_mesh<Point_3>& sm, VertexPointMap vpm)
{
  using SM = CGAL::Surface_mesh<Point_3>;
  using size_type = typename SM::size_type;
  using Point = typename boost::property_traits<VertexPointMap>::value_type;
  sm.reserve(static_cast<size_type>(mesh.number_of_nodes()), static_cast<size_type>(sm.num_edges()), static_cast<size_type>(sm.num_faces()));
  advise_huge_pages(sm.points().data(), mesh.number_of_nodes() * sizeof(Point_3)); // its largest vertex array
  sm.resize(static_cast<size_type>(mesh.number_of_nodes()), static_cast<size_type>(sm.num_edges()), static_cast<size_type>(sm.num_faces()));
  for(std::size_t v = 0; v < mesh.number_of_nodes(); ++v)
    put(vpm, typename SM::Vertex_index(static_cast<size_type>(v)), Point(mesh.points[v].x(), mesh.points[v].y(), 0));
}

// build_face_graph()'s Surface_mesh: the halfedges, with a copy of the neighbours for the pass to
// overwrite, then the vertices.
template <class K, class Point_3, class VertexPointMap>
Surface_mesh_descriptors<Point_3> connect_surface_mesh(const Quad_mesh_2<K>& mesh, CGAL::Surface_mesh<Point_3>& sm, VertexPointMap vpm)
{
  sm.clear_without_removing_property_maps(); // no garbage left: indices start at 0
  std::vector<std::array<std::int32_t, 4>> neighbors = mesh.neighbors;
  connect_halfedges<K>(mesh.quads, neighbors, number_of_border_edges(mesh), sm);
  add_surface_mesh_vertices(mesh, sm, vpm);
  link_vertices(mesh.boundary_loops, sm);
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
    for(std::size_t v = 0; v < mesh.number_of_nodes(); ++v) put(types, d.vertex(v), internal::node_type(mesh, boundary, v));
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

/// \ingroup PkgSubmap2Stages
/// `build_surface_mesh()` that takes `mesh` apart as it goes: each of its arrays is released
/// once the `Surface_mesh` has what it held, so that the two are never whole at once (at 10^7
/// quads the CLI's peak is about 120 bytes a quad rather than 204, doc/benchmarks.md). With
/// `with_maps` false, the `Surface_mesh` gets no `"v:logical"` and `"v:vertex_type"` maps.
/// Afterwards `mesh` holds only its `boundary_loops`.
template <class K, class Point_3>
void build_surface_mesh(Quad_mesh_2<K>&& mesh, const Submap_boundary_2<K>& boundary, CGAL::Surface_mesh<Point_3>& sm,
                        bool with_maps = true)
{
  using V = typename CGAL::Surface_mesh<Point_3>::Vertex_index;
  CGAL_precondition(mesh.has_consistent_arrays());
  const std::size_t nv = mesh.number_of_nodes();
  // The types in a byte a node until the map can take them; the halfedges while the points are
  // the mesh's 2D ones, smaller than the Surface_mesh's; then the vertices.
  std::vector<std::int8_t> type;
  if(with_maps) {
    type.resize(nv);
    for(std::size_t v = 0; v < nv; ++v) type[v] = static_cast<std::int8_t>(internal::node_type(mesh, boundary, v));
  } else {
    internal::release(mesh.logical);
  }
  internal::release(mesh.on_boundary);
  internal::release(mesh.boundary_vertex);
  sm.clear();
  internal::connect_halfedges<K>(mesh.quads, mesh.neighbors, internal::number_of_border_edges(mesh), sm);
  internal::release(mesh.quads);
  internal::release(mesh.neighbors);
  internal::add_surface_mesh_vertices(mesh, sm, get(CGAL::vertex_point, sm));
  internal::release(mesh.points);
  internal::link_vertices(mesh.boundary_loops, sm);
  if(with_maps) {
    auto logical = sm.template add_property_map<V, std::array<int, 2>>("v:logical", {{0, 0}}).first;
    for(std::size_t v = 0; v < nv; ++v) logical[V(static_cast<std::uint32_t>(v))] = mesh.logical[v];
    internal::release(mesh.logical);
    auto types = sm.template add_property_map<V, Vertex_type>("v:vertex_type", Vertex_type::INTERIOR).first;
    for(std::size_t v = 0; v < nv; ++v) types[V(static_cast<std::uint32_t>(v))] = static_cast<Vertex_type>(type[v]);
  }
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_BUILD_FACE_GRAPH_H
