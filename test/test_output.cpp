// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 8 and the writers: the Surface_mesh, its property maps, OFF/OBJ/PLY/VTK/MSH/SVG/JSON.
#include "test_support.h"

#include <CGAL/Submap_2/IO/write_MSH.h>
#include <CGAL/Submap_2/IO/write_OBJ.h>
#include <CGAL/Submap_2/IO/write_OFF.h>
#include <CGAL/Submap_2/IO/write_PLY.h>
#include <CGAL/Submap_2/IO/write_SVG.h>
#include <CGAL/Submap_2/IO/write_VTK.h>
#include <CGAL/Submap_2/IO/write_report.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <boost/property_map/property_map.hpp>

#include <cstdio>
#include <cstring>
#include <sstream>

using namespace submap_test;

namespace {

using Mesh = CGAL::Surface_mesh<K::Point_3>;

S2::Submap_result_2<K> e_mesh(Mesh& sm)
{
  return S2::submap_2(read_corpus("letter_E"), sm, SP::element_size(0.5));
}

// The same connectivity through CGAL's generic add_face(), to compare with the direct build.
Mesh with_add_face(const S2::Quad_mesh_2<K>& m)
{
  Mesh sm;
  for(const auto& p : m.points) sm.add_vertex(K::Point_3(p.x(), p.y(), 0));
  for(const auto& q : m.quads)
    sm.add_face(Mesh::Vertex_index(q[0]), Mesh::Vertex_index(q[1]), Mesh::Vertex_index(q[2]), Mesh::Vertex_index(q[3]));
  return sm;
}

} // namespace

TEST(BuildSurfaceMesh, ValidQuadsWithPropertyMaps)
{
  Mesh sm;
  const auto r = e_mesh(sm);
  ASSERT_TRUE(sm.is_valid(false));
  EXPECT_EQ(sm.number_of_vertices(), r.mesh.number_of_nodes());
  EXPECT_EQ(sm.number_of_faces(), r.mesh.number_of_quads());
  for(auto f : sm.faces()) {
    EXPECT_EQ(CGAL::degree(f, sm), 4u);
    std::vector<K::Point_3> p;
    for(auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) p.push_back(sm.point(v));
    EXPECT_EQ(CGAL::orientation(Point(p[0].x(), p[0].y()), Point(p[1].x(), p[1].y()), Point(p[2].x(), p[2].y())), CGAL::LEFT_TURN);
    EXPECT_EQ(p[0].z(), 0.0);
  }
  std::size_t border = 0;
  for(auto h : sm.halfedges()) border += sm.is_border(h);
  EXPECT_EQ(border, r.mesh.boundary_loops[0].size());
  const auto [type, has_type] = sm.property_map<Mesh::Vertex_index, S2::Vertex_type>("v:vertex_type");
  const auto [logical, has_logical] = sm.property_map<Mesh::Vertex_index, std::array<int, 2>>("v:logical");
  ASSERT_TRUE(has_type);
  ASSERT_TRUE(has_logical);
  std::map<S2::Vertex_type, int> count;
  for(auto v : sm.vertices()) {
    ++count[type[v]];
    if(type[v] == S2::Vertex_type::INTERIOR) {
      EXPECT_FALSE(sm.is_border(v));
      EXPECT_EQ(CGAL::degree(v, sm), 4u);
    } else {
      EXPECT_TRUE(sm.is_border(v));
      EXPECT_EQ(static_cast<int>(CGAL::degree(v, sm)) - 1, 2 - S2::alpha(type[v])); // faces = edges - 1 on the border
    }
    EXPECT_EQ(logical[v], r.mesh.logical[v]);
  }
  EXPECT_EQ(count[S2::Vertex_type::END], 8);
  EXPECT_EQ(count[S2::Vertex_type::CORNER], 4);
}

TEST(BuildSurfaceMesh, SameConnectivityAsAddFace)
{
  Mesh sm;
  const auto r = e_mesh(sm);
  const Mesh reference = with_add_face(r.mesh);
  ASSERT_EQ(reference.number_of_faces(), sm.number_of_faces());
  EXPECT_EQ(reference.number_of_edges(), sm.number_of_edges());
  EXPECT_EQ(reference.number_of_halfedges(), sm.number_of_halfedges());
  for(auto v : sm.vertices()) EXPECT_EQ(CGAL::degree(v, sm), CGAL::degree(v, reference));
}

