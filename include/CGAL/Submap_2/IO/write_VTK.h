// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: legacy VTK output for ParaView, with the submap data on it.
#ifndef CGAL_SUBMAP_2_IO_WRITE_VTK_H
#define CGAL_SUBMAP_2_IO_WRITE_VTK_H

#include <CGAL/Submap_2/Hex_mesh_3.h>
#include <CGAL/Submap_2/IO/internal/number_writer.h>
#include <CGAL/Submap_2/Vertex_type.h>
#include <CGAL/Submap_2/internal/quad_geometry.h>

#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstdint>
#include <ostream>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace IO {

/// \ingroup PkgSubmap2IO
/// Writes a quad `Surface_mesh` as a legacy ASCII VTK unstructured grid (VTK_QUAD cells), with
/// the point data `vertex_type` (alpha; 2 for interior nodes) and `logical_ik`, when the mesh has
/// the maps of `build_surface_mesh()`, and the cell data `scaled_jacobian`, and `region` where
/// the mesh has the face map `"f:region"` (a model's, `submap_model_2()`).
/// \returns `false` if the stream failed.
template <class Point_3>
bool write_VTK_legacy(std::ostream& out, const CGAL::Surface_mesh<Point_3>& sm)
{
  using SM = CGAL::Surface_mesh<Point_3>;
  using V = typename SM::Vertex_index;
  internal::Number_writer w(out);
  const std::size_t nv = sm.number_of_vertices(), nf = sm.number_of_faces();
  w.text("# vtk DataFile Version 3.0\nSubmap_2 structured quad mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n");
  w.text("POINTS ").number(nv).text(" double\n");
  const std::vector<std::size_t> id = internal::write_point_lines(w, sm);
  w.text("CELLS ").number(nf).put(' ').number(5 * nf).put('\n');
  std::vector<double> sj;
  for(auto f : sm.faces()) {
    w.put('4');
    std::array<double, 4> x{}, y{};
    int c = 0;
    for(V v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      w.put(' ').number(id[v]);
      if(c < 4) { x[c] = CGAL::to_double(sm.point(v).x()); y[c] = CGAL::to_double(sm.point(v).y()); }
      ++c;
    }
    w.put('\n');
    sj.push_back(c == 4 ? Submap_2::internal::scaled_jacobian(x, y) : -1.0);
  }
  w.text("CELL_TYPES ").number(nf).put('\n');
  for(std::size_t f = 0; f < nf; ++f) w.text("9\n");
  const auto [type, has_type] = sm.template property_map<V, Vertex_type>("v:vertex_type");
  const auto [logical, has_logical] = sm.template property_map<V, std::array<int, 2>>("v:logical");
  if(has_type || has_logical) {
    w.text("POINT_DATA ").number(nv).put('\n');
    if(has_type) {
      w.text("SCALARS vertex_type int 1\nLOOKUP_TABLE default\n");
      for(V v : sm.vertices()) w.number(alpha(type[v])).put('\n');
    }
    if(has_logical) {
      w.text("FIELD submap 1\nlogical_ik 2 ").number(nv).text(" int\n");
      for(V v : sm.vertices()) w.number(logical[v][0]).put(' ').number(logical[v][1]).put('\n');
    }
  }
  w.text("CELL_DATA ").number(nf).text("\nSCALARS scaled_jacobian double 1\nLOOKUP_TABLE default\n");
  for(double s : sj) w.number(s).put('\n');
  if(const auto [region, has_region] = sm.template property_map<typename SM::Face_index, std::size_t>("f:region"); has_region) {
    w.text("SCALARS region int 1\nLOOKUP_TABLE default\n");
    for(auto f : sm.faces()) w.number(region[f]).put('\n');
  }
  return w.flush();
}

/// \ingroup PkgSubmap2IO
/// Writes a swept hexahedral mesh (`extrude_mesh()`, `revolve_mesh()`) as a legacy ASCII VTK
/// unstructured grid of `VTK_HEXAHEDRON` cells, with the cell data `region`.
/// \returns `false` if the stream failed.
inline bool write_VTK_legacy(std::ostream& out, const Hex_mesh_3& h)
{
  internal::Number_writer w(out);
  const std::size_t n = h.hexes.size();
  w.text("# vtk DataFile Version 3.0\nSubmap_2 swept hexahedral mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n");
  w.text("POINTS ").number(h.points.size()).text(" double\n");
  for(const auto& p : h.points) w.number(p[0]).put(' ').number(p[1]).put(' ').number(p[2]).put('\n');
  w.text("CELLS ").number(n).put(' ').number(9 * n).put('\n');
  for(const auto& c : h.hexes) {
    w.put('8');
    for(std::uint32_t v : c) w.put(' ').number(v);
    w.put('\n');
  }
  w.text("CELL_TYPES ").number(n).put('\n');
  for(std::size_t c = 0; c < n; ++c) w.text("12\n");
  w.text("CELL_DATA ").number(n).text("\nSCALARS region int 1\nLOOKUP_TABLE default\n");
  for(std::size_t r : h.hex_region) w.number(r).put('\n');
  return w.flush();
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_WRITE_VTK_H
