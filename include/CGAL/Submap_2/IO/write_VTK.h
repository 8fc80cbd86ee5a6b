// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: VTK output for ParaView, legacy (ASCII or binary) and XML (.vtu, appended binary),
// with the submap data on it.
#ifndef CGAL_SUBMAP_2_IO_WRITE_VTK_H
#define CGAL_SUBMAP_2_IO_WRITE_VTK_H

#include <CGAL/Submap_2/Hex_mesh_3.h>
#include <CGAL/Submap_2/IO/internal/number_writer.h>
#include <CGAL/Submap_2/Named_function_parameters.h>
#include <CGAL/Submap_2/Vertex_type.h>
#include <CGAL/Submap_2/internal/quad_geometry.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace IO {
namespace internal {

// What a VTK file holds, read through functions so that the three encodings share one
// description of a quad or a hexahedral mesh and nothing is copied: points, cells of one type
// with `cell_nodes` nodes each, and named arrays on points and cells (their values as doubles;
// integer arrays are written as integers).
struct VTK_grid
{
  struct Array
  {
    std::string name;
    bool integer;
    int components;
    std::function<void(std::size_t, double*)> values; // of item i, `components` of them
  };
  std::string title;
  std::size_t points = 0, cells = 0;
  int cell_nodes = 0;
  std::uint8_t cell_type = 0; // VTK_QUAD 9, VTK_HEXAHEDRON 12
  std::function<std::array<double, 3>(std::size_t)> point;
  std::function<void(std::size_t, std::size_t*)> cell; // the `cell_nodes` point numbers of cell i
  std::vector<Array> point_data, cell_data;
};

// The grid of a quad Surface_mesh, with the maps of build_surface_mesh() and a model's regions
// where the mesh has them; the functions refer to `sm` and to this object's orders. Empty, and
// `all_quads` false, if a face is not a quad.
template <class Point_3>
struct Quad_VTK_grid
{
  using SM = CGAL::Surface_mesh<Point_3>;
  using V = typename SM::Vertex_index;
  using F = typename SM::Face_index;
  std::vector<V> vertex;           // by point number
  std::vector<std::size_t> number; // of each vertex, by index
  std::vector<F> face;             // by cell number
  VTK_grid grid;
  bool all_quads = false;

