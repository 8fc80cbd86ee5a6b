// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: hexahedra from a planar quad mesh, by extrusion along z or revolution about an axis
// of its plane, as a sweep's source face is meant to be used.
#ifndef CGAL_SUBMAP_2_SWEEP_MESH_H
#define CGAL_SUBMAP_2_SWEEP_MESH_H

#include <CGAL/Submap_2/Hex_mesh_3.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/IO/write_MSH.h>
#include <CGAL/Submap_2/internal/memory_budget.h>
#include <CGAL/Submap_2/internal/point_text.h>

#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <limits>
#include <string>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// The axis of `revolve_mesh()`: a coordinate axis of the mesh's plane, through the origin.
enum class Revolve_axis {
  X, ///< the x axis: the mesh must lie on one side of it (all y > 0, or all y < 0)
  Y  ///< the y axis: all x > 0, or all x < 0
};

namespace internal {

// The sweep of the planar quad mesh `sm` in `layers` steps: `place(p, k)` is where the point p of
// the plane is after step k (k = 0 is the plane itself). With `closed` the last step comes back
// to the first (a full turn). `along_normal` says whether the sweep leaves the plane towards +z.
template <class Point_3, class Place>
Hex_mesh_3 sweep(const CGAL::Surface_mesh<Point_3>& sm, int layers, bool closed, bool along_normal, const Place& place)
{
  using SM = CGAL::Surface_mesh<Point_3>;
  using V = typename SM::Vertex_index;
  using F = typename SM::Face_index;
  using E = typename SM::Edge_index;
  CGAL_precondition(!sm.has_garbage());
  const std::size_t n = sm.number_of_vertices(), rings = std::size_t(closed ? layers : layers + 1);
  const double hexes = double(sm.number_of_faces()) * layers, nodes = double(n) * double(rings);
  if(nodes >= double(std::numeric_limits<std::uint32_t>::max()))
    throw Invalid_input("the sweep would have " + count_text(nodes) + " nodes, more than the 2^32 a hexahedral mesh's indices can name");
  // The hexahedra and their regions, the nodes, and about two quads a hexahedron on the surfaces.
  const double bytes = hexes * (sizeof(Hex_mesh_3::Hex) + sizeof(std::size_t)) + nodes * sizeof(std::array<double, 3>) +
                       2 * hexes * (sizeof(Hex_mesh_3::Quad) + sizeof(Sweep_surface));
  if(!(bytes <= allowed_memory(0)))
    throw Invalid_input("the sweep would take about " + gigabytes(bytes) + " for " + count_text(hexes) + " hexahedra, more than the " +
                        gigabytes(allowed_memory(0)) + " this process can have; use fewer layers or a larger size");
  const auto region_map = sm.template property_map<F, std::size_t>("f:region");
  const auto curve_map = sm.template property_map<E, std::size_t>("e:curve");
  Hex_mesh_3 h;
  h.points.reserve(std::size_t(nodes));
  for(std::size_t k = 0; k < rings; ++k)
    for(V v : sm.vertices()) h.points.push_back(place(sm.point(v), int(k)));
  const auto node = [&](V v, int k) { return std::uint32_t(std::size_t(k) % rings * n + std::size_t(v)); };
  const auto x = [&](V v) { return std::array<double, 2>{{CGAL::to_double(sm.point(v).x()), CGAL::to_double(sm.point(v).y())}}; };
  h.hexes.reserve(std::size_t(hexes));
  h.hex_region.reserve(std::size_t(hexes));
  std::vector<std::uint32_t> first_hex(sm.number_of_faces()); // of each face, its layers following
  for(F f : sm.faces()) {
    first_hex[std::size_t(f)] = std::uint32_t(h.hexes.size());
    std::array<V, 4> q;
    int i = 0;
    for(V v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if(i == 4) throw Invalid_input("only quads are swept; face " + std::to_string(std::size_t(f)) + " has more than 4 vertices");
      q[std::size_t(i++)] = v;
    }
    if(i != 4) throw Invalid_input("only quads are swept; face " + std::to_string(std::size_t(f)) + " has " + std::to_string(i) + " vertices");
    const auto a = x(q[0]), b = x(q[1]), c = x(q[2]), d = x(q[3]);
    const double area2 = (c[0] - a[0]) * (d[1] - b[1]) - (c[1] - a[1]) * (d[0] - b[0]);
    if((area2 > 0) != along_normal) std::swap(q[1], q[3]); // counter-clockwise seen from where the sweep goes
    const std::size_t region = region_map.second ? region_map.first[f] : 0;
    h.number_of_regions = std::max(h.number_of_regions, region + 1);
    for(int k = 0; k < layers; ++k) {
      h.hexes.push_back({{node(q[0], k), node(q[1], k), node(q[2], k), node(q[3], k), node(q[0], k + 1), node(q[1], k + 1),
                          node(q[2], k + 1), node(q[3], k + 1)}});
      h.hex_region.push_back(region);
    }
    if(closed) continue;
    h.quads.push_back({{node(q[0], 0), node(q[3], 0), node(q[2], 0), node(q[1], 0)}}); // out of the first layer
    h.quad_surface.push_back({Sweep_surface::SOURCE, region});
    h.quad_side.emplace_back(first_hex[std::size_t(f)], std::uint8_t(5));
    h.quads.push_back({{node(q[0], layers), node(q[1], layers), node(q[2], layers), node(q[3], layers)}});
    h.quad_surface.push_back({Sweep_surface::TARGET, region});
    h.quad_side.emplace_back(std::uint32_t(h.hexes.size() - 1), std::uint8_t(6));
  }
  if(!curve_map.second) return h;
  for(E e : sm.edges()) {
    const std::size_t c = curve_map.first[e];
    if(c == IO::no_curve) continue;
    auto g = sm.halfedge(e, 0);
    if(sm.is_border(g)) g = sm.opposite(g);
    // The face is left of g in the plane; out of it is right of g, which the quad below faces
    // when the sweep goes along +z, and the reversed quad when it does not.
    V s = sm.source(g), t = sm.target(g);
    const auto a = x(s), b = x(t);
    const auto center = [&] {
      std::array<double, 2> m{{0, 0}};
      for(V v : CGAL::vertices_around_face(g, sm)) m[0] += x(v)[0] / 4, m[1] += x(v)[1] / 4;
      return m;
    }();
    const bool left = (b[0] - a[0]) * (center[1] - a[1]) - (b[1] - a[1]) * (center[0] - a[0]) > 0;
    if(left != along_normal) std::swap(s, t);
    h.number_of_curves = std::max(h.number_of_curves, c + 1);
    // The side of the face's hexahedra over this edge: the one over their edge i to i + 1.
    const std::uint32_t first = first_hex[std::size_t(sm.face(g))];
    const auto& base = h.hexes[first];
    std::uint8_t side = 0;
    for(std::uint8_t i = 0; i < 4; ++i) {
      const std::uint32_t from = base[i], to = base[(i + 1) % 4];
      if((from == node(s, 0) && to == node(t, 0)) || (from == node(t, 0) && to == node(s, 0))) side = std::uint8_t(i + 1);
    }
    for(int k = 0; k < layers; ++k) {
      h.quads.push_back({{node(s, k), node(t, k), node(t, k + 1), node(s, k + 1)}});
      h.quad_surface.push_back({Sweep_surface::SIDE, c});
      h.quad_side.emplace_back(first + std::uint32_t(k), side);
    }
  }
  return h;
}

inline void check_layers(int layers, int least)
{
  if(layers < least) throw Invalid_input("a sweep needs at least " + std::to_string(least) + " layers, got " + std::to_string(layers));
}

} // namespace internal

