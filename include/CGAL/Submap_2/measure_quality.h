// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 6: element quality.
#ifndef CGAL_SUBMAP_2_MEASURE_QUALITY_H
#define CGAL_SUBMAP_2_MEASURE_QUALITY_H

#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/internal/huge_pages.h>
#include <CGAL/Submap_2/internal/quad_geometry.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// The scaled Jacobian of the quads: the least over a quad's four corners of the sine of the
/// angle between its two sides there (1 for a rectangle, <= 0 for an inverted corner).
struct Quality_report
{
  std::vector<double> scaled_jacobian; ///< per quad, in [-1, 1]
  double min = 1;                      ///< over the quads
  double mean = 0;                     ///< over the quads
  /// Quads per tenth of [0, 1]: bin b counts b/10 <= SJ < (b+1)/10 (SJ = 1 in the last bin,
  /// SJ <= 0, which a returned mesh never has, in the first).
  std::array<std::size_t, 10> histogram{};
};

namespace internal {

// The pass over the quads, with `sj` the scaled Jacobian of a quad's corners. Inlined into
// each caller, so that the AVX2 one is compiled for AVX2 with its scaled Jacobian inside.
template <class K, class ScaledJacobian>
[[gnu::always_inline]] inline void measure_quads(const Quad_mesh_2<K>& mesh, Quality_report& r, ScaledJacobian sj)
{
  // The running values are locals: a member of `r` might alias the stores of the Jacobians, and
  // went to memory at each quad (a chain of stores and loads, 1 ms in 8.6 at 10^6 quads).
  double min = 1, sum = 0;
  std::array<std::size_t, 10> histogram{};
  double* const jacobians = r.scaled_jacobian.data();
  for(std::size_t q = 0; q < mesh.number_of_quads(); ++q) {
    std::array<double, 4> x, y;
    quad_coordinates(mesh, q, x, y);
    const double j = sj(x, y);
    jacobians[q] = j;
    min = std::min(min, j);
    sum += j;
    ++histogram[std::min<std::size_t>(9, static_cast<std::size_t>(std::max(0.0, j) * 10))];
  }
  r.min = min;
  r.mean = mesh.number_of_quads() ? sum / mesh.number_of_quads() : 0;
  r.histogram = histogram;
}

#ifdef CGAL_SUBMAP_2_HAS_AVX2_PATH
struct Scaled_jacobian_avx2
{
  [[gnu::target("avx2")]] double operator()(const std::array<double, 4>& x, const std::array<double, 4>& y) const { return scaled_jacobian_avx2(x, y); }
};

template <class K>
[[gnu::target("avx2")]] void measure_quads_avx2(const Quad_mesh_2<K>& mesh, Quality_report& r)
{
  measure_quads(mesh, r, Scaled_jacobian_avx2());
}
#endif

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Scaled Jacobian of every quad (the Verdict definition: the worst corner's cross product over
/// the product of its edge lengths), its minimum, mean and histogram. On x86-64 with AVX2 the
/// corners are taken four at a time, with the same bits as two at a time.
template <class K>
Quality_report measure_quality(const Quad_mesh_2<K>& mesh)
{
  CGAL_precondition(mesh.has_consistent_arrays());
  Quality_report r;
  internal::assign_in_huge_pages(r.scaled_jacobian, mesh.number_of_quads(), 0.0);
#ifdef CGAL_SUBMAP_2_HAS_AVX2_PATH
  if(internal::has_avx2()) {
    internal::measure_quads_avx2(mesh, r);
    return r;
  }
#endif
  internal::measure_quads(mesh, r, [](const std::array<double, 4>& x, const std::array<double, 4>& y) { return internal::scaled_jacobian(x, y); });
  return r;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_MEASURE_QUALITY_H
