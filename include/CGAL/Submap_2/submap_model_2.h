// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 models: many faces that share edges (segments and circular arcs), one conforming
// structured quad mesh.
#ifndef CGAL_SUBMAP_2_SUBMAP_MODEL_2_H
#define CGAL_SUBMAP_2_SUBMAP_MODEL_2_H

#include <CGAL/Submap_2.h>
#include <CGAL/Submap_2/Planar_model_2.h>
#include <CGAL/Submap_2/assign_model_intervals.h>
#include <CGAL/Submap_2/sample_model_arcs.h>
#include <CGAL/Submap_2/IO/write_MSH.h>
#include <CGAL/Submap_2/internal/parallel_for.h>

#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <tuple>
#include <type_traits>
#include <utility>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// What `submap_model_2()` made: the model, each face's corners and mesh, and each curve's count.
template <class K>
struct Submap_model_result_2
{
  Planar_model_2<K> model;                  ///< the faces, edges and curves of the input
  std::vector<Submap_result_2<K>> faces;    ///< per model face: its corners, and its mesh at the model's counts
  Interval_assignment_report intervals;     ///< the one interval program of all faces
  std::vector<int> curve_intervals;         ///< per model curve: its number of intervals
  std::vector<double> curve_length;         ///< per model curve: its length
  std::vector<std::pair<std::string, double>> seconds; ///< the model's stages, wall-clock: planar model, faces alone, program, faces at the counts, merge
  std::vector<std::string> left_out;        ///< per model face: why it is not in the mesh (`keep_going`), empty if it is
};

