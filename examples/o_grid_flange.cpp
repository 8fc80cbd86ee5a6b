// SPDX-License-Identifier: GPL-3.0-or-later
// A flange with a bore and four bolt holes: the corner program chooses a seamless O-grid
// around the bore, with the bolt holes as holes of the map; the other embedding is reported.
// usage: o_grid_flange [INPUT.wkt [SIZE [OUTPUT.off]]]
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
  const std::string input = argc > 1 ? argv[1] : "data/flange.wkt";
  const double size = argc > 2 ? std::stod(argv[2]) : 0.25;
  const std::string output = argc > 3 ? argv[3] : "flange.off";
  try {
    CGAL::Polygon_with_holes_2<K> flange;
    S2::IO::read_polygon_WKT_file(input, flange);
    CGAL::Surface_mesh<K::Point_3> mesh;
    const auto result = S2::submap_2(flange, mesh, S2::parameters::element_size(size));
    std::cout << input << ": " << result.corners.embedding << " (" << result.boundary.period << " intervals around hole "
              << result.boundary.o_grid_hole << "), " << mesh.number_of_faces() << " quads, scaled Jacobian min "
              << result.quality.min << "\n  runner-up: " << result.corners.alternative << "\n";
    return result.boundary.embedding == S2::Map_embedding::O_GRID && CGAL::IO::write_OFF(output, mesh) ? 0 : 1;
  } catch(const S2::Submap_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
