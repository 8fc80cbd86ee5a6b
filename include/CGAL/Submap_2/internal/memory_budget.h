// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: how much memory a run may take, and the estimates checked against it before any
// large allocation.
#ifndef CGAL_SUBMAP_2_INTERNAL_MEMORY_BUDGET_H
#define CGAL_SUBMAP_2_INTERNAL_MEMORY_BUDGET_H

#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/internal/limits.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace CGAL {
namespace Submap_2 {
namespace internal {

// The memory this process can have: the machine's physical memory, or less where a cgroup
// (a container, a batch job) or an address-space limit says so. Infinity where unknown.
inline double available_memory_bytes()
{
  double bytes = 1.0 / 0.0;
#if defined(__unix__) || defined(__APPLE__)
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if(pages > 0 && page > 0) bytes = double(pages) * double(page);
  for(int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    struct rlimit limit;
    if(::getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) bytes = std::min(bytes, double(limit.rlim_cur));
  }
#endif
  // cgroup v2, then v1: a number of bytes, or "max".
  for(const char* path : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(path);
    double limit;
    if(in >> limit && limit > 0) bytes = std::min(bytes, limit);
  }
  return bytes;
}

inline std::string gigabytes(double bytes)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
  return text;
}

inline std::string count_text(double n)
{
  char text[32];
  std::snprintf(text, sizeof text, n < 1e7 ? "%.0f" : "%.3g", n);
  return text;
}

// The memory a mesh of about `quads` quads on a lattice of `lattice_cells` cells with
// `boundary_nodes` boundary nodes takes at the peak of a run, in bytes.
inline double memory_estimate(double quads, double lattice_cells, double boundary_nodes)
{
  return quads * bytes_per_quad + lattice_cells * bytes_per_lattice_cell + boundary_nodes * bytes_per_boundary_node;
}

// The bytes a run may take: `limit`, or with 0 the available memory.
inline double allowed_memory(double limit) { return limit > 0 ? limit : available_memory_bytes(); }

// Refuses a mesh of that size if it would need more than `limit` bytes (0: the available
// memory), before anything of that size is allocated.
// \throws Invalid_input, with the estimate, the limit and `what` (how the counts were found).
inline void check_memory(double quads, double lattice_cells, double boundary_nodes, double limit, const std::string& what)
{
  const double bytes = memory_estimate(quads, lattice_cells, boundary_nodes);
  const double allowed = allowed_memory(limit);
  if(!(bytes <= allowed))
    throw Invalid_input(what + " the mesh would have about " + count_text(quads) + " quads and " + count_text(boundary_nodes) +
                        " boundary nodes, needing about " + gigabytes(bytes) + " of memory; " +
                        (limit > 0 ? "the memory limit is " : "this machine has ") + gigabytes(allowed) +
                        ": use a larger size");
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_MEMORY_BUDGET_H
