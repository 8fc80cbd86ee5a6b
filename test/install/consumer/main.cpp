// SPDX-License-Identifier: GPL-3.0-or-later
// A user's program against the installed package: an L-shaped face, meshed into a Surface_mesh.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Submap_2.h>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int main()
{
  CGAL::Polygon_2<K> l;
  for(auto [x, y] : {std::pair{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}) l.push_back(K::Point_2(x, y));
  CGAL::Surface_mesh<K::Point_3> mesh;
  const auto result = CGAL::Submap_2::submap_2(l, mesh, CGAL::Submap_2::parameters::element_size(0.25));
  return mesh.number_of_faces() == 48 && result.check.valid() ? 0 : 1;
}
