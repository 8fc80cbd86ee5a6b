// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: Exodus II output (the SEACAS library of Debian's libexodusii-dev), what Cubit users
// hand to their solvers: an element block per region, a side set per curve or swept surface.
// A program that includes this links the target Submap_2::Exodus (libexoIIv2c and netCDF).
#ifndef CGAL_SUBMAP_2_IO_WRITE_EXODUS_H
#define CGAL_SUBMAP_2_IO_WRITE_EXODUS_H

#include <CGAL/Submap_2/Hex_mesh_3.h>
#include <CGAL/Submap_2/IO/write_MSH.h>

#include <CGAL/Surface_mesh.h>

#include <exodusII.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// An Exodus file being written: every call checked, the file closed however the writing ends.
class Exodus_file
{
public:
  explicit Exodus_file(const std::string& path)
  {
    int cpu_word_size = sizeof(double), io_word_size = sizeof(double);
    m_id = ex_create(path.c_str(), EX_CLOBBER, &cpu_word_size, &io_word_size);
    m_ok = m_id >= 0 && ex_set_max_name_length(m_id, name_length) >= 0;
  }
  ~Exodus_file() { if(m_id >= 0) ex_close(m_id); }
  Exodus_file(const Exodus_file&) = delete;
  Exodus_file& operator=(const Exodus_file&) = delete;
  int id() const { return m_id; }
  bool ok() const { return m_ok; }
  void check(int status) { m_ok = m_ok && status >= 0; }
  // Ends the file: whether everything was written and it closed.
  bool close()
  {
    const int status = m_id >= 0 ? ex_close(m_id) : -1;
    m_id = -1;
    return m_ok && status >= 0;
  }

  // Element block `id` of `type` with its connectivity (1-based node numbers), and its name.
  void block(int id, const char* type, const std::vector<int>& connectivity, int nodes_per_element, const std::string& name)
  {
    if(!m_ok) return;
    check(ex_put_block(m_id, EX_ELEM_BLOCK, id, type, std::int64_t(connectivity.size()) / nodes_per_element, nodes_per_element, 0, 0, 0));
    check(ex_put_conn(m_id, EX_ELEM_BLOCK, id, connectivity.data(), nullptr, nullptr));
    check(ex_put_name(m_id, EX_ELEM_BLOCK, id, name.c_str()));
  }
  // Side set `id`: the sides `side` of the elements `element` (both 1-based), and its name.
  void side_set(int id, const std::vector<int>& element, const std::vector<int>& side, const std::string& name)
  {
    if(!m_ok) return;
    check(ex_put_set_param(m_id, EX_SIDE_SET, id, std::int64_t(element.size()), 0));
    check(ex_put_set(m_id, EX_SIDE_SET, id, element.data(), side.data()));
    check(ex_put_name(m_id, EX_SIDE_SET, id, name.c_str()));
  }
  // The nodes' coordinates, x, y and (with 3 dimensions) z.
  void coordinates(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>* z)
  {
    if(!m_ok) return;
    check(ex_put_coord(m_id, x.data(), y.data(), z ? z->data() : nullptr));
    const char* names[] = {"x", "y", "z"};
    check(ex_put_coord_names(m_id, const_cast<char**>(names)));
  }

private:
  static constexpr int name_length = 80; // region and curve names longer than Exodus's default 32
  int m_id = -1;
  bool m_ok = false;
};

} // namespace internal

