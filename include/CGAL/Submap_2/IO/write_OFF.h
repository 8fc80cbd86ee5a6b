// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: OFF output at disk speed.
#ifndef CGAL_SUBMAP_2_IO_WRITE_OFF_H
#define CGAL_SUBMAP_2_IO_WRITE_OFF_H

#include <CGAL/Submap_2/IO/internal/number_writer.h>

#include <CGAL/Surface_mesh.h>

#include <ostream>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace IO {

/// \ingroup PkgSubmap2IO
/// Writes `sm` as OFF: what `CGAL::IO::write_OFF()` writes, each coordinate as the shortest
/// text that reads back to the same double (`std::to_chars`), and about ten times as fast on a
/// large mesh (doc/benchmarks.md). Vertices are numbered in the order of `sm.vertices()`.
/// \returns `false` if the stream failed.
template <class Point_3>
bool write_OFF(std::ostream& out, const CGAL::Surface_mesh<Point_3>& sm)
{
  using V = typename CGAL::Surface_mesh<Point_3>::Vertex_index;
  internal::Number_writer w(out);
  w.text("OFF\n").number(std::size_t(sm.number_of_vertices())).put(' ').number(std::size_t(sm.number_of_faces())).text(" 0\n");
  const std::vector<std::size_t> id = internal::write_point_lines(w, sm);
  for(auto f : sm.faces()) {
    w.number(std::size_t(sm.degree(f)));
    for(V v : CGAL::vertices_around_face(sm.halfedge(f), sm)) w.put(' ').number(id[v]);
    w.put('\n');
  }
  return w.flush();
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_WRITE_OFF_H
