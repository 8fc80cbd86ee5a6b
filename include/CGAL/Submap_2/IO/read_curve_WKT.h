// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: reading a face bounded by straight segments and circular arcs from OGC SQL/MM curve
// WKT (CURVEPOLYGON, CIRCULARSTRING, COMPOUNDCURVE), with errors that say what is wrong and where.
#ifndef CGAL_SUBMAP_2_IO_READ_CURVE_WKT_H
#define CGAL_SUBMAP_2_IO_READ_CURVE_WKT_H

#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/internal/read_text_file.h>

#include <CGAL/Origin.h>
#include <CGAL/assertions.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// One piece of a curved boundary: the straight segment from `source` to `target` or, if
/// `is_arc`, the circular arc from `source` to `target` that passes through `through`.
/// An arc whose `source` equals its `target` is a full circle, and `through` is the point
/// diametrically opposite them; the reader only produces it as the single segment of a ring.
/// \tparam K a CGAL kernel
template <class K>
struct Curve_segment_2
{
  typename K::Point_2 source, target;
  bool is_arc = false;
  /// For an arc: the middle point of its WKT triple, on the arc between `source` and `target`.
  /// The origin for a straight segment, which has no use for it.
  typename K::Point_2 through = typename K::Point_2(CGAL::ORIGIN);
};

/// \ingroup PkgSubmap2Ref
/// A closed boundary curve: the target of segment `i` is the source of segment `i + 1`, and
/// the target of the last segment is the source of the first.
template <class K>
using Curve_ring_2 = std::vector<Curve_segment_2<K>>;

/// \ingroup PkgSubmap2Ref
/// A face whose boundary may contain circular arcs: `rings[0]` is the outer boundary, the
/// others are holes, each in the orientation of the input.
template <class K>
struct Curve_polygon_2
{
  std::vector<Curve_ring_2<K>> rings;
};

/// \ingroup PkgSubmap2Ref
/// The circle that carries an arc.
/// \param arc a segment with `is_arc` set
/// \returns its center and its squared radius, computed from the three input points of the
///          arc (from `source` and `through` alone for a full circle), so the radius does not
///          inherit the rounding of the constructed center.
template <class K>
std::pair<typename K::Point_2, typename K::FT> circle_center_and_radius(const Curve_segment_2<K>& arc)
{
  CGAL_precondition(arc.is_arc);
  const K k;
  if(arc.source == arc.target)
    return {k.construct_midpoint_2_object()(arc.source, arc.through),
            k.compute_squared_radius_2_object()(arc.source, arc.through)};
  return {k.construct_circumcenter_2_object()(arc.source, arc.through, arc.target),
          k.compute_squared_radius_2_object()(arc.source, arc.through, arc.target)};
}

/// \ingroup PkgSubmap2Ref
/// Whether an arc runs counterclockwise around its center, decided exactly on its input points.
/// \param arc a segment with `is_arc` set
/// \returns `true` if `source`, `through`, `target` make a left turn. Three points do not give a
///          full circle a direction: it counts as counterclockwise.
template <class K>
bool arc_is_counterclockwise(const Curve_segment_2<K>& arc)
{
  CGAL_precondition(arc.is_arc);
  return arc.source == arc.target ||
         K().orientation_2_object()(arc.source, arc.through, arc.target) == CGAL::LEFT_TURN;
}

namespace internal {

// Shortest text that reads back as the same double: messages show 0.1 as the user wrote it,
// yet two points that differ in the last bit never print alike.
inline std::string shortest_text(double x)
{
  char buffer[32];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, r.ptr);
}

template <class Point>
std::string curve_point_text(const Point& p)
{
  return "(" + shortest_text(CGAL::to_double(p.x())) + ", " + shortest_text(CGAL::to_double(p.y())) + ")";
}

// A recursive-descent reader of the grammar
//   polygon := ( POLYGON | CURVEPOLYGON ) ( EMPTY | '(' ring {',' ring} ')' )
//   ring    := list | CIRCULARSTRING list | COMPOUNDCURVE '(' piece {',' piece} ')'
//   piece   := list | CIRCULARSTRING list
//   list    := '(' x y {',' x y} ')'
// where the rings of a POLYGON are lists only. Positions in messages are character offsets into the
// text counted from 0, like the ring, piece, point and arc indices.
template <class K>
class Curve_WKT_reader
{
  using Point = typename K::Point_2;
  using Segment = Curve_segment_2<K>;
  using Ring = Curve_ring_2<K>;

public:
  explicit Curve_WKT_reader(const std::string& text) : m_text(text) {}

