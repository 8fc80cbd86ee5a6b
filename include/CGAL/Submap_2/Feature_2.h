// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: a recognised boundary feature, separate from the template that found it and from
// its treatment.
#ifndef CGAL_SUBMAP_2_FEATURE_2_H
#define CGAL_SUBMAP_2_FEATURE_2_H

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// ROUND: a convex arc (material inside the circle); FILLET: a concave one (the rounded
/// reflex corner of the public corpus); CHAMFER: one short edge cut across a corner; RING: an
/// arc concentric with another arc of the same loop (the paper's Fig. 7).
enum class Feature_kind { ROUND, FILLET, CHAMFER, RING };

/// "round", "fillet", "chamfer" or "concentric ring", as the report writes it.
inline const char* feature_kind_name(Feature_kind k)
{
  switch(k) {
    case Feature_kind::ROUND: return "round";
    case Feature_kind::FILLET: return "fillet";
    case Feature_kind::CHAMFER: return "chamfer";
    default: return "concentric ring";
  }
}

/// \ingroup PkgSubmap2Ref
/// A feature on one boundary loop: its chain of consecutive vertices (indices into
/// `Submap_boundary_2::vertices`, in loop order), how much the boundary turns along it, and the
/// vertices its treatment makes the corners of the map.
struct Feature_2
{
  Feature_kind kind = Feature_kind::ROUND; ///< what it is, which decides its treatment
  std::string source = "template"; ///< the template that found it, or "user"
  std::size_t loop = 0;             ///< the boundary loop it lies on
  std::vector<std::size_t> chain;   ///< its vertices, consecutive in loop order
  double turning_deg = 0;            ///< sum of (180 - angle) along the chain: > 0 convex
  std::array<double, 2> center{{0, 0}}; ///< arcs only: the centre of the circle
  double radius = 0;                 ///< arcs only
  int corners = 0;                   ///< k = round(|turning| / 90): virtual vertices of the template
  std::vector<std::size_t> virtual_vertices; ///< where they went: chain vertices (see match_features.h)
  bool whole_loop = false;          ///< the chain is its whole loop (a round hole)
  /// Where the template corners go along the chain: at fractions of its arc length (an arc), or
  /// of its turning (a smooth run that is no circle, where the turning is what a corner needs).
  bool placed_by_turning = false;
};

/// \ingroup PkgSubmap2Ref
/// A feature marked by hand: the chain from vertex `first` to vertex `last` of ring `loop`
/// (input indices, walking the ring forward; `first == last` marks the whole ring). Its
/// treatment is that of an arc, or of a ring with a marked arc of the other turn on the same
/// ring and about the same centre (the paper's Fig. 7).
struct Feature_mark
{
  std::size_t loop = 0;  ///< the ring: 0 the outer boundary, h hole h
  std::size_t first = 0; ///< input index of the chain's first vertex
  std::size_t last = 0;  ///< input index of its last vertex
};

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_FEATURE_2_H
