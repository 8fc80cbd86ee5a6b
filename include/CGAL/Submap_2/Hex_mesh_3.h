// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the hexahedral mesh a sweep of a quad mesh makes (sweep_mesh.h).
#ifndef CGAL_SUBMAP_2_HEX_MESH_3_H
#define CGAL_SUBMAP_2_HEX_MESH_3_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// A surface of a swept mesh: the source or target copy of a region's quads, or the sweep of a
/// curve's edges.
struct Sweep_surface
{
  /// Which part of the sweep the surface is.
  enum Kind {
    SOURCE, ///< the quads of region `index` where the sweep starts
    TARGET, ///< the quads of region `index` where it ends
    SIDE    ///< the edges of curve `index`, swept
  };
  Kind kind = SIDE;      ///< which of the three
  std::size_t index = 0; ///< the region or the curve
  /// The order of their tags in a file: the sides by curve, then each region's source and target.
  friend bool operator<(const Sweep_surface& a, const Sweep_surface& b)
  {
    const auto key = [](const Sweep_surface& s) { return std::make_tuple(s.kind != SIDE, s.index, s.kind == TARGET); };
    return key(a) < key(b);
  }
};

/// \ingroup PkgSubmap2Ref
/// A hexahedral mesh as index arrays, with the regions of its cells and the surfaces of its
/// boundary and interface quads.
struct Hex_mesh_3
{
  using Hex = std::array<std::uint32_t, 8>;  ///< nodes 0-3 one quad, 4-7 the one across, node i + 4 across from node i
  using Quad = std::array<std::uint32_t, 4>; ///< a quad on a surface

  std::vector<std::array<double, 3>> points; ///< the position of every node
  /// Every hexahedron, in the node order of VTK's `VTK_HEXAHEDRON` and Gmsh's type 5: quad
  /// 0-1-2-3 turns counter-clockwise seen from quad 4-5-6-7, so that the volume is positive.
  std::vector<Hex> hexes;
  std::vector<std::size_t> hex_region; ///< the region of every hexahedron (that of its source quad)
  /// The quads of the sources, targets and swept curves: on the mesh's boundary, oriented out of
  /// it, and between two regions, oriented out of the region of the quad or edge swept.
  std::vector<Quad> quads;
  std::vector<Sweep_surface> quad_surface; ///< the surface of every quad
  /// The hexahedron every quad is a side of (of its region, or of the quad's or edge's own
  /// region between two), and which side, numbered 1 to 6 as Exodus II numbers the sides of a
  /// HEX8: 1 to 4 over the edges 0-1, 1-2, 2-3 and 3-0 of quad 0-1-2-3, 5 that quad, 6 the
  /// one across.
  std::vector<std::pair<std::uint32_t, std::uint8_t>> quad_side;
  std::size_t number_of_regions = 0;      ///< one more than the largest region
  std::size_t number_of_curves = 0;       ///< one more than the largest curve swept

  std::size_t number_of_nodes() const { return points.size(); } ///< the number of nodes
  std::size_t number_of_hexes() const { return hexes.size(); }  ///< the number of hexahedra
};

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_HEX_MESH_3_H
