// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: Wavefront OBJ output at disk speed.
#ifndef CGAL_SUBMAP_2_IO_WRITE_OBJ_H
#define CGAL_SUBMAP_2_IO_WRITE_OBJ_H

#include <CGAL/Submap_2/IO/internal/number_writer.h>

#include <CGAL/Surface_mesh.h>

#include <ostream>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace IO {

/// \ingroup PkgSubmap2IO
/// Writes `sm` as Wavefront OBJ: a line `v x y z` per vertex in the order of `sm.vertices()`,
/// each coordinate as the shortest text that reads back to the same double, then a line `f`
/// per face with its vertices counted from 1, as `CGAL::IO::write_OBJ()` would.
/// \returns `false` if the stream failed.
template <class Point_3>
bool write_OBJ(std::ostream& out, const CGAL::Surface_mesh<Point_3>& sm)
{
  using V = typename CGAL::Surface_mesh<Point_3>::Vertex_index;
  internal::Number_writer w(out);
  w.text("# Submap_2 structured quad mesh\n");
  const std::vector<std::size_t> id = internal::write_point_lines(w, sm, "v ");
  for(auto f : sm.faces()) {
    w.put('f');
    for(V v : CGAL::vertices_around_face(sm.halfedge(f), sm)) w.put(' ').number(id[v] + 1);
    w.put('\n');
  }
  return w.flush();
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_WRITE_OBJ_H
