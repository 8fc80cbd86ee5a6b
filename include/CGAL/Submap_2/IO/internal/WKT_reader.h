// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the one WKT reader behind read_polygon_WKT_text() and read_curve_polygon_WKT_text().
#ifndef CGAL_SUBMAP_2_IO_INTERNAL_WKT_READER_H
#define CGAL_SUBMAP_2_IO_INTERNAL_WKT_READER_H

#include <CGAL/Submap_2/Curve_polygon_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/internal/limits.h>
#include <CGAL/Submap_2/internal/point_text.h>

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// A recursive-descent reader of the grammar
//   polygon := ( POLYGON | CURVEPOLYGON ) ( EMPTY | '(' ring {',' ring} ')' )
//   model   := polygon | MULTIPOLYGON '(' '(' ring {',' ring} ')' {',' ...} ')'
//            | GEOMETRYCOLLECTION '(' polygon {',' polygon} ')'             (read_all() only)
//   ring    := list | CIRCULARSTRING list | COMPOUNDCURVE '(' piece {',' piece} ')'
//   piece   := list | CIRCULARSTRING list
//   list    := '(' x y {',' x y} ')'
// where the rings of a POLYGON are lists only, and CURVEPOLYGON is refused unless `curves`.
// Keywords are case-insensitive, a UTF-8 byte-order mark and any white space (CR LF included)
// are skipped. Messages give the line and column (from 1, in bytes) where the text is wrong,
// and the ring, piece and point at fault (indices from 0, ring 0 the outer boundary).
// CGAL 5.5's own read_polygon_WKT() is not used: it dereferences the end of an empty ring and
// accepts a point without its y (doc/errors.md).
template <class K>
class WKT_reader
{
  using Point = typename K::Point_2;
  using Segment = Curve_segment_2<K>;
  using Ring = Curve_ring_2<K>;

public:
  WKT_reader(const std::string& text, bool curves) : m_text(text), m_curves(curves)
  {
    if(m_text.compare(0, 3, "\xEF\xBB\xBF") == 0) m_pos = m_begin = 3;
  }

  Curve_polygon_2<K> read()
  {
    const std::size_t start = start_text();
    const std::string keyword = read_word();
    check_polygon_keyword(keyword, start, m_curves ? "POLYGON or CURVEPOLYGON" : "POLYGON");
    Curve_polygon_2<K> polygon = read_polygon(keyword);
    end_text("the polygon");
    return polygon;
  }

  // The members of a MULTIPOLYGON, or of a GEOMETRYCOLLECTION of POLYGONs and CURVEPOLYGONs, or
  // the one POLYGON or CURVEPOLYGON: the faces of a model.
  std::vector<Curve_polygon_2<K>> read_all()
  {
    const std::size_t start = start_text();
    const std::string keyword = read_word();
    std::vector<Curve_polygon_2<K>> polygons;
    const auto members = [&](auto read_member) {
      skip_space();
      const std::size_t after_keyword = m_pos;
      if(read_word() == "EMPTY") fail(after_keyword, "the " + keyword + " is empty");
      m_pos = after_keyword;
      expect('(', "'('");
      do polygons.push_back(read_member());
      while(accept(','));
      expect(')', "',' or ')'");
    };
    if(keyword == "MULTIPOLYGON") {
      members([&] { return read_polygon("POLYGON", false); });
    } else if(keyword == "GEOMETRYCOLLECTION") {
      members([&] {
        skip_space();
        const std::size_t at = m_pos;
        const std::string member = read_word();
        check_polygon_keyword(member, at, "POLYGON or CURVEPOLYGON", "member " + std::to_string(polygons.size()) + " of the collection",
                              "POLYGON and CURVEPOLYGON members are");
        return read_polygon(member);
      });
    } else {
      check_polygon_keyword(keyword, start, "POLYGON, CURVEPOLYGON, MULTIPOLYGON or GEOMETRYCOLLECTION", "the input",
                            "POLYGON, CURVEPOLYGON, MULTIPOLYGON and GEOMETRYCOLLECTION are");
      polygons.push_back(read_polygon(keyword));
    }
    end_text(keyword == "MULTIPOLYGON" || keyword == "GEOMETRYCOLLECTION" ? "the " + keyword : std::string("the polygon"));
    return polygons;
  }

private:
  // Past a byte-order mark and white space; where the text starts.
  std::size_t start_text()
  {
    skip_space();
    if(at_end()) throw Invalid_input("WKT: the text is empty");
    return m_pos;
  }

  void end_text(const std::string& what)
  {
    skip_space();
    if(!at_end()) fail(m_pos, "unexpected text after " + what + ": '" + word_at(m_pos) + "'");
  }

