// SPDX-License-Identifier: GPL-3.0-or-later
// Sweeps: hexahedra by extruding or revolving a model's quad mesh, and their MSH and VTK files.
#include "test_support.h"

#include <CGAL/Submap_2/IO/write_Exodus.h>
#include <CGAL/Submap_2/IO/write_MSH.h>
#include <CGAL/Submap_2/IO/write_VTK.h>
#include <CGAL/Submap_2/submap_model_2.h>
#include <CGAL/Submap_2/sweep_mesh.h>

#include <array>
#include <cstdio>
#include <map>
#include <sstream>
#include <unistd.h>

using namespace submap_test;

namespace {

using Mesh = CGAL::Surface_mesh<K::Point_3>;
using P3 = std::array<double, 3>;

Polygon_with_holes rectangle(double x0, double y0, double x1, double y1)
{
  return Polygon_with_holes(polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}));
}

P3 minus(const P3& a, const P3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
double triple(const P3& a, const P3& b, const P3& c)
{
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// The smallest Jacobian determinant at the eight corners of a hexahedron (VTK's node order):
// positive when it is not inverted anywhere.
double min_corner_jacobian(const S2::Hex_mesh_3& h, const S2::Hex_mesh_3::Hex& c)
{
  // Each corner with its three neighbours, in the right-handed order of the reference cube.
  static const int corner[8][4] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                   {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};
  double least = 1e300;
  for(const auto& k : corner) {
    const P3& o = h.points[c[k[0]]];
    least = std::min(least, triple(minus(h.points[c[k[1]]], o), minus(h.points[c[k[2]]], o), minus(h.points[c[k[3]]], o)));
  }
  return least;
}

// The faces of the hexahedra that only one of them has, as sorted node sets, each with its
// hexahedron's center.
std::map<std::array<std::uint32_t, 4>, P3> boundary_faces(const S2::Hex_mesh_3& h)
{
  static const int face[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::map<std::array<std::uint32_t, 4>, std::pair<int, P3>> seen;
  for(const auto& c : h.hexes) {
    P3 center{{0, 0, 0}};
    for(auto v : c)
      for(int i = 0; i < 3; ++i) center[i] += h.points[v][i] / 8;
    for(const auto& f : face) {
      std::array<std::uint32_t, 4> key{{c[f[0]], c[f[1]], c[f[2]], c[f[3]]}};
      std::sort(key.begin(), key.end());
      auto& s = seen[key];
      ++s.first;
      s.second = center;
    }
  }
  std::map<std::array<std::uint32_t, 4>, P3> once;
  for(const auto& [key, s] : seen)
    if(s.first == 1) once.emplace(key, s.second);
  return once;
}

// Every hexahedron positive; every boundary face of the hexahedra a quad of a surface, facing
// out of its hexahedron.
void expect_valid(const S2::Hex_mesh_3& h)
{
  double least = 1e300;
  for(const auto& c : h.hexes) least = std::min(least, min_corner_jacobian(h, c));
  EXPECT_GT(least, 0);
  const auto once = boundary_faces(h);
  std::size_t found = 0, outward = 0;
  for(const auto& q : h.quads) {
    std::array<std::uint32_t, 4> key = q;
    std::sort(key.begin(), key.end());
    const auto it = once.find(key);
    if(it == once.end()) continue; // between two regions
    ++found;
    P3 m{{0, 0, 0}};
    for(auto v : q)
      for(int i = 0; i < 3; ++i) m[i] += h.points[v][i] / 4;
    const P3 a = minus(h.points[q[1]], h.points[q[0]]), b = minus(h.points[q[3]], h.points[q[0]]);
    const P3 normal{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
    const P3 out = minus(m, it->second);
    outward += normal[0] * out[0] + normal[1] * out[1] + normal[2] * out[2] > 0;
  }
  EXPECT_EQ(found, once.size()); // the surfaces cover the whole boundary
  EXPECT_EQ(outward, found);
  // Each quad is the side of its hexahedron that quad_side says, in Exodus II's numbering.
  static const int side[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {0, 4, 7, 3}, {0, 3, 2, 1}, {4, 5, 6, 7}};
  ASSERT_EQ(h.quad_side.size(), h.quads.size());
  std::size_t matching = 0;
  for(std::size_t q = 0; q < h.quads.size(); ++q) {
    const auto& [c, s] = h.quad_side[q];
    ASSERT_TRUE(c < h.hexes.size() && s >= 1 && s <= 6);
    std::array<std::uint32_t, 4> a = h.quads[q], b;
    for(int i = 0; i < 4; ++i) b[std::size_t(i)] = h.hexes[c][std::size_t(side[s - 1][i])];
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    matching += a == b;
  }
  EXPECT_EQ(matching, h.quads.size());
}

std::size_t count(const S2::Hex_mesh_3& h, S2::Sweep_surface::Kind kind, std::size_t index)
{
  std::size_t n = 0;
  for(const auto& s : h.quad_surface) n += s.kind == kind && s.index == index;
  return n;
}

// The plate of test_model: a square and two rectangles, three regions.
Mesh plate(S2::Submap_model_result_2<K>* result = nullptr)
{
  const std::vector<Polygon_with_holes> parts{rectangle(1, 0, 3, 2), rectangle(3, 0, 5, 1), rectangle(3, 1, 5, 2)};
  Mesh sm;
  auto r = S2::submap_model_2(parts, sm, SP::element_size(0.5));
  if(result) *result = std::move(r);
  return sm;
}

} // namespace

// Extruded by 1.5 in 3 layers: layers times the quads and layers + 1 times the nodes, each
// region's quads at both ends, and each curve's edges swept; with a negative height too.
TEST(Sweep, ExtrusionHasLayersTimesTheQuads)
{
  S2::Submap_model_result_2<K> r;
  const Mesh sm = plate(&r);
  ASSERT_EQ(sm.number_of_faces(), 16u + 8 + 8);
  for(double height : {1.5, -1.5}) {
    const S2::Hex_mesh_3 h = S2::extrude_mesh(sm, height, 3);
    EXPECT_EQ(h.number_of_hexes(), 3 * sm.number_of_faces());
    EXPECT_EQ(h.number_of_nodes(), 4 * sm.number_of_vertices());
    EXPECT_EQ(h.number_of_regions, 3u);
    EXPECT_EQ(h.number_of_curves, r.model.number_of_curves);
    const std::vector<std::size_t> quads{16, 8, 8};
    for(std::size_t g = 0; g < 3; ++g) {
      EXPECT_EQ(std::count(h.hex_region.begin(), h.hex_region.end(), g), std::ptrdiff_t(3 * quads[g]));
      EXPECT_EQ(count(h, S2::Sweep_surface::SOURCE, g), quads[g]);
      EXPECT_EQ(count(h, S2::Sweep_surface::TARGET, g), quads[g]);
    }
    for(std::size_t c = 0; c < r.model.number_of_curves; ++c) EXPECT_EQ(count(h, S2::Sweep_surface::SIDE, c), 3u * r.curve_intervals[c]);
    double zmin = 0, zmax = 0;
    for(const auto& p : h.points) zmin = std::min(zmin, p[2]), zmax = std::max(zmax, p[2]);
    EXPECT_EQ(height > 0 ? zmax : zmin, height);
    expect_valid(h);
  }
}

// A full turn about y closes on itself: no ends, as many node rings as layers. A quarter turn
// about x, with the plate below the axis, has both ends.
TEST(Sweep, RevolutionClosesAFullTurn)
{
  const Mesh sm = plate();
  const S2::Hex_mesh_3 turn = S2::revolve_mesh(sm, S2::Revolve_axis::Y, 360, 12);
  EXPECT_EQ(turn.number_of_hexes(), 12 * sm.number_of_faces());
  EXPECT_EQ(turn.number_of_nodes(), 12 * sm.number_of_vertices());
  for(std::size_t g = 0; g < 3; ++g) EXPECT_EQ(count(turn, S2::Sweep_surface::SOURCE, g) + count(turn, S2::Sweep_surface::TARGET, g), 0u);
  expect_valid(turn);

  Mesh below = sm;
  for(auto v : below.vertices()) below.point(v) = K::Point_3(sm.point(v).x(), sm.point(v).y() - 3, 0);
  const S2::Hex_mesh_3 quarter = S2::revolve_mesh(below, S2::Revolve_axis::X, 90, 4);
  EXPECT_EQ(quarter.number_of_nodes(), 5 * sm.number_of_vertices());
  EXPECT_EQ(count(quarter, S2::Sweep_surface::TARGET, 0), 16u);
  double zmin = 0;
  for(const auto& p : quarter.points) zmin = std::min(zmin, p[2]);
  EXPECT_NEAR(zmin, -3, 1e-12); // (x, y, 0) turns right-handed about +x: y < 0 goes to -z
  expect_valid(quarter);
}

// Bad sweeps are refused, naming what is wrong.
TEST(Sweep, BadSweepsAreNamed)
{
  Mesh sm = plate();
  const auto error = [](auto sweep) {
    try {
      sweep();
    } catch(const S2::Invalid_input& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error([&] { S2::extrude_mesh(sm, 0, 3); }), "the extrusion height must be finite and nonzero, got 0");
  EXPECT_EQ(error([&] { S2::extrude_mesh(sm, 1, 0); }), "a sweep needs at least 1 layers, got 0");
  EXPECT_EQ(error([&] { S2::revolve_mesh(sm, S2::Revolve_axis::Y, 360, 2); }), "a sweep needs at least 3 layers, got 2");
  EXPECT_EQ(error([&] { S2::revolve_mesh(sm, S2::Revolve_axis::Y, 400, 8); }), "the angle of revolution must be in (0, 360] degrees, got 400");
  // The plate spans y = 0 to 2: about x it touches the axis at its first node with y = 0.
  Mesh::Vertex_index touching;
  for(auto v : sm.vertices())
    if(sm.point(v).y() == 0) { touching = v; break; }
  EXPECT_EQ(error([&] { S2::revolve_mesh(sm, S2::Revolve_axis::X, 90, 4); }),
            "the mesh touches the axis of revolution (y = 0) at node " + std::to_string(std::size_t(touching)) + ", (" +
              S2::internal::shortest_text(sm.point(touching).x()) + ", 0); the hexahedra there would be degenerate");
  for(auto v : sm.vertices()) sm.point(v) = K::Point_3(sm.point(v).x() - 2.25, sm.point(v).y(), 0); // x from -1.25 to 2.75, never 0
  EXPECT_EQ(error([&] { S2::revolve_mesh(sm, S2::Revolve_axis::Y, 90, 4); }).rfind("the mesh crosses the axis of revolution (x = 0) at node ", 0), 0u);
}

// The MSH file of a sweep: a physical volume per region, a physical surface per swept curve and
// per region's ends, and every element once.
TEST(Sweep, MSHHasVolumesAndSurfaces)
{
  const Mesh sm = plate();
  const S2::Hex_mesh_3 h = S2::extrude_mesh(sm, 1, 2);
  S2::IO::MSH_names names;
  names.regions = {"square", "lower", "upper"};
  std::ostringstream out;
  ASSERT_TRUE(S2::IO::write_MSH(out, h, names));
  const std::string s = out.str();
  const std::size_t surfaces = h.number_of_curves + 6;
  EXPECT_NE(s.find("$PhysicalNames\n" + std::to_string(surfaces + 3) + "\n2 1 \"curve 0\"\n"), std::string::npos) << s.substr(0, 400);
  EXPECT_NE(s.find("2 " + std::to_string(h.number_of_curves + 1) + " \"square source\"\n2 " + std::to_string(h.number_of_curves + 2) +
                   " \"square target\"\n2 " + std::to_string(h.number_of_curves + 3) + " \"lower source\"\n"), std::string::npos);
  EXPECT_NE(s.find("3 1 \"square\"\n3 2 \"lower\"\n3 3 \"upper\"\n$EndPhysicalNames\n"), std::string::npos);
  EXPECT_NE(s.find("$Entities\n0 0 " + std::to_string(surfaces) + " 3\n"), std::string::npos);
  EXPECT_NE(s.find("$Nodes\n3 " + std::to_string(h.number_of_nodes()) + " 1 " + std::to_string(h.number_of_nodes()) + "\n"), std::string::npos);
  const std::size_t elements = h.quads.size() + h.hexes.size();
  EXPECT_NE(s.find("$Elements\n" + std::to_string(surfaces + 3) + " " + std::to_string(elements) + " 1 " + std::to_string(elements) + "\n"),
            std::string::npos);
  std::ostringstream vtk;
  ASSERT_TRUE(S2::IO::write_VTK_legacy(vtk, h));
  EXPECT_NE(vtk.str().find("CELL_TYPES " + std::to_string(h.number_of_hexes()) + "\n12\n"), std::string::npos);
  EXPECT_NE(vtk.str().find("CELL_DATA " + std::to_string(h.number_of_hexes()) + "\nSCALARS region int 1\n"), std::string::npos);
}

// Exodus II, read back with the same library: an element block per region, a side set per
// curve (the quads) or per surface (the hexahedra), with the elements and names written.
TEST(Sweep, ExodusHasABlockPerRegionAndASideSetPerSurface)
{
  S2::Submap_model_result_2<K> r;
  const Mesh sm = plate(&r);
  const S2::Hex_mesh_3 h = S2::extrude_mesh(sm, 1, 2);
  S2::IO::MSH_names names;
  names.regions = {"square", "lower", "upper"};
  const std::string dir = ::testing::TempDir();
  const std::string quads_path = dir + "submap_test_plate.exo", hexes_path = dir + "submap_test_plate_hex.exo";
  ASSERT_TRUE(S2::IO::write_Exodus(quads_path, sm, names));
  ASSERT_TRUE(S2::IO::write_Exodus(hexes_path, h, names));
  EXPECT_FALSE(S2::IO::write_Exodus(dir + "no/such/dir.exo", h, names));
  const auto read = [](const std::string& path, int dims, std::size_t nodes, std::size_t elements, std::size_t sets,
                       const std::string& first_set, std::size_t first_set_sides) {
    int cpu = sizeof(double), io = 0;
    float version = 0;
    const int id = ex_open(path.c_str(), EX_READ, &cpu, &io, &version);
    ASSERT_GE(id, 0);
    char title[MAX_LINE_LENGTH + 1];
    int d = 0, n = 0, e = 0, blocks = 0, node_sets = 0, side_sets = 0; // the 32-bit API, as the file was written
    ASSERT_GE(ex_get_init(id, title, &d, &n, &e, &blocks, &node_sets, &side_sets), 0);
    EXPECT_EQ(d, dims);
    EXPECT_EQ(std::size_t(n), nodes);
    EXPECT_EQ(std::size_t(e), elements);
    EXPECT_EQ(blocks, 3);
    EXPECT_EQ(std::size_t(side_sets), sets);
    ex_set_max_name_length(id, 80);
    char name[81];
    ASSERT_GE(ex_get_name(id, EX_ELEM_BLOCK, 2, name), 0);
    EXPECT_STREQ(name, "lower");
    ASSERT_GE(ex_get_name(id, EX_SIDE_SET, 1, name), 0);
    EXPECT_EQ(std::string(name), first_set);
    int count = 0, factors = 0;
    ASSERT_GE(ex_get_set_param(id, EX_SIDE_SET, 1, &count, &factors), 0);
    EXPECT_EQ(std::size_t(count), first_set_sides);
    ex_close(id);
  };
  read(quads_path, 2, sm.number_of_vertices(), sm.number_of_faces(), r.model.number_of_curves, "curve 0", std::size_t(r.curve_intervals[0]));
  read(hexes_path, 3, h.number_of_nodes(), h.number_of_hexes(), h.number_of_curves + 6, "curve 0", 2u * r.curve_intervals[0]);
  std::remove(quads_path.c_str());
  std::remove(hexes_path.c_str());
}
