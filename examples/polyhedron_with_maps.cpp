// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes a face into a CGAL::Polyhedron_3, any MutableFaceGraph would do, with the vertex types
// and each quad's scaled Jacobian written into property maps the caller owns; prints the
// corners and the worst quad, and writes OFF.
// usage: polyhedron_with_maps [INPUT.wkt [SIZE [OUTPUT.off]]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Submap_2.h>
#include <CGAL/Submap_2/IO/read_WKT.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <boost/property_map/property_map.hpp>

#include <iostream>
#include <map>
#include <string>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polyhedron = CGAL::Polyhedron_3<K>;
using vertex_descriptor = boost::graph_traits<Polyhedron>::vertex_descriptor;
using face_descriptor = boost::graph_traits<Polyhedron>::face_descriptor;
namespace S2 = CGAL::Submap_2;
namespace SP = CGAL::Submap_2::parameters;

int main(int argc, char** argv)
{
  CGAL::Polygon_with_holes_2<K> polygon;
  S2::IO::read_polygon_WKT_file(argc > 1 ? argv[1] : "data/plate_round_hole.wkt", polygon);
  const double size = argc > 2 ? std::stod(argv[2]) : 0.25;

  std::map<vertex_descriptor, S2::Vertex_type> type;
  std::map<face_descriptor, double> quality;
  Polyhedron mesh;
  S2::submap_2(polygon, mesh,
               SP::element_size(size).vertex_type_map(boost::make_assoc_property_map(type))
                 .face_quality_map(boost::make_assoc_property_map(quality)));

  std::map<S2::Vertex_type, int> count;
  for(const auto& [v, t] : type) ++count[t];
  for(const auto& [t, n] : count) std::cout << n << " " << S2::vertex_type_name(t) << "\n";
  face_descriptor worst = quality.begin()->first;
  for(const auto& [f, sj] : quality)
    if(sj < quality[worst]) worst = f;
  std::cout << num_faces(mesh) << " quads; the worst has scaled Jacobian " << quality[worst] << ", around ("
            << worst->halfedge()->vertex()->point() << ")\n";
  return CGAL::IO::write_polygon_mesh(argc > 3 ? argv[3] : "plate_round_hole.off", mesh, CGAL::parameters::stream_precision(17)) ? 0 : 1;
}