  Curve_polygon_2<K> read()
  {
    skip_space();
    if(at_end()) throw Invalid_input("unreadable input: the WKT text is empty");
    const std::size_t start = m_pos;
    const std::string keyword = read_word();
    if(keyword.empty()) fail_expected("CURVEPOLYGON or POLYGON", start);
    if(keyword != "CURVEPOLYGON" && keyword != "POLYGON")
      throw Invalid_input("not a CURVEPOLYGON or POLYGON: the input is a " + keyword);
    const bool curved = keyword == "CURVEPOLYGON";
    skip_space();
    const std::size_t after_keyword = m_pos;
    if(read_word() == "EMPTY") throw Invalid_input("the " + keyword + " is empty");
    m_pos = after_keyword;
    expect('(', "'('");
    Curve_polygon_2<K> polygon;
    do polygon.rings.push_back(read_ring(polygon.rings.size(), curved));
    while(accept(','));
    expect(')', "',' or ')'");
    skip_space();
    if(!at_end())
      throw Invalid_input("curve WKT: unexpected text after the polygon at character " + std::to_string(m_pos));
    return polygon;
  }

private:
  Ring read_ring(std::size_t r, bool curved)
  {
    Ring ring;
    std::size_t point = 0; // points of the ring as written, across its pieces
    skip_space();
    const std::size_t start = m_pos;
    if(peek() == '(') {
      const std::vector<Point> points = read_points(r, point);
      if(points.size() < 4)
        throw Invalid_input("curve WKT: ring " + std::to_string(r) + " has " + count(points.size(), "point") +
                            "; a closed linear ring needs at least 4");
      append_line(points, ring);
    } else if(!curved) {
      const std::string word = read_word();
      const bool curve = word == "CIRCULARSTRING" || word == "COMPOUNDCURVE";
      fail_expected("'('", start, curve ? "; curved rings need a CURVEPOLYGON" : "");
    } else {
      const std::string word = read_word();
      if(word == "CIRCULARSTRING")
        append_arcs(read_points(r, point), "CIRCULARSTRING in ring " + std::to_string(r), ring);
      else if(word == "COMPOUNDCURVE")
        read_compound_curve(r, point, ring);
      else
        fail_expected("a ring ('(', CIRCULARSTRING or COMPOUNDCURVE)", start);
    }
    check_ring(r, ring);
    return ring;
  }

  void read_compound_curve(std::size_t r, std::size_t& point, Ring& ring)
  {
    expect('(', "'('");
    std::size_t piece = 0;
    do {
      const std::string where = "piece " + std::to_string(piece) + " of ring " + std::to_string(r);
      const std::size_t first = ring.size();
      skip_space();
      const std::size_t start = m_pos;
      if(peek() == '(') {
        const std::vector<Point> points = read_points(r, point);
        if(points.size() < 2)
          throw Invalid_input("curve WKT: " + where + " has 1 point; a line piece needs at least 2");
        append_line(points, ring);
      } else if(read_word() == "CIRCULARSTRING") {
        append_arcs(read_points(r, point), "CIRCULARSTRING " + where, ring);
      } else {
        fail_expected("a piece ('(' or CIRCULARSTRING)", start);
      }
      if(piece > 0 && ring[first].source != ring[first - 1].target)
        throw Invalid_input("curve WKT: " + where + " starts at " + curve_point_text(ring[first].source) +
                            ", not where piece " + std::to_string(piece - 1) + " ends " +
                            curve_point_text(ring[first - 1].target));
      ++piece;
    } while(accept(','));
    expect(')', "',' or ')'");
  }

  // Closure first: an arc is only judged once its ring is known to be well formed.
  void check_ring(std::size_t r, const Ring& ring) const
  {
    if(ring.back().target != ring.front().source)
      throw Invalid_input("curve WKT: ring " + std::to_string(r) + " is not closed: it ends at " +
                          curve_point_text(ring.back().target) + ", not at its start " +
                          curve_point_text(ring.front().source));
    std::size_t arc = 0;
    for(const Segment& s : ring) {
      if(!s.is_arc) continue;
      const bool circle = s.source == s.target;
      // Three collinear points lie on no circle; for a full circle, through must differ from source.
      if(circle ? s.through == s.source
                : K().orientation_2_object()(s.source, s.through, s.target) == CGAL::COLLINEAR)
        throw Invalid_input("curve WKT: the three points of arc " + std::to_string(arc) + " of ring " +
                            std::to_string(r) + " are collinear");
      // A full circle inside a longer ring would make the ring touch itself.
      if(circle && ring.size() > 1)
        throw Invalid_input("curve WKT: arc " + std::to_string(arc) + " of ring " + std::to_string(r) +
                            " starts and ends at " + curve_point_text(s.source) +
                            "; a full circle must be a ring of its own");
      ++arc;
    }
  }

  static void append_line(const std::vector<Point>& points, Ring& ring)
  {
    for(std::size_t i = 0; i + 1 < points.size(); ++i) ring.push_back(Segment{points[i], points[i + 1]});
  }

  static void append_arcs(const std::vector<Point>& points, const std::string& what, Ring& ring)
  {
    if(points.size() < 3 || points.size() % 2 == 0)
      throw Invalid_input("curve WKT: " + what + " has " + count(points.size(), "point") +
                          "; it needs an odd number, at least 3");
    for(std::size_t i = 0; i + 2 < points.size(); i += 2)
      ring.push_back(Segment{points[i], points[i + 2], true, points[i + 1]});
  }

