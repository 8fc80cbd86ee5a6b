// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 IO: numbers as text or as bytes at memory speed, for the writers of large meshes.
#ifndef CGAL_SUBMAP_2_IO_INTERNAL_NUMBER_WRITER_H
#define CGAL_SUBMAP_2_IO_INTERNAL_NUMBER_WRITER_H

#include <CGAL/Surface_mesh.h>

#include <charconv>
#include <cstring>
#include <ostream>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace IO {
namespace internal {

// Numbers formatted by std::to_chars (a double as the shortest text that reads back to the same
// bits, so no precision to choose) into a buffer that goes to the stream 1 MiB at a time: an
// ostream's operator<< formats each number through its locale, about 35 MB/s here. Binary
// formats put the bytes of a number in the byte order the format names.
class Number_writer
{
public:
  explicit Number_writer(std::ostream& out) : m_out(out), m_buffer(std::size_t(1) << 20) {}
  Number_writer(const Number_writer&) = delete;
  Number_writer& operator=(const Number_writer&) = delete;
  ~Number_writer() { flush(); }

  template <class T>
  Number_writer& number(T value)
  {
    room(32); // the longest double, "-2.2250738585072014e-308", is 24 characters
    m_size = std::size_t(std::to_chars(m_buffer.data() + m_size, m_buffer.data() + m_buffer.size(), value).ptr - m_buffer.data());
    return *this;
  }
  Number_writer& text(std::string_view s)
  {
    room(s.size());
    if(s.size() > m_buffer.size()) m_out.write(s.data(), std::streamsize(s.size()));
    else { s.copy(m_buffer.data() + m_size, s.size()); m_size += s.size(); }
    return *this;
  }
  static constexpr bool host_is_big_endian = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;

  // The bytes of `value`, least significant first (`big_endian` false) or most significant first.
  template <class T>
  Number_writer& bytes(T value, bool big_endian = false)
  {
    static_assert(std::is_arithmetic<T>::value, "a number");
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if(big_endian != host_is_big_endian)
      for(std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    room(sizeof(T));
    std::memcpy(m_buffer.data() + m_size, b, sizeof(T));
    m_size += sizeof(T);
    return *this;
  }
  Number_writer& put(char c)
  {
    room(1);
    m_buffer[m_size++] = c;
    return *this;
  }
  // Everything so far to the stream; whether the stream is still good.
  bool flush()
  {
    m_out.write(m_buffer.data(), std::streamsize(m_size));
    m_size = 0;
    return static_cast<bool>(m_out);
  }

private:
  void room(std::size_t n)
  {
    if(m_size + n > m_buffer.size()) flush();
  }
  std::ostream& m_out;
  std::vector<char> m_buffer;
  std::size_t m_size = 0;
};

// The number of each vertex of `sm` in the order of `sm.vertices()`, by index (a removed
// vertex has an entry, unused).
template <class Point_3>
std::vector<std::size_t> vertex_numbers(const CGAL::Surface_mesh<Point_3>& sm)
{
  std::vector<std::size_t> number(sm.num_vertices());
  std::size_t next = 0;
  for(auto v : sm.vertices()) number[v] = next++;
  return number;
}

// The points of `sm`, a line "`prefix`x y z" each in the order of `sm.vertices()`; the number
// of each vertex in that order, by index.
template <class Point_3>
std::vector<std::size_t> write_point_lines(Number_writer& w, const CGAL::Surface_mesh<Point_3>& sm, std::string_view prefix = {})
{
  for(auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    w.text(prefix).number(CGAL::to_double(p.x())).put(' ').number(CGAL::to_double(p.y())).put(' ').number(CGAL::to_double(p.z())).put('\n');
  }
  return vertex_numbers(sm);
}

} // namespace internal
} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_INTERNAL_NUMBER_WRITER_H
