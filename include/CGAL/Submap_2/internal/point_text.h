// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: numbers and points as messages show them.
#ifndef CGAL_SUBMAP_2_INTERNAL_POINT_TEXT_H
#define CGAL_SUBMAP_2_INTERNAL_POINT_TEXT_H

#include <CGAL/number_utils.h>

#include <charconv>
#include <string>

namespace CGAL {
namespace Submap_2 {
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
std::string point_text(const Point& p)
{
  return "(" + shortest_text(CGAL::to_double(p.x())) + ", " + shortest_text(CGAL::to_double(p.y())) + ")";
}

// Bytes of the input as a message may quote them: printable ASCII as it is, anything else
// as \xNN, so that a message about binary input is still one line of text.
inline std::string quoted_bytes(const std::string& s)
{
  static const char* hex = "0123456789abcdef";
  std::string out;
  for(const char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if(u >= 0x20 && u < 0x7f) { out += c; continue; }
    out += "\\x";
    out += hex[u >> 4];
    out += hex[u & 15];
  }
  return out;
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_POINT_TEXT_H
