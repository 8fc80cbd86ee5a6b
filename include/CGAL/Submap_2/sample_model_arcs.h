// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 model stage 0b: every arc of a model sampled once, so that the two faces that share
// it have the same boundary nodes on it, and each face with arcs as the sampled polygon the
// pipeline meshes.
#ifndef CGAL_SUBMAP_2_SAMPLE_MODEL_ARCS_H
#define CGAL_SUBMAP_2_SAMPLE_MODEL_ARCS_H

#include <CGAL/Submap_2/Curve_polygon_2.h>
#include <CGAL/Submap_2/Feature_2.h>
#include <CGAL/Submap_2/Planar_model_2.h>
#include <CGAL/Submap_2/internal/resolution.h>
#include <CGAL/Submap_2/sample_arcs.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// The samples of a model's arcs at one element size.
template <class K>
struct Model_arc_samples_2
{
  std::vector<std::size_t> chords;                    ///< per model edge: its chords (1 for a segment)
  std::vector<std::vector<typename K::Point_2>> inner; ///< per model edge: the points between its chords, from source to target
  /// per model edge: the arcs given one count (concentric sides of a ring, through the faces
  /// that have them) share a group, the index of one of them
  std::vector<std::size_t> group;
  std::vector<bool> widenable; ///< per model edge: an arc whose chords at its template corners can be widened
  /// per model edge: its widened chords (by index from the source), each fixed to one interval
  std::vector<std::vector<std::size_t>> widened;
};

/// \ingroup PkgSubmap2Ref
/// A face of a model as the pipeline meshes it: its arcs replaced by the model's samples, and,
/// for each vertex of the sampled rings, where the chord that starts there lies in the model.
template <class K>
struct Sampled_model_face_2
{
  Sampled_curve_polygon_2<K> sampled; ///< the face with its arcs sampled, each run of arcs on one circle a marked feature
  /// [ring][i]: the edge of the face's ring (an index into `Planar_model_2::Face::edge[ring]`)
  /// that the chord from sampled vertex `i` to `i + 1` is part of
  std::vector<std::vector<std::size_t>> ring_edge;
  std::vector<std::vector<std::size_t>> chord; ///< [ring][i]: which of that edge's chords it is, counted the way the ring runs
};

namespace internal {

template <class K>
Arc_geometry arc_geometry(const Planar_model_2<K>& model, const typename Planar_model_2<K>::Edge& e)
{
  const auto& s = model.vertices[e.source];
  Arc_geometry g;
  g.cx = e.center_x;
  g.cy = e.center_y;
  g.r = e.radius;
  g.a0 = std::atan2(CGAL::to_double(s.y()) - g.cy, CGAL::to_double(s.x()) - g.cx);
  g.sweep = e.sweep;
  g.corners = std::max(1, static_cast<int>(std::lround(std::abs(g.sweep) / (CGAL_PI / 2))));
  return g;
}

// Whether two arc edges lie on one circle (to rounding).
template <class Edge>
bool same_circle(const Edge& x, const Edge& y)
{
  const double scale = std::max(x.radius, y.radius);
  return std::hypot(x.center_x - y.center_x, x.center_y - y.center_y) <= relative_tie * scale &&
         std::abs(x.radius - y.radius) <= relative_tie * scale;
}

// Whether edges i and i + 1 of a face's ring continue one arc: arcs of one circle, turning the
// same way as the ring runs.
template <class K>
bool continues_arc(const Planar_model_2<K>& model, const typename Planar_model_2<K>::Face& face, std::size_t ring, std::size_t i)
{
  const std::size_t j = (i + 1) % face.edge[ring].size();
  const auto& a = model.edges[face.edge[ring][i]];
  const auto& b = model.edges[face.edge[ring][j]];
  if(!a.is_arc || !b.is_arc) return false;
  const bool a_left = (a.sweep > 0) == face.forward[ring][i], b_left = (b.sweep > 0) == face.forward[ring][j];
  return a_left == b_left && same_circle(a, b);
}

// A ring whose edges are all arcs of one circle.
template <class K>
bool is_circle_ring(const Planar_model_2<K>& model, const typename Planar_model_2<K>::Face& face, std::size_t ring)
{
  for(std::size_t i = 0; i < face.edge[ring].size(); ++i)
    if(!continues_arc(model, face, ring, i)) return false;
  return true;
}

} // namespace internal

