// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes a WKT polygon by submapping and writes the quads as OFF.
// usage: mesh_polygon [INPUT.wkt [SIZE [OUTPUT.off]]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Submap_2.h>
#include <CGAL/Submap_2/IO/read_WKT.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <cstdlib>
#include <iostream>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace S2 = CGAL::Submap_2;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : "data/letter_E.wkt";
  const double size = argc > 2 ? std::stod(argv[2]) : 0.5;
  const std::string output = argc > 3 ? argv[3] : "letter_E.off";
  try {
    CGAL::Polygon_with_holes_2<K> polygon;
    S2::IO::read_polygon_WKT_file(input, polygon);
    CGAL::Surface_mesh<K::Point_3> mesh;
    const auto result = S2::submap_2(polygon, mesh, S2::parameters::element_size(size));
    std::cout << input << ": " << mesh.number_of_faces() << " quads, " << result.number_of_sides << " logical sides, scaled Jacobian min "
              << result.quality.min << "\n";
    return CGAL::IO::write_OFF(output, mesh) ? 0 : 1;
  } catch(const S2::Submap_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
