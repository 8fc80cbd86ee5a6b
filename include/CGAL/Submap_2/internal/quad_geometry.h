// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: corner Jacobians of quads, shared by smoothing, quality and the self-check.
#ifndef CGAL_SUBMAP_2_INTERNAL_QUAD_GEOMETRY_H
#define CGAL_SUBMAP_2_INTERNAL_QUAD_GEOMETRY_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#ifdef __SSE2__
#include <emmintrin.h>
#endif
#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#endif

namespace CGAL {
namespace Submap_2 {
namespace internal {

// Scaled Jacobian (Verdict) of a quad given by its corner coordinates, counter-clockwise: the
// smallest corner cross product divided by the lengths of its two edges. <= 0 means inverted
// or degenerate. Corner by corner: the definition, and the path where SSE2 is missing.
inline double scaled_jacobian_by_corner(const std::array<double, 4>& x, const std::array<double, 4>& y)
{
  // Each side's length once: corner c's two sides are side c (to c + 1) and side c - 1. The
  // smoothing calls this for every move it tries, twice over four quads.
  std::array<double, 4> length;
  for(int c = 0; c < 4; ++c) {
    const double dx = x[(c + 1) % 4] - x[c], dy = y[(c + 1) % 4] - y[c];
    length[c] = std::sqrt(dx * dx + dy * dy);
  }
  double worst = 1.0;
  for(int c = 0; c < 4; ++c) {
    const int n = (c + 1) % 4, p = (c + 3) % 4;
    const double ax = x[n] - x[c], ay = y[n] - y[c], bx = x[p] - x[c], by = y[p] - y[c];
    const double la = length[c], lb = length[p];
    const double j = la > 0 && lb > 0 ? (ax * by - ay * bx) / (la * lb) : -1.0;
    worst = std::min(worst, j);
  }
  return worst;
}

#ifdef __SSE2__
// The same operations two corners at a time, so the same bits: IEEE rounds a square root,
// product or quotient alike in any lane, and the corners are taken in the same order for the
// least. Each side is a difference of its own, x[p] - x[c] too: 0 - (x[c] - x[p]) is the same
// number but where x[p] is -0 and x[c] is +0, and gave a flat corner +0 for -0 until session 26.
// The scalar square roots (which also test for errno) were most of the quality's time.
inline double scaled_jacobian(const std::array<double, 4>& x, const std::array<double, 4>& y)
{
  const __m128d x01 = _mm_loadu_pd(&x[0]), x23 = _mm_loadu_pd(&x[2]);
  const __m128d y01 = _mm_loadu_pd(&y[0]), y23 = _mm_loadu_pd(&y[2]);
  // Side c runs from corner c to c + 1; the lanes hold corners (0, 1) and (2, 3).
  const __m128d dx01 = _mm_sub_pd(_mm_shuffle_pd(x01, x23, 1), x01), dx23 = _mm_sub_pd(_mm_shuffle_pd(x23, x01, 1), x23);
  const __m128d dy01 = _mm_sub_pd(_mm_shuffle_pd(y01, y23, 1), y01), dy23 = _mm_sub_pd(_mm_shuffle_pd(y23, y01, 1), y23);
  const __m128d l01 = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(dx01, dx01), _mm_mul_pd(dy01, dy01)));
  const __m128d l23 = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(dx23, dx23), _mm_mul_pd(dy23, dy23)));
  // Corner c's other side runs to corner c - 1: corners (3, 0) and (1, 2) minus the lanes.
  const __m128d zero = _mm_setzero_pd();
  const __m128d bx01 = _mm_sub_pd(_mm_shuffle_pd(x23, x01, 1), x01), bx23 = _mm_sub_pd(_mm_shuffle_pd(x01, x23, 1), x23);
  const __m128d by01 = _mm_sub_pd(_mm_shuffle_pd(y23, y01, 1), y01), by23 = _mm_sub_pd(_mm_shuffle_pd(y01, y23, 1), y23);
  const __m128d lb01 = _mm_shuffle_pd(l23, l01, 1), lb23 = _mm_shuffle_pd(l01, l23, 1);
  const __m128d j01 = _mm_div_pd(_mm_sub_pd(_mm_mul_pd(dx01, by01), _mm_mul_pd(dy01, bx01)), _mm_mul_pd(l01, lb01));
  const __m128d j23 = _mm_div_pd(_mm_sub_pd(_mm_mul_pd(dx23, by23), _mm_mul_pd(dy23, bx23)), _mm_mul_pd(l23, lb23));
  // A corner with a side of no length counts -1, as above (its quotient is 0/0 or x/0).
  const __m128d ok01 = _mm_and_pd(_mm_cmpgt_pd(l01, zero), _mm_cmpgt_pd(lb01, zero));
  const __m128d ok23 = _mm_and_pd(_mm_cmpgt_pd(l23, zero), _mm_cmpgt_pd(lb23, zero));
  const __m128d minus_one = _mm_set1_pd(-1.0);
  alignas(16) double j[4];
  _mm_store_pd(j, _mm_or_pd(_mm_and_pd(ok01, j01), _mm_andnot_pd(ok01, minus_one)));
  _mm_store_pd(j + 2, _mm_or_pd(_mm_and_pd(ok23, j23), _mm_andnot_pd(ok23, minus_one)));
  double worst = 1.0;
  for(int c = 0; c < 4; ++c) worst = std::min(worst, j[c]);
  return worst;
}
#else
inline double scaled_jacobian(const std::array<double, 4>& x, const std::array<double, 4>& y)
{
  return scaled_jacobian_by_corner(x, y);
}
#endif

