// SPDX-License-Identifier: GPL-3.0-or-later
// Reads the submap data that the output Surface_mesh carries (logical (i,k), vertex types),
// and writes legacy VTK for ParaView.
// usage: surface_mesh_properties [INPUT.wkt [OUTPUT.vtk]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Submap_2.h>
#include <CGAL/Submap_2/IO/read_WKT.h>
#include <CGAL/Submap_2/IO/write_VTK.h>

#include <fstream>
#include <iostream>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
namespace S2 = CGAL::Submap_2;

int main(int argc, char** argv)
{
  CGAL::Polygon_with_holes_2<K> polygon;
  S2::IO::read_polygon_WKT_file(argc > 1 ? argv[1] : "data/v_notch_20.wkt", polygon);
  Mesh mesh;
  S2::submap_2(polygon, mesh, S2::parameters::element_size(0.4));

  const auto [type, has_type] = mesh.property_map<Mesh::Vertex_index, S2::Vertex_type>("v:vertex_type");
  const auto [logical, has_logical] = mesh.property_map<Mesh::Vertex_index, std::array<int, 2>>("v:logical");
  if(!has_type || !has_logical) return 1;
  for(auto v : mesh.vertices())
    if(type[v] != S2::Vertex_type::SIDE && type[v] != S2::Vertex_type::INTERIOR)
      std::cout << S2::vertex_type_name(type[v]) << " at (" << mesh.point(v).x() << ", " << mesh.point(v).y() << "), logical ("
                << logical[v][0] << ", " << logical[v][1] << "), in " << CGAL::degree(v, mesh) - 1 << " quads\n";
  std::ofstream out(argc > 2 ? argv[2] : "v_notch_20.vtk");
  return S2::IO::write_VTK_legacy(out, mesh) ? 0 : 1;
}