// The build that takes the mesh apart gives the Surface_mesh of the one that copies it, index
// for index, on a face, a plate with a hole (two loops) and a ring meshed as an O-grid (quads
// across the seam); it leaves the mesh with its boundary loops only, and with_maps false adds
// no vertex maps.
TEST(BuildSurfaceMesh, TakingTheMeshApartGivesTheSameSurfaceMesh)
{
  for(const auto& [name, size] : {std::pair<const char*, double>{"letter_E", 0.5}, {"plate_square_hole", 0.5}, {"ring_100", 0.4}}) {
    const auto r = S2::submap_2(read_corpus(name), SP::element_size(size));
    if(std::string(name) == "ring_100") {
      EXPECT_EQ(r.boundary.embedding, S2::Map_embedding::O_GRID);
    }
    Mesh copied, taken, bare;
    S2::build_surface_mesh(r.mesh, r.boundary, copied);
    S2::Quad_mesh_2<K> mesh = r.mesh;
    S2::build_surface_mesh(std::move(mesh), r.boundary, taken);
    EXPECT_TRUE(mesh.points.empty() && mesh.quads.empty() && mesh.neighbors.empty() && mesh.logical.empty()) << name;
    EXPECT_EQ(mesh.boundary_loops, r.mesh.boundary_loops) << name;
    S2::Quad_mesh_2<K> again = r.mesh;
    S2::build_surface_mesh(std::move(again), r.boundary, bare, false);
    EXPECT_FALSE((bare.property_map<Mesh::Vertex_index, S2::Vertex_type>("v:vertex_type").second)) << name;
    ASSERT_TRUE(taken.is_valid(false)) << name;
    ASSERT_TRUE(bare.is_valid(false)) << name;
    ASSERT_EQ(taken.number_of_halfedges(), copied.number_of_halfedges()) << name;
    for(auto h : copied.halfedges()) {
      ASSERT_EQ(taken.target(h), copied.target(h)) << name;
      ASSERT_EQ(taken.next(h), copied.next(h)) << name;
      ASSERT_EQ(taken.face(h), copied.face(h)) << name;
      ASSERT_EQ(bare.next(h), copied.next(h)) << name;
    }
    const auto type = copied.property_map<Mesh::Vertex_index, S2::Vertex_type>("v:vertex_type").first;
    const auto logical = copied.property_map<Mesh::Vertex_index, std::array<int, 2>>("v:logical").first;
    const auto taken_type = taken.property_map<Mesh::Vertex_index, S2::Vertex_type>("v:vertex_type").first;
    const auto taken_logical = taken.property_map<Mesh::Vertex_index, std::array<int, 2>>("v:logical").first;
    for(auto v : copied.vertices()) {
      ASSERT_EQ(taken.halfedge(v), copied.halfedge(v)) << name;
      ASSERT_EQ(taken.point(v), copied.point(v)) << name;
      ASSERT_EQ(taken_type[v], type[v]) << name;
      ASSERT_EQ(taken_logical[v], logical[v]) << name;
    }
  }
}

