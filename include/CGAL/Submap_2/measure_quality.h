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
#include <cmath>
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
  std::size_t inverted = 0;            ///< quads with a scaled Jacobian <= 0
  /// The quads' signed areas added up, with compensation (`check_mesh()` compares it with the
  /// face's area).
  double area = 0;
  /// Quads per tenth of [0, 1]: bin b counts b/10 <= SJ < (b+1)/10 (SJ = 1 in the last bin,
  /// SJ <= 0, which a returned mesh never has, in the first).
  std::array<std::size_t, 10> histogram{};
};

namespace internal {

// The quads' area as eight running sums with Neumaier's compensation, quad q into sum q mod 8
// (a lane of the eight quads measured at a time, so the same bits on every path), the eight
// added in order at the end: 10^8 quad areas summed naively drift by more than the self-check's
// 1e-9, and one running sum is a chain of additions as long as the mesh. Twice the areas are
// added and the total halved, which is exactly the sum of the halves.
struct Area_sum
{
  std::array<double, 8> sum{}, compensation{};

  static void add(double& sum, double& compensation, double a)
  {
    const double t = sum + a;
    compensation += std::abs(sum) >= std::abs(a) ? (sum - t) + a : (a - t) + sum;
    sum = t;
  }
  void add(std::size_t q, double twice_area) { add(sum[q % 8], compensation[q % 8], twice_area); }
  double area() const
  {
    double s = 0, c = 0;
    for(int lane = 0; lane < 8; ++lane) {
      add(s, c, sum[lane]);
      c += compensation[lane];
    }
    return 0.5 * (s + c);
  }
};

// The minimum, mean, histogram and inverted quads of the measured Jacobians, in a pass of their
// own: the loops that measure are bound by how many quads the processor keeps in flight, and
// run faster without this work. Quad q goes to lane q mod 8 of eight least values and sums (the
// lanes of eight quads at a time), the lanes then taken in order: one running sum or least is a
// chain of dependent operations as long as the mesh. The running values are locals: members of
// the report might alias the stores of the Jacobians, and went to memory at each quad.
struct Quality_sums
{
  std::array<double, 8> least, sum;
  std::array<std::size_t, 10> histogram{};
  std::size_t inverted = 0;

