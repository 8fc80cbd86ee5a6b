// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: Gmsh MSH 4.1 output (ASCII and binary), with a physical group per region and curve.
#ifndef CGAL_SUBMAP_2_IO_WRITE_MSH_H
#define CGAL_SUBMAP_2_IO_WRITE_MSH_H

#include <CGAL/Submap_2/Hex_mesh_3.h>
#include <CGAL/Submap_2/IO/internal/number_writer.h>
#include <CGAL/Submap_2/Named_function_parameters.h>
#include <CGAL/Submap_2/Quad_mesh_2.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// The sections of an MSH file write numbers as text, a line at a time, or as raw bytes: one
// writer for both, through the buffer of the other writers. In binary files every count is a
// size_t and every tag an int (MSH 4.1 with data-size 8), in the host's byte order, which the
// header's int 1 tells a reader.
class MSH_stream
{
public:
  MSH_stream(std::ostream& out, bool binary) : m_w(out), m_binary(binary) {}
  void count(std::size_t n) { put(static_cast<std::uint64_t>(n)); }
  void tag(long t) { put(static_cast<std::int32_t>(t)); }
  void real(double x) { put(x); }
  void line() // ends a line of numbers (a binary file has none)
  {
    if(!m_binary) m_w.put('\n');
    m_first = true;
  }
  void end_section() { if(m_binary) m_w.put('\n'); } // binary data ends with a newline before $End...
  IO::internal::Number_writer& text() { return m_w; } // the lines that are text in both
  bool flush() { return m_w.flush(); }

private:
  template <class T>
  void put(T value)
  {
    if(m_binary) { m_w.bytes(value, IO::internal::Number_writer::host_is_big_endian); return; }
    if(!m_first) m_w.put(' ');
    m_w.number(value);
    m_first = false;
  }
  IO::internal::Number_writer m_w;
  bool m_binary;
  bool m_first = true; // no space before the first number of a line
};

// A physical name as MSH quotes it: a double quote inside would end it.
inline std::string msh_quoted(std::string name)
{
  std::replace(name.begin(), name.end(), '"', '\'');
  return '"' + name + '"';
}

// The header: version 4.1, ASCII or binary (then the int 1 that shows a reader the byte order).
inline void msh_format(MSH_stream& s, bool binary)
{
  s.text().text(binary ? "$MeshFormat\n4.1 1 8\n" : "$MeshFormat\n4.1 0 8\n");
  if(binary) { s.tag(1); s.end_section(); }
  s.text().text("$EndMeshFormat\n");
}

// A line of $PhysicalNames: dimension, tag, quoted name.
inline void physical_name_line(IO::internal::Number_writer& w, int dimension, std::size_t tag, const std::string& name)
{
  w.number(dimension).put(' ').number(tag).put(' ').text(msh_quoted(name)).put('\n');
}

// The name of region or curve `i`: as `given` names it, else "<kind> i".
inline std::string physical_name(const std::vector<std::string>& given, const char* kind, std::size_t i)
{
  return i < given.size() && !given[i].empty() ? given[i] : std::string(kind) + " " + std::to_string(i);
}

} // namespace internal

namespace IO {

/// \ingroup PkgSubmap2IO
/// The physical names of an MSH file. Region `r` of the quads is the physical surface `r + 1`,
/// curve `c` of the edges the physical curve `c + 1`; a region or curve without a name here is
/// called "region r" or "curve c".
struct MSH_names
{
  std::vector<std::string> regions; ///< the name of each region, by index
  std::vector<std::string> curves;  ///< the name of each curve, by index
};

} // namespace IO

namespace internal {

// The name of a swept surface: its curve's, or its region's with " source" or " target", as
// Cubit names the ends of a sweep.
inline std::string surface_name(const IO::MSH_names& names, const Sweep_surface& s)
{
  return s.kind == Sweep_surface::SIDE ? physical_name(names.curves, "curve", s.index)
                                       : physical_name(names.regions, "region", s.index) + (s.kind == Sweep_surface::SOURCE ? " source" : " target");
}

} // namespace internal

