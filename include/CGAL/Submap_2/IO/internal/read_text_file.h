// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the whole of a text file, for the WKT readers, read up to a bound.
#ifndef CGAL_SUBMAP_2_IO_INTERNAL_READ_TEXT_FILE_H
#define CGAL_SUBMAP_2_IO_INTERNAL_READ_TEXT_FILE_H

#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/internal/limits.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <sys/stat.h>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// Reads at most `max_bytes` bytes; a longer input is refused without reading the rest, so a
// device such as /dev/zero or a pipe that never ends is refused too.
// \throws Invalid_input if the file cannot be read, is a directory or is longer than `max_bytes`.
inline std::string read_text_file(const std::string& path, std::size_t max_bytes = max_input_bytes)
{
  struct stat info;
  if(::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    throw Invalid_input("cannot read '" + path + "': it is a directory");
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if(!file) throw Invalid_input("cannot read '" + path + "': " + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  while(true) {
    const std::size_t got = std::fread(buffer, 1, sizeof(buffer), file.get());
    if(got == 0) break;
    if(text.size() + got > max_bytes)
      throw Invalid_input("cannot read '" + path + "': it is longer than " +
                          (max_bytes % (1 << 20) == 0 ? std::to_string(max_bytes >> 20) + " MiB"
                                                      : std::to_string(max_bytes) + " bytes") +
                          ", the limit of the WKT reader");
    text.append(buffer, got);
  }
  if(std::ferror(file.get())) throw Invalid_input("cannot read '" + path + "': " + std::strerror(errno));
  return text;
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_INTERNAL_READ_TEXT_FILE_H