  Quality_sums() { least.fill(1.0); sum.fill(0.0); }
  void add(std::size_t q, double j)
  {
    least[q % 8] = std::min(least[q % 8], j);
    sum[q % 8] += j;
    ++histogram[std::min<std::size_t>(9, static_cast<std::size_t>(std::max(0.0, j) * 10))];
    inverted += j <= 0;
  }
  void summarize(Quality_report& r) const
  {
    double min = 1, total = 0;
    for(std::size_t lane = 0; lane < 8; ++lane) {
      min = std::min(min, least[lane]);
      total += sum[lane];
    }
    r.min = min;
    r.mean = r.scaled_jacobian.empty() ? 0 : total / r.scaled_jacobian.size();
    r.histogram = histogram;
    r.inverted = inverted;
  }
};

#ifdef CGAL_SUBMAP_2_HAS_X86_SIMD_PATHS
// The bins of `tenths` (the Jacobians times 10, at least 0) as counts of those at or above each
// bin's lower end, b: the integer part of t is at least b exactly where t >= b.
inline void add_bins(Quality_sums& s, std::size_t quads, const std::array<std::size_t, 10>& at_least)
{
  s.histogram[0] += quads - at_least[1];
  for(std::size_t b = 1; b < 9; ++b) s.histogram[b] += at_least[b] - at_least[b + 1];
  s.histogram[9] += at_least[9];
}

// Quality_sums::add() for the first n / 8 * 8 quads, eight at a time as two fours, with its
// operations lane by lane (_mm256_min_pd(j, least) is j < least ? j : least, as std::min(least,
// j); _mm256_max_pd(j, 0) is 0 < j ? j : 0, as std::max(0.0, j)). Returns how many it took.
[[gnu::target("avx2,popcnt")]] inline std::size_t summarize_avx2(const double* j, std::size_t n, Quality_sums& s)
{
  const std::size_t batched = n / 8 * 8;
  __m256d least[2] = {_mm256_set1_pd(1.0), _mm256_set1_pd(1.0)}, sum[2] = {_mm256_setzero_pd(), _mm256_setzero_pd()};
  const __m256d zero = _mm256_setzero_pd(), ten = _mm256_set1_pd(10.0);
  std::array<std::size_t, 10> at_least{};
  for(std::size_t q = 0; q < batched; q += 8)
    for(int half = 0; half < 2; ++half) {
      const __m256d v = _mm256_loadu_pd(j + q + 4 * half);
      least[half] = _mm256_min_pd(v, least[half]);
      sum[half] = _mm256_add_pd(sum[half], v);
      s.inverted += _mm_popcnt_u32(unsigned(_mm256_movemask_pd(_mm256_cmp_pd(v, zero, _CMP_LE_OQ))));
      const __m256d tenths = _mm256_mul_pd(_mm256_max_pd(v, zero), ten);
      for(std::size_t b = 1; b < 10; ++b)
        at_least[b] += _mm_popcnt_u32(unsigned(_mm256_movemask_pd(_mm256_cmp_pd(tenths, _mm256_set1_pd(double(b)), _CMP_GE_OQ))));
    }
  for(int half = 0; half < 2; ++half) {
    _mm256_storeu_pd(s.least.data() + 4 * half, least[half]);
    _mm256_storeu_pd(s.sum.data() + 4 * half, sum[half]);
  }
  add_bins(s, batched, at_least);
  return batched;
}

// The same eight quads at a time with AVX-512.
[[gnu::target("avx512f,popcnt")]] inline std::size_t summarize_avx512(const double* j, std::size_t n, Quality_sums& s)
{
  const std::size_t batched = n / 8 * 8;
  __m512d least = _mm512_set1_pd(1.0), sum = _mm512_setzero_pd();
  const __m512d zero = _mm512_setzero_pd(), ten = _mm512_set1_pd(10.0);
  std::array<std::size_t, 10> at_least{};
  for(std::size_t q = 0; q < batched; q += 8) {
    const __m512d v = _mm512_loadu_pd(j + q);
    least = _mm512_maskz_min_pd(every_lane, v, least);
    sum = _mm512_add_pd(sum, v);
    s.inverted += _mm_popcnt_u32(_mm512_cmp_pd_mask(v, zero, _CMP_LE_OQ));
    const __m512d tenths = product_avx512(_mm512_maskz_max_pd(every_lane, v, zero), ten);
    for(std::size_t b = 1; b < 10; ++b) at_least[b] += _mm_popcnt_u32(_mm512_cmp_pd_mask(tenths, _mm512_set1_pd(double(b)), _CMP_GE_OQ));
  }
  _mm512_storeu_pd(s.least.data(), least);
  _mm512_storeu_pd(s.sum.data(), sum);
  add_bins(s, batched, at_least);
  return batched;
}
#endif

inline void summarize_quality(Quality_report& r)
{
  const std::size_t n = r.scaled_jacobian.size();
  const double* const j = r.scaled_jacobian.data();
  Quality_sums s;
  std::size_t q = 0;
#ifdef CGAL_SUBMAP_2_HAS_X86_SIMD_PATHS
  if(has_avx512())
    q = summarize_avx512(j, n, s);
  else if(has_avx2())
    q = summarize_avx2(j, n, s);
#endif
  for(; q < n; ++q) s.add(q, j[q]);
  s.summarize(r);
}

// The scaled Jacobians and areas of the quads from `first` on, one at a time.
template <class K>
void measure_quads(const Quad_mesh_2<K>& mesh, Quality_report& r, std::size_t first, Area_sum& area)
{
  double* const jacobians = r.scaled_jacobian.data();
  for(std::size_t q = first; q < mesh.number_of_quads(); ++q) {
    std::array<double, 4> x, y;
    quad_coordinates(mesh, q, x, y);
    jacobians[q] = scaled_jacobian(x, y);
    area.add(q, twice_area(x, y));
  }
}

#ifdef CGAL_SUBMAP_2_HAS_X86_SIMD_PATHS
// Area_sum::add() in each lane, with its operations.
[[gnu::target("avx2")]] inline void add_compensated_avx2(__m256d& sum, __m256d& compensation, __m256d a)
{
  const __m256d t = _mm256_add_pd(sum, a), sign = _mm256_set1_pd(-0.0);
  const __m256d big = _mm256_cmp_pd(_mm256_andnot_pd(sign, sum), _mm256_andnot_pd(sign, a), _CMP_GE_OQ);
  compensation = _mm256_add_pd(compensation, _mm256_blendv_pd(_mm256_add_pd(_mm256_sub_pd(a, t), sum),
                                                              _mm256_add_pd(_mm256_sub_pd(sum, t), a), big));
  sum = t;
}

[[gnu::target("avx512f")]] inline void add_compensated_avx512(__m512d& sum, __m512d& compensation, __m512d a)
{
  const __m512d t = _mm512_add_pd(sum, a);
  const __mmask8 big = _mm512_cmp_pd_mask(_mm512_abs_pd(sum), _mm512_abs_pd(a), _CMP_GE_OQ);
  compensation = _mm512_add_pd(compensation, _mm512_mask_blend_pd(big, _mm512_add_pd(_mm512_sub_pd(a, t), sum),
                                                                  _mm512_add_pd(_mm512_sub_pd(sum, t), a)));
  sum = t;
}

// Eight quads at a time as two fours, the rest one at a time. A quad a lane: corner c's (x, y)
// of quads 0 and 2 and of quads 1 and 3 in two registers, whose low and high halves are then
// corner c's x and y of the four in order. The first four's areas go to the area sums 0 to 3,
// the second's to 4 to 7.
template <class K>
[[gnu::target("avx2")]] void measure_quads_avx2(const Quad_mesh_2<K>& mesh, Quality_report& r, Area_sum& area)
{
  std::size_t batched = 0;
  if constexpr(has_packed_points<K>()) {
    batched = mesh.number_of_quads() / 8 * 8;
    const auto& quads = mesh.quads;
    double* const jacobians = r.scaled_jacobian.data();
    __m256d sum[2] = {_mm256_setzero_pd(), _mm256_setzero_pd()}, compensation[2] = {sum[0], sum[1]};
    for(std::size_t q = 0; q < batched; q += 8)
      for(int half = 0; half < 2; ++half) {
        const std::size_t first = q + 4 * half;
        __m256d x[4], y[4];
        for(int c = 0; c < 4; ++c) {
          __m128d corner[4];
          for(int k = 0; k < 4; ++k) corner[k] = _mm_loadu_pd(packed_point(mesh, quads[first + k][c]));
          const __m256d even = _mm256_insertf128_pd(_mm256_castpd128_pd256(corner[0]), corner[2], 1);
          const __m256d odd = _mm256_insertf128_pd(_mm256_castpd128_pd256(corner[1]), corner[3], 1);
          x[c] = _mm256_unpacklo_pd(even, odd);
          y[c] = _mm256_unpackhi_pd(even, odd);
        }
        _mm256_storeu_pd(jacobians + first, scaled_jacobians_of_four_avx2(x, y));
        add_compensated_avx2(sum[half], compensation[half], twice_areas_of_four_avx2(x, y));
      }
    for(int half = 0; half < 2; ++half) {
      _mm256_storeu_pd(area.sum.data() + 4 * half, sum[half]);
      _mm256_storeu_pd(area.compensation.data() + 4 * half, compensation[half]);
    }
  }
  measure_quads(mesh, r, batched, area);
}

// Eight quads at a time, loaded as above, the rest one at a time.
template <class K>
[[gnu::target("avx512f,avx512dq")]] void measure_quads_avx512(const Quad_mesh_2<K>& mesh, Quality_report& r, Area_sum& area)
{
  std::size_t batched = 0;
  if constexpr(has_packed_points<K>()) {
    batched = mesh.number_of_quads() / 8 * 8;
    const auto& quads = mesh.quads;
    double* const jacobians = r.scaled_jacobian.data();
    __m512d sum = _mm512_setzero_pd(), compensation = sum;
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
      add_compensated_avx512(sum, compensation, twice_areas_of_eight_avx512(x, y));
    }
    _mm512_storeu_pd(area.sum.data(), sum);
    _mm512_storeu_pd(area.compensation.data(), compensation);
  }
  measure_quads(mesh, r, batched, area);
}
#endif

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Scaled Jacobian of every quad (the Verdict definition: the worst corner's cross product over
/// the product of its edge lengths), its minimum, mean and histogram, the inverted quads and the
/// mesh's area. On x86-64 with AVX-512 or AVX2, eight or four quads are measured at a time, with
/// the same bits as one at a time.
template <class K>
Quality_report measure_quality(const Quad_mesh_2<K>& mesh)
{
  CGAL_precondition(mesh.has_consistent_arrays());
  Quality_report r;
  internal::assign_in_huge_pages(r.scaled_jacobian, mesh.number_of_quads(), 0.0);
  internal::Area_sum area;
#ifdef CGAL_SUBMAP_2_HAS_X86_SIMD_PATHS
  if(internal::has_avx512())
    internal::measure_quads_avx512(mesh, r, area);
  else if(internal::has_avx2())
    internal::measure_quads_avx2(mesh, r, area);
  else
#endif
    internal::measure_quads(mesh, r, 0, area);
  internal::summarize_quality(r);
  r.area = area.area();
  return r;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_MEASURE_QUALITY_H
