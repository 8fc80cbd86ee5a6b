// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: reading the input face from WKT, with errors that say what is wrong.
#ifndef CGAL_SUBMAP_2_IO_READ_WKT_H
#define CGAL_SUBMAP_2_IO_READ_WKT_H

#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/internal/read_text_file.h>

#include <CGAL/IO/WKT.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <cctype>
#include <sstream>
#include <string>

namespace CGAL {
namespace Submap_2 {
namespace IO {

/// \ingroup PkgSubmap2IO
/// Reads one `POLYGON` from WKT text, which may span several lines, through
/// `CGAL::IO::read_polygon_WKT()`.
/// \throws Invalid_input for empty text, another geometry type, `POLYGON EMPTY` or text that
///         does not parse.
template <class Kernel, class Container>
void read_polygon_WKT_text(const std::string& text, CGAL::Polygon_with_holes_2<Kernel, Container>& polygon)
{
  // read_polygon_WKT() reads a single line: join them.
  std::string line;
  for(char c : text) line += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  const std::size_t first = line.find_first_not_of(' ');
  if(first == std::string::npos) throw Invalid_input("unreadable input: the WKT text is empty");
  line = line.substr(first);
  std::size_t end = 0;
  while(end < line.size() && std::isalpha(static_cast<unsigned char>(line[end]))) ++end;
  std::string keyword = line.substr(0, end);
  for(char& c : keyword) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if(keyword.empty())
    throw Invalid_input("unreadable input: expected WKT starting with POLYGON, got '" + line.substr(0, 40) + "'");
  if(keyword != "POLYGON")
    throw Invalid_input("not a POLYGON: the input is a " + keyword + " (only POLYGON is meshed)");
  line = keyword + line.substr(end);
  std::string rest = line.substr(7);
  rest.erase(0, rest.find_first_not_of(' '));
  std::string word = rest.substr(0, 5);
  for(char& c : word) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if(word == "EMPTY") throw Invalid_input("the POLYGON is empty");
  std::istringstream in(line);
  if(!CGAL::IO::read_polygon_WKT(in, polygon))
    throw Invalid_input("unreadable WKT: '" + line.substr(0, 60) + (line.size() > 60 ? "...'" : "'") +
                        " is not a valid POLYGON ((x y, ...), ...)");
  if(polygon.outer_boundary().is_empty()) throw Invalid_input("the POLYGON has no vertices");
}

/// \ingroup PkgSubmap2IO
/// Same, from a file. \throws Invalid_input if the file cannot be read.
template <class Kernel, class Container>
void read_polygon_WKT_file(const std::string& path, CGAL::Polygon_with_holes_2<Kernel, Container>& polygon)
{
  read_polygon_WKT_text(internal::read_text_file(path), polygon);
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_READ_WKT_H
