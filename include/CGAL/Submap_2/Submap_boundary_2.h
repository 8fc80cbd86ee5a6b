// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the boundary description that flows through the stages of the pipeline.
#ifndef CGAL_SUBMAP_2_SUBMAP_BOUNDARY_2_H
#define CGAL_SUBMAP_2_SUBMAP_BOUNDARY_2_H

#include <CGAL/Submap_2/Vertex_type.h>

#include <CGAL/number_utils.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// One boundary vertex. Each stage fills in its own fields, in the order they are declared.
template <class Traits>
struct Boundary_vertex_2
{
  typename Traits::Point_2 point; ///< where it is, exactly as given (or a chord's midpoint if virtual)
  std::size_t loop = 0;        ///< 0 = outer boundary, h = hole h
  std::size_t input_index = 0; ///< index in the input ring (virtual vertices: of the vertex before)
  bool is_virtual = false;     ///< inserted by the corner stage, not an input vertex
  /// The edge that leaves this vertex is a chord of `Submap_boundary_2::circles[circle]` (a
  /// sampled circular arc): the nodes inside it go on the circle. -1 for a straight edge.
  long circle = -1;

  // classify_vertices()
  double angle_deg = 0;        ///< interior angle, in [0, 360)
  double effective_angle_deg = 0; ///< the angle the corner program sees: angle_deg, or a template's
  int angle_type = 0;          ///< Eq. 1, ties toward SIDE (see doc/pipeline.md)
  int min_type = -2;           ///< admissible types (Eqs. 6-8, or the user's fixed type)
  int max_type = 1;            ///< the largest admissible type (`min_type` the least)
  bool user_fixed = false;     ///< its type was fixed by the user

  // match_features()
  long feature = -1;           ///< index of the feature it belongs to, or -1
  bool template_corner = false; ///< where a template put a virtual vertex (snapped to this vertex)
  bool on_round_loop = false;  ///< on an arc that is its whole loop: an O-grid makes it all SIDE

  // assign_corners()
  int type = 0;                ///< the final alpha

  Vertex_type vertex_type() const { return vertex_type_from_alpha(type); } ///< `type` as a `Vertex_type`
};

/// \ingroup PkgSubmap2Ref
/// How the loops of a face with holes sit in the logical (i,k) space (Eq. 9's sum split per
/// loop). `LOGICAL_HOLES`: each hole is a hole of the map, the outer loop turns by 4 quarter
/// turns and each hole by -4. `O_GRID`: i is periodic around one hole (`Submap_boundary_2::
/// o_grid_hole`), that hole and the outer loop each turn by 0, any other hole by -4 (a hole of
/// the map inside the O-grid), and the mesh has no seam (the paper's Fig. 7d).
enum class Map_embedding { LOGICAL_HOLES, O_GRID };

/// "O-grid" or "logical holes", as the report writes it.
inline const char* embedding_name(Map_embedding e) { return e == Map_embedding::O_GRID ? "O-grid" : "logical holes"; }

/// \ingroup PkgSubmap2Ref
/// A circle that chords of the boundary lie on (a circular arc of the input, sampled).
struct Boundary_circle_2
{
  double cx = 0; ///< the centre's x
  double cy = 0; ///< the centre's y
  double r = 0;  ///< the radius
};

/// \ingroup PkgSubmap2Ref
/// The boundary edge that leaves vertex `v` of the same index.
struct Boundary_edge_2
{
  // parameterize_sides()
  Logical_direction direction = Logical_direction::PLUS_I; ///< which way it runs in logical space
  std::size_t side = 0;          ///< logical side (maximal run of edges joined by SIDE vertices)
  // assign_intervals()
  double length = 0;             ///< physical length
  double goal = 0;               ///< length / size, at least 1
  int intervals = 0;             ///< the number of mesh edges along it
  bool user_fixed = false;       ///< `intervals` was fixed by the user
  std::array<int, 2> logical_source{{0, 0}}; ///< (i,k) of the source vertex
};

/// \ingroup PkgSubmap2Ref
/// Every boundary loop of the face, counter-clockwise for the outer boundary and clockwise for
/// holes, so that the face is always on the left. Loop `l` holds the vertices
/// `[loop_begin[l], loop_begin[l+1])`; edge `e` joins vertex `e` to `next(e)`.
template <class Traits>
struct Submap_boundary_2
{
  std::vector<Boundary_vertex_2<Traits>> vertices; ///< every vertex, loop after loop
  std::vector<Boundary_edge_2> edges;              ///< edge `e` leaves vertex `e`
  std::vector<std::size_t> loop_begin{0};          ///< first vertex of every loop, and the end
  /// The circles of the input's arcs (see `Boundary_vertex_2::circle`).
  std::vector<Boundary_circle_2> circles;
  /// assign_intervals(): the (i,k) of every loop's first vertex; (0,0) for the outer loop, the
  /// logical placement of each hole.
  std::vector<std::array<int, 2>> loop_origin;
  /// assign_corners(): the embedding of the loops, and for an O-grid the hole it runs around.
  Map_embedding embedding = Map_embedding::LOGICAL_HOLES;
  std::size_t o_grid_hole = 0; ///< the loop the O-grid runs around
  /// assign_intervals(): for an O-grid, the number of intervals once around the hole (i is
  /// taken modulo it); 0 for a planar map.
  int period = 0;