namespace IO {

/// \ingroup PkgSubmap2IO
/// Writes a quad `Surface_mesh` as a 2D Exodus II file at `path`, as Cubit exports one:
/// - an element block of QUAD4 elements per region (the face map `"f:region"`, else all region
///   0), with id r + 1 and the region's name (`names.regions`, else "region r");
/// - a side set per curve (the edge map `"e:curve"`), with id c + 1 and the curve's name: each
///   edge as a side of the quad on its left (on an edge between two regions, of the quad its
///   halfedge 0 or its opposite borders), sides numbered 1 to 4 from the quad's first node.
/// Node numbers are the vertex indices plus 1; the mesh must have no garbage. Elements are
/// numbered block after block.
/// \returns `false` if the file could not be created or written.
template <class Point_3>
bool write_Exodus(const std::string& path, const CGAL::Surface_mesh<Point_3>& sm, const MSH_names& names = {})
{
  using SM = CGAL::Surface_mesh<Point_3>;
  using F = typename SM::Face_index;
  using E = typename SM::Edge_index;
  CGAL_precondition(!sm.has_garbage());
  const auto region_map = sm.template property_map<F, std::size_t>("f:region");
  const auto curve_map = sm.template property_map<E, std::size_t>("e:curve");
  std::map<std::size_t, std::vector<F>> blocks;
  for(F f : sm.faces()) blocks[region_map.second ? region_map.first[f] : 0].push_back(f);
  std::vector<int> element(sm.number_of_faces());
  int next = 0;
  for(const auto& [region, faces] : blocks)
    for(F f : faces) element[std::size_t(f)] = ++next;
  std::map<std::size_t, std::pair<std::vector<int>, std::vector<int>>> sides; // curve -> elements, sides
  if(curve_map.second)
    for(E e : sm.edges()) {
      const std::size_t c = curve_map.first[e];
      if(c == no_curve) continue;
      auto h = sm.halfedge(e, 0);
      if(sm.is_border(h)) h = sm.opposite(h);
      int side = 1;
      for(auto g = sm.halfedge(sm.face(h)); g != h; g = sm.next(g)) ++side;
      sides[c].first.push_back(element[std::size_t(sm.face(h))]);
      sides[c].second.push_back(side);
    }

  Submap_2::internal::Exodus_file file(path);
  if(!file.ok()) return false;
  file.check(ex_put_init(file.id(), "Submap_2 structured quad mesh", 2, std::int64_t(sm.number_of_vertices()), std::int64_t(sm.number_of_faces()),
                         std::int64_t(blocks.size()), 0, std::int64_t(sides.size())));
  std::vector<double> x, y;
  for(auto v : sm.vertices()) x.push_back(CGAL::to_double(sm.point(v).x())), y.push_back(CGAL::to_double(sm.point(v).y()));
  file.coordinates(x, y, nullptr);
  for(const auto& [region, faces] : blocks) {
    std::vector<int> connectivity;
    for(F f : faces)
      for(auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) connectivity.push_back(int(v) + 1);
    file.block(int(region) + 1, "QUAD4", connectivity, 4, Submap_2::internal::physical_name(names.regions, "region", region));
  }
  for(const auto& [curve, set] : sides) file.side_set(int(curve) + 1, set.first, set.second, Submap_2::internal::physical_name(names.curves, "curve", curve));
  return file.close();
}

/// \ingroup PkgSubmap2IO
/// Writes a swept hexahedral mesh (`extrude_mesh()`, `revolve_mesh()`) as a 3D Exodus II file
/// at `path`: an element block of HEX8 elements per region (id r + 1, the region's name), and a
/// side set per surface (ids 1, 2, ... in the order of `write_MSH()`'s physical surfaces, named
/// as there), each quad the side `Hex_mesh_3::quad_side` of its hexahedron.
/// \returns `false` if the file could not be created or written.
inline bool write_Exodus(const std::string& path, const Hex_mesh_3& h, const MSH_names& names = {})
{
  std::map<std::size_t, std::vector<std::size_t>> blocks;
  for(std::size_t c = 0; c < h.hexes.size(); ++c) blocks[h.hex_region[c]].push_back(c);
  std::vector<int> element(h.hexes.size());
  int next = 0;
  for(const auto& [region, hexes] : blocks)
    for(std::size_t c : hexes) element[c] = ++next;
  std::map<Sweep_surface, std::pair<std::vector<int>, std::vector<int>>> sides;
  for(std::size_t q = 0; q < h.quads.size(); ++q) {
    auto& set = sides[h.quad_surface[q]];
    set.first.push_back(element[h.quad_side[q].first]);
    set.second.push_back(h.quad_side[q].second);
  }

  Submap_2::internal::Exodus_file file(path);
  if(!file.ok()) return false;
  file.check(ex_put_init(file.id(), "Submap_2 swept hexahedral mesh", 3, std::int64_t(h.points.size()), std::int64_t(h.hexes.size()),
                         std::int64_t(blocks.size()), 0, std::int64_t(sides.size())));
  std::vector<double> x, y, z;
  for(const auto& p : h.points) x.push_back(p[0]), y.push_back(p[1]), z.push_back(p[2]);
  file.coordinates(x, y, &z);
  for(const auto& [region, hexes] : blocks) {
    std::vector<int> connectivity;
    for(std::size_t c : hexes)
      for(std::uint32_t v : h.hexes[c]) connectivity.push_back(int(v) + 1);
    file.block(int(region) + 1, "HEX8", connectivity, 8, Submap_2::internal::physical_name(names.regions, "region", region));
  }
  int id = 0;
  for(const auto& [surface, set] : sides) file.side_set(++id, set.first, set.second, Submap_2::internal::surface_name(names, surface));
  return file.close();
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_WRITE_EXODUS_H