namespace internal {

// The kernel of a range of polygons with holes or of curved faces.
template <class Face>
struct Face_kernel
{
  using type = typename CGAL::Kernel_traits<typename Face::Polygon_2::Point_2>::Kernel;
};
template <class K>
struct Face_kernel<Curve_polygon_2<K>>
{
  using type = K;
};
template <class PolygonRange>
using Range_face = std::decay_t<decltype(*std::begin(std::declval<const PolygonRange&>()))>;
template <class PolygonRange>
using Range_kernel = typename Face_kernel<Range_face<PolygonRange>>::type;

// Where a boundary edge of a model face lies: the model edge of the input edge (a chord of a
// sampled arc, or a segment) it is part of (a virtual vertex splits an input edge), which of
// the model edge's chords that is from its source, and whether it is all of that input edge.
struct Model_edge_of
{
  std::size_t edge = 0;
  std::size_t chord = 0;
  bool forward = true;
  bool whole = true;
};

template <class K>
std::vector<Model_edge_of> model_edges_of(const Submap_boundary_2<K>& b, const typename Planar_model_2<K>::Face& face,
                                          const Sampled_model_face_2<K>& sampled, const Model_arc_samples_2<K>& samples)
{
  std::vector<Model_edge_of> of(b.edges.size());
  for(std::size_t l = 0; l < b.number_of_loops(); ++l)
    for(std::size_t e = b.loop_begin[l]; e < b.loop_begin[l + 1]; ++e) {
      std::size_t from = e; // the input vertex the input edge starts at
      while(b.vertices[from].is_virtual) from = b.prev(from);
      std::size_t to = b.next(e);
      while(b.vertices[to].is_virtual) to = b.next(to);
      const std::size_t n = sampled.ring_edge[l].size(), i = b.vertices[from].input_index, j = b.vertices[to].input_index;
      const bool along_ring = j == (i + 1) % n; // else the ring was reversed by validation: j = i - 1
      const std::size_t chord_start = along_ring ? i : j, ring_edge = sampled.ring_edge[l][chord_start], c = sampled.chord[l][chord_start];
      const std::size_t edge = face.edge[l][ring_edge];
      const bool ring_forward = face.forward[l][ring_edge];
      of[e] = {edge, ring_forward ? c : samples.chords[edge] - 1 - c, ring_forward == along_ring,
               !b.vertices[e].is_virtual && !b.vertices[b.next(e)].is_virtual};
    }
  return of;
}

// A model face with arcs, meshed from its sampled polygon in local coordinates, as `submap_2()`
// meshes a curved face (with the model's sampling, not its own choice of widened chords, which
// the face across an arc would not share).
template <class MIPTraits, class K, class NamedParameters>
Submap_result_2<K> submap_sampled_model_face(const Sampled_curve_polygon_2<K>& sampled, const Options& parameters, const NamedParameters& np)
{
  std::vector<typename K::Point_2> points(sampled.polygon.outer_boundary().begin(), sampled.polygon.outer_boundary().end());
  for(auto h = sampled.polygon.holes_begin(); h != sampled.polygon.holes_end(); ++h) points.insert(points.end(), h->begin(), h->end());
  const Local_frame_2<K> frame = local_frame<K>(points);
  Sampled_curve_polygon_2<K> local = sampled;
  const auto moved = [&](const CGAL::Polygon_2<K>& ring) {
    CGAL::Polygon_2<K> out;
    for(const auto& p : ring) out.push_back(frame.to_local(p));
    return out;
  };
  local.polygon = CGAL::Polygon_with_holes_2<K>(moved(sampled.polygon.outer_boundary()));
  for(auto h = sampled.polygon.holes_begin(); h != sampled.polygon.holes_end(); ++h) local.polygon.add_hole(moved(*h));
  for(auto& c : local.circles) { c.cx -= frame.dx; c.cy -= frame.dy; }
  Submap_result_2<K> validated;
  try {
    validated = validate_sampled(local, np);
  } catch(const Invalid_input& e) {
    throw chords_cross(parameters.element_size, e);
  }
  Submap_result_2<K> r = submap_sampled<MIPTraits>(std::move(validated), local, parameters, np);
  to_input_frame(r, frame);
  return r;
}

// Whether two faces in the mesh (not left out) have the edge.
template <class K>
bool is_shared(const Submap_model_result_2<K>& r, const typename Planar_model_2<K>::Edge& e)
{
  return std::count_if(e.faces.begin(), e.faces.end(), [&](std::size_t f) { return r.left_out[f].empty(); }) > 1;
}

// Frees what the solver keeps for a thread, where it has a way to (`release_thread_resources()`).
template <class MIPTraits, class = void>
struct has_thread_resources : std::false_type {};
template <class MIPTraits>
struct has_thread_resources<MIPTraits, std::void_t<decltype(MIPTraits::release_thread_resources())>> : std::true_type {};

template <class MIPTraits>
void release_solver_thread()
{
  if constexpr(has_thread_resources<MIPTraits>::value) MIPTraits::release_thread_resources();
}

// The faces' meshes as one `Surface_mesh`: a node on a model vertex, on an arc's sample or inside
// a chord of a model edge is one vertex however many faces have it, found by what it is (the
// vertex; the edge and the sample's index; the edge, the chord and the node's index from the
// chord's start), not by where it is.
template <class K, class Point_3>
void merge_face_meshes(const Submap_model_result_2<K>& r, const std::vector<Sampled_model_face_2<K>>& sampled,
                       const Model_arc_samples_2<K>& samples, const std::vector<std::vector<Model_edge_of>>& edge_of,
                       CGAL::Surface_mesh<Point_3>& sm)
{
  using SM = CGAL::Surface_mesh<Point_3>;
  using V = typename SM::Vertex_index;
  sm.clear();
  auto region = sm.template add_property_map<typename SM::Face_index, std::size_t>("f:region", 0).first;
  auto curve = sm.template add_property_map<typename SM::Edge_index, std::size_t>("e:curve", IO::no_curve).first;
  // The vertex of each model vertex, and of each node inside a model edge by its index from
  // the edge's source (index 0 unused), made by the first face that has it.
  std::vector<V> at_vertex(r.model.vertices.size(), SM::null_vertex());
  std::vector<std::vector<std::vector<V>>> on_edge(r.model.edges.size()); // [edge][chord]
  std::vector<std::vector<V>> at_sample(r.model.edges.size()); // [edge][j]: the end of chord j - 1
  std::size_t nodes = 0, quads = 0; // at most, before the shared nodes are merged
  for(const auto& x : r.faces) nodes += x.mesh.number_of_nodes(), quads += x.mesh.number_of_quads();
  sm.reserve(typename SM::size_type(nodes), typename SM::size_type(nodes + quads), typename SM::size_type(quads)); // edges: V + F - 1 a face
  for(std::size_t f = 0; f < r.faces.size(); ++f) {
    if(!r.left_out[f].empty()) continue;
    const auto& b = r.faces[f].boundary;
    const auto& mesh = r.faces[f].mesh;
    const auto& face = r.model.faces[f];
    std::vector<V> vertex(mesh.number_of_nodes(), SM::null_vertex());
    // Every boundary node: its loop, its place in it, the boundary edge it starts and its index there.
    const auto for_each_boundary_node = [&](auto visit) {
      for(std::size_t l = 0; l < b.number_of_loops(); ++l) {
        std::size_t s = 0;
        for(std::size_t e = b.loop_begin[l]; e < b.loop_begin[l + 1]; ++e)
          for(int j = 0; j < b.edges[e].intervals; ++j, ++s) visit(l, s, e, j);
      }
    };
    for_each_boundary_node([&](std::size_t l, std::size_t s, std::size_t e, int j) {
      const std::uint32_t node = mesh.boundary_loops[l][s];
      const Model_edge_of& m = edge_of[f][e];
      V* shared = nullptr;
      if(j == 0 && !b.vertices[e].is_virtual) {
        const std::size_t i = b.vertices[e].input_index, ring_edge = sampled[f].ring_edge[l][i], c = sampled[f].chord[l][i];
        const std::size_t edge = face.edge[l][ring_edge], chords = samples.chords[edge];
        if(c == 0) shared = &at_vertex[face.vertex[l][ring_edge]];
        else {
          at_sample[edge].resize(chords, SM::null_vertex());
          shared = &at_sample[edge][face.forward[l][ring_edge] ? c : chords - c];
        }
      } else if(j > 0 && m.whole) {
        on_edge[m.edge].resize(samples.chords[m.edge]);
        auto& inside = on_edge[m.edge][m.chord];
        inside.resize(std::size_t(b.edges[e].intervals), SM::null_vertex()); // the same count from every face
        shared = &inside[std::size_t(m.forward ? j : b.edges[e].intervals - j)];
      } else return; // on this face alone
      if(*shared == SM::null_vertex()) *shared = sm.add_vertex(Point_3(mesh.points[node].x(), mesh.points[node].y(), 0));
      vertex[node] = *shared;
    });
    for(std::size_t n = 0; n < vertex.size(); ++n)
      if(vertex[n] == SM::null_vertex()) vertex[n] = sm.add_vertex(Point_3(mesh.points[n].x(), mesh.points[n].y(), 0));
    for(const auto& q : mesh.quads) {
      const auto g = sm.add_face(vertex[q[0]], vertex[q[1]], vertex[q[2]], vertex[q[3]]);
      if(g == SM::null_face())
        throw Not_submappable("merging the faces' meshes: a quad of face " + std::to_string(f) +
                              " does not fit the quads of the faces before it (the model's mesh would not conform)");
      region[g] = face.region;
    }
    // Border edges on their model curves: node s to node s + 1 lies on the edge node s starts.
    for_each_boundary_node([&](std::size_t l, std::size_t s, std::size_t e, int) {
      const auto& loop = mesh.boundary_loops[l];
      const auto h = sm.halfedge(vertex[loop[s]], vertex[loop[(s + 1) % loop.size()]]);
      if(h != SM::null_halfedge()) curve[sm.edge(h)] = r.model.edges[edge_of[f][e].edge].curve;
    });
  }
  // The mesh conforms where the model's faces meet: no border edge on a curve two meshed faces share.
  std::vector<bool> shared_curve(r.model.number_of_curves, false);
  for(const auto& e : r.model.edges) shared_curve[e.curve] = shared_curve[e.curve] || is_shared(r, e);
  for(auto h : sm.halfedges())
    if(sm.is_border(h) && (curve[sm.edge(h)] == IO::no_curve || shared_curve[curve[sm.edge(h)]]))
      throw Not_submappable("merging the faces' meshes: curve " + std::to_string(curve[sm.edge(h)]) +
                            ", shared by two faces, has a node of one face that the other lacks");
}

} // namespace internal