  std::size_t number_of_loops() const { return loop_begin.size() - 1; } ///< the outer loop and the holes
  /// Whether the loops partition the vertices, each with at least 3, and every vertex has its
  /// edge: what every stage after validation takes as given.
  bool has_consistent_loops() const
  {
    if(loop_begin.size() < 2 || loop_begin.front() != 0 || loop_begin.back() != vertices.size() || edges.size() != vertices.size())
      return false;
    for(std::size_t l = 0; l + 1 < loop_begin.size(); ++l)
      if(loop_begin[l + 1] < loop_begin[l] + 3) return false;
    return true;
  }
  std::size_t number_of_holes() const { return number_of_loops() - 1; } ///< the loops but the outer one
  std::size_t loop_of(std::size_t v) const { return vertices[v].loop; } ///< the loop of vertex `v`
  /// The vertex after `v` on its loop (the target of edge `v`).
  std::size_t next(std::size_t v) const
  {
    const std::size_t l = vertices[v].loop;
    return v + 1 == loop_begin[l + 1] ? loop_begin[l] : v + 1;
  }
  /// The vertex before `v` on its loop.
  std::size_t prev(std::size_t v) const
  {
    const std::size_t l = vertices[v].loop;
    return v == loop_begin[l] ? loop_begin[l + 1] - 1 : v - 1;
  }
  /// Area of the face (the holes, clockwise, count negatively), in double precision.
  double signed_area() const
  {
    double area = 0;
    for(std::size_t l = 0; l < number_of_loops(); ++l) area += loop_signed_area(l);
    return area;
  }
  /// Signed area of loop `l` (negative for a hole), in double precision, about the loop's first
  /// vertex: the shoelace sum about the origin cancels catastrophically far from it.
  double loop_signed_area(std::size_t l) const
  {
    const auto& o = vertices[loop_begin[l]].point;
    const double ox = CGAL::to_double(o.x()), oy = CGAL::to_double(o.y());
    double area = 0;
    for(std::size_t v = loop_begin[l]; v < loop_begin[l + 1]; ++v) {
      const auto& p = vertices[v].point;
      const auto& q = vertices[next(v)].point;
      area += 0.5 * ((CGAL::to_double(p.x()) - ox) * (CGAL::to_double(q.y()) - oy) -
                     (CGAL::to_double(q.x()) - ox) * (CGAL::to_double(p.y()) - oy));
    }
    return area;
  }
  /// Mean of the vertices of loop `l`: the centre of an O-grid's polar frame.
  std::array<double, 2> loop_centroid(std::size_t l) const
  {
    std::array<double, 2> c{{0, 0}};
    const double n = double(loop_begin[l + 1] - loop_begin[l]);
    for(std::size_t v = loop_begin[l]; v < loop_begin[l + 1]; ++v) {
      c[0] += CGAL::to_double(vertices[v].point.x()) / n;
      c[1] += CGAL::to_double(vertices[v].point.y()) / n;
    }
    return c;
  }
  /// Whether loop `l` runs against the order of its input ring (validation reversed it to put
  /// the face on the left): its input indices mostly decrease along it.
  bool loop_reversed(std::size_t l) const
  {
    std::size_t up = 0, n = loop_begin[l + 1] - loop_begin[l];
    for(std::size_t v = loop_begin[l]; v < loop_begin[l + 1]; ++v)
      up += !vertices[v].is_virtual && !vertices[next(v)].is_virtual && vertices[next(v)].input_index > vertices[v].input_index;
    return 2 * up < n;
  }
  /// Sum of the vertex types that the face needs: 4 - 4g (Eq. 9).
  int required_type_sum() const { return 4 - 4 * static_cast<int>(number_of_holes()); }
  /// Whether loop `l` goes once round the periodic direction of an O-grid (the outer loop in +i,
  /// the O-grid's hole in -i).
  bool is_periodic_loop(std::size_t l) const
  {
    return embedding == Map_embedding::O_GRID && (l == 0 || l == o_grid_hole);
  }
  /// How Eq. 9's sum splits between the loops, by `embedding`.
  int required_loop_sum(std::size_t l) const
  {
    if(is_periodic_loop(l)) return 0;
    return l == 0 ? 4 : -4;
  }
};

namespace internal {

// The number of vertices of each type, by alpha + 2: REVERSAL, CORNER, SIDE, END.
template <class K>
std::array<int, 4> vertex_type_counts(const Submap_boundary_2<K>& b)
{
  std::array<int, 4> count{{0, 0, 0, 0}};
  for(const auto& v : b.vertices) ++count[std::size_t(v.type + 2)];
  return count;
}

} // namespace internal

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_SUBMAP_BOUNDARY_2_H
