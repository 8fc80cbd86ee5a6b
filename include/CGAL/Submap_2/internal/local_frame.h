// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the local coordinates a face is meshed in, so that it meshes the same wherever it
// lies (survey coordinates of 10^6 m, a model placed at 10^15).
#ifndef CGAL_SUBMAP_2_INTERNAL_LOCAL_FRAME_H
#define CGAL_SUBMAP_2_INTERNAL_LOCAL_FRAME_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// A translation by (dx, dy): local = input - (dx, dy). The offset is the centre of the face's
// box rounded to a multiple of a power of two at least 8 times the face's extent, so it is 0
// for a face near the origin, and otherwise every input coordinate minus it is exact in double
// precision (both are multiples of the coordinate's unit in the last place, and the difference
// is small): the local face is the input face, moved, and moving its vertices back gives the
// input vertices bit for bit (this is checked, and the frame is the identity if it fails).
template <class K>
struct Local_frame_2
{
  using Point = typename K::Point_2;
  double dx = 0, dy = 0;

  bool is_identity() const { return dx == 0 && dy == 0; }
  Point to_local(const Point& p) const
  {
    return is_identity() ? p : Point(p.x() - typename K::FT(dx), p.y() - typename K::FT(dy));
  }
  Point to_input(const Point& p) const
  {
    return is_identity() ? p : Point(p.x() + typename K::FT(dx), p.y() + typename K::FT(dy));
  }
};

template <class K>
Local_frame_2<K> local_frame(const std::vector<typename K::Point_2>& points)
{
  Local_frame_2<K> frame;
  if(points.empty()) return frame;
  double x0 = 1.0 / 0.0, x1 = -x0, y0 = x0, y1 = -x0;
  for(const auto& p : points) {
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
    x0 = std::min(x0, x); x1 = std::max(x1, x); y0 = std::min(y0, y); y1 = std::max(y1, y);
  }
  const double extent = std::max(x1 - x0, y1 - y0);
  if(!(extent > 0) || !std::isfinite(extent)) return frame;
  const double unit = std::ldexp(1.0, std::ilogb(8 * extent) + 1);
  frame.dx = unit * std::round(0.5 * (x0 + x1) / unit);
  frame.dy = unit * std::round(0.5 * (y0 + y1) / unit);
  for(const auto& p : points)
    if(!(frame.to_input(frame.to_local(p)) == p)) return Local_frame_2<K>();
  return frame;
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_LOCAL_FRAME_H