namespace internal {

// The options of a model: not those that name a vertex of one face, or drop vertices.
inline void check_model_parameters(const Options& parameters)
{
  check_parameters(parameters);
  if(!parameters.fixed_vertex_types.empty() || !parameters.fixed_intervals.empty() || !parameters.marked_features.empty())
    throw Invalid_input("a model's faces are meshed with their own corners and the model's counts: fixed vertex types, "
                        "fixed intervals and marked features name a vertex of one face, and are not taken");
  if(parameters.composite_tolerance > 0)
    throw Invalid_input("composite smooth runs drop vertices face by face, which two faces that share an edge may not agree "
                        "on: not taken for a model");
}

// The stages of submap_model_2() after the planar model `r.model`: the faces alone, the one
// program, the faces at its counts, the merge. Faces are named "face F (REGION_WORD R)".
template <class MIPTraits, class K, class Point_3, class NamedParameters>
void mesh_planar_model(Submap_model_result_2<K>& r, Stage_timer& time, const char* region_word, CGAL::Surface_mesh<Point_3>& sm,
                       const NamedParameters& np, const Options& parameters)
{
  if(r.model.faces.empty()) throw Invalid_input("the model has no face to mesh");
  const auto name = [&](std::size_t f) { return "face " + std::to_string(f) + " (" + region_word + " " + std::to_string(r.model.faces[f].region) + ")"; };
  // Each face on a thread, under the model's deadline with a clock of its own (the late corner
  // attempts of submap_with_retries() count from the face's start): a face's mesh does not
  // depend on the faces before it or on the number of threads. A face that cannot be submapped
  // refuses the model or, with keep_going, is left out.
  const internal::Deadline& model_deadline = *internal::Deadline::current();
  const unsigned threads = internal::threads_to_use(parameters.number_of_threads);
  r.left_out.assign(r.model.faces.size(), std::string());
  const auto leave_out = [&](std::size_t f, const std::string& why) {
    if(!parameters.keep_going) throw Not_submappable(name(f) + ": " + why);
    r.left_out[f] = why;
    r.faces[f] = Submap_result_2<K>();
  };
  const auto for_each_face = [&](const std::vector<std::size_t>& faces, auto mesh_face) {
    internal::parallel_for(faces.size(), threads, [&](std::size_t k) {
      const std::size_t f = faces[k];
      const internal::Deadline_scope face_deadline(model_deadline);
      try {
        const double before = r.faces[f].work; // the earlier passes' over the face
        mesh_face(f);
        r.faces[f].work = before + internal::work_done();
      } catch(const Cancelled& e) {
        throw Cancelled(name(f) + ": " + e.what());
      } catch(const Time_limit_reached& e) {
        throw Time_limit_reached(name(f) + ": " + e.what());
      } catch(const Not_submappable& e) {
        leave_out(f, e.what());
      } catch(const Invalid_input& e) {
        throw Invalid_input(name(f) + ": " + e.what());
      }
    }, [] { internal::release_solver_thread<MIPTraits>(); });
  };
  const auto meshed_faces = [&] {
    std::vector<std::size_t> faces;
    for(std::size_t f = 0; f < r.left_out.size(); ++f)
      if(r.left_out[f].empty()) faces.push_back(f);
    return faces;
  };
  // The model's arcs sampled once, for both faces of each (a face's own sampling would depend on
  // its other arcs), once every face with arcs passed the size check.
  const bool has_arcs = std::any_of(r.model.faces.begin(), r.model.faces.end(), [](const auto& face) { return face.has_arcs; });
  for(std::size_t f = 0; f < r.model.faces.size(); ++f) {
    if(!r.model.faces[f].has_arcs) continue;
    try {
      internal::check_size_before_meshing(curve_polygon(r.model, f), parameters);
    } catch(const Invalid_input& e) {
      throw Invalid_input(name(f) + ": " + e.what());
    }
  }
  Model_arc_samples_2<K> samples;
  std::vector<Sampled_model_face_2<K>> sampled;
  const auto sample = [&](const std::vector<bool>& widen) {
    std::pair<Model_arc_samples_2<K>, std::vector<Sampled_model_face_2<K>>> out;
    out.first = sample_model_arcs(r.model, parameters.element_size, widen);
    for(std::size_t f = 0; f < r.model.faces.size(); ++f) out.second.push_back(sample_model_face(r.model, out.first, f));
    return out;
  };
  std::tie(samples, sampled) = has_arcs ? time("sample_arcs", [&] { return sample({}); }) : sample({});
  const auto mesh_alone = [&](std::size_t f, const Sampled_model_face_2<K>& face) {
    return r.model.faces[f].has_arcs ? internal::submap_sampled_model_face<MIPTraits>(face.sampled, parameters, np)
                                     : submap_2<MIPTraits>(r.model.faces[f].polygon, np);
  };
  r.faces.resize(r.model.faces.size());
  time("faces_alone", [&] { for_each_face(meshed_faces(), [&](std::size_t f) { r.faces[f] = mesh_alone(f, sampled[f]); }); });
  // Widened chords at the arcs' template corners, as a curved face alone tries them
  // (doc/models.md, "Arcs"): every arc that can be is widened in a second sampling and its faces
  // meshed again; the arcs of a group (which share a count) keep their widened chords where that
  // makes the worst quad along them, over their faces, better; and the faces with a widened arc
  // are meshed at that choice. If one of them fails, the uniform sampling stands.
  const auto widen_arc_corners = [&] {
    const auto with_widenable = [&](const std::vector<bool>& widen) {
      std::vector<std::size_t> faces;
      for(std::size_t f : meshed_faces())
        for(const auto& ring : r.model.faces[f].edge)
          if(std::any_of(ring.begin(), ring.end(), [&](std::size_t e) { return widen[e]; })) { faces.push_back(f); break; }
      return faces;
    };
    const auto try_meshing = [&](const std::vector<std::size_t>& faces, const std::vector<Sampled_model_face_2<K>>& at) {
      std::vector<std::optional<Submap_result_2<K>>> out(r.model.faces.size());
      internal::parallel_for(faces.size(), threads, [&](std::size_t k) {
        const internal::Deadline_scope face_deadline(model_deadline);
        try {
          out[faces[k]] = mesh_alone(faces[k], at[faces[k]]);
          out[faces[k]]->work = internal::work_done();
        } catch(const Submap_error&) { // this sampling does not mesh the face
        }
      }, [] { internal::release_solver_thread<MIPTraits>(); });
      return out;
    };
    // The worst quad along model edge `e` in face `f`'s mesh `m` of sampling `at`.
    const auto worst_along = [&](const Submap_result_2<K>& m, const Sampled_model_face_2<K>& at, std::size_t f, std::size_t e) {
      double worst = 1;
      const auto& face = r.model.faces[f];
      for(std::size_t l = 0; l < face.edge.size(); ++l)
        for(std::size_t i = 0; i < face.edge[l].size(); ++i) {
          if(face.edge[l][i] != e) continue;
          const auto& ring = at.ring_edge[l];
          const std::size_t first = std::size_t(std::find(ring.begin(), ring.end(), i) - ring.begin());
          const std::size_t last = (first + std::size_t(std::count(ring.begin(), ring.end(), i))) % ring.size();
          worst = std::min(worst, internal::worst_quad_along(m, Feature_mark{l, first, last}));
        }
      return worst;
    };
    const std::vector<bool>& widenable = samples.widenable;
    if(std::none_of(widenable.begin(), widenable.end(), [](bool w) { return w; })) return;
    auto [wide, wide_faces] = sample(widenable);
    const auto widened = try_meshing(with_widenable(widenable), wide_faces);
    // By group: arcs that share a count are widened together, so that they keep it.
    const std::size_t n = r.model.edges.size();
    std::vector<double> uniform(n, 1), wider(n, 1);
    std::vector<bool> meshed(n, true), chosen(n, false);
    for(std::size_t e = 0; e < n; ++e) {
      if(!widenable[e]) continue;
      const std::size_t g = samples.group[e];
      for(std::size_t f : r.model.edges[e].faces) {
        if(!r.left_out[f].empty()) continue;
        if(!widened[f]) { meshed[g] = false; continue; }
        uniform[g] = std::min(uniform[g], worst_along(r.faces[f], sampled[f], f, e));
        wider[g] = std::min(wider[g], worst_along(*widened[f], wide_faces[f], f, e));
      }
    }
    for(std::size_t e = 0; e < n; ++e) {
      const std::size_t g = samples.group[e];
      chosen[e] = widenable[e] && meshed[g] && wider[g] > uniform[g];
    }
    const std::vector<std::size_t> redo = with_widenable(chosen);
    if(redo.empty()) return;
    auto mixed = chosen == widenable ? std::make_pair(wide, wide_faces) : sample(chosen);
    const auto meshes = chosen == widenable ? widened : try_meshing(redo, mixed.second);
    if(std::any_of(redo.begin(), redo.end(), [&](std::size_t f) { return !meshes[f]; })) return;
    std::tie(samples, sampled) = std::move(mixed);
    for(std::size_t f : redo) r.faces[f] = *meshes[f];
  };
  if(has_arcs) time("arc_corners", widen_arc_corners);
  // The counts each face's mesh was made at: its own, until it is meshed at the model's; and
  // its own program's report, which the model's replaces.
  std::vector<std::vector<int>> mesh_counts(r.faces.size());
  std::vector<Interval_assignment_report> alone(r.faces.size());
  for(std::size_t f : meshed_faces()) {
    for(const auto& e : r.faces[f].boundary.edges) mesh_counts[f].push_back(e.intervals);
    alone[f] = r.faces[f].intervals;
  }
  const auto traits = internal::geom_traits<K>(np);
  std::vector<std::vector<internal::Model_edge_of>> edge_of(r.faces.size());
  // One program over the faces in the mesh. A face left out at the model's counts (keep_going)
  // changes what its neighbours share, so the program is solved again without it; the rounds'
  // times add up.
  std::vector<std::pair<std::string, double>> rounds;
  internal::Stage_timer round_time(rounds);
  for(std::vector<std::size_t> faces = meshed_faces();; faces = meshed_faces()) {
    if(faces.empty()) throw Not_submappable("every face of the model was left out; " + name(0) + ": " + r.left_out[0]);
    // One variable per model edge that is all of a boundary edge; an input edge that a virtual
    // vertex splits keeps its own counts, and may not be shared.
    internal::Interval_system<K> system;
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> variable_of_edge; // (edge, chord)
    bool refused = false;
    for(std::size_t k = 0; k < faces.size(); ++k) {
      const std::size_t f = faces[k];
      auto& b = r.faces[f].boundary;
      edge_of[f] = internal::model_edges_of(b, r.model.faces[f], sampled[f], samples);
      system.faces.push_back(&b);
      system.constraints.emplace_back();
      system.estimate.emplace_back();
      system.variable.emplace_back(b.edges.size());
      system.one_interval.emplace_back();
      for(std::size_t e = 0; e < b.edges.size(); ++e) {
        const auto& m = edge_of[f][e];
        const auto& widened = samples.widened[m.edge];
        if(m.whole && std::find(widened.begin(), widened.end(), m.chord) != widened.end()) system.one_interval.back().push_back(e);
        if(!m.whole && internal::is_shared(r, r.model.edges[m.edge])) {
          leave_out(f, "it puts a virtual vertex on an edge it shares with another face, from " +
                         internal::point_text(r.model.vertices[r.model.edges[m.edge].source]) + "; split that edge at the corner, or mesh the faces apart");
          refused = true;
        }
        const auto [it, added] = m.whole ? variable_of_edge.emplace(std::make_pair(m.edge, m.chord), system.edge_of.size())
                                         : std::make_pair(variable_of_edge.end(), true);
        if(added) system.edge_of.emplace_back(k, e);
        system.variable[k][e] = m.whole ? it->second : system.edge_of.size() - 1;
      }
    }
    if(refused) continue;
    // A bound on the model's deviation: a face alone whose program needed no embedding
    // constraint had the least deviation of any counts that match its sides, and the model's
    // counts must match them too.
    system.lower_bound = 0.0;
    for(std::size_t f : faces)
      if(alone[f].status == Interval_status::OPTIMAL && alone[f].embedding_constraints == 0 && alone[f].refinement == 1)
        system.lower_bound = std::max(*system.lower_bound, alone[f].max_relative_deviation);
    const auto system_name = [&](std::size_t k) { return name(faces[k]); };
    r.intervals = round_time("model_intervals", [&] {
      return internal::assign_model_intervals<MIPTraits>(system, parameters, traits, system_name, threads);
    });
    round_time("faces_at_counts", [&] {
      for_each_face(faces, [&](std::size_t f) {
        auto& face = r.faces[f];
        // A refinement of the face's own counts is not one of the model's.
        face.warnings.erase(std::remove_if(face.warnings.begin(), face.warnings.end(), [](const std::string& w) {
                              return w.rfind("the fill at the assigned interval counts folded", 0) == 0;
                            }), face.warnings.end());
        const bool same_counts = std::equal(mesh_counts[f].begin(), mesh_counts[f].end(), face.boundary.edges.begin(), face.boundary.edges.end(),
                                            [](int n, const Boundary_edge_2& e) { return n == e.intervals; });
        if(!same_counts) { // else its mesh, which passed the self-check, is the one at these counts
          std::vector<std::pair<std::string, double>> seconds;
          internal::check_size_before_fill(face.boundary, parameters);
          internal::mesh_at_counts(face, parameters, seconds);
          face.seconds.insert(face.seconds.end(), seconds.begin(), seconds.end());
          for(std::size_t e = 0; e < face.boundary.edges.size(); ++e) mesh_counts[f][e] = face.boundary.edges[e].intervals;
          if(!face.check.valid())
            throw Not_submappable("the structured mesh at the model's interval counts failed the self-check (" + face.check.failures() + ")");
        }
        face.intervals = r.intervals;
      });
    });
    if(meshed_faces().size() == faces.size()) break;
  }
  for(const char* stage : {"model_intervals", "faces_at_counts"}) {
    double seconds = 0;
    for(const auto& [s, t] : rounds) seconds += s == stage ? t : 0;
    r.seconds.emplace_back(stage, seconds);
  }
  time("merge", [&] { internal::merge_face_meshes(r, sampled, samples, edge_of, sm); });
  r.curve_intervals.assign(r.model.number_of_curves, 0);
  r.curve_length.assign(r.model.number_of_curves, 0);
  const auto curve = sm.template property_map<typename CGAL::Surface_mesh<Point_3>::Edge_index, std::size_t>("e:curve").first;
  for(auto e : sm.edges())
    if(curve[e] != IO::no_curve) ++r.curve_intervals[curve[e]];
  for(const auto& e : r.model.edges)
    r.curve_length[e.curve] += e.is_arc ? e.radius * std::abs(e.sweep)
                                        : std::sqrt(CGAL::to_double(CGAL::squared_distance(r.model.vertices[e.source], r.model.vertices[e.target])));
}

} // namespace internal

