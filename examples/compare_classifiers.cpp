// SPDX-License-Identifier: GPL-3.0-or-later
// The three corner classifiers on one face: angle-only (Whiteley et al.), the +-1 restricted
// program (Ruiz-Girones et al.) and the optimal program of the paper.
// usage: compare_classifiers [INPUT.wkt]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Submap_2.h>
#include <CGAL/Submap_2/IO/read_WKT.h>

#include <iostream>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace S2 = CGAL::Submap_2;

int main(int argc, char** argv)
{
  CGAL::Polygon_with_holes_2<K> polygon;
  S2::IO::read_polygon_WKT_file(argc > 1 ? argv[1] : "data/hexagon.wkt", polygon);
  int meshed = 0;
  for(auto classifier : {S2::Corner_classifier::ANGLE, S2::Corner_classifier::RESTRICTED, S2::Corner_classifier::OPTIMAL}) {
    try {
      const auto r = S2::submap_2(polygon, S2::parameters::element_size(0.5).classifier(classifier));
      std::cout << r.corners.classifier << ": types";
      for(const auto& v : r.boundary.vertices) std::cout << ' ' << S2::vertex_type_name(v.vertex_type());
      std::cout << ", max angle deviation " << r.corners.max_deviation_deg << " deg, " << r.mesh.number_of_quads()
                << " quads, scaled Jacobian min " << r.quality.min << "\n";
      ++meshed;
    } catch(const S2::Submap_error& e) {
      std::cout << "refused: " << e.what() << "\n";
    }
  }
  return meshed > 0 ? 0 : 1; // the optimal classifier meshes whatever the others do
}