  // `keyword`, at `start`, is a polygon's: else the error says what `what` is and what is read
  // (`accepted`, or this reader's polygons).
  void check_polygon_keyword(const std::string& keyword, std::size_t start, const char* expected,
                             const std::string& what = "the input", const char* accepted = nullptr)
  {
    if(keyword.empty()) fail_expected(expected, start);
    if(keyword != "POLYGON" && keyword != "CURVEPOLYGON")
      fail(start, what + " is a " + keyword + "; only " +
                    (accepted ? accepted : m_curves ? "POLYGON and CURVEPOLYGON are" : "POLYGON is") + " read");
    if(keyword == "CURVEPOLYGON" && !m_curves)
      fail(start, "the input is a CURVEPOLYGON; read it with read_curve_polygon_WKT_text()");
  }

  // A polygon's rings after its keyword: ( EMPTY | '(' ring {',' ring} ')' ); in a
  // MULTIPOLYGON, where no keyword comes first, without EMPTY.
  Curve_polygon_2<K> read_polygon(const std::string& keyword, bool may_say_empty = true)
  {
    skip_space();
    const std::size_t after_keyword = m_pos;
    if(may_say_empty && read_word() == "EMPTY") fail(after_keyword, "the " + keyword + " is empty");
    m_pos = after_keyword;
    expect('(', "'('");
    skip_space();
    if(peek() == ')') fail(m_pos, "the " + keyword + " has no rings");
    Curve_polygon_2<K> polygon;
    do polygon.rings.push_back(read_ring(polygon.rings.size(), keyword == "CURVEPOLYGON"));
    while(accept(','));
    expect(')', "',' or ')'");
    return polygon;
  }

  Ring read_ring(std::size_t r, bool curved)
  {
    Ring ring;
    std::size_t point = 0; // points of the ring as written, across its pieces
    const std::string name = "ring " + std::to_string(r);
    skip_space();
    const std::size_t start = m_pos;
    if(peek() == '(') {
      const std::vector<Point> points = read_points(name, point);
      if(points.size() < 4)
        fail(start, name + " has " + count(points.size(), "point") + "; a closed linear ring needs at least 4");
      append_line(points, ring);
    } else if(!curved) {
      const std::string word = read_word();
      const bool curve = word == "CIRCULARSTRING" || word == "COMPOUNDCURVE";
      fail_expected("'('", start, curve ? "; curved rings need a CURVEPOLYGON" : "");
    } else {
      const std::string word = read_word();
      if(word == "CIRCULARSTRING")
        append_arcs(read_points(name, point), "the CIRCULARSTRING of " + name, start, ring);
      else if(word == "COMPOUNDCURVE")
        read_compound_curve(r, point, ring);
      else
        fail_expected("a ring ('(', CIRCULARSTRING or COMPOUNDCURVE)", start);
    }
    check_ring(r, ring, start);
    return ring;
  }

  void read_compound_curve(std::size_t r, std::size_t& point, Ring& ring)
  {
    const std::string name = "ring " + std::to_string(r);
    expect('(', "'('");
    skip_space();
    if(peek() == ')') fail(m_pos, "the COMPOUNDCURVE of " + name + " is empty");
    std::size_t piece = 0;
    do {
      const std::string where = "piece " + std::to_string(piece) + " of " + name;
      const std::size_t first = ring.size();
      skip_space();
      const std::size_t start = m_pos;
      if(peek() == '(') {
        const std::vector<Point> points = read_points(name, point);
        if(points.size() < 2) fail(start, where + " has 1 point; a line piece needs at least 2");
        append_line(points, ring);
      } else if(read_word() == "CIRCULARSTRING") {
        append_arcs(read_points(name, point), "the CIRCULARSTRING " + where, start, ring);
      } else {
        fail_expected("a piece ('(' or CIRCULARSTRING)", start);
      }
      if(piece > 0 && ring[first].source != ring[first - 1].target)
        fail(start, where + " starts at " + point_text(ring[first].source) + ", not where piece " +
                      std::to_string(piece - 1) + " ends " + point_text(ring[first - 1].target));
      ++piece;
    } while(accept(','));
    expect(')', "',' or ')'");
  }

  // Closure first: an arc is only judged once its ring is known to be well formed.
  void check_ring(std::size_t r, const Ring& ring, std::size_t at) const
  {
    const std::string name = "ring " + std::to_string(r);
    if(ring.back().target != ring.front().source)
      fail(at, name + " is not closed: it ends at " + point_text(ring.back().target) + ", not at its start " +
                 point_text(ring.front().source));
    std::size_t arc = 0;
    for(const Segment& s : ring) {
      if(!s.is_arc) continue;
      const bool circle = s.source == s.target;
      // Three collinear points lie on no circle; for a full circle, through must differ from source.
      if(circle ? s.through == s.source
                : K().orientation_2_object()(s.source, s.through, s.target) == CGAL::COLLINEAR)
        fail(at, "the three points of arc " + std::to_string(arc) + " of " + name + " are collinear");
      // A full circle inside a longer ring would make the ring touch itself.
      if(circle && ring.size() > 1)
        fail(at, "arc " + std::to_string(arc) + " of " + name + " starts and ends at " + point_text(s.source) +
                   "; a full circle must be a ring of its own");
      ++arc;
    }
  }

  static void append_line(const std::vector<Point>& points, Ring& ring)
  {
    for(std::size_t i = 0; i + 1 < points.size(); ++i) ring.push_back(Segment{points[i], points[i + 1]});
  }

