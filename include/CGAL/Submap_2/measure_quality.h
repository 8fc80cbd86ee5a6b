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

// The minimum, mean and histogram of the measured Jacobians, in a pass of their own: the loops
// that measure are bound by how many quads the processor keeps in flight, and run faster without
// this work. The running values are locals: members of the report might alias the stores of
// the Jacobians, and went to memory at each quad (a chain of stores and loads).
inline void summarize_quality(Quality_report& r)
{
  double min = 1, sum = 0;
  std::array<std::size_t, 10> histogram{};
  for(const double j : r.scaled_jacobian) {
    min = std::min(min, j);
    sum += j;
    ++histogram[std::min<std::size_t>(9, static_cast<std::size_t>(std::max(0.0, j) * 10))];
  }
  r.min = min;
  r.mean = r.scaled_jacobian.empty() ? 0 : sum / r.scaled_jacobian.size();
  r.histogram = histogram;
}

// The scaled Jacobians of the quads from `first` on, one at a time.
template <class K>
void measure_quads(const Quad_mesh_2<K>& mesh, Quality_report& r, std::size_t first)
{
  double* const jacobians = r.scaled_jacobian.data();
  for(std::size_t q = first; q < mesh.number_of_quads(); ++q) {
    std::array<double, 4> x, y;
    quad_coordinates(mesh, q, x, y);
    jacobians[q] = scaled_jacobian(x, y);
  }
}

#ifdef CGAL_SUBMAP_2_HAS_X86_SIMD_PATHS
// Four quads at a time, the rest one at a time. A quad a lane: corner c's (x, y) of quads 0 and
// 2 and of quads 1 and 3 in two registers, whose low and high halves are then corner c's x
// and y of the four in order.
template <class K>
[[gnu::target("avx2")]] void measure_quads_avx2(const Quad_mesh_2<K>& mesh, Quality_report& r)
{
  std::size_t batched = 0;
  if constexpr(has_packed_points<K>()) {
    batched = mesh.number_of_quads() / 4 * 4;
    const auto& quads = mesh.quads;
    double* const jacobians = r.scaled_jacobian.data();
    for(std::size_t q = 0; q < batched; q += 4) {
      __m256d x[4], y[4];
      for(int c = 0; c < 4; ++c) {
        __m128d corner[4];
        for(int k = 0; k < 4; ++k) corner[k] = _mm_loadu_pd(packed_point(mesh, quads[q + k][c]));
        const __m256d even = _mm256_insertf128_pd(_mm256_castpd128_pd256(corner[0]), corner[2], 1);
        const __m256d odd = _mm256_insertf128_pd(_mm256_castpd128_pd256(corner[1]), corner[3], 1);
        x[c] = _mm256_unpacklo_pd(even, odd);
        y[c] = _mm256_unpackhi_pd(even, odd);
      }
      _mm256_storeu_pd(jacobians + q, scaled_jacobians_of_four_avx2(x, y));
    }
  }
  measure_quads(mesh, r, batched);
}

// Eight quads at a time, loaded as above, the rest one at a time.
template <class K>
[[gnu::target("avx512f,avx512dq")]] void measure_quads_avx512(const Quad_mesh_2<K>& mesh, Quality_report& r)
{
  std::size_t batched = 0;
  if constexpr(has_packed_points<K>()) {
    batched = mesh.number_of_quads() / 8 * 8;
    const auto& quads = mesh.quads;
    double* const jacobians = r.scaled_jacobian.data();
    for(std::size_t q = 0; q < batched; q += 8) {
      __m512d x[4], y[4];
      for(int c = 0; c < 4; ++c) {
        __m128d corner[8];
        for(int k = 0; k < 8; ++k) corner[k] = _mm_loadu_pd(packed_point(mesh, quads[q + k][c]));
        const __m512d even = _mm512_insertf64x2(_mm512_insertf64x2(_mm512_insertf64x2(_mm512_castpd128_pd512(corner[0]), corner[2], 1), corner[4], 2), corner[6], 3);
        const __m512d odd = _mm512_insertf64x2(_mm512_insertf64x2(_mm512_insertf64x2(_mm512_castpd128_pd512(corner[1]), corner[3], 1), corner[5], 2), corner[7], 3);
        x[c] = _mm512_maskz_unpacklo_pd(every_lane, even, odd);
        y[c] = _mm512_maskz_unpackhi_pd(every_lane, even, odd);
      }
      _mm512_storeu_pd(jacobians + q, scaled_jacobians_of_eight_avx512(x, y));
    }
  }
  measure_quads(mesh, r, batched);
}
#endif

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Scaled Jacobian of every quad (the Verdict definition: the worst corner's cross product over
/// the product of its edge lengths), its minimum, mean and histogram. On x86-64 with AVX-512 or
/// AVX2, eight or four quads are measured at a time, with the same bits as one at a time.
template <class K>
Quality_report measure_quality(const Quad_mesh_2<K>& mesh)
{
  CGAL_precondition(mesh.has_consistent_arrays());
  Quality_report r;
  internal::assign_in_huge_pages(r.scaled_jacobian, mesh.number_of_quads(), 0.0);
#ifdef CGAL_SUBMAP_2_HAS_X86_SIMD_PATHS
  if(internal::has_avx512())
    internal::measure_quads_avx512(mesh, r);
  else if(internal::has_avx2())
    internal::measure_quads_avx2(mesh, r);
  else
#endif
    internal::measure_quads(mesh, r, 0);
  internal::summarize_quality(r);
  return r;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_MEASURE_QUALITY_H
