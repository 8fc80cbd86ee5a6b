// SPDX-License-Identifier: GPL-3.0-or-later
// The CLI's allocations: every block of 8 MiB or more asked for in transparent huge pages
// before anything writes it. The library asks so for its own arrays (internal/huge_pages.h);
// the Surface_mesh's and the standard library's arrays are out of its reach, and at 10^6 quads
// the Surface_mesh's halfedges alone are 64 MB, 16,000 page faults on first touch.
#include <CGAL/Submap_2/internal/huge_pages.h>

#include <cstdlib>
#include <new>

void* operator new(std::size_t bytes)
{
  void* p = std::malloc(bytes > 0 ? bytes : 1);
  if(!p) throw std::bad_alloc();
  CGAL::Submap_2::internal::advise_huge_pages(p, bytes);
  return p;
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