#if defined(__GNUC__) && defined(__x86_64__)
#define CGAL_SUBMAP_2_HAS_X86_SIMD_PATHS 1
// The scaled Jacobians of four quads at once with AVX2, a quad a lane: `x[c]` and `y[c]` hold
// corner c of each. Corner by corner, the operations of scaled_jacobian_by_corner() (the least by
// _mm256_min_pd(j, worst), which is j < worst ? j : worst, as std::min(worst, j)), so again the
// same bits (no FMA: AVX2 does not enable it, and a fused multiply-add would round once where the
// definition rounds twice), and no operation across lanes: a loop over quads is bound by how
// many the processor keeps in flight, so by the instructions a quad. Compiled for AVX2 whatever
// the build's flags, and called only where the processor has it (has_avx2()), from a loop
// compiled for AVX2 too, so that it is inlined there.
[[gnu::target("avx2")]] inline __m256d scaled_jacobians_of_four_avx2(const __m256d (&x)[4], const __m256d (&y)[4])
{
  __m256d dx[4], dy[4], l[4];
  for(int c = 0; c < 4; ++c) {
    dx[c] = _mm256_sub_pd(x[(c + 1) % 4], x[c]);
    dy[c] = _mm256_sub_pd(y[(c + 1) % 4], y[c]);
    l[c] = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dx[c], dx[c]), _mm256_mul_pd(dy[c], dy[c])));
  }
  const __m256d zero = _mm256_setzero_pd(), minus_one = _mm256_set1_pd(-1.0);
  __m256d worst = _mm256_set1_pd(1.0);
  for(int c = 0; c < 4; ++c) {
    const int p = (c + 3) % 4;
    const __m256d bx = _mm256_sub_pd(x[p], x[c]), by = _mm256_sub_pd(y[p], y[c]);
    const __m256d j = _mm256_div_pd(_mm256_sub_pd(_mm256_mul_pd(dx[c], by), _mm256_mul_pd(dy[c], bx)), _mm256_mul_pd(l[c], l[p]));
    const __m256d ok = _mm256_and_pd(_mm256_cmp_pd(l[c], zero, _CMP_GT_OQ), _mm256_cmp_pd(l[p], zero, _CMP_GT_OQ));
    worst = _mm256_min_pd(_mm256_blendv_pd(minus_one, j, ok), worst);
  }
  return worst;
}

// The same eight quads at once with AVX-512, a quad a lane, for the same bits. The products go
// through the rounding-mode intrinsics (the current mode, so the plain instruction): AVX-512
// enables FMA, and the compiler would fuse a plain product into the sum or difference after it.
// GCC 12's plain AVX-512 intrinsics of a product, a root, a least and an unpacking pass an
// undefined vector that -Wmaybe-uninitialized reports; their zero-masked forms keeping every
// lane (`every_lane`) are the same instructions.
constexpr __mmask8 every_lane = 0xFF;

[[gnu::target("avx512f")]] inline __m512d product_avx512(__m512d a, __m512d b)
{
  return _mm512_maskz_mul_round_pd(every_lane, a, b, _MM_FROUND_CUR_DIRECTION);
}

