// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 1: interior angles, angle-based types (Eq. 1) and admissible types (Eqs. 6-8).
#ifndef CGAL_SUBMAP_2_CLASSIFY_VERTICES_H
#define CGAL_SUBMAP_2_CLASSIFY_VERTICES_H

#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/Named_function_parameters.h>
#include <CGAL/Submap_2/Submap_traits_2.h>
#include <CGAL/Submap_2/internal/point_text.h>
#include <CGAL/Submap_2/internal/resolution.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <utility>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// Double estimates closer than this (degrees) to a tie of Eq. 1 are decided exactly.
constexpr double tie_band_deg = 1e-6;

// Interior angle at p between the edges to a (previous) and b (next), the face on the left of
// a -> p -> b, rounded to `angle_quantum_deg` (resolution.h). Its side of 180 degrees always
// agrees with the exact orientation predicate.
template <class Traits>
double interior_angle_deg(const typename Traits::Point_2& a, const typename Traits::Point_2& p, const typename Traits::Point_2& b,
                          const Traits& traits)
{
  const CGAL::Orientation o = traits.orientation_2_object()(a, p, b);
  if(o == CGAL::COLLINEAR)
    return traits.collinear_are_strictly_ordered_along_line_2_object()(a, p, b) ? 180.0 : 0.0;
  // Normalised vectors keep cross and dot products in range for any accepted coordinates.
  double ux = CGAL::to_double(a.x()) - CGAL::to_double(p.x()), uy = CGAL::to_double(a.y()) - CGAL::to_double(p.y());
  double vx = CGAL::to_double(b.x()) - CGAL::to_double(p.x()), vy = CGAL::to_double(b.y()) - CGAL::to_double(p.y());
  const double su = std::max(std::abs(ux), std::abs(uy)), sv = std::max(std::abs(vx), std::abs(vy));
  ux /= su; uy /= su; vx /= sv; vy /= sv;
  double theta = std::atan2(vx * uy - vy * ux, vx * ux + vy * uy) * 180.0 / CGAL_PI;
  if(theta < 0) theta += 360.0;
  theta = quantize(theta, angle_quantum_deg);
  const double q = angle_quantum_deg;
  if(o == CGAL::LEFT_TURN) theta = std::min(std::max(theta, q), 180.0 - q);
  else theta = std::min(std::max(theta, 180.0 + q), 360.0 - q);
  return theta;
}