/// \ingroup PkgSubmap2Ref
/// Meshes a model, the faces of `polygons` (polygons with holes, or `Curve_polygon_2` faces with
/// circular arcs) that share edges, into one conforming structured quad mesh `sm`, as
/// doc/models.md describes: the planar model of the faces (`build_planar_model()`); its arcs
/// sampled once (`sample_model_arcs()`), the same nodes for both faces of an arc; each face's
/// corners by its own stages 1 to 3 (templates and retries included, as `submap_2()` finds
/// them); one interval program over all faces, in which an edge (or a chord of an arc) two faces
/// share has one count; each face filled, smoothed and checked at those counts; and the faces'
/// meshes merged, one vertex per node on a shared edge.
/// `sm` gets the face map `"f:region"` (`std::size_t`, the input polygon of each quad) and the
/// edge map `"e:curve"` (`std::size_t`: the model curve of each edge on one, `IO::no_curve`
/// elsewhere), which `IO::write_MSH()` writes as physical groups.
///
/// \submap_named_parameters{element_size epsilon classifier embedding use_feature_templates feature_templates do_smooth number_of_iterations smoothing_tolerance max_embedding_rounds corner_attempts time_limit progress memory_limit keep_going number_of_threads geom_traits}
/// \throws Invalid_input for a bad polygon, overlapping polygons, or a parameter that names a
///         vertex of a single face (fixed types and intervals, marked features) or drops
///         vertices (`composite_tolerance`); Not_submappable naming the face that cannot be
///         meshed, or a virtual vertex that one face puts on an edge it shares. With
///         `keep_going`, such a face is left out of `sm` instead, its reason in
///         `Submap_model_result_2::left_out`, and its neighbours meshed without it (the edges
///         they shared with it are then on the border); Not_submappable only if every face is
///         left out, or for the program over the faces that are left.
template <class MIPTraits = CGAL::Submap_2::GLPK_mixed_integer_program_traits<>, class PolygonRange, class Point_3,
          class NamedParameters = parameters::Default_named_parameters>