/// \ingroup PkgSubmap2Ref
/// Extrudes the planar quad mesh `sm` (at z = 0) by `height` along z in `layers` layers of
/// hexahedra of equal thickness, as Gmsh's `Extrude {0, 0, H} { Layers{N}; Recombine; }`: each
/// quad of region r (the face map `"f:region"`, else 0) gives `layers` hexahedra of region r, its
/// copies at z = 0 and z = H are the surfaces SOURCE r and TARGET r, and the edges of curve c
/// (the edge map `"e:curve"`) give the surface SIDE c. A negative height extrudes along -z.
/// \throws Invalid_input for a height that is not finite and nonzero, fewer than 1 layer, a face
///         that is not a quad, or a mesh larger than the memory this process can have.
template <class Point_3>
Hex_mesh_3 extrude_mesh(const CGAL::Surface_mesh<Point_3>& sm, double height, int layers)
{
  if(!std::isfinite(height) || height == 0) throw Invalid_input("the extrusion height must be finite and nonzero, got " + internal::shortest_text(height));
  internal::check_layers(layers, 1);
  return internal::sweep(sm, layers, false, height > 0, [&](const Point_3& p, int k) {
    return std::array<double, 3>{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), height * k / layers}};
  });
}

/// \ingroup PkgSubmap2Ref
/// Revolves the planar quad mesh `sm` (at z = 0) by `angle_deg` degrees about `axis`, in
/// `layers` layers of hexahedra of equal angle, the right-hand way about the axis's positive
/// direction, as Gmsh's `Extrude {{0, 1, 0}, {0, 0, 0}, angle} { Layers{N}; Recombine; }` does
/// about y. The surfaces are those of `extrude_mesh()`; a full turn (360 degrees) closes on
/// itself and has no SOURCE or TARGET.
/// \throws Invalid_input for an angle outside (0, 360], fewer than 1 layer (3 for a full turn), a
///         node on the axis or nodes on both sides of it (the hexahedra there would be
///         degenerate or overlap), a face that is not a quad, or a mesh too large.
template <class Point_3>
Hex_mesh_3 revolve_mesh(const CGAL::Surface_mesh<Point_3>& sm, Revolve_axis axis, double angle_deg, int layers)
{
  if(!(angle_deg > 0 && angle_deg <= 360))
    throw Invalid_input("the angle of revolution must be in (0, 360] degrees, got " + internal::shortest_text(angle_deg));
  const bool closed = angle_deg == 360;
  internal::check_layers(layers, closed ? 3 : 1);
  const bool about_y = axis == Revolve_axis::Y;
  // The distance from the axis of every node must have one sign.
  int side = 0;
  for(auto v : sm.vertices()) {
    const double r = CGAL::to_double(about_y ? sm.point(v).x() : sm.point(v).y());
    const int s = r > 0 ? 1 : r < 0 ? -1 : 0;
    if(s == 0 || (side != 0 && s != side))
      throw Invalid_input(std::string("the mesh ") + (s == 0 ? "touches" : "crosses") + " the axis of revolution (" +
                          (about_y ? "x" : "y") + " = 0) at node " + std::to_string(std::size_t(v)) + ", (" +
                          internal::shortest_text(CGAL::to_double(sm.point(v).x())) + ", " +
                          internal::shortest_text(CGAL::to_double(sm.point(v).y())) + "); the hexahedra there would be " +
                          (s == 0 ? "degenerate" : "overlapping"));
    side = s;
  }
  // About y, a point at x > 0 leaves the plane towards -z; about x, one at y > 0 towards +z.
  const bool along_normal = about_y ? side < 0 : side > 0;
  const double pi = 3.14159265358979323846;
  return internal::sweep(sm, layers, closed, along_normal, [&](const Point_3& p, int k) {
    const double t = angle_deg * pi / 180 * k / layers, x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
    return about_y ? std::array<double, 3>{{x * std::cos(t), y, -x * std::sin(t)}}
                   : std::array<double, 3>{{x, y * std::cos(t), y * std::sin(t)}};
  });
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_SWEEP_MESH_H