  void append_arcs(const std::vector<Point>& points, const std::string& what, std::size_t at, Ring& ring) const
  {
    if(points.size() < 3 || points.size() % 2 == 0)
      fail(at, what + " has " + count(points.size(), "point") + "; it needs an odd number, at least 3");
    for(std::size_t i = 0; i + 2 < points.size(); i += 2)
      ring.push_back(Segment{points[i], points[i + 2], true, points[i + 1]});
  }

  std::vector<Point> read_points(const std::string& ring, std::size_t& point)
  {
    expect('(', "'('");
    skip_space();
    if(peek() == ')') fail(m_pos, ring + " is empty");
    std::vector<Point> points;
    do points.push_back(read_point(ring, point++));
    while(accept(','));
    expect(')', "',' or ')'");
    return points;
  }

  Point read_point(const std::string& ring, std::size_t index)
  {
    const std::string where = ring + ", point " + std::to_string(index);
    double xy[2];
    for(int c = 0; c < 2; ++c)
      if(!read_number(where, xy[c])) fail_expected(c == 0 ? "its x coordinate" : "its y coordinate", m_pos, "", where);
    double extra;
    skip_space();
    const std::size_t after = m_pos;
    if(read_number(where, extra)) {
      std::size_t coordinates = 3;
      while(read_number(where, extra)) ++coordinates;
      fail(after, where + " has " + std::to_string(coordinates) + " coordinates; only x y is supported");
    }
    return Point(xy[0], xy[1]);
  }

  // A number must be a whole token (up to a delimiter), so "1.0.0" and "8,5" are refused, and
  // read by std::from_chars, which does not depend on the locale. Non-finite values, values
  // that overflow or underflow a double, and magnitudes above `max_coordinate` are refused.
  // Returns false, reading nothing, if the token does not start like a number.
  bool read_number(const std::string& where, double& value)
  {
    skip_space();
    const std::size_t start = m_pos;
    std::size_t end = start;
    while(!is_delimiter(end)) ++end;
    if(end == start) return false;
    const char* first = m_text.data() + start;
    const char* last = m_text.data() + end;
    const char c0 = *first == '+' || *first == '-' ? (first + 1 < last ? first[1] : '\0') : *first;
    const bool numeric = (c0 >= '0' && c0 <= '9') || c0 == '.';
    const bool word = std::isalpha(static_cast<unsigned char>(c0)) != 0; // inf, nan
    if(!numeric && !word) return false;
    if(*first == '+') ++first; // from_chars takes no plus sign
    const std::from_chars_result r = std::from_chars(first, last, value);
    const std::string token = m_text.substr(start, end - start);
    if(word && r.ptr != last) return false; // a keyword, not a number
    if(r.ptr != last || r.ec == std::errc::invalid_argument) fail_expected("a number", start, "", where);
    if(r.ec == std::errc::result_out_of_range)
      fail(start, where + ": '" + quoted_bytes(token) + "' is out of the range of double precision");
    if(!std::isfinite(value)) fail(start, where + ": '" + quoted_bytes(token) + "' is not a finite number");
    if(std::abs(value) > max_coordinate)
      fail(start, where + ": " + quoted_bytes(token) + " is outside the supported range [-1e100, 1e100]; rescale the input");
    m_pos = end;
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

  // The token at `at` (up to 20 bytes), or the one delimiter there, quoted.
  std::string word_at(std::size_t at) const
  {
    std::size_t end = at + 1;
    if(!is_delimiter(at))
      for(end = at; end < m_text.size() && end < at + 20 && !is_delimiter(end); ++end) {}
    return quoted_bytes(m_text.substr(at, end - at));
  }

  [[noreturn]] void fail_expected(const std::string& what, std::size_t at, const std::string& hint = "",
                                  const std::string& where = "") const
  {
    const std::string found = at < m_text.size() ? word_at(at) : std::string();
    std::string upper = found;
    for(char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    // A dimension tag (POLYGON Z, CURVEPOLYGON ZM, ...) is the likely cause of a word here.
    const bool dimension = upper == "Z" || upper == "M" || upper == "ZM";
    fail(at, (where.empty() ? "" : where + ": ") + "expected " + what + ", got " +
               (found.empty() ? std::string("the end of the text") : "'" + found + "'") +
               (dimension ? "; only x y coordinates are supported" : hint));
  }

  // "WKT, line L, column C: message", L and C from 1, C in bytes.
  [[noreturn]] void fail(std::size_t at, const std::string& message) const
  {
    std::size_t line = 1, line_start = m_begin;
    for(std::size_t i = m_begin; i < at && i < m_text.size(); ++i)
      if(m_text[i] == '\n') { ++line; line_start = i + 1; }
    throw Invalid_input("WKT, line " + std::to_string(line) + ", column " + std::to_string(at - line_start + 1) +
                        ": " + message);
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
  const bool m_curves;
  std::size_t m_begin = 0, m_pos = 0;
};

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_INTERNAL_WKT_READER_H