Submap_model_result_2<internal::Range_kernel<PolygonRange>> submap_model_2(const PolygonRange& polygons, CGAL::Surface_mesh<Point_3>& sm,
                                                                           const NamedParameters& np = parameters::default_values())
{
  using K = internal::Range_kernel<PolygonRange>;
  const internal::Options parameters = internal::options(np);
  internal::check_model_parameters(parameters);
  const internal::Deadline_scope deadline(parameters.time_limit, parameters.progress);
  Submap_model_result_2<K> r;
  std::size_t index = 0;
  for(const auto& p : polygons) { // each a valid face, before the arrangement takes its rings
    try {
      std::vector<std::string> warnings;
      if constexpr(std::is_same_v<internal::Range_face<PolygonRange>, Curve_polygon_2<K>>) {
        if(p.has_arcs()) validate_curve_polygon(p);
        else validate_polygon(polygon_with_holes(p), warnings, np); // as a polygon is, by the same messages
      } else validate_polygon(p, warnings, np);
    } catch(const Invalid_input& e) {
      throw Invalid_input("polygon " + std::to_string(index) + ": " + e.what());
    }
    ++index;
  }
  internal::Stage_timer time(r.seconds);
  r.model = time("planar_model", [&] { return build_planar_model<K>(polygons); });
  internal::mesh_planar_model<MIPTraits>(r, time, "polygon", sm, np, parameters);
  internal::check_cancelled();
  return r;
}

