// SPDX-License-Identifier: GPL-3.0-or-later
// A lug built with CGAL's Boolean set operations on circle segments (a plate joined with a
// disk, a smaller disk taken out), meshed straight from the resulting face: true arcs, with
// every boundary node on its circle.
// usage: lug_from_boolean_operations [SIZE [OUTPUT.off]]
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Gps_circle_segment_traits_2.h>
#include <CGAL/Submap_2.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <cstdlib>
#include <iostream>
#include <iterator>
#include <list>

using Traits = CGAL::Gps_circle_segment_traits_2<CGAL::Epeck>;
using EK = CGAL::Epeck;
namespace S2 = CGAL::Submap_2;

// A closed curve as a general polygon: its x-monotone pieces, in order.
Traits::Polygon_2 polygon(const std::list<Traits::Curve_2>& curves)
{
  Traits::Polygon_2 p;
  for(const auto& c : curves) {
    std::list<boost::variant<Traits::Point_2, Traits::X_monotone_curve_2>> pieces;
    Traits().make_x_monotone_2_object()(c, std::back_inserter(pieces));
    for(const auto& piece : pieces) p.push_back(boost::get<Traits::X_monotone_curve_2>(piece));
  }
  return p;
}

int main(int argc, char** argv)
{
  const double size = argc > 1 ? std::stod(argv[1]) : 0.2;
  const std::string output = argc > 2 ? argv[2] : "lug.off";
  const auto segment = [](double x0, double y0, double x1, double y1) {
    return Traits::Curve_2(EK::Segment_2(EK::Point_2(x0, y0), EK::Point_2(x1, y1)));
  };
  const auto disk = [](double x, double y, double r) {
    return polygon({Traits::Curve_2(EK::Circle_2(EK::Point_2(x, y), r * r, CGAL::COUNTERCLOCKWISE))});
  };
  const Traits::Polygon_2 plate = polygon({segment(0, -2, 6, -2), segment(6, -2, 6, 2), segment(6, 2, 0, 2), segment(0, 2, 0, -2)});
  Traits::Polygon_with_holes_2 joined;
  CGAL::join(plate, disk(6, 0, 2), joined);
  std::list<Traits::Polygon_with_holes_2> lug;
  CGAL::difference(joined, disk(6, 0, 1), std::back_inserter(lug));
  try {
    CGAL::Surface_mesh<CGAL::Epick::Point_3> mesh;
    const auto result = S2::submap_2(lug.front(), mesh, S2::parameters::element_size(size));
    std::cout << "lug: " << result.features.size() << " arcs, " << result.corners.embedding << ", " << mesh.number_of_faces()
              << " quads, scaled Jacobian min " << result.quality.min << "\n";
    return result.check.valid() && CGAL::IO::write_OFF(output, mesh) ? 0 : 1;
  } catch(const S2::Submap_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