// Sign of (theta - 45*k) for k in {3, 5, 7}, decided exactly on the input points.
template <class Traits>
CGAL::Comparison_result compare_angle_exactly(const typename Traits::Point_2& a, const typename Traits::Point_2& p,
                                              const typename Traits::Point_2& b, int k, const Traits& traits)
{
  // Named types, not auto: with gmpxx, auto would keep expression templates of temporaries.
  using EFT = typename Traits::Exact_kernel::FT;
  using EPoint = typename Traits::Exact_kernel::Point_2;
  const auto to_exact = traits.to_exact_object();
  const EPoint ea = to_exact(a), ep = to_exact(p), eb = to_exact(b);
  const EFT ux = ea.x() - ep.x(), uy = ea.y() - ep.y(), vx = eb.x() - ep.x(), vy = eb.y() - ep.y();
  const EFT c = vx * uy - vy * ux; // |u||v| sin(theta)
  const EFT d = vx * ux + vy * uy; // |u||v| cos(theta)
  const EFT minus_c = -c, minus_d = -d;
  switch(k) {
    case 3: return CGAL::compare(minus_d, c); // theta in (90, 180)
    case 5: return CGAL::compare(d, c);       // theta in (180, 270)
    default: return CGAL::compare(d, minus_c); // theta in (270, 360)
  }
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Eq. 1: the nearest type to `2 (1 - theta / 180)`, clamped to END for angles below 45 degrees.
/// Ties (exactly 135, 225 or 315 degrees) go to the type of smaller magnitude: SIDE, SIDE and
/// CORNER, the less singular vertex.
template <class Traits>
int angle_based_type(const typename Traits::Point_2& a, const typename Traits::Point_2& p,
                     const typename Traits::Point_2& b, double theta, const Traits& traits)
{
  for(int k : {3, 5, 7}) {
    if(std::abs(theta - 45.0 * k) >= internal::tie_band_deg)
      continue;
    const CGAL::Comparison_result c = internal::compare_angle_exactly(a, p, b, k, traits);
    const int below = 3 - (k + 1) / 2, above = below - 1; // types just below / above the tie
    if(c == CGAL::SMALLER) return below;
    if(c == CGAL::LARGER) return above;
    return k == 7 ? -1 : 0;
  }
  return std::max(-2, std::min(1, static_cast<int>(std::lround(2.0 * (1.0 - theta / 180.0)))));
}

/// \ingroup PkgSubmap2Stages
/// The paper's vertex classifier: the angle-based type of Eq. 1, its ties decided exactly by
/// `angle_based_type()`, and the admissible types of Eqs. 6-8: `{-2..1}`, at most SIDE from
/// `180 - epsilon` degrees, at most CORNER from `360 - epsilon`.
///
/// \cgalModels `SubmapVertexClassifier_2`
struct Angle_rule_classifier
{
  /// Eq. 1 at the vertex `p` between `a` and `b`, of interior angle `theta` degrees.
  template <class Traits>
  int angle_type(const typename Traits::Point_2& a, const typename Traits::Point_2& p, const typename Traits::Point_2& b,
                 double theta, const Traits& traits) const
  {
    return angle_based_type(a, p, b, theta, traits);
  }
  /// Eqs. 6-8: the least and the largest admissible type.
  std::pair<int, int> admissible_types(double theta, int /* angle_type */, double epsilon) const
  {
    return {-2, theta >= 360.0 - epsilon ? -1 : theta >= 180.0 - epsilon ? 0 : 1};
  }
};

/// \ingroup PkgSubmap2Stages
/// A vertex classifier with the angle thresholds a user sets, as ANSYS and Cubit let one set
/// them: END below `end_below` degrees, SIDE below `side_below`, CORNER below `corner_below`,
/// REVERSAL from there; the admissible types are the paper's (`Angle_rule_classifier`). Decided
/// on the computed angle, so a vertex exactly at a threshold takes the larger angle's type. At
/// 135, 225 and 315 degrees it is Eq. 1 but for exact ties.
///
/// \cgalModels `SubmapVertexClassifier_2`
class Threshold_classifier
{
public:
  /// \throws Invalid_input unless `0 < end_below < side_below < corner_below < 360`.
  Threshold_classifier(double end_below = 135, double side_below = 225, double corner_below = 315)
    : m_end(end_below), m_side(side_below), m_corner(corner_below)
  {
    if(!(0 < m_end && m_end < m_side && m_side < m_corner && m_corner < 360))
      throw Invalid_input("the vertex type thresholds must increase within (0, 360) degrees, got " + internal::shortest_text(m_end) +
                          ", " + internal::shortest_text(m_side) + " and " + internal::shortest_text(m_corner));
  }
  /// The type whose range holds `theta`.
  template <class Traits>
  int angle_type(const typename Traits::Point_2&, const typename Traits::Point_2&, const typename Traits::Point_2&, double theta,
                 const Traits&) const
  {
    return theta < m_end ? 1 : theta < m_side ? 0 : theta < m_corner ? -1 : -2;
  }
  /// As `Angle_rule_classifier::admissible_types()`.
  std::pair<int, int> admissible_types(double theta, int type, double epsilon) const
  {
    return Angle_rule_classifier().admissible_types(theta, type, epsilon);
  }

private:
  double m_end, m_side, m_corner;
};

/// \ingroup PkgSubmap2Stages
/// Computes, for every vertex, its interior angle, and with the `vertex_classifier` its
/// angle-based type and its admissible types (by default Eq. 1 and Eqs. 6-8,
/// `Angle_rule_classifier`). A type fixed by `fixed_vertex_types` replaces the admissible range.
///
/// \submap_named_parameters{epsilon fixed_vertex_types vertex_classifier geom_traits}
/// \throws Invalid_input when a fixed type names a vertex that does not exist, or when the
///         classifier gives a type outside REVERSAL..END or an empty admissible range.
template <class K, class NamedParameters = parameters::Default_named_parameters>
void classify_vertices(Submap_boundary_2<K>& boundary, const NamedParameters& np = parameters::default_values())
{
  CGAL_precondition(boundary.has_consistent_loops());
  const internal::Options& parameters = internal::options(np);
  const auto traits = internal::geom_traits<K>(np);
  const auto classifier = internal::typed_parameter<Angle_rule_classifier>(np, internal_np::vertex_classifier);
  for(std::size_t v = 0; v < boundary.vertices.size(); ++v) {
    auto& vertex = boundary.vertices[v];
    const auto& a = boundary.vertices[boundary.prev(v)].point;
    const auto& b = boundary.vertices[boundary.next(v)].point;
    vertex.angle_deg = internal::interior_angle_deg(a, vertex.point, b, traits);
    vertex.effective_angle_deg = vertex.angle_deg;
    vertex.angle_type = classifier.angle_type(a, vertex.point, b, vertex.angle_deg, traits);
    std::tie(vertex.min_type, vertex.max_type) = classifier.admissible_types(vertex.angle_deg, vertex.angle_type, parameters.epsilon);
    if(vertex.angle_type < -2 || vertex.angle_type > 1 || vertex.min_type < -2 || vertex.max_type > 1 || vertex.min_type > vertex.max_type)
      throw Invalid_input("the vertex classifier gave vertex " + std::to_string(vertex.input_index) + " of ring " +
                          std::to_string(vertex.loop) + " the type " + std::to_string(vertex.angle_type) + " and the admissible types " +
                          std::to_string(vertex.min_type) + " to " + std::to_string(vertex.max_type) +
                          "; types run from -2 (REVERSAL) to 1 (END)");
    vertex.user_fixed = false;
  }
  for(const auto& [where, type] : parameters.fixed_vertex_types) {
    bool found = false;
    for(auto& vertex : boundary.vertices)
      if(vertex.loop == where.first && vertex.input_index == where.second && !vertex.is_virtual) {
        vertex.min_type = vertex.max_type = alpha(type);
        vertex.user_fixed = found = true;
      }
    if(!found)
      throw Invalid_input("fixed vertex type: ring " + std::to_string(where.first) + " has no vertex " +
                          std::to_string(where.second));
  }
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_CLASSIFY_VERTICES_H