/// \ingroup PkgSubmap2Ref
/// Meshes the faces of `arrangement`, a `CGAL::Arrangement_2` of segments or of circle segments
/// (`CGAL::Arr_circle_segment_traits_2`), that `region` maps to a region (`no_region`: a hole
/// of the model, not meshed) into one conforming mesh `sm`, as the overload on polygons does
/// from the arrangement on (`build_planar_model()`).
/// `"f:region"` is then each quad's region from `region`, and faces are named in errors as
/// "face F (region R)".
/// \tparam RegionMap a `ReadablePropertyMap` from `Arrangement_2<Traits, Dcel>::Face_const_handle`
///         to `std::size_t`
/// \tparam K the kernel of the faces' polygons, whose doubles the arrangement's points are
///         rounded to
///
/// \submap_named_parameters{element_size epsilon classifier embedding use_feature_templates feature_templates do_smooth number_of_iterations smoothing_tolerance max_embedding_rounds corner_attempts time_limit progress memory_limit keep_going number_of_threads geom_traits}
/// \throws Invalid_input for a straight face that is not a valid polygon with holes (an edge
///         with the face on both sides, say), and as the overload on polygons does;
///         Not_submappable as it does, and for a face with arcs whose sampled polygon is not
///         valid (as for a curved face whose chords cross).
template <class MIPTraits = CGAL::Submap_2::GLPK_mixed_integer_program_traits<>, class K = CGAL::Exact_predicates_inexact_constructions_kernel,
          class Traits, class Dcel, class RegionMap, class Point_3, class NamedParameters = parameters::Default_named_parameters>
