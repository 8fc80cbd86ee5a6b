// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the whole of a text file, for the WKT readers.
#ifndef CGAL_SUBMAP_2_INTERNAL_READ_TEXT_FILE_H
#define CGAL_SUBMAP_2_INTERNAL_READ_TEXT_FILE_H

#include <CGAL/Submap_2/Submap_error.h>

#include <fstream>
#include <sstream>
#include <string>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// \throws Invalid_input if the file cannot be read.
inline std::string read_text_file(const std::string& path)
{
  std::ifstream in(path);
  if(!in) throw Invalid_input("cannot read '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_READ_TEXT_FILE_H
