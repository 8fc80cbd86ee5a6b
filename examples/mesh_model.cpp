// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes a model, polygons that share edges, into one conforming quad mesh and writes it as a
// Gmsh .msh with a physical surface per polygon and a physical curve per model curve.
// usage: mesh_model [SIZE [OUTPUT.msh]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Submap_2/IO/write_MSH.h>
#include <CGAL/Submap_2/submap_model_2.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace S2 = CGAL::Submap_2;

CGAL::Polygon_with_holes_2<K> rectangle(double x0, double y0, double x1, double y1)
{
  CGAL::Polygon_2<K> p;
  for(const auto& [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}) p.push_back(K::Point_2(x, y));
  return CGAL::Polygon_with_holes_2<K>(p);
}

int main(int argc, char** argv)
{
  const double size = argc > 1 ? std::stod(argv[1]) : 0.25;
  const std::string output = argc > 2 ? argv[2] : "model.msh";
  // A plate of two materials: iron on the left, and on the right two parts whose common edge
  // ends in the middle of the iron's right edge (a T-junction the arrangement finds).
  const std::vector<CGAL::Polygon_with_holes_2<K>> parts{rectangle(0, 0, 2, 2), rectangle(2, 0, 4, 1), rectangle(2, 1, 4, 2)};
  try {
    CGAL::Surface_mesh<K::Point_3> mesh;
    const auto model = S2::submap_model_2(parts, mesh, S2::parameters::element_size(size));
    std::cout << model.faces.size() << " faces, " << model.model.number_of_curves << " curves, " << mesh.number_of_faces()
              << " quads, " << mesh.number_of_vertices() << " nodes\n";
    for(std::size_t c = 0; c < model.curve_intervals.size(); ++c)
      std::cout << "  curve " << c << ": length " << model.curve_length[c] << ", " << model.curve_intervals[c] << " intervals\n";
    S2::IO::MSH_names names;
    names.regions = {"iron", "magnet", "air"};
    std::ofstream out(output);
    return S2::IO::write_MSH(out, mesh, names) && out.flush() ? 0 : 1;
  } catch(const S2::Submap_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
