// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the default model of the SubmapTraits_2 concept.
#ifndef CGAL_SUBMAP_2_SUBMAP_TRAITS_2_H
#define CGAL_SUBMAP_2_SUBMAP_TRAITS_2_H

#include <CGAL/Submap_2/Named_function_parameters.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Concepts
/// Default model of `SubmapTraits_2`. It is the kernel `K` itself, whose predicates and
/// constructions the stages use, plus what a kernel lacks: an exact kernel and a converter into
/// it, used to decide the angle ties of Eq. 1 (135, 225 and 315 degrees) exactly on the input
/// points.
///
/// \cgalModels `SubmapTraits_2`
///
/// \tparam K a CGAL kernel whose `FT` converts exactly to `CGAL::Exact_rational`
///         (`Epick`, `Epeck`, `Simple_cartesian<double>`, ...).
template <class K>
class Submap_traits_2 : public K
{
public:
  using Kernel = K;                                                  ///< the kernel of the input
  using Exact_kernel = CGAL::Simple_cartesian<CGAL::Exact_rational>; ///< where angle ties are decided
  using To_exact = CGAL::Cartesian_converter<K, Exact_kernel>;       ///< from `Kernel` to `Exact_kernel`

  To_exact to_exact_object() const { return To_exact(); } ///< the converter
};

namespace internal {

// The traits a pack names (`geom_traits`), or `Submap_traits_2<K>` for the kernel `K` of the input.
template <class K, class NamedParameters>
auto geom_traits(const NamedParameters& np)
{
  return typed_parameter<Submap_traits_2<K>>(np, CGAL::internal_np::geom_traits);
}

} // namespace internal

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_SUBMAP_TRAITS_2_H