/// \ingroup PkgSubmap2Ref
/// A face of the model as a curved face: its edges, each arc with the point halfway along it as
/// its `through` point. Its rings run as the face's do (outer counterclockwise, holes clockwise).
template <class K>
Curve_polygon_2<K> curve_polygon(const Planar_model_2<K>& model, std::size_t f)
{
  const auto& face = model.faces[f];
  Curve_polygon_2<K> out;
  for(std::size_t l = 0; l < face.edge.size(); ++l) {
    Curve_ring_2<K> ring;
    for(std::size_t i = 0; i < face.edge[l].size(); ++i) {
      const auto& e = model.edges[face.edge[l][i]];
      const bool forward = face.forward[l][i];
      Curve_segment_2<K> s;
      s.source = model.vertices[forward ? e.source : e.target];
      s.target = model.vertices[forward ? e.target : e.source];
      s.is_arc = e.is_arc;
      if(e.is_arc) s.through = internal::arc_point<K>(internal::arc_geometry(model, e), 0.5);
      ring.push_back(s);
    }
    out.rings.push_back(ring);
  }
  return out;
}

/// \ingroup PkgSubmap2Stages
/// Samples the arcs of `model` for the element size `size`, as `sample_arcs()` samples those of
/// one face: each arc edge by its own radius and sweep (its chords a multiple of twice its
/// template corners), and the arcs that a face's map would join node to node (concentric arcs
/// of equal sweep, and in a face whose outer ring is a circle the arcs of equal sweep of its
/// circle rings) the largest count among them, through every face that has them. Points are
/// placed by arc length from the edge's source, so both faces of an arc get the same doubles.
/// An edge that `widen` names (if it is widenable) gets the chords at its template corners
/// widened, as `sample_arcs()` widens an arc's.
/// \pre every face with arcs passed the size check (`submap_model_2()` makes it first)
template <class K>
Model_arc_samples_2<K> sample_model_arcs(const Planar_model_2<K>& model, double size, const std::vector<bool>& widen = {})
{
  const std::size_t n = model.edges.size();
  Model_arc_samples_2<K> out;
  out.chords.assign(n, 1);
  out.inner.resize(n);
  std::vector<internal::Arc_geometry> g(n);
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const auto root = [&](std::size_t x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for(std::size_t e = 0; e < n; ++e)
    if(model.edges[e].is_arc) {
      g[e] = internal::arc_geometry(model, model.edges[e]);
      out.chords[e] = std::size_t(internal::arc_chords(g[e], size));
    }
  for(const auto& face : model.faces) {
    if(!face.has_arcs) continue;
    std::vector<std::pair<std::size_t, bool>> arcs; // edge, on a circle ring
    std::vector<bool> circle(face.edge.size());
    for(std::size_t l = 0; l < face.edge.size(); ++l) circle[l] = internal::is_circle_ring(model, face, l);
    for(std::size_t l = 0; l < face.edge.size(); ++l)
      for(std::size_t e : face.edge[l])
        if(model.edges[e].is_arc) arcs.emplace_back(e, circle[l]);
    for(std::size_t a = 0; a < arcs.size(); ++a)
      for(std::size_t b = a + 1; b < arcs.size(); ++b) {
        const auto& x = g[arcs[a].first];
        const auto& y = g[arcs[b].first];
        const bool circles = circle[0] && arcs[a].second && arcs[b].second && std::abs(std::abs(x.sweep) - std::abs(y.sweep)) <= internal::relative_tie;
        if(circles || internal::concentric_equal_sweep(x, y)) parent[root(arcs[a].first)] = root(arcs[b].first);
      }
  }
  std::vector<std::size_t> most(n, 1);
  for(std::size_t e = 0; e < n; ++e) most[root(e)] = std::max(most[root(e)], out.chords[e]);
  // A group's arcs widen their corner chords by the same angle, the least any of them takes, so
  // that they keep one count.
  std::vector<double> span(n, internal::widened_corner_span_deg);
  for(std::size_t e = 0; e < n; ++e) {
    out.group.push_back(root(e));
    if(model.edges[e].is_arc) span[root(e)] = std::min(span[root(e)], internal::widest_corner_span(g[e], size) * 180 / CGAL_PI);
  }
  out.widenable.assign(n, false);
  out.widened.resize(n);
  for(std::size_t e = 0; e < n; ++e) {
    if(!model.edges[e].is_arc) continue;
    std::vector<std::size_t> wide;
    const std::vector<double> uniform = internal::arc_fractions(g[e], int(most[root(e)]), size, 0.0, wide);
    const std::vector<double> widened = internal::arc_fractions(g[e], int(most[root(e)]), size, span[root(e)], wide);
    out.widenable[e] = !wide.empty();
    if(!(out.widenable[e] && e < widen.size() && widen[e])) wide.clear();
    const auto& t = wide.empty() ? uniform : widened;
    out.widened[e] = wide;
    out.chords[e] = t.size() + 1;
    for(double f : t) out.inner[e].push_back(internal::arc_point<K>(g[e], f));
  }
  return out;
}

/// \ingroup PkgSubmap2Stages
/// Face `f` of `model` with its arcs replaced by `samples`: the polygon the pipeline meshes,
/// each chord's circle, each widened chord fixed to one interval, and each run of arcs on one
/// circle (a whole ring, or from where the circle starts to where it ends) marked as one
/// feature, as `sample_arcs()` marks one arc.
/// A straight face gets its own polygon.
template <class K>
Sampled_model_face_2<K> sample_model_face(const Planar_model_2<K>& model, const Model_arc_samples_2<K>& samples, std::size_t f)
{
  const auto& face = model.faces[f];
  Sampled_model_face_2<K> out;
  auto& sampled = out.sampled;
  for(std::size_t l = 0; l < face.edge.size(); ++l) {
    CGAL::Polygon_2<K> polygon;
    std::vector<std::size_t> start(face.edge[l].size()); // the sampled index of each ring vertex
    std::vector<std::size_t> ring_edge, chord;
    for(std::size_t i = 0; i < face.edge[l].size(); ++i) {
      const std::size_t e = face.edge[l][i];
      const bool forward = face.forward[l][i];
      start[i] = polygon.size();
      const std::size_t chords = samples.chords[e];
      for(std::size_t c = 0; c < chords; ++c) {
        polygon.push_back(c == 0 ? model.vertices[face.vertex[l][i]] : samples.inner[e][forward ? c - 1 : chords - 1 - c]);
        ring_edge.push_back(i);
        chord.push_back(c);
      }
      if(!model.edges[e].is_arc) continue;
      for(std::size_t c : samples.widened[e]) sampled.chord_intervals[{l, start[i] + (forward ? c : chords - 1 - c)}] = 1;
      const auto& m = model.edges[e];
      sampled.chords.push_back({l, start[i], chords});
      sampled.circles.push_back({l, m.center_x, m.center_y, m.radius});
      sampled.widened.push_back(!samples.widened[e].empty());
    }
    // The runs of arcs: each from an edge that does not continue the one before it.
    const std::size_t m = face.edge[l].size();
    if(internal::is_circle_ring(model, face, l)) sampled.arcs.push_back({l, 0, 0});
    else
      for(std::size_t i = 0; i < m; ++i) {
        if(!model.edges[face.edge[l][i]].is_arc || internal::continues_arc(model, face, l, (i + m - 1) % m)) continue;
        std::size_t last = i;
        while(internal::continues_arc(model, face, l, last)) last = (last + 1) % m;
        sampled.arcs.push_back({l, start[i], (start[last] + samples.chords[face.edge[l][last]]) % polygon.size()});
      }
    if(l == 0) sampled.polygon = CGAL::Polygon_with_holes_2<K>(polygon);
    else sampled.polygon.add_hole(polygon);
    out.ring_edge.push_back(std::move(ring_edge));
    out.chord.push_back(std::move(chord));
  }
  return out;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_SAMPLE_MODEL_ARCS_H
