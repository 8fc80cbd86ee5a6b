// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: legacy VTK output for ParaView, with the submap data on it.
#ifndef CGAL_SUBMAP_2_IO_WRITE_VTK_H
#define CGAL_SUBMAP_2_IO_WRITE_VTK_H

#include <CGAL/Submap_2/Hex_mesh_3.h>
#include <CGAL/Submap_2/Vertex_type.h>
#include <CGAL/Submap_2/internal/quad_geometry.h>

#include <CGAL/Surface_mesh.h>

#include <array>
#include <ostream>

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
  out.precision(17);
  out << "# vtk DataFile Version 3.0\nSubmap_2 structured quad mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << sm.number_of_vertices() << " double\n";
  std::vector<std::size_t> id(sm.num_vertices());
  std::size_t next = 0;
  for(V v : sm.vertices()) {
    id[v] = next++;
    const auto& p = sm.point(v);
    out << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << '\n';
  }
  out << "CELLS " << sm.number_of_faces() << ' ' << 5 * sm.number_of_faces() << '\n';
  std::vector<double> sj;
  for(auto f : sm.faces()) {
    out << 4;
    std::array<double, 4> x{}, y{};
    int c = 0;
    for(V v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      out << ' ' << id[v];
      if(c < 4) { x[c] = CGAL::to_double(sm.point(v).x()); y[c] = CGAL::to_double(sm.point(v).y()); }
      ++c;
    }
    out << '\n';
    sj.push_back(c == 4 ? Submap_2::internal::scaled_jacobian(x, y) : -1.0);
  }
  out << "CELL_TYPES " << sm.number_of_faces() << '\n';
  for(std::size_t f = 0; f < sm.number_of_faces(); ++f) out << "9\n";
  const auto [type, has_type] = sm.template property_map<V, Vertex_type>("v:vertex_type");
  const auto [logical, has_logical] = sm.template property_map<V, std::array<int, 2>>("v:logical");
  if(has_type || has_logical) {
    out << "POINT_DATA " << sm.number_of_vertices() << '\n';
    if(has_type) {
      out << "SCALARS vertex_type int 1\nLOOKUP_TABLE default\n";
      for(V v : sm.vertices()) out << alpha(type[v]) << '\n';
    }
    if(has_logical) {
      out << "FIELD submap 1\nlogical_ik 2 " << sm.number_of_vertices() << " int\n";
      for(V v : sm.vertices()) out << logical[v][0] << ' ' << logical[v][1] << '\n';
    }
  }
  out << "CELL_DATA " << sm.number_of_faces() << "\nSCALARS scaled_jacobian double 1\nLOOKUP_TABLE default\n";
  for(double s : sj) out << s << '\n';
  if(const auto [region, has_region] = sm.template property_map<typename SM::Face_index, std::size_t>("f:region"); has_region) {
    out << "SCALARS region int 1\nLOOKUP_TABLE default\n";
    for(auto f : sm.faces()) out << region[f] << '\n';
  }
  return static_cast<bool>(out);
}

/// \ingroup PkgSubmap2IO
/// Writes a swept hexahedral mesh (`extrude_mesh()`, `revolve_mesh()`) as a legacy ASCII VTK
/// unstructured grid of `VTK_HEXAHEDRON` cells, with the cell data `region`.
/// \returns `false` if the stream failed.
inline bool write_VTK_legacy(std::ostream& out, const Hex_mesh_3& h)
{
  out.precision(17);
  out << "# vtk DataFile Version 3.0\nSubmap_2 swept hexahedral mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << h.points.size() << " double\n";
  for(const auto& p : h.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  out << "CELLS " << h.hexes.size() << ' ' << 9 * h.hexes.size() << '\n';
  for(const auto& c : h.hexes) {
    out << 8;
    for(std::uint32_t v : c) out << ' ' << v;
    out << '\n';
  }
  out << "CELL_TYPES " << h.hexes.size() << '\n';
  for(std::size_t c = 0; c < h.hexes.size(); ++c) out << "12\n";
  out << "CELL_DATA " << h.hexes.size() << "\nSCALARS region int 1\nLOOKUP_TABLE default\n";
  for(std::size_t r : h.hex_region) out << r << '\n';
  return static_cast<bool>(out);
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_WRITE_VTK_H