  std::vector<Point> read_points(std::size_t r, std::size_t& point)
  {
    expect('(', "'('");
    std::vector<Point> points;
    do points.push_back(read_point(r, point++));
    while(accept(','));
    expect(')', "',' or ')'");
    return points;
  }

  Point read_point(std::size_t r, std::size_t index)
  {
    const double x = read_coordinate(), y = read_coordinate();
    std::size_t coordinates = 2;
    for(double extra; read_number(extra);) ++coordinates;
    const std::string where = "curve WKT: ring " + std::to_string(r) + ": point " + std::to_string(index);
    if(coordinates > 2)
      throw Invalid_input(where + " has " + std::to_string(coordinates) + " coordinates; only x y is supported");
    if(!std::isfinite(x) || !std::isfinite(y)) throw Invalid_input(where + " has a non-finite coordinate");
    return Point(x, y);
  }

  double read_coordinate()
  {
    double value;
    if(!read_number(value)) fail_expected("a number", m_pos);
    return value;
  }

  // std::strtod reads the number, so "nan", "inf" and overflowing values arrive as non-finite
  // doubles and are reported as such; the decimal point is that of the C locale, unless the
  // program has changed LC_NUMERIC. A number must end at a delimiter, which rejects "1.0.0".
  bool read_number(double& value)
  {
    skip_space();
    const char* begin = m_text.c_str() + m_pos;
    char* end = nullptr;
    value = std::strtod(begin, &end);
    if(end == begin) return false;
    if(!is_delimiter(m_pos + static_cast<std::size_t>(end - begin))) fail_expected("a number", m_pos);
    m_pos += static_cast<std::size_t>(end - begin);
    return true;
  }

  // Letters at the current position, upper-cased (keywords are case-insensitive).
  std::string read_word()
  {
    std::string word;
    for(; !at_end() && std::isalpha(static_cast<unsigned char>(m_text[m_pos])); ++m_pos)
      word += static_cast<char>(std::toupper(static_cast<unsigned char>(m_text[m_pos])));
    return word;
  }

  bool accept(char c)
  {
    skip_space();
    if(peek() != c) return false;
    ++m_pos;
    return true;
  }

  void expect(char c, const char* what)
  {
    if(!accept(c)) fail_expected(what, m_pos);
  }

  [[noreturn]] void fail_expected(const std::string& what, std::size_t at, const std::string& hint = "") const
  {
    // Show the word found there (up to 20 characters), or the one delimiter.
    std::size_t end = at + 1;
    if(!is_delimiter(at))
      for(end = at; end < m_text.size() && end < at + 20 && !is_delimiter(end); ++end) {}
    const std::string found = at < m_text.size() ? m_text.substr(at, end - at) : std::string();
    std::string upper = found;
    for(char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    // A dimension tag (POLYGON Z, CURVEPOLYGON ZM, ...) is the likely cause of a word here.
    const bool dimension = upper == "Z" || upper == "M" || upper == "ZM";
    throw Invalid_input("curve WKT: expected " + what + " at character " + std::to_string(at) + ", got " +
                        (found.empty() ? std::string("the end of the text") : "'" + found + "'") +
                        (dimension ? "; only x y coordinates are supported" : hint));
  }

  static std::string count(std::size_t n, const char* noun)
  {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
  }

  bool is_delimiter(std::size_t at) const
  {
    if(at >= m_text.size()) return true;
    const char c = m_text[at];
    return c == ',' || c == '(' || c == ')' || std::isspace(static_cast<unsigned char>(c));
  }

  void skip_space()
  {
    while(!at_end() && std::isspace(static_cast<unsigned char>(m_text[m_pos]))) ++m_pos;
  }

  bool at_end() const { return m_pos >= m_text.size(); }
  char peek() const { return at_end() ? '\0' : m_text[m_pos]; }

  const std::string& m_text;
  std::size_t m_pos = 0;
};

} // namespace internal

namespace IO {

/// \ingroup PkgSubmap2IO
/// Reads one face with straight and circular edges from OGC SQL/MM WKT text, which may span
/// several lines and whose keywords may be in any case:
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
/// \throws Invalid_input naming the character offset (from 0) of a syntax error, or the ring,
///         piece, point or arc at fault (indices from 0, ring 0 the outer boundary) for: empty
///         text, another geometry type, `POLYGON EMPTY` or `CURVEPOLYGON EMPTY`, more than two
///         coordinates, a non-finite coordinate, a linear ring of fewer than 4 points, a
///         `CIRCULARSTRING` of an even number or fewer than 3 points, a piece not starting where
///         the previous one ends, a ring not closed, an arc through three collinear points, a
///         full circle sharing its ring, and text after the polygon.
template <class K>
void read_curve_polygon_WKT_text(const std::string& text, Curve_polygon_2<K>& out)
{
  out = internal::Curve_WKT_reader<K>(text).read();
}

/// \ingroup PkgSubmap2IO
/// Same, from a file. \throws Invalid_input if the file cannot be read.
template <class K>
void read_curve_polygon_WKT_file(const std::string& path, Curve_polygon_2<K>& out)
{
  read_curve_polygon_WKT_text(internal::read_text_file(path), out);
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_READ_CURVE_WKT_H