[[gnu::target("avx512f")]] inline __m512d scaled_jacobians_of_eight_avx512(const __m512d (&x)[4], const __m512d (&y)[4])
{
  const auto mul = product_avx512;
  __m512d dx[4], dy[4], l[4];
  for(int c = 0; c < 4; ++c) {
    dx[c] = _mm512_sub_pd(x[(c + 1) % 4], x[c]);
    dy[c] = _mm512_sub_pd(y[(c + 1) % 4], y[c]);
    l[c] = _mm512_maskz_sqrt_pd(every_lane, _mm512_add_pd(mul(dx[c], dx[c]), mul(dy[c], dy[c])));
  }
  const __m512d zero = _mm512_setzero_pd(), minus_one = _mm512_set1_pd(-1.0);
  __m512d worst = _mm512_set1_pd(1.0);
  for(int c = 0; c < 4; ++c) {
    const int p = (c + 3) % 4;
    const __m512d bx = _mm512_sub_pd(x[p], x[c]), by = _mm512_sub_pd(y[p], y[c]);
    const __m512d j = _mm512_div_pd(_mm512_sub_pd(mul(dx[c], by), mul(dy[c], bx)), mul(l[c], l[p]));
    const __mmask8 ok = _mm512_cmp_pd_mask(l[c], zero, _CMP_GT_OQ) & _mm512_cmp_pd_mask(l[p], zero, _CMP_GT_OQ);
    worst = _mm512_maskz_min_pd(every_lane, _mm512_mask_blend_pd(ok, minus_one, j), worst);
  }
  return worst;
}

// Twice the signed areas of four quads, and of eight, a quad a lane: the operations of
// twice_area() below, so its bits (the AVX-512 products unfused, as above).
[[gnu::target("avx2")]] inline __m256d twice_areas_of_four_avx2(const __m256d (&x)[4], const __m256d (&y)[4])
{
  return _mm256_sub_pd(_mm256_mul_pd(_mm256_sub_pd(x[0], x[2]), _mm256_sub_pd(y[1], y[3])),
                       _mm256_mul_pd(_mm256_sub_pd(x[1], x[3]), _mm256_sub_pd(y[0], y[2])));
}

[[gnu::target("avx512f")]] inline __m512d twice_areas_of_eight_avx512(const __m512d (&x)[4], const __m512d (&y)[4])
{
  return _mm512_sub_pd(product_avx512(_mm512_sub_pd(x[0], x[2]), _mm512_sub_pd(y[1], y[3])),
                       product_avx512(_mm512_sub_pd(x[1], x[3]), _mm512_sub_pd(y[0], y[2])));
}

// Whether a mesh's points are two doubles side by side, x then y, as in CGAL's Cartesian
// kernels (an array of two): each point is then one 16-byte load.
template <class K>
constexpr bool has_packed_points()
{
  using Point = typename K::Point_2;
  return std::is_same_v<typename K::FT, double> && sizeof(Point) == 2 * sizeof(double) &&
         std::is_lvalue_reference_v<decltype(std::declval<const Point&>().x())>;
}

template <class Mesh>
const double* packed_point(const Mesh& mesh, std::uint32_t n) { return &mesh.points[n].x(); }

// Whether the processor and the system run AVX2, or AVX-512 F and DQ, asked once. The compiler
// runtime probes at start-up; the explicit probe covers a call from a static constructor that
// runs before it.
inline bool has_avx2()
{
  static const bool avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  return avx2;
}

inline bool has_avx512()
{
  static const bool avx512 = (__builtin_cpu_init(), __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq"));
  return avx512;
}
#endif

// Twice the signed area (shoelace) of a quad.
inline double twice_area(const std::array<double, 4>& x, const std::array<double, 4>& y)
{
  return (x[0] - x[2]) * (y[1] - y[3]) - (x[1] - x[3]) * (y[0] - y[2]);
}

template <class Mesh>
void quad_coordinates(const Mesh& mesh, std::size_t q, std::array<double, 4>& x, std::array<double, 4>& y)
{
  for(int c = 0; c < 4; ++c) {
    const auto& p = mesh.points[mesh.quads[q][c]];
    x[c] = CGAL::to_double(p.x());
    y[c] = CGAL::to_double(p.y());
  }
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_INTERNAL_QUAD_GEOMETRY_H