namespace IO {

/// \ingroup PkgSubmap2IO
/// The value of the `"e:curve"` map on an edge that is on no curve.
constexpr std::size_t no_curve = std::numeric_limits<std::size_t>::max();

/// \ingroup PkgSubmap2IO
/// Puts every border edge of a `Surface_mesh` built from `mesh` (`build_surface_mesh()`) on the
/// curve of its boundary loop, in the edge map `"e:curve"` (`std::size_t`): the outer boundary is
/// curve 0, hole `h` curve `h`. Interior edges get `no_curve`.
template <class K, class Point_3>
void add_boundary_curve_map(const Quad_mesh_2<K>& mesh, CGAL::Surface_mesh<Point_3>& sm)
{
  using SM = CGAL::Surface_mesh<Point_3>;
  using V = typename SM::Vertex_index;
  auto curve = sm.template add_property_map<typename SM::Edge_index, std::size_t>("e:curve", no_curve).first;
  for(std::size_t l = 0; l < mesh.boundary_loops.size(); ++l) {
    const auto& loop = mesh.boundary_loops[l];
    for(std::size_t i = 0; i < loop.size(); ++i) {
      const auto h = sm.halfedge(V(loop[i]), V(loop[(i + 1) % loop.size()]));
      if(h != SM::null_halfedge()) curve[sm.edge(h)] = l;
    }
  }
}


/// \ingroup PkgSubmap2IO
/// Writes a quad `Surface_mesh` as a Gmsh MSH 4.1 file, ASCII or binary
/// (`CGAL::parameters::use_binary_mode`, default `false`), as Gmsh and meshio read it.
/// - Each region of the quads (the face map `"f:region"`, `std::size_t`; all quads are region 0
///   without it) is a surface entity and a physical surface, with its quads (element type 3).
/// - Each curve of the edges (the edge map `"e:curve"`, `std::size_t`, `no_curve` for none;
///   without it every border cycle is a curve) is a curve entity and a physical curve, with its
///   edges as 2-node lines (type 1), oriented along the quad on their left.
/// - A node where curves meet or a curve ends is a point entity; a node on one curve belongs to
///   that curve, every other node to the surface of a quad around it.
/// Node tags are the vertex indices plus 1; the mesh must have no garbage.
/// \returns `false` if the stream failed.
template <class Point_3, class NamedParameters = parameters::Default_named_parameters>
bool write_MSH(std::ostream& out, const CGAL::Surface_mesh<Point_3>& sm, const MSH_names& names = {},
               const NamedParameters& np = parameters::default_values())
{
  using SM = CGAL::Surface_mesh<Point_3>;
  using V = typename SM::Vertex_index;
  using E = typename SM::Edge_index;
  using F = typename SM::Face_index;
  using H = typename SM::Halfedge_index;
  CGAL_precondition(!sm.has_garbage());
  const bool binary = CGAL::parameters::choose_parameter(Submap_2::internal::lookup(np, CGAL::internal_np::use_binary_mode), false);
  const std::size_t nv = sm.number_of_vertices();
  const auto xyz = [&](V v) {
    const auto& p = sm.point(v);
    return std::array<double, 3>{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  };

  // Region of every quad, curve of every edge.
  std::vector<std::size_t> region(sm.number_of_faces(), 0);
  if(const auto [map, found] = sm.template property_map<F, std::size_t>("f:region"); found)
    for(F f : sm.faces()) region[f] = map[f];
  std::vector<std::size_t> curve(sm.number_of_edges(), no_curve);
  if(const auto [map, found] = sm.template property_map<E, std::size_t>("e:curve"); found) {
    for(E e : sm.edges()) curve[e] = map[e];
  } else { // each border cycle, in the order of its first edge
    std::size_t cycles = 0;
    for(E e : sm.edges()) {
      H h = sm.halfedge(e, 0);
      if(!sm.is_border(h)) h = sm.opposite(h);
      if(!sm.is_border(h) || curve[e] != no_curve) continue;
      for(H g : CGAL::halfedges_around_face(h, sm)) curve[sm.edge(g)] = cycles;
      ++cycles;
    }
  }
  std::size_t n_regions = 0, n_curves = 0;
  for(std::size_t r : region) n_regions = std::max(n_regions, r + 1);
  for(std::size_t c : curve)
    if(c != no_curve) n_curves = std::max(n_curves, c + 1);

  // The entity of every node: (dimension, tag), entity tags counted from 1 per dimension.
  std::vector<std::array<std::int32_t, 2>> entity(nv, {{2, 1}}); // int: the tags of a binary file
  std::vector<std::array<double, 3>> point_position; // of the point entities, in tag order
  std::vector<std::set<long>> curve_points(n_curves);
  for(V v : sm.vertices()) {
    std::map<std::size_t, int> edges_of; // curve -> this node's edges on it
    for(H h : CGAL::halfedges_around_target(sm.halfedge(v), sm))
      if(curve[sm.edge(h)] != no_curve) ++edges_of[curve[sm.edge(h)]];
    for(H h : CGAL::halfedges_around_target(sm.halfedge(v), sm))
      if(!sm.is_border(h)) { entity[v] = {{2, std::int32_t(region[sm.face(h)]) + 1}}; break; }
    if(edges_of.size() == 1 && edges_of.begin()->second == 2) {
      entity[v] = {{1, std::int32_t(edges_of.begin()->first) + 1}};
    } else if(!edges_of.empty()) {
      point_position.push_back(xyz(v));
      entity[v] = {{0, std::int32_t(point_position.size())}};
      for(const auto& c : edges_of) curve_points[c.first].insert(long(point_position.size()));
    }
  }
  // Bounding boxes and bounding entities of curves and surfaces.
  const double inf = std::numeric_limits<double>::infinity();
  const std::array<double, 6> empty_box{{inf, inf, inf, -inf, -inf, -inf}};
  std::vector<std::array<double, 6>> curve_box(n_curves, empty_box), region_box(n_regions, empty_box);
  const auto grow = [&](std::array<double, 6>& box, V v) {
    const auto x = xyz(v);
    for(int i = 0; i < 3; ++i) { box[i] = std::min(box[i], x[i]); box[3 + i] = std::max(box[3 + i], x[i]); }
  };
  std::vector<std::set<long>> region_curves(n_regions);
  std::vector<std::vector<H>> lines(n_curves); // each curve's edges, as the halfedge of the quad on their left
  for(E e : sm.edges()) {
    if(curve[e] == no_curve) continue;
    H h = sm.halfedge(e, 0);
    if(sm.is_border(h)) h = sm.opposite(h);
    lines[curve[e]].push_back(h);
    grow(curve_box[curve[e]], sm.source(h));
    grow(curve_box[curve[e]], sm.target(h));
    for(H g : {h, sm.opposite(h)})
      if(!sm.is_border(g)) region_curves[region[sm.face(g)]].insert(long(curve[e]) + 1);
  }
  std::vector<std::vector<F>> quads(n_regions);
  for(F f : sm.faces()) {
    quads[region[f]].push_back(f);
    for(V v : CGAL::vertices_around_face(sm.halfedge(f), sm)) grow(region_box[region[f]], v);
  }
  const auto name = Submap_2::internal::physical_name;

  Submap_2::internal::MSH_stream s(out, binary);
  auto& text = s.text();
  Submap_2::internal::msh_format(s, binary);
  // A region or curve index with no element (a gap in the maps' values) gets no entity.
  const auto used = [](const auto& elements) {
    return std::size_t(std::count_if(elements.begin(), elements.end(), [](const auto& e) { return !e.empty(); }));
  };
  text.text("$PhysicalNames\n").number(used(lines) + used(quads)).put('\n');
  for(std::size_t c = 0; c < n_curves; ++c)
    if(!lines[c].empty()) Submap_2::internal::physical_name_line(text, 1, c + 1, name(names.curves, "curve", c));
  for(std::size_t r = 0; r < n_regions; ++r)
    if(!quads[r].empty()) Submap_2::internal::physical_name_line(text, 2, r + 1, name(names.regions, "region", r));
  text.text("$EndPhysicalNames\n$Entities\n");
  s.count(point_position.size()); s.count(used(lines)); s.count(used(quads)); s.count(0); s.line();
  for(std::size_t p = 0; p < point_position.size(); ++p) {
    s.tag(long(p) + 1);
    for(double x : point_position[p]) s.real(x);
    s.count(0); s.line();
  }
  // A curve or surface entity: its tag, box, its one physical group (the same tag) and the
  // entities that bound it.
  const auto entity_line = [&](std::size_t i, const std::array<double, 6>& box, const std::set<long>& bounding) {
    s.tag(long(i) + 1);
    for(double x : box) s.real(x);
    s.count(1); s.tag(long(i) + 1);
    s.count(bounding.size());
    for(long b : bounding) s.tag(b);
    s.line();
  };
  for(std::size_t c = 0; c < n_curves; ++c)
    if(!lines[c].empty()) entity_line(c, curve_box[c], curve_points[c]);
  for(std::size_t r = 0; r < n_regions; ++r)
    if(!quads[r].empty()) entity_line(r, region_box[r], region_curves[r]);
  s.end_section();
  text.text("$EndEntities\n$Nodes\n");
  // Nodes by entity: points, then curves, then surfaces, each in vertex order.
  std::map<std::array<std::int32_t, 2>, std::vector<V>> blocks;
  auto block = blocks.end(); // the last one used: a run of vertices is mostly on one entity
  for(V v : sm.vertices()) {
    if(block == blocks.end() || block->first != entity[v]) block = blocks.try_emplace(entity[v]).first;
    block->second.push_back(v);
  }
  s.count(blocks.size()); s.count(nv); s.count(nv == 0 ? 0 : 1); s.count(nv); s.line();
  for(const auto& [where, vs] : blocks) {
    s.tag(where[0]); s.tag(where[1]); s.tag(0); s.count(vs.size()); s.line();
    for(V v : vs) { s.count(std::size_t(v) + 1); s.line(); }
    for(V v : vs) {
      for(double x : xyz(v)) s.real(x);
      s.line();
    }
  }
  s.end_section();
  text.text("$EndNodes\n$Elements\n");
  std::size_t n_lines = 0;
  for(const auto& l : lines) n_lines += l.size();
  const std::size_t n_elements = n_lines + sm.number_of_faces();
  s.count(used(lines) + used(quads)); s.count(n_elements); s.count(n_elements == 0 ? 0 : 1); s.count(n_elements); s.line();
  std::size_t element = 0;
  for(std::size_t c = 0; c < n_curves; ++c) {
    if(lines[c].empty()) continue;
    s.tag(1); s.tag(long(c) + 1); s.tag(1); s.count(lines[c].size()); s.line();
    for(H h : lines[c]) { s.count(++element); s.count(std::size_t(sm.source(h)) + 1); s.count(std::size_t(sm.target(h)) + 1); s.line(); }
  }
  for(std::size_t r = 0; r < n_regions; ++r) {
    if(quads[r].empty()) continue;
    s.tag(2); s.tag(long(r) + 1); s.tag(3); s.count(quads[r].size()); s.line();
    for(F f : quads[r]) {
      s.count(++element);
      for(V v : CGAL::vertices_around_face(sm.halfedge(f), sm)) s.count(std::size_t(v) + 1);
      s.line();
    }
  }
  s.end_section();
  text.text("$EndElements\n");
  return s.flush();
}

/// \ingroup PkgSubmap2IO
/// Writes a swept hexahedral mesh (`extrude_mesh()`, `revolve_mesh()`) as a Gmsh MSH 4.1 file,
/// ASCII or binary (`CGAL::parameters::use_binary_mode`).
/// - Each region is a volume entity and a physical volume (tag r + 1, named as `names.regions`
///   names the region), with its hexahedra (element type 5).
/// - Each surface is a surface entity and a physical surface with its quads (type 3): SIDE c
///   named after curve c, SOURCE r and TARGET r after region r with " source" and " target", as
///   Cubit names a sweep's ends. Their tags follow that order: sides, then each region's source
///   and target.
/// - Every node is on the volume of the lowest region around it.
/// \returns `false` if the stream failed.
template <class NamedParameters = parameters::Default_named_parameters>
bool write_MSH(std::ostream& out, const Hex_mesh_3& h, const MSH_names& names = {}, const NamedParameters& np = parameters::default_values())
{
  const bool binary = CGAL::parameters::choose_parameter(Submap_2::internal::lookup(np, CGAL::internal_np::use_binary_mode), false);
  const auto name = Submap_2::internal::physical_name;
  // The elements of every entity, and the surfaces in tag order.
  std::map<Sweep_surface, std::vector<std::size_t>> surface_quads;
  for(std::size_t q = 0; q < h.quads.size(); ++q) surface_quads[h.quad_surface[q]].push_back(q);
  std::vector<std::vector<std::size_t>> region_hexes(h.number_of_regions);
  for(std::size_t c = 0; c < h.hexes.size(); ++c) region_hexes[h.hex_region[c]].push_back(c);
  std::vector<long> node_volume(h.points.size(), 0);
  for(std::size_t c = 0; c < h.hexes.size(); ++c)
    for(std::uint32_t v : h.hexes[c])
      if(node_volume[v] == 0 || node_volume[v] > long(h.hex_region[c]) + 1) node_volume[v] = long(h.hex_region[c]) + 1;
  const double inf = std::numeric_limits<double>::infinity();
  const auto box_of = [&](const auto& elements, const auto& nodes_of) {
    std::array<double, 6> box{{inf, inf, inf, -inf, -inf, -inf}};
    for(std::size_t e : elements)
      for(std::uint32_t v : nodes_of(e))
        for(int i = 0; i < 3; ++i) box[i] = std::min(box[i], h.points[v][i]), box[3 + i] = std::max(box[3 + i], h.points[v][i]);
    return box;
  };
  const auto quad_nodes = [&](std::size_t q) { return h.quads[q]; };
  const auto hex_nodes = [&](std::size_t c) { return h.hexes[c]; };
  std::size_t volumes = 0;
  for(const auto& r : region_hexes) volumes += !r.empty();

  Submap_2::internal::MSH_stream s(out, binary);
  auto& text = s.text();
  Submap_2::internal::msh_format(s, binary);
  text.text("$PhysicalNames\n").number(surface_quads.size() + volumes).put('\n');
  long tag = 0;
  for(const auto& [surface, quads] : surface_quads) Submap_2::internal::physical_name_line(text, 2, std::size_t(++tag), Submap_2::internal::surface_name(names, surface));
  for(std::size_t r = 0; r < h.number_of_regions; ++r)
    if(!region_hexes[r].empty()) Submap_2::internal::physical_name_line(text, 3, r + 1, name(names.regions, "region", r));
  text.text("$EndPhysicalNames\n$Entities\n");
  s.count(0); s.count(0); s.count(surface_quads.size()); s.count(volumes); s.line();
  // An entity: its tag, box, its one physical group (the same tag), and no bounding entities.
  const auto entity_line = [&](long t, const std::array<double, 6>& box) {
    s.tag(t);
    for(double x : box) s.real(x);
    s.count(1); s.tag(t); s.count(0); s.line();
  };
  tag = 0;
  for(const auto& [surface, quads] : surface_quads) entity_line(++tag, box_of(quads, quad_nodes));
  for(std::size_t r = 0; r < h.number_of_regions; ++r)
    if(!region_hexes[r].empty()) entity_line(long(r) + 1, box_of(region_hexes[r], hex_nodes));
  s.end_section();
  text.text("$EndEntities\n$Nodes\n");
  std::vector<std::vector<std::size_t>> blocks(h.number_of_regions + 1);
  for(std::size_t v = 0; v < h.points.size(); ++v) blocks[std::size_t(node_volume[v])].push_back(v);
  const std::size_t nv = h.points.size();
  std::size_t used_blocks = 0;
  for(std::size_t r = 1; r < blocks.size(); ++r) used_blocks += !blocks[r].empty();
  s.count(used_blocks); s.count(nv); s.count(nv == 0 ? 0 : 1); s.count(nv); s.line();
  for(std::size_t r = 1; r < blocks.size(); ++r) { // a node in no hexahedron is not written: a sweep makes none
    if(blocks[r].empty()) continue;
    s.tag(3); s.tag(long(r)); s.tag(0); s.count(blocks[r].size()); s.line();
    for(std::size_t v : blocks[r]) { s.count(v + 1); s.line(); }
    for(std::size_t v : blocks[r]) {
      for(double x : h.points[v]) s.real(x);
      s.line();
    }
  }
  s.end_section();
  text.text("$EndNodes\n$Elements\n");
  const std::size_t n_elements = h.quads.size() + h.hexes.size();
  s.count(surface_quads.size() + volumes); s.count(n_elements); s.count(n_elements == 0 ? 0 : 1); s.count(n_elements); s.line();
  std::size_t element = 0;
  tag = 0;
  for(const auto& [surface, quads] : surface_quads) {
    s.tag(2); s.tag(++tag); s.tag(3); s.count(quads.size()); s.line();
    for(std::size_t q : quads) {
      s.count(++element);
      for(std::uint32_t v : h.quads[q]) s.count(std::size_t(v) + 1);
      s.line();
    }
  }
  for(std::size_t r = 0; r < h.number_of_regions; ++r) {
    if(region_hexes[r].empty()) continue;
    s.tag(3); s.tag(long(r) + 1); s.tag(5); s.count(region_hexes[r].size()); s.line();
    for(std::size_t c : region_hexes[r]) {
      s.count(++element);
      for(std::uint32_t v : h.hexes[c]) s.count(std::size_t(v) + 1);
      s.line();
    }
  }
  s.end_section();
  text.text("$EndElements\n");
  return s.flush();
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_WRITE_MSH_H
