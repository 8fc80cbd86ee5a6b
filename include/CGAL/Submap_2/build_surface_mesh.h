// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 8: the output Surface_mesh, with its connectivity built directly.
#ifndef CGAL_SUBMAP_2_BUILD_SURFACE_MESH_H
#define CGAL_SUBMAP_2_BUILD_SURFACE_MESH_H

#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Vertex_type.h>

#include <CGAL/Surface_mesh.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Stages
/// Writes `mesh` into `sm` (cleared first): z = 0, quads counter-clockwise seen from +z, with
/// the property maps
/// - `"v:logical"` (`std::array<int,2>`): the (i,k) of every vertex;
/// - `"v:vertex_type"` (`Vertex_type`): END, SIDE, CORNER or REVERSAL on border vertices,
///   `INTERIOR` elsewhere.
///
/// The halfedges are set from the structured grid (each quad knows its neighbours), which
/// avoids the per-face search of `Surface_mesh::add_face()`; see doc/benchmarks.md.
template <class K, class Point_3>
void build_surface_mesh(const Quad_mesh_2<K>& mesh, const Submap_boundary_2<K>& boundary, CGAL::Surface_mesh<Point_3>& sm)
{
  using SM = CGAL::Surface_mesh<Point_3>;
  using V = typename SM::Vertex_index;
  using H = typename SM::Halfedge_index;
  using F = typename SM::Face_index;
  using size_type = typename SM::size_type;
  sm.clear();
  const std::size_t nv = mesh.number_of_nodes(), nq = mesh.number_of_quads();
  std::size_t n_border = 0;
  for(const auto& loop : mesh.boundary_loops) n_border += loop.size();
  const std::size_t ne = (4 * nq + n_border) / 2;
  // One resize, then writes by index: add_vertex()/add_edge()/add_face() push into every
  // property array one element at a time, which dominated this stage (doc/benchmarks.md).
  sm.resize(static_cast<size_type>(nv), static_cast<size_type>(ne), static_cast<size_type>(nq));

  auto logical = sm.template add_property_map<V, std::array<int, 2>>("v:logical", {{0, 0}}).first;
  auto type = sm.template add_property_map<V, Vertex_type>("v:vertex_type", Vertex_type::INTERIOR).first;
  auto& points = sm.points();
  for(std::size_t v = 0; v < nv; ++v) {
    const V vi(static_cast<size_type>(v));
    points[vi] = Point_3(mesh.points[v].x(), mesh.points[v].y(), 0);
    logical[vi] = mesh.logical[v];
    if(mesh.on_boundary[v])
      type[vi] = mesh.boundary_vertex[v] >= 0 ? boundary.vertices[mesh.boundary_vertex[v]].vertex_type() : Vertex_type::SIDE;
  }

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
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_BUILD_SURFACE_MESH_H
