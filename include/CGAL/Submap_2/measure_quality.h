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

/// \ingroup PkgSubmap2Stages
/// Scaled Jacobian of every quad (the Verdict definition: the worst corner's cross product over
/// the product of its edge lengths), its minimum, mean and histogram.
template <class K>
Quality_report measure_quality(const Quad_mesh_2<K>& mesh)
{
  CGAL_precondition(mesh.has_consistent_arrays());
  Quality_report r;
  internal::assign_in_huge_pages(r.scaled_jacobian, mesh.number_of_quads(), 0.0);
  double sum = 0;
  for(std::size_t q = 0; q < mesh.number_of_quads(); ++q) {
    std::array<double, 4> x, y;
    internal::quad_coordinates(mesh, q, x, y);
    const double sj = internal::scaled_jacobian(x, y);
    r.scaled_jacobian[q] = sj;
    r.min = std::min(r.min, sj);
    sum += sj;
    ++r.histogram[std::min<std::size_t>(9, static_cast<std::size_t>(std::max(0.0, sj) * 10))];
  }
  r.mean = mesh.number_of_quads() ? sum / mesh.number_of_quads() : 0;
  return r;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_MEASURE_QUALITY_H