TEST(BuildFaceGraph, AnyMutableFaceGraphWithTheMapsGiven)
{
  // A Polyhedron_3, built by the generic path, with the three maps as associative maps.
  using Polyhedron = CGAL::Polyhedron_3<K>;
  using vertex_descriptor = boost::graph_traits<Polyhedron>::vertex_descriptor;
  using face_descriptor = boost::graph_traits<Polyhedron>::face_descriptor;
  std::map<vertex_descriptor, S2::Vertex_type> types;
  std::map<vertex_descriptor, std::array<int, 2>> logical;
  std::map<face_descriptor, double> quality;
  Polyhedron polyhedron;
  const auto r = S2::submap_2(read_corpus("letter_E"), polyhedron,
                              SP::element_size(0.5)
                                .vertex_type_map(boost::make_assoc_property_map(types))
                                .logical_coordinates_map(boost::make_assoc_property_map(logical))
                                .face_quality_map(boost::make_assoc_property_map(quality)));
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(polyhedron));
  ASSERT_TRUE(CGAL::is_quad_mesh(polyhedron));
  EXPECT_EQ(num_vertices(polyhedron), r.mesh.number_of_nodes());
  EXPECT_EQ(num_faces(polyhedron), r.mesh.number_of_quads());
  // The same types and logical coordinates as the Surface_mesh's, node by node.
  Mesh sm;
  e_mesh(sm);
  const auto sm_type = sm.property_map<Mesh::Vertex_index, S2::Vertex_type>("v:vertex_type").first;
  const auto sm_logical = sm.property_map<Mesh::Vertex_index, std::array<int, 2>>("v:logical").first;
  ASSERT_EQ(types.size(), sm.number_of_vertices());
  std::map<std::pair<double, double>, Mesh::Vertex_index> at;
  for(auto v : sm.vertices()) at[{sm.point(v).x(), sm.point(v).y()}] = v;
  for(auto v : vertices(polyhedron)) {
    const auto w = at.at({v->point().x(), v->point().y()});
    EXPECT_EQ(types.at(v), sm_type[w]);
    EXPECT_EQ(logical.at(v), sm_logical[w]);
    EXPECT_EQ(CGAL::degree(v, polyhedron), CGAL::degree(w, sm));
  }
  ASSERT_EQ(quality.size(), r.mesh.number_of_quads());
  double worst = 1;
  for(const auto& [f, sj] : quality) worst = std::min(worst, sj);
  EXPECT_EQ(worst, r.quality.min);

  // A Surface_mesh given its maps by name gets them filled, through the fast path.
  Mesh named;
  auto t = named.add_property_map<Mesh::Vertex_index, S2::Vertex_type>("v:my_type", S2::Vertex_type::SIDE).first;
  S2::submap_2(read_corpus("letter_E"), named, SP::element_size(0.5).vertex_type_map(t));
  ASSERT_TRUE(named.is_valid(false));
  const bool has_logical = named.property_map<Mesh::Vertex_index, std::array<int, 2>>("v:logical").second;
  EXPECT_FALSE(has_logical); // not asked for
  for(auto v : named.vertices()) EXPECT_EQ(t[v], sm_type[v]);

  // A graph that is not empty is refused before any meshing: its maps may be the ones given.
  try {
    S2::submap_2(read_corpus("letter_E"), polyhedron, SP::element_size(0.5));
    FAIL();
  } catch(const S2::Invalid_input& e) {
    EXPECT_EQ(std::string(e.what()), "the output graph must be empty; it has " + std::to_string(r.mesh.number_of_nodes()) + " vertices");
  }
}

TEST(Writers, OffObjPlyRoundTrip)
{
  Mesh sm;
  e_mesh(sm);
  for(const char* ext : {"off", "obj", "ply"}) {
    const std::string path = std::string(::testing::TempDir()) + "submap_test." + ext;
    ASSERT_TRUE(CGAL::IO::write_polygon_mesh(path, sm, CGAL::parameters::stream_precision(17))) << ext;
    Mesh back;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path, back)) << ext;
    EXPECT_EQ(back.number_of_faces(), sm.number_of_faces()) << ext;
    EXPECT_EQ(back.number_of_vertices(), sm.number_of_vertices()) << ext;
    std::remove(path.c_str());
  }
}

// The same points, bit for bit, and the same faces, in the order of `sm`'s iterators.
void expect_same_mesh(const Mesh& back, const Mesh& sm, const char* format)
{
  ASSERT_EQ(back.number_of_vertices(), sm.number_of_vertices()) << format;
  ASSERT_EQ(back.number_of_faces(), sm.number_of_faces()) << format;
  std::vector<Mesh::Vertex_index> order(sm.vertices().begin(), sm.vertices().end());
  std::vector<std::size_t> number(sm.num_vertices());
  for(std::size_t i = 0; i < order.size(); ++i) number[order[i]] = i;
  auto b = back.vertices().begin();
  for(auto v : sm.vertices()) ASSERT_EQ(back.point(*b++), sm.point(v)) << format;
  auto g = back.faces().begin();
  for(auto f : sm.faces()) {
    std::vector<std::size_t> x, y;
    for(auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) x.push_back(number[v]);
    for(auto v : CGAL::vertices_around_face(back.halfedge(*g), back)) y.push_back(v.idx());
    ASSERT_EQ(x, y) << format;
    ++g;
  }
}

