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
#include <type_traits>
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

#ifdef CGAL_SUBMAP_2_HAS_AVX2_PATH
// Four quads at a time where the coordinates are doubles, the rest one at a time.
template <class K>
[[gnu::target("avx2")]] void measure_quads_avx2(const Quad_mesh_2<K>& mesh, Quality_report& r)
{
  std::size_t batched = 0;
  if constexpr(std::is_same_v<typename K::FT, double>) {
    batched = mesh.number_of_quads() / 4 * 4;
    const auto& points = mesh.points;
    const auto& quads = mesh.quads;
    double* const jacobians = r.scaled_jacobian.data();
    for(std::size_t q = 0; q < batched; q += 4) {
      __m256d x[4], y[4];
      for(int c = 0; c < 4; ++c) {
        const auto &p0 = points[quads[q][c]], &p1 = points[quads[q + 1][c]], &p2 = points[quads[q + 2][c]], &p3 = points[quads[q + 3][c]];
        x[c] = _mm256_set_pd(p3.x(), p2.x(), p1.x(), p0.x());
        y[c] = _mm256_set_pd(p3.y(), p2.y(), p1.y(), p0.y());
      }
      _mm256_storeu_pd(jacobians + q, scaled_jacobians_of_four_avx2(x, y));
    }
  }
  measure_quads(mesh, r, batched);
}
#endif

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Scaled Jacobian of every quad (the Verdict definition: the worst corner's cross product over
/// the product of its edge lengths), its minimum, mean and histogram. On x86-64 with AVX2, four
/// quads are measured at a time, with the same bits as one at a time.
template <class K>
Quality_report measure_quality(const Quad_mesh_2<K>& mesh)
{
  CGAL_precondition(mesh.has_consistent_arrays());
  Quality_report r;
  internal::assign_in_huge_pages(r.scaled_jacobian, mesh.number_of_quads(), 0.0);
#ifdef CGAL_SUBMAP_2_HAS_AVX2_PATH
  if(internal::has_avx2())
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
