// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: reading a face bounded by straight segments and circular arcs from OGC SQL/MM curve
// WKT (CURVEPOLYGON, CIRCULARSTRING, COMPOUNDCURVE), with errors that say what is wrong and where.
#ifndef CGAL_SUBMAP_2_IO_READ_CURVE_WKT_H
#define CGAL_SUBMAP_2_IO_READ_CURVE_WKT_H

#include <CGAL/Submap_2/Curve_polygon_2.h>
#include <CGAL/Submap_2/IO/internal/WKT_reader.h>
#include <CGAL/Submap_2/IO/internal/read_text_file.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace IO {

/// \ingroup PkgSubmap2IO
/// Reads one face with straight and circular edges from OGC SQL/MM WKT text, which may span
/// several lines (LF or CR LF), may start with a UTF-8 byte-order mark, and whose keywords may
/// be in any case:
/// - `POLYGON ((x y, ...), ...)`, linear rings only;
/// - `CURVEPOLYGON (ring, ...)`, where a ring is a linear ring `(x y, ...)`,
///   `CIRCULARSTRING (x y, ...)` (an odd number of points, at least 3: each triple start, middle,
///   end is an arc through the three points, the end of one arc starting the next), or
///   `COMPOUNDCURVE (piece, ...)` of linestrings `(x y, ...)` and `CIRCULARSTRING`s, each piece
///   starting where the previous one ends.
///
/// A ring closes exactly: its last point equals its first. An arc whose end equals its start is
/// a full circle whose middle point is diametrically opposite; it must be a ring by itself, e.g.
/// `CIRCULARSTRING (1 0, -1 0, 1 0)`. Repeated consecutive points are kept, as zero-length
/// segments: judging the shape of the face is left to its validation.
///
/// \tparam K a CGAL kernel, whose points are made from the coordinates read as `double`
/// \param text the WKT
/// \param out receives the face; it is left unchanged when the text is rejected
/// \throws Invalid_input, as `WKT, line L, column C: ...` (from 1, columns in bytes) naming the
///         ring, piece or point at fault (indices from 0, ring 0 the outer boundary), for: empty
///         text, another geometry type, `EMPTY`, a polygon without rings, an empty ring, a
///         missing coordinate, more than two coordinates, a number that is not one whole token,
///         a non-finite number or one beyond double precision, a magnitude above 1e100, a
///         linear ring of fewer than 4 points, a `CIRCULARSTRING` of an even number or fewer
///         than 3 points, a piece not starting where the previous one ends, a ring not closed,
///         an arc through three collinear points, a full circle sharing its ring, and text after
///         the polygon.
template <class K>
void read_curve_polygon_WKT_text(const std::string& text, Curve_polygon_2<K>& out)
{
  out = internal::WKT_reader<K>(text, true).read();
}

/// \ingroup PkgSubmap2IO
/// Reads the faces of a model: `MULTIPOLYGON (((x y, ...), ...), ...)`, or
/// `GEOMETRYCOLLECTION (POLYGON (...), CURVEPOLYGON (...), ...)`, or one `POLYGON` or
/// `CURVEPOLYGON` as `read_curve_polygon_WKT_text()` reads it, into `out` in their order.
/// \throws Invalid_input as `read_curve_polygon_WKT_text()` does, and for an empty collection
///         or a member of another type.
template <class K>
void read_curve_polygons_WKT_text(const std::string& text, std::vector<Curve_polygon_2<K>>& out)
{
  out = internal::WKT_reader<K>(text, true).read_all();
}

/// \ingroup PkgSubmap2IO
/// Same, from a file of at most 256 MiB.
/// \throws Invalid_input also if the file cannot be read, is a directory or is longer.
template <class K>
void read_curve_polygons_WKT_file(const std::string& path, std::vector<Curve_polygon_2<K>>& out)
{
  read_curve_polygons_WKT_text(internal::read_text_file(path), out);
}

/// \ingroup PkgSubmap2IO
/// Same as `read_curve_polygon_WKT_text()`, from a file of at most 256 MiB.
/// \throws Invalid_input also if the file cannot be read, is a directory or is longer.
template <class K>
void read_curve_polygon_WKT_file(const std::string& path, Curve_polygon_2<K>& out)
{
  read_curve_polygon_WKT_text(internal::read_text_file(path), out);
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_READ_CURVE_WKT_H