Submap_model_result_2<K> submap_model_2(const CGAL::Arrangement_2<Traits, Dcel>& arrangement, const RegionMap& region,
                                        CGAL::Surface_mesh<Point_3>& sm, const NamedParameters& np = parameters::default_values())
{
  const internal::Options parameters = internal::options(np);
  internal::check_model_parameters(parameters);
  const internal::Deadline_scope deadline(parameters.time_limit, parameters.progress);
  Submap_model_result_2<K> r;
  internal::Stage_timer time(r.seconds);
  r.model = time("planar_model", [&] { return build_planar_model<K>(arrangement, region); });
  for(std::size_t f = 0; f < r.model.faces.size(); ++f) {
    if(r.model.faces[f].has_arcs) continue; // its sampled polygon is validated when it is meshed
    try {
      std::vector<std::string> warnings;
      validate_polygon(r.model.faces[f].polygon, warnings, np);
    } catch(const Invalid_input& e) {
      throw Invalid_input("face " + std::to_string(f) + " (region " + std::to_string(r.model.faces[f].region) + "): " + e.what());
    }
  }
  internal::mesh_planar_model<MIPTraits>(r, time, "region", sm, np, parameters);
  internal::check_cancelled();
  return r;
}


} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_SUBMAP_MODEL_2_H