  explicit Quad_VTK_grid(const SM& sm)
  {
    for(F f : sm.faces())
      if(sm.degree(f) != 4) return;
    all_quads = true;
    vertex.assign(sm.vertices().begin(), sm.vertices().end());
    number = vertex_numbers(sm);
    face.assign(sm.faces().begin(), sm.faces().end());
    grid.title = "Submap_2 structured quad mesh";
    grid.points = vertex.size();
    grid.cells = face.size();
    grid.cell_nodes = 4;
    grid.cell_type = 9;
    const auto xyz = [&sm](V v) {
      const auto& p = sm.point(v);
      return std::array<double, 3>{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
    };
    grid.point = [this, xyz](std::size_t i) { return xyz(vertex[i]); };
    grid.cell = [this, &sm](std::size_t i, std::size_t* nodes) {
      for(V v : CGAL::vertices_around_face(sm.halfedge(face[i]), sm)) *nodes++ = number[v];
    };
    const auto [type, has_type] = sm.template property_map<V, Vertex_type>("v:vertex_type");
    if(has_type)
      grid.point_data.push_back({"vertex_type", true, 1, [this, type = type](std::size_t i, double* x) { *x = alpha(type[vertex[i]]); }});
    const auto [logical, has_logical] = sm.template property_map<V, std::array<int, 2>>("v:logical");
    if(has_logical)
      grid.point_data.push_back({"logical_ik", true, 2, [this, logical = logical](std::size_t i, double* x) {
                                   x[0] = logical[vertex[i]][0];
                                   x[1] = logical[vertex[i]][1];
                                 }});
    grid.cell_data.push_back({"scaled_jacobian", false, 1, [this, &sm, xyz](std::size_t i, double* s) {
                                std::array<double, 4> x{}, y{};
                                int c = 0;
                                for(V v : CGAL::vertices_around_face(sm.halfedge(face[i]), sm)) {
                                  const auto p = xyz(v);
                                  x[c] = p[0];
                                  y[c++] = p[1];
                                }
                                *s = Submap_2::internal::scaled_jacobian(x, y);
                              }});
    const auto [region, has_region] = sm.template property_map<F, std::size_t>("f:region");
    if(has_region)
      grid.cell_data.push_back({"region", true, 1, [this, region = region](std::size_t i, double* r) { *r = double(region[face[i]]); }});
  }
  Quad_VTK_grid(const Quad_VTK_grid&) = delete; // the functions refer to this object
  Quad_VTK_grid& operator=(const Quad_VTK_grid&) = delete;
};

// The grid of a swept hexahedral mesh, with its cells' regions.
inline VTK_grid hex_VTK_grid(const Hex_mesh_3& h)
{
  VTK_grid grid;
  grid.title = "Submap_2 swept hexahedral mesh";
  grid.points = h.points.size();
  grid.cells = h.hexes.size();
  grid.cell_nodes = 8;
  grid.cell_type = 12;
  grid.point = [&h](std::size_t i) { return h.points[i]; };
  grid.cell = [&h](std::size_t i, std::size_t* nodes) {
    for(std::uint32_t v : h.hexes[i]) *nodes++ = v;
  };
  grid.cell_data.push_back({"region", true, 1, [&h](std::size_t i, double* r) { *r = double(h.hex_region[i]); }});
  return grid;
}

// Legacy VTK, ASCII or binary (big-endian, 32-bit integers, as the format requires).
inline bool write_legacy(std::ostream& out, const VTK_grid& g, bool binary)
{
  Number_writer w(out);
  const auto integer = [&](long n) {
    if(binary) w.bytes(std::int32_t(n), true);
    else w.number(n);
  };
  const auto real = [&](double x) {
    if(binary) w.bytes(x, true);
    else w.number(x);
  };
  const auto separator = [&](int k, int n) {
    if(!binary) w.put(k + 1 < n ? ' ' : '\n');
  };
  const auto array = [&](const VTK_grid::Array& a, std::size_t items) {
    if(a.components == 1) w.text("SCALARS ").text(a.name).text(a.integer ? " int 1\nLOOKUP_TABLE default\n" : " double 1\nLOOKUP_TABLE default\n");
    else w.text("FIELD submap 1\n").text(a.name).put(' ').number(a.components).put(' ').number(items).text(a.integer ? " int\n" : " double\n");
    double x[3];
    for(std::size_t i = 0; i < items; ++i) {
      a.values(i, x);
      for(int k = 0; k < a.components; ++k) {
        if(a.integer) integer(long(x[k]));
        else real(x[k]);
        separator(k, a.components);
      }
    }
    if(binary) w.put('\n');
  };
  w.text("# vtk DataFile Version 3.0\n").text(g.title).text(binary ? "\nBINARY\n" : "\nASCII\n").text("DATASET UNSTRUCTURED_GRID\n");
  w.text("POINTS ").number(g.points).text(" double\n");
  for(std::size_t i = 0; i < g.points; ++i) {
    const auto p = g.point(i);
    for(int k = 0; k < 3; ++k) { real(p[std::size_t(k)]); separator(k, 3); }
  }
  if(binary) w.put('\n');
  w.text("CELLS ").number(g.cells).put(' ').number((std::size_t(g.cell_nodes) + 1) * g.cells).put('\n');
  std::array<std::size_t, 8> nodes{};
  for(std::size_t i = 0; i < g.cells; ++i) {
    integer(g.cell_nodes);
    separator(0, 2);
    g.cell(i, nodes.data());
    for(int k = 0; k < g.cell_nodes; ++k) { integer(long(nodes[std::size_t(k)])); separator(k, g.cell_nodes); }
  }
  if(binary) w.put('\n');
  w.text("CELL_TYPES ").number(g.cells).put('\n');
  for(std::size_t i = 0; i < g.cells; ++i) { integer(g.cell_type); separator(0, 1); }
  if(binary) w.put('\n');
  if(!g.point_data.empty()) {
    w.text("POINT_DATA ").number(g.points).put('\n');
    for(const auto& a : g.point_data) array(a, g.points);
  }
  if(!g.cell_data.empty()) {
    w.text("CELL_DATA ").number(g.cells).put('\n');
    for(const auto& a : g.cell_data) array(a, g.cells);
  }
  return w.flush();
}

// VTK XML unstructured grid (.vtu) with every array in one appended raw block, little-endian,
// 64-bit sizes: what ParaView reads fastest. Each array's offset is known before any data is
// written, from its length.
inline bool write_vtu(std::ostream& out, const VTK_grid& g)
{
  Number_writer w(out);
  std::size_t offset = 0;
  const auto declare = [&](const char* type, const std::string& name, int components, std::size_t items, std::size_t bytes) {
    w.text("        <DataArray type=\"").text(type).put('"');
    if(!name.empty()) w.text(" Name=\"").text(name).put('"');
    if(components > 1) w.text(" NumberOfComponents=\"").number(components).put('"');
    w.text(" format=\"appended\" offset=\"").number(offset).text("\"/>\n");
    offset += 8 + std::size_t(components) * items * bytes;
  };
  const auto declare_arrays = [&](const char* section, const std::vector<VTK_grid::Array>& arrays, std::size_t items) {
    if(arrays.empty()) return;
    w.text("      <").text(section);
    if(arrays.front().components == 1) w.text(" Scalars=\"").text(arrays.front().name).put('"');
    w.text(">\n");
    for(const auto& a : arrays) declare(a.integer ? "Int32" : "Float64", a.name, a.components, items, a.integer ? 4 : 8);
    w.text("      </").text(section).text(">\n");
  };
  w.text("<?xml version=\"1.0\"?>\n<!-- ").text(g.title).text(" -->\n");
  w.text("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n");
  w.text("  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"").number(g.points).text("\" NumberOfCells=\"").number(g.cells).text("\">\n");
  declare_arrays("PointData", g.point_data, g.points);
  declare_arrays("CellData", g.cell_data, g.cells);
  w.text("      <Points>\n");
  declare("Float64", "", 3, g.points, 8);
  w.text("      </Points>\n      <Cells>\n");
  declare("Int64", "connectivity", 1, g.cells * std::size_t(g.cell_nodes), 8);
  declare("Int64", "offsets", 1, g.cells, 8);
  declare("UInt8", "types", 1, g.cells, 1);
  w.text("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _");
  // The blocks in the order declared: each its byte count, then its values.
  const auto data = [&](const std::vector<VTK_grid::Array>& arrays, std::size_t items) {
    double x[3];
    for(const auto& a : arrays) {
      w.bytes(std::uint64_t(std::size_t(a.components) * items * (a.integer ? 4 : 8)));
      for(std::size_t i = 0; i < items; ++i) {
        a.values(i, x);
        for(int k = 0; k < a.components; ++k) {
          if(a.integer) w.bytes(std::int32_t(x[k]));
          else w.bytes(x[k]);
        }
      }
    }
  };
  data(g.point_data, g.points);
  data(g.cell_data, g.cells);
  w.bytes(std::uint64_t(24 * g.points));
  for(std::size_t i = 0; i < g.points; ++i)
    for(double x : g.point(i)) w.bytes(x);
  w.bytes(std::uint64_t(8 * g.cells * std::size_t(g.cell_nodes)));
  std::array<std::size_t, 8> nodes{};
  for(std::size_t i = 0; i < g.cells; ++i) {
    g.cell(i, nodes.data());
    for(int k = 0; k < g.cell_nodes; ++k) w.bytes(std::int64_t(nodes[std::size_t(k)]));
  }
  w.bytes(std::uint64_t(8 * g.cells));
  for(std::size_t i = 0; i < g.cells; ++i) w.bytes(std::int64_t((i + 1) * std::size_t(g.cell_nodes)));
  w.bytes(std::uint64_t(g.cells));
  for(std::size_t i = 0; i < g.cells; ++i) w.bytes(g.cell_type);
  w.text("\n  </AppendedData>\n</VTKFile>\n");
  return w.flush();
}

} // namespace internal

/// \ingroup PkgSubmap2IO
/// Writes a quad `Surface_mesh` as a legacy VTK unstructured grid (VTK_QUAD cells), ASCII or
/// binary (`CGAL::parameters::use_binary_mode`, default `false`), with the point data
/// `vertex_type` (alpha; 2 for interior nodes) and `logical_ik`, when the mesh has the maps of
/// `build_surface_mesh()`, and the cell data `scaled_jacobian`, and `region` where the mesh has
/// the face map `"f:region"` (a model's, `submap_model_2()`). Points are numbered in the order of
/// `sm.vertices()`.
/// \returns `false` if a face is not a quad (nothing is written) or the stream failed.
template <class Point_3, class NamedParameters = parameters::Default_named_parameters>
bool write_VTK_legacy(std::ostream& out, const CGAL::Surface_mesh<Point_3>& sm, const NamedParameters& np = parameters::default_values())
{
  const internal::Quad_VTK_grid<Point_3> quads(sm);
  if(!quads.all_quads) return false;
  return internal::write_legacy(out, quads.grid, CGAL::parameters::choose_parameter(Submap_2::internal::lookup(np, CGAL::internal_np::use_binary_mode), false));
}

/// \ingroup PkgSubmap2IO
/// Writes a swept hexahedral mesh (`extrude_mesh()`, `revolve_mesh()`) as a legacy VTK
/// unstructured grid of `VTK_HEXAHEDRON` cells, ASCII or binary
/// (`CGAL::parameters::use_binary_mode`), with the cell data `region`.
/// \returns `false` if the stream failed.
template <class NamedParameters = parameters::Default_named_parameters>
bool write_VTK_legacy(std::ostream& out, const Hex_mesh_3& h, const NamedParameters& np = parameters::default_values())
{
  return internal::write_legacy(out, internal::hex_VTK_grid(h), CGAL::parameters::choose_parameter(Submap_2::internal::lookup(np, CGAL::internal_np::use_binary_mode), false));
}

/// \ingroup PkgSubmap2IO
/// Writes a quad `Surface_mesh` as a VTK XML unstructured grid (`.vtu`) with its arrays in one
/// appended raw binary block (little-endian, `UInt64` headers): the data of `write_VTK_legacy()`.
/// \returns `false` if a face is not a quad (nothing is written) or the stream failed.
template <class Point_3>
bool write_VTU(std::ostream& out, const CGAL::Surface_mesh<Point_3>& sm)
{
  const internal::Quad_VTK_grid<Point_3> quads(sm);
  if(!quads.all_quads) return false;
  return internal::write_vtu(out, quads.grid);
}

/// \ingroup PkgSubmap2IO
/// Writes a swept hexahedral mesh as a VTK XML unstructured grid (`.vtu`, appended raw binary),
/// with the cell data `region`.
/// \returns `false` if the stream failed.
inline bool write_VTU(std::ostream& out, const Hex_mesh_3& h) { return internal::write_vtu(out, internal::hex_VTK_grid(h)); }

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_WRITE_VTK_H
