// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the large arrays of a mesh in transparent huge pages. A mesh of 10^6 quads writes
// some 150 MB fresh from the kernel, and each 4 KiB page costs a fault on its first touch:
// 0.2-0.5 us on bare metal, about 11 us on the virtual machine measured (doc/benchmarks.md),
// where the faults cost more than the arithmetic. Asked before the first touch, Linux maps the
// array 2 MiB at a time instead (transparent huge pages in `madvise` or `always` mode; in
// `never` the request is ignored). Only a hint: nothing depends on it being honoured.
#ifndef CGAL_SUBMAP_2_INTERNAL_HUGE_PAGES_H
#define CGAL_SUBMAP_2_INTERNAL_HUGE_PAGES_H

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Submap_2 {
namespace internal {

constexpr std::size_t huge_page_bytes = std::size_t(2) << 20;

// Asks for huge pages over the whole 2 MiB pages inside [data, data + bytes).
inline void advise_huge_pages(const void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if(bytes < huge_page_bytes) return; // no whole huge page inside
  const std::uintptr_t first = (reinterpret_cast<std::uintptr_t>(data) + huge_page_bytes - 1) & ~(huge_page_bytes - 1);
  const std::uintptr_t last = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge_page_bytes - 1);
  if(last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE); // a refusal changes nothing
#else
  (void)data;
  (void)bytes;
#endif
}

// v.reserve(n), with the storage asked for in huge pages before anything writes it: call it on
// an array that is about to be filled (`assign()`, `resize()`, `push_back()` up to n).
template <class T, class Allocator>
void reserve_in_huge_pages(std::vector<T, Allocator>& v, std::size_t n)
{
  const bool fresh = v.capacity() < n;
  v.reserve(n);
  if(fresh) advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

// v.assign(n, value) into storage asked for in huge pages.
template <class T, class Allocator>
void assign_in_huge_pages(std::vector<T, Allocator>& v, std::size_t n, const T& value)
{
  reserve_in_huge_pages(v, n);
  v.assign(n, value);
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_HUGE_PAGES_H
