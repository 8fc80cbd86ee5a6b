// SPDX-License-Identifier: GPL-3.0-or-later
// The CLI's allocation. A mesh of 10^6 quads allocates some 280 MB of arrays that live for one
// stage or two, and fresh memory is expensive: the kernel zeroes and maps every page on its first
// touch (on the development VM a third of a run's time was that zeroing, doc/benchmarks.md).
// - Every block with a whole 2 MiB page inside is asked for in transparent huge pages before
//   anything writes it, as the library asks for its own arrays (internal/huge_pages.h): the
//   Surface_mesh's and the standard library's arrays are out of the library's reach.
// - glibc gives blocks above its mmap threshold back to the kernel when they are freed, so the
//   next stage's arrays are fresh again; with the threshold at its largest (32 MiB) and no
//   trimming below 2 GiB, blocks up to 32 MiB are kept and reused. Larger ones (meshes past
//   about 2 x 10^6 quads) are still mapped and returned, so the peak memory stays what it was.
#include <CGAL/Submap_2/internal/huge_pages.h>

#include <climits>
#include <cstdlib>
#include <new>

#if defined(__GLIBC__)
#include <malloc.h>

namespace {
const bool glibc_tuned = [] {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
  return true;
}();
} // namespace
#endif

// A sanitizer's allocator must see every block itself: under ASan the standard one stays.
#if !defined(__SANITIZE_ADDRESS__)
void* operator new(std::size_t bytes)
{
  void* p = std::malloc(bytes > 0 ? bytes : 1);
  if(!p) throw std::bad_alloc();
  CGAL::Submap_2::internal::advise_huge_pages(p, bytes);
  return p;
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif
