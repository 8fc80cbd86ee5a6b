// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 4a: logical direction of every boundary edge, and the logical sides.
#ifndef CGAL_SUBMAP_2_PARAMETERIZE_SIDES_H
#define CGAL_SUBMAP_2_PARAMETERIZE_SIDES_H

#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/Submap_traits_2.h>
#include <CGAL/Submap_2/internal/resolution.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <cmath>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Stages
/// Walks every loop and gives each edge one of +i, +k, -i, -k: the direction turns by `alpha`
/// quarter turns at each vertex. Of the four rotations of a loop's directions, the one that best
/// matches the physical edge directions (length-weighted) is taken, so that +i points roughly
/// along +x; in an O-grid, the one that best matches the polar frame around the hole (+i
/// counter-clockwise, +k toward the hole). Edges joined by SIDE vertices share a logical side; sides are numbered over all
/// loops. Returns the number of sides.
///
/// \submap_named_parameters{geom_traits}
/// \pre `boundary` passed `assign_corners()`.
/// \throws Not_submappable if a loop's types do not make its directions close (sum not 0 mod 4).
template <class K, class NamedParameters = parameters::Default_named_parameters>
std::size_t parameterize_sides(Submap_boundary_2<K>& boundary, const NamedParameters& np = parameters::default_values())
{
  CGAL_precondition(boundary.has_consistent_loops());
  const auto traits = internal::geom_traits<K>(np);
  std::size_t sides = 0;
  // O-grid: the centre of the polar frame.
  const std::array<double, 2> center = boundary.embedding == Map_embedding::O_GRID
                                         ? boundary.loop_centroid(boundary.o_grid_hole)
                                         : std::array<double, 2>{{0, 0}};
  for(std::size_t l = 0; l < boundary.number_of_loops(); ++l) {
    const std::size_t first = boundary.loop_begin[l], end = boundary.loop_begin[l + 1];
    int turns = 0, sum = 0;
    std::vector<int> relative(end - first);
    for(std::size_t e = first; e < end; ++e) {
      relative[e - first] = turns;
      turns += boundary.vertices[boundary.next(e)].type;
      sum += boundary.vertices[e].type;
    }
    if(((sum % 4) + 4) % 4 != 0)
      throw Not_submappable("side parameterization: the vertex types of ring " + std::to_string(l) + " sum to " +
                            std::to_string(sum) + ", which does not close the loop (must be a multiple of 4)");
    // In an O-grid the frame is polar around the hole: +i counter-clockwise, +k toward the hole.
    const bool polar = boundary.embedding == Map_embedding::O_GRID; // every loop: other holes sit in the cylinder
    double best = -1e300, tolerance = 0;
    for(std::size_t e = first; e < end; ++e)
      tolerance += internal::relative_tie * std::sqrt(CGAL::to_double(traits.compute_squared_distance_2_object()(
                     boundary.vertices[e].point, boundary.vertices[boundary.next(e)].point)));
    int rotation = 0;
    for(int r = 0; r < 4; ++r) {
      double score = 0;
      for(std::size_t e = first; e < end; ++e) {
        const auto& p = boundary.vertices[e].point;
        const auto& q = boundary.vertices[boundary.next(e)].point;
        const double dx = CGAL::to_double(q.x()) - CGAL::to_double(p.x()), dy = CGAL::to_double(q.y()) - CGAL::to_double(p.y());
        const auto step = logical_step(turn(Logical_direction::PLUS_I, relative[e - first] + r));
        if(!polar) { score += step[0] * dx + step[1] * dy; continue; }
        const double rx = center[0] - 0.5 * (CGAL::to_double(p.x()) + CGAL::to_double(q.x()));
        const double ry = center[1] - 0.5 * (CGAL::to_double(p.y()) + CGAL::to_double(q.y()));
        const double norm = std::max(std::hypot(rx, ry), 1e-300);
        // +i along (ry, -rx) / norm (counter-clockwise around the centre), +k along (rx, ry) / norm
        score += (step[0] * (ry * dx - rx * dy) + step[1] * (rx * dx + ry * dy)) / norm;
      }
      if(score > best + tolerance) { best = score; rotation = r; } // a tie keeps the first rotation
    }
    // Number the sides from the first vertex that starts one, so no side wraps around the start.
    std::size_t start = first;
    while(start < end && boundary.vertices[start].type == 0) ++start;
    if(start == end) start = first; // all SIDE: only possible for an O-grid loop
    for(std::size_t k = 0; k < end - first; ++k) {
      const std::size_t e = first + (start - first + k) % (end - first);
      if(k == 0 || boundary.vertices[e].type != 0) ++sides;
      boundary.edges[e].direction = turn(Logical_direction::PLUS_I, relative[e - first] + rotation);
      boundary.edges[e].side = sides - 1;
    }
  }
  return sides;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_PARAMETERIZE_SIDES_H