// Our OFF, OBJ and PLY writers read back through CGAL's readers to the same doubles, bit for
// bit, and the same faces: coordinates with 17 digits of precision and without many digits, a
// mesh with a removed vertex (the others renumbered), and a mesh larger than the writers' buffer.
TEST(Writers, OFFOBJPLYReadBackBitForBit)
{
  Mesh sm;
  e_mesh(sm);
  const auto v0 = *sm.vertices().begin();
  sm.point(v0) = K::Point_3(0.1 + 0.2, -1.0 / 3.0, 2.2250738585072014e-308);
  Mesh with_garbage;
  const auto removed = with_garbage.add_vertex(K::Point_3(7, 7, 7));
  with_garbage.join(sm);
  with_garbage.remove_vertex(removed);
  ASSERT_TRUE(with_garbage.has_garbage());
  Mesh large; // 2^17 quads: several of the writer's 1 MiB blocks
  std::vector<Mesh::Vertex_index> v;
  for(int j = 0; j <= 256; ++j)
    for(int i = 0; i <= 512; ++i) v.push_back(large.add_vertex(K::Point_3(i * 0.1, j * 0.3, 0)));
  for(int j = 0; j < 256; ++j)
    for(int i = 0; i < 512; ++i)
      large.add_face(v[j * 513 + i], v[j * 513 + i + 1], v[(j + 1) * 513 + i + 1], v[(j + 1) * 513 + i]);
  for(const Mesh* m : {&sm, &with_garbage, &large}) {
    std::ostringstream off, obj, ply;
    ASSERT_TRUE(S2::IO::write_OFF(off, *m));
    ASSERT_TRUE(S2::IO::write_OBJ(obj, *m));
    ASSERT_TRUE(S2::IO::write_PLY(ply, *m));
    if(m == &large) {
      EXPECT_GT(off.str().size(), std::size_t(3) << 20);
    }
    EXPECT_EQ(ply.str().rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
    std::istringstream off_in(off.str()), obj_in(obj.str()), ply_in(ply.str());
    Mesh a, b, c;
    ASSERT_TRUE(CGAL::IO::read_OFF(off_in, a));
    ASSERT_TRUE(CGAL::IO::read_OBJ(obj_in, b));
    ASSERT_TRUE(CGAL::IO::read_PLY(ply_in, c));
    expect_same_mesh(a, *m, "OFF");
    expect_same_mesh(b, *m, "OBJ");
    expect_same_mesh(c, *m, "PLY");
  }
}

// The VTK writers write quads: a face of another degree makes them refuse, before writing.
TEST(Writers, VTKRefusesAFaceThatIsNotAQuad)
{
  Mesh sm;
  const auto a = sm.add_vertex(K::Point_3(0, 0, 0)), b = sm.add_vertex(K::Point_3(1, 0, 0)), c = sm.add_vertex(K::Point_3(0, 1, 0));
  sm.add_face(a, b, c);
  std::ostringstream legacy, xml;
  EXPECT_FALSE(S2::IO::write_VTK_legacy(legacy, sm));
  EXPECT_FALSE(S2::IO::write_VTU(xml, sm));
  EXPECT_TRUE(legacy.str().empty());
  EXPECT_TRUE(xml.str().empty());
}

TEST(Writers, LegacyVTK)
{
  Mesh sm;
  e_mesh(sm);
  std::ostringstream out;
  ASSERT_TRUE(S2::IO::write_VTK_legacy(out, sm));
  const std::string s = out.str();
  EXPECT_EQ(s.rfind("# vtk DataFile Version 3.0\n", 0), 0u);
  EXPECT_NE(s.find("POINTS " + std::to_string(sm.number_of_vertices()) + " double"), std::string::npos);
  EXPECT_NE(s.find("CELLS 224 1120"), std::string::npos);
  EXPECT_NE(s.find("CELL_TYPES 224\n9\n"), std::string::npos);
  EXPECT_NE(s.find("SCALARS vertex_type int 1"), std::string::npos);
  EXPECT_NE(s.find("logical_ik 2 "), std::string::npos);
  EXPECT_NE(s.find("SCALARS scaled_jacobian double 1"), std::string::npos);

  // Binary: the same sections, the numbers big-endian as the legacy format has them.
  std::ostringstream binary;
  ASSERT_TRUE(S2::IO::write_VTK_legacy(binary, sm, CGAL::parameters::use_binary_mode(true)));
  const std::string b = binary.str();
  EXPECT_NE(b.find("\nBINARY\nDATASET UNSTRUCTURED_GRID\n"), std::string::npos);
  const std::string points = "POINTS " + std::to_string(sm.number_of_vertices()) + " double\n";
  ASSERT_NE(b.find(points), std::string::npos);
  std::size_t at = b.find(points) + points.size();
  const auto p0 = sm.point(*sm.vertices().begin());
  for(double expected : {p0.x(), p0.y(), p0.z()}) {
    unsigned char bytes[8];
    for(int i = 0; i < 8; ++i) bytes[7 - i] = static_cast<unsigned char>(b[at + std::size_t(i)]);
    double x;
    std::memcpy(&x, bytes, 8);
    EXPECT_EQ(x, expected);
    at += 8;
  }
  EXPECT_EQ(b.substr(at + 24 * (sm.number_of_vertices() - 1), 11), "\nCELLS 224 ");
}

// Two regions meeting on one curve, as a model gives them: the curve is written once, its two
// ends are point entities, and a region index without quads gets no entity. (Gmsh reads the
// CLI's files back in test_msh.py.)
TEST(Writers, MSHRegionsAndASharedCurve)
{
  Mesh sm;
  using V = Mesh::Vertex_index;
  V v[6];
  for(int i = 0; i < 6; ++i) v[i] = sm.add_vertex(K::Point_3(i % 3, i / 3, 0));
  sm.add_face(v[0], v[1], v[4], v[3]);
  const auto right = sm.add_face(v[1], v[2], v[5], v[4]);
  auto region = sm.add_property_map<Mesh::Face_index, std::size_t>("f:region", 0).first;
  region[right] = 2;
  auto curve = sm.add_property_map<Mesh::Edge_index, std::size_t>("e:curve", S2::IO::no_curve).first;
  curve[sm.edge(sm.halfedge(v[1], v[4]))] = 0;
  std::ostringstream out;
  S2::IO::MSH_names names;
  names.regions = {"iron", "unused", "air \"gap\""};
  ASSERT_TRUE(S2::IO::write_MSH(out, sm, names));
  const std::string s = out.str();
  EXPECT_NE(s.find("$PhysicalNames\n3\n1 1 \"curve 0\"\n2 1 \"iron\"\n2 3 \"air 'gap'\"\n$EndPhysicalNames"), std::string::npos) << s;
  EXPECT_NE(s.find("$Entities\n2 1 2 0\n1 1 0 0 0\n2 1 1 0 0\n1 1 0 0 1 1 0 1 1 2 1 2\n1 0 0 0 1 1 0 1 1 1 1\n3 1 0 0 2 1 0 1 3 1 1\n$EndEntities"),
            std::string::npos) << s;
  EXPECT_NE(s.find("$Elements\n3 3 1 3\n1 1 1 1\n1 2 5\n2 1 3 1\n2 1 2 5 4\n2 3 3 1\n3 2 3 6 5\n$EndElements"), std::string::npos) << s;
}

TEST(Writers, SVGHasQuadsVerticesAndLegend)
{
  Mesh sm;
  const auto r = e_mesh(sm);
  std::ostringstream out;
  ASSERT_TRUE(S2::IO::write_SVG(out, r.boundary, r.mesh, "letter E"));
  const std::string s = out.str();
  std::size_t circles = 0;
  for(std::size_t at = s.find("<circle"); at != std::string::npos; at = s.find("<circle", at + 1)) ++circles;
  EXPECT_EQ(circles, r.boundary.vertices.size() + 5); // the vertices, and the legend's five
  std::size_t quads = 0;
  for(char c : s) quads += c == 'Z';
  EXPECT_EQ(quads, r.mesh.number_of_quads() + 1); // the quads and the polygon
  for(const char* word : {"END", "SIDE", "CORNER", "REVERSAL", "virtual", "letter E", "224 quads"})
    EXPECT_NE(s.find(word), std::string::npos) << word;
}

TEST(Writers, ReportHasTheContractKeys)
{
  Mesh sm;
  const auto r = e_mesh(sm);
  std::ostringstream out;
  S2::IO::write_report_JSON(out, r, {}, SP::element_size(0.5));
  const std::string s = out.str();
  for(const char* key : {"\"status\": \"ok\"", "\"eps_deg\": 10", "\"holes\": 0", "\"vertices\"", "\"loop\"", "\"index\"", "\"x\"",
                         "\"y\"", "\"angle_deg\"", "\"type\": \"CORNER\"", "\"alpha\"", "\"virtual\": false", "\"type_sum\": 4",
                         "\"max_angle_deviation_deg\": 0", "\"corner_solver\"", "\"seconds\"", "\"intervals\"", "\"nodes\": 285",
                         "\"quads\": 224", "\"scaled_jacobian\"", "\"histogram_0_to_1\"", "\"structured\": true", "\"inverted\": 0",
                         "\"meshing_total\""})
    EXPECT_NE(s.find(key), std::string::npos) << key;
}
