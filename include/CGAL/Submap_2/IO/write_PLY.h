// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: binary PLY output at disk speed.
#ifndef CGAL_SUBMAP_2_IO_WRITE_PLY_H
#define CGAL_SUBMAP_2_IO_WRITE_PLY_H

#include <CGAL/Submap_2/IO/internal/number_writer.h>

#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <ostream>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace IO {

/// \ingroup PkgSubmap2IO
/// Writes `sm` as binary little-endian PLY: the element `vertex` with the `double` properties
/// `x`, `y`, `z` in the order of `sm.vertices()`, and the element `face` with its
/// `vertex_indices` (a `uchar` count, `int` indices). Nothing else: a region or a vertex type
/// after the list is valid PLY, but meshio 1.x, for one, then misreads the faces; write MSH,
/// VTK or Exodus for those. The stream must be opened in binary mode.
/// \returns `false` if the stream failed or a face has more than 255 vertices.
template <class Point_3>
bool write_PLY(std::ostream& out, const CGAL::Surface_mesh<Point_3>& sm)
{
  using SM = CGAL::Surface_mesh<Point_3>;
  using V = typename SM::Vertex_index;
  internal::Number_writer w(out);
  w.text("ply\nformat binary_little_endian 1.0\ncomment Submap_2 structured quad mesh\nelement vertex ").number(std::size_t(sm.number_of_vertices()));
  w.text("\nproperty double x\nproperty double y\nproperty double z\nelement face ").number(std::size_t(sm.number_of_faces()));
  w.text("\nproperty list uchar int vertex_indices\n").text("end_header\n");
  for(V v : sm.vertices()) {
    const auto& p = sm.point(v);
    w.bytes(CGAL::to_double(p.x())).bytes(CGAL::to_double(p.y())).bytes(CGAL::to_double(p.z()));
  }
  const std::vector<std::size_t> id = internal::vertex_numbers(sm);
  for(auto f : sm.faces()) {
    const auto degree = sm.degree(f);
    if(degree > 255) return false; // more than a uchar count
    w.bytes(std::uint8_t(degree));
    for(V v : CGAL::vertices_around_face(sm.halfedge(f), sm)) w.bytes(std::int32_t(id[v]));
  }
  return w.flush();
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_WRITE_PLY_H
