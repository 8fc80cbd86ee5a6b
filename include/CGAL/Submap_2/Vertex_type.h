// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: vertex types and logical directions of a submap boundary.
#ifndef CGAL_SUBMAP_2_VERTEX_TYPE_H
#define CGAL_SUBMAP_2_VERTEX_TYPE_H

#include <array>
#include <optional>
#include <string>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// The type `alpha` of a boundary vertex (paper, Eq. 2): the number of quads that share the
/// vertex is `2 - alpha`. `INTERIOR` is not a boundary type: it marks interior mesh nodes in
/// the `"v:vertex_type"` property map of the output mesh.
enum class Vertex_type : int { REVERSAL = -2, CORNER = -1, SIDE = 0, END = 1, INTERIOR = 2 };

/// The type's alpha: its number of quarter turns.
inline int alpha(Vertex_type t) { return static_cast<int>(t); }
/// The type of an alpha in [-2, 2].
inline Vertex_type vertex_type_from_alpha(int a) { return static_cast<Vertex_type>(a); }

/// The type's name in capitals, as the CLI and the report write it.
inline const char* vertex_type_name(Vertex_type t)
{
  switch(t) {
    case Vertex_type::END: return "END";
    case Vertex_type::SIDE: return "SIDE";
    case Vertex_type::CORNER: return "CORNER";
    case Vertex_type::REVERSAL: return "REVERSAL";
    default: return "INTERIOR";
  }
}

/// Parses `END`, `SIDE`, `CORNER` or `REVERSAL` (case-insensitive); empty on anything else.
inline std::optional<Vertex_type> parse_vertex_type(std::string s)
{
  for(char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if(s == "END") return Vertex_type::END;
  if(s == "SIDE") return Vertex_type::SIDE;
  if(s == "CORNER") return Vertex_type::CORNER;
  if(s == "REVERSAL") return Vertex_type::REVERSAL;
  return std::nullopt;
}

/// \ingroup PkgSubmap2Ref
/// Logical direction of a boundary edge in the (i,k) parameter space. The values are quarter
/// turns counter-clockwise from +i, so a vertex of type `alpha` turns the direction by `alpha`.
enum class Logical_direction : int { PLUS_I = 0, PLUS_K = 1, MINUS_I = 2, MINUS_K = 3 };

/// `d` turned counter-clockwise by `quarter_turns` (negative: clockwise).
inline Logical_direction turn(Logical_direction d, int quarter_turns)
{
  return static_cast<Logical_direction>(((static_cast<int>(d) + quarter_turns) % 4 + 4) % 4);
}

/// Unit step of a direction in the (i,k) lattice.
inline std::array<int, 2> logical_step(Logical_direction d)
{
  static const std::array<std::array<int, 2>, 4> steps{{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};
  return steps[static_cast<int>(d)];
}

/// "+i", "+k", "-i" or "-k".
inline const char* direction_name(Logical_direction d)
{
  static const char* names[] = {"+i", "+k", "-i", "-k"};
  return names[static_cast<int>(d)];
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_VERTEX_TYPE_H
