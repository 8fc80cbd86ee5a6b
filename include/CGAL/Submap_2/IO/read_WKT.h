// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: reading the input polygon from WKT, with errors that say what is wrong and where.
#ifndef CGAL_SUBMAP_2_IO_READ_WKT_H
#define CGAL_SUBMAP_2_IO_READ_WKT_H

#include <CGAL/Submap_2/Curve_polygon_2.h>
#include <CGAL/Submap_2/IO/internal/WKT_reader.h>
#include <CGAL/Submap_2/IO/internal/read_text_file.h>

#include <CGAL/Polygon_with_holes_2.h>

#include <string>

namespace CGAL {
namespace Submap_2 {
namespace IO {

/// \ingroup PkgSubmap2IO
/// Reads one `POLYGON ((x y, ...), ...)` from WKT text, with the reader and the checks of
/// `read_curve_polygon_WKT_text()`: each ring closed by repeating its first point, which is
/// then dropped.
/// \throws Invalid_input as `read_curve_polygon_WKT_text()` does, and for a `CURVEPOLYGON`.
template <class Kernel, class Container>
void read_polygon_WKT_text(const std::string& text, CGAL::Polygon_with_holes_2<Kernel, Container>& polygon)
{
  polygon = polygon_with_holes<Kernel, Container>(internal::WKT_reader<Kernel>(text, false).read());
}

/// \ingroup PkgSubmap2IO
/// Same, from a file of at most 256 MiB.
/// \throws Invalid_input also if the file cannot be read, is a directory or is longer.
template <class Kernel, class Container>
void read_polygon_WKT_file(const std::string& path, CGAL::Polygon_with_holes_2<Kernel, Container>& polygon)
{
  read_polygon_WKT_text(internal::read_text_file(path), polygon);
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_READ_WKT_H
