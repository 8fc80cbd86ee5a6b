// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 2: feature templates. Fillets, rounds and chamfers are recognised on the
// polyline boundary, then treated: the types of their vertices are restricted, and the vertices
// where the paper's templates put virtual vertices become the corners of the map.
#ifndef CGAL_SUBMAP_2_MATCH_FEATURES_H
#define CGAL_SUBMAP_2_MATCH_FEATURES_H

#include <CGAL/Submap_2/Feature_2.h>
#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/Submap_traits_2.h>
#include <CGAL/Submap_2/internal/resolution.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

template <class K>
double turning_deg(const Submap_boundary_2<K>& b, std::size_t v) { return 180.0 - b.vertices[v].angle_deg; }

template <class K>
std::array<double, 2> xy(const Submap_boundary_2<K>& b, std::size_t v)
{
  return {{CGAL::to_double(b.vertices[v].point.x()), CGAL::to_double(b.vertices[v].point.y())}};
}

// Circle through the first, middle and last vertex of a chain; false if they are collinear.
template <class K, class Traits>
bool fit_circle(const Submap_boundary_2<K>& b, const std::vector<std::size_t>& chain, std::array<double, 2>& c, double& r,
                const Traits& traits)
{
  const std::size_t mid = chain.size() / 2;
  if(traits.collinear_2_object()(b.vertices[chain.front()].point, b.vertices[chain[mid]].point, b.vertices[chain.back()].point)) return false;
  const auto p = xy(b, chain.front()), q = xy(b, chain[mid]), s = xy(b, chain.back());
  const double ax = q[0] - p[0], ay = q[1] - p[1], bx = s[0] - p[0], by = s[1] - p[1];
  const double d = 2 * (ax * by - ay * bx);
  const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
  c = {{p[0] + (by * a2 - ay * b2) / d, p[1] + (ax * b2 - bx * a2) / d}};
  r = std::hypot(p[0] - c[0], p[1] - c[1]);
  return std::isfinite(r) && r > 0;
}

template <class K, class Traits>
void describe_chain(const Submap_boundary_2<K>& b, Feature_2& f, const Traits& traits)
{
  f.turning_deg = 0;
  for(std::size_t v : f.chain) f.turning_deg += turning_deg(b, v);
  f.corners = std::max(1, static_cast<int>(std::lround(std::abs(f.turning_deg) / 90.0)));
  if(f.kind != Feature_kind::CHAMFER && f.kind != Feature_kind::RING) f.kind = f.turning_deg > 0 ? Feature_kind::ROUND : Feature_kind::FILLET;
  if(f.chain.size() >= 3) fit_circle(b, f.chain, f.center, f.radius, traits);
}

// A marked chain on a circle (as `sample_arcs()` makes them) may end at corners, where the
// boundary turns by more than the arc: its turning is then the arc's own, the signed angle it
// sweeps about the centre. Chains off their circle keep the turning of their vertices.
template <class K>
void use_sweep_of_marked_arc(const Submap_boundary_2<K>& b, Feature_2& f)
{
  if(f.chain.size() < 3 || !(f.radius > 0)) return;
  double sweep = 0;
  const std::size_t m = f.chain.size();
  for(std::size_t i = 0; i < m; ++i) {
    const auto p = xy(b, f.chain[i]);
    if(std::abs(std::hypot(p[0] - f.center[0], p[1] - f.center[1]) - f.radius) > 1e-3 * f.radius) return;
    if(i + 1 == m && !f.whole_loop) break;
    const auto q = xy(b, f.chain[(i + 1) % m]);
    const double ux = p[0] - f.center[0], uy = p[1] - f.center[1], vx = q[0] - f.center[0], vy = q[1] - f.center[1];
    sweep += std::atan2(ux * vy - uy * vx, ux * vx + uy * vy) * 180.0 / CGAL_PI;
  }
  f.turning_deg = sweep;
  f.corners = std::max(1, static_cast<int>(std::lround(std::abs(sweep) / 90.0)));
  f.kind = sweep > 0 ? Feature_kind::ROUND : Feature_kind::FILLET;
}

// Calls f(i, j) for every i < j from `first` on whose features lie on one loop, i then j in
// increasing order within each loop. Only such pairs can be a ring's two sides, and a face with
// many holes has a feature on each: all pairs were quadratic in the holes.
template <class F>
void for_each_pair_on_one_loop(const std::vector<Feature_2>& out, std::size_t first, F f)
{
  std::vector<std::size_t> order(out.size() - std::min(first, out.size()));
  std::iota(order.begin(), order.end(), first);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return out[a].loop < out[b].loop; });
  for(std::size_t a = 0; a < order.size(); ++a)
    for(std::size_t c = a + 1; c < order.size() && out[order[c]].loop == out[order[a]].loop; ++c) f(order[a], order[c]);
}

// Concentric arcs of one loop, one convex and one concave, are the two sides of a ring: no
// virtual vertices (Fig. 7). Among out[first...], centres within `tolerance` of the radius.
inline void pair_concentric_arcs(std::vector<Feature_2>& out, std::size_t first, double tolerance)
{
  for_each_pair_on_one_loop(out, first, [&](std::size_t i, std::size_t j) {
    if(out[i].kind != out[j].kind && out[i].kind != Feature_kind::CHAMFER && out[j].kind != Feature_kind::CHAMFER &&
       out[i].radius > 0 && out[j].radius > 0 &&
       std::hypot(out[i].center[0] - out[j].center[0], out[i].center[1] - out[j].center[1]) <=
         tolerance * std::max(out[i].radius, out[j].radius))
      out[i].kind = out[j].kind = Feature_kind::RING;
  });
}

} // namespace internal

/// \ingroup PkgSubmap2Ref
/// Polyline arcs: runs of consecutive vertices that turn the same way by at most
/// `max_vertex_turning_deg` each, grown while they stay on the circle through the run's first,
/// middle and last vertex to within `circle_tolerance` times its radius (so a straight edge
/// between two arcs ends the first), and turning in all to within
/// `quarter_tolerance_deg` of 90 or `turning_tolerance_deg` of 180, 270 or (a whole loop) 360
/// degrees. At least 3 vertices.
/// A convex and a concave arc of one loop whose centres agree to within `circle_tolerance`
/// times the radius are a concentric ring. All tolerances are relative: to the radius, or angles.
/// \cgalModels `SubmapFeatureTemplate_2`
struct Arc_template
{
  double max_vertex_turning_deg = 46; ///< a little over 45: two segments per quarter still make an arc
  double circle_tolerance = 1e-3;     ///< distance from the circle, relative to the radius
  double quarter_tolerance_deg = 20;  ///< a quarter turns 70 to 110 degrees: a 60-degree arc is no feature
  double turning_tolerance_deg = 35;  ///< half and three quarters: the corpus's Fig. 10 knob spans 240 degrees

  /// Appends the arcs and rings of `b` to `out` (`SubmapFeatureTemplate_2`).
  template <class K, class Traits>
  void detect(const Submap_boundary_2<K>& b, std::vector<Feature_2>& out, const Traits& traits) const
  {
    const std::size_t first_found = out.size();
    for(std::size_t l = 0; l < b.number_of_loops(); ++l) {
      const std::size_t first = b.loop_begin[l], n = b.loop_begin[l + 1] - first;
      const auto at = [&](std::size_t k) { return first + k % n; };
      const auto sign = [&](std::size_t k) {
        const double t = internal::turning_deg(b, at(k));
        return (t == 0 || std::abs(t) > max_vertex_turning_deg) ? 0 : (t > 0 ? 1 : -1);
      };
      std::vector<std::size_t> all;
      for(std::size_t k = 0; k < n; ++k) all.push_back(at(k));
      if(sign(0) != 0 && on_one_circle(b, all, traits)) { // a whole circle
        Feature_2 f;
        f.loop = l;
        f.whole_loop = true;
        f.chain = all;
        consider(b, f, out, traits);
        continue;
      }
      // Start where an arc cannot continue: after a corner, a change of turning, or a straight
      // edge between two arcs (where the circle through the last points breaks).
      std::size_t start = 0;
      while(start < n && sign(start) != 0 && sign(start) == sign(start + n - 1) &&
            on_one_circle(b, {at(start + n - 3), at(start + n - 2), at(start + n - 1), at(start)}, traits))
        ++start;
      // Grow arcs greedily along runs of same-turning vertices: extend while every vertex
      // stays on the circle through the arc's first, middle and last vertex.
      for(std::size_t k = 0; k < n;) {
        const int s = sign(start + k);
        if(s == 0) { ++k; continue; }
        Feature_2 f;
        f.loop = l;
        f.chain.push_back(at(start + k++));
        while(k < n && sign(start + k) == s) {
          f.chain.push_back(at(start + k));
          if(f.chain.size() > 3 && !on_one_circle(b, f.chain, traits)) { f.chain.pop_back(); break; }
          ++k;
        }
        consider(b, f, out, traits);
      }
    }
    internal::pair_concentric_arcs(out, first_found, circle_tolerance);
  }

private:
  template <class K, class Traits>
  bool on_one_circle(const Submap_boundary_2<K>& b, const std::vector<std::size_t>& chain, const Traits& traits) const
  {
    std::array<double, 2> c;
    double r;
    if(!internal::fit_circle(b, chain, c, r, traits)) return false;
    for(std::size_t v : chain) {
      const auto p = internal::xy(b, v);
      if(std::abs(std::hypot(p[0] - c[0], p[1] - c[1]) - r) > circle_tolerance * r) return false;
    }
    return true;
  }

  template <class K, class Traits>
  void consider(const Submap_boundary_2<K>& b, Feature_2& f, std::vector<Feature_2>& out, const Traits& traits) const
  {
    if(f.chain.size() < 3 || !on_one_circle(b, f.chain, traits)) return;
    internal::describe_chain(b, f, traits);
    const double turning = std::abs(f.turning_deg);
    const long k = std::lround(turning / 90.0);
    if(k < 1 || std::abs(turning - 90.0 * k) > (k == 1 ? quarter_tolerance_deg : turning_tolerance_deg)) return;
    if(f.whole_loop && f.corners != 4) return;
    f.source = "arc template";
    out.push_back(f);
  }
};

/// \ingroup PkgSubmap2Ref
/// Chamfers: an edge whose two vertices turn the same way by 30 to 60 degrees each, 90 in all
/// to within `corner_tolerance_deg`, and that is at most `max_relative_length` times as long as
/// either neighbouring edge.
/// \cgalModels `SubmapFeatureTemplate_2`
struct Chamfer_template
{
  double corner_tolerance_deg = 20; ///< how far from 90 degrees the two vertices may turn in all
  double max_relative_length = 0.5; ///< the chamfer's length over the shorter neighbouring edge's

  /// Appends the chamfers of `b` to `out` (`SubmapFeatureTemplate_2`).
  template <class K, class Traits>
  void detect(const Submap_boundary_2<K>& b, std::vector<Feature_2>& out, const Traits& traits) const
  {
    const auto length = [&](std::size_t v) {
      return std::sqrt(CGAL::to_double(traits.compute_squared_distance_2_object()(b.vertices[v].point, b.vertices[b.next(v)].point)));
    };
    for(std::size_t v = 0; v < b.vertices.size(); ++v) {
      const std::size_t w = b.next(v);
      const double tv = internal::turning_deg(b, v), tw = internal::turning_deg(b, w);
      const auto in_range = [](double t) { return std::abs(t) >= 30 && std::abs(t) <= 60; };
      if(!in_range(tv) || !in_range(tw) || tv * tw <= 0 || std::abs(std::abs(tv + tw) - 90) > corner_tolerance_deg) continue;
      if(length(v) > max_relative_length * std::min(length(b.prev(v)), length(w))) continue;
      Feature_2 f;
      f.kind = Feature_kind::CHAMFER;
      f.source = "chamfer template";
      f.loop = b.loop_of(v);
      f.chain = {v, w};
      internal::describe_chain(b, f, traits);
      out.push_back(f);
    }
  }
};

/// \ingroup PkgSubmap2Ref
/// Smooth runs that are no circle: maximal runs of consecutive vertices that turn the same way by
/// at most `max_vertex_turning_deg` each, and by at least `min_turning_deg` in all (an ellipse,
/// a spline or a font's round stroke end flattened into a polyline). Treated as a round or a
/// fillet whose k = round(|T| / 90) template corners go where the run's turning reaches
/// (2j-1)/(2k) of it. Vertices already in a feature of `out` (a circular arc) are left to it.
/// \cgalModels `SubmapFeatureTemplate_2`
struct Smooth_run_template
{
  double max_vertex_turning_deg = 35; ///< the most one vertex of a run may turn
  double min_turning_deg = 70; ///< as the arc template's quarter: a 60-degree bend is no feature

  /// Appends the smooth runs of `b` that no arc took to `out` (`SubmapFeatureTemplate_2`).
  template <class K, class Traits>
  void detect(const Submap_boundary_2<K>& b, std::vector<Feature_2>& out, const Traits& traits) const
  {
    const std::size_t first_found = out.size();
    std::vector<std::uint8_t> taken(b.vertices.size(), 0);
    for(const Feature_2& f : out)
      for(std::size_t v : f.chain) taken[v] = 1;
    for(std::size_t l = 0; l < b.number_of_loops(); ++l) {
      const std::size_t first = b.loop_begin[l], n = b.loop_begin[l + 1] - first;
      const auto at = [&](std::size_t k) { return first + k % n; };
      const auto sign = [&](std::size_t k) {
        const double t = internal::turning_deg(b, at(k));
        return (taken[at(k)] || t == 0 || std::abs(t) > max_vertex_turning_deg) ? 0 : (t > 0 ? 1 : -1);
      };
      std::size_t start = 0; // a vertex that begins a run
      while(start < n && sign(start) != 0 && sign(start) == sign(start + n - 1)) ++start;
      if(start == n) { // the whole loop turns smoothly one way
        if(sign(0) == 0) continue;
        Feature_2 f;
        f.loop = l;
        f.whole_loop = true;
        for(std::size_t k = 0; k < n; ++k) f.chain.push_back(at(k));
        consider(b, f, out, traits);
        continue;
      }
      for(std::size_t k = 0; k < n;) {
        const int s = sign(start + k);
        if(s == 0) { ++k; continue; }
        Feature_2 f;
        f.loop = l;
        while(k < n && sign(start + k) == s) f.chain.push_back(at(start + k++));
        consider(b, f, out, traits);
      }
    }
    pair_parallel_runs(b, out, first_found, traits);
  }

private:
  // A convex and a concave run of one loop that turn as much (to `ring_turning_tolerance_deg`)
  // and lie side by side, each end near the other's opposite end and the middles near, as the
  // two sides of a bent stroke do (a C, the bowl of a J): the two sides of a ring, meshed as a
  // strip with no template corners (the paper's Fig. 7 for curves that are no circles).
  template <class K, class Traits>
  void pair_parallel_runs(const Submap_boundary_2<K>& b, std::vector<Feature_2>& out, std::size_t first, const Traits& traits) const
  {
    const auto distance = [&](std::size_t u, std::size_t v) {
      return std::sqrt(CGAL::to_double(traits.compute_squared_distance_2_object()(b.vertices[u].point, b.vertices[v].point)));
    };
    const auto length = [&](const Feature_2& f) {
      double total = 0;
      for(std::size_t j = 0; j + 1 < f.chain.size(); ++j) total += distance(f.chain[j], f.chain[j + 1]);
      return total;
    };
    internal::for_each_pair_on_one_loop(out, first, [&](std::size_t i, std::size_t j) {
      Feature_2& a = out[i];
      Feature_2& c = out[j];
      if(a.whole_loop || c.whole_loop || a.kind == c.kind || a.kind == Feature_kind::RING || c.kind == Feature_kind::RING ||
         std::abs(std::abs(a.turning_deg) - std::abs(c.turning_deg)) > ring_turning_tolerance_deg)
        return;
      const double near = 0.25 * std::min(length(a), length(c));
      if(distance(a.chain.front(), c.chain.back()) <= near && distance(a.chain.back(), c.chain.front()) <= near &&
         distance(a.chain[a.chain.size() / 2], c.chain[c.chain.size() / 2]) <= near)
        a.kind = c.kind = Feature_kind::RING;
    });
  }

public:
  /// A convex and a concave run that turn as much to within this, side by side, are a bent stroke.
  double ring_turning_tolerance_deg = 30;

private:
  template <class K, class Traits>
  void consider(const Submap_boundary_2<K>& b, Feature_2& f, std::vector<Feature_2>& out, const Traits& traits) const
  {
    if(f.chain.size() < 3) return;
    internal::describe_chain(b, f, traits);
    if(std::abs(f.turning_deg) < min_turning_deg || (f.whole_loop && f.corners != 4)) return;
    f.radius = 0; // no circle
    f.placed_by_turning = true;
    f.source = "smooth run template";
    out.push_back(f);
  }
};

/// \ingroup PkgSubmap2Stages
/// The treatment of a feature, by its kind (user-fixed vertices keep their types):
/// - a concentric ring's arcs get no virtual vertex: their inner vertices are SIDE, and the
///   corners of the map are where the arcs meet the radial edges (Fig. 7);
/// - an arc turning by T gets k = round(|T| / 90) virtual vertices at arc-length fractions
///   (2j-1)/(2k) of the chain: 1/2 for a quarter, 1/4 and 3/4 for a half, 1/6, 1/2, 5/6 for
///   three quarters, eighths for a whole circle. On a polyline each goes to the nearest chain
///   vertex: a new vertex in the middle of a straight segment would be a corner at 180 degrees,
///   a degenerate quad. Those vertices see the angle 180 - T/k (90 for a round: END; 270 for a
///   fillet: CORNER), with the admissible types of Eqs. 6-8 for it; the other chain vertices are
///   SIDE, but for an end whose angle-based type is not SIDE (an arc meeting its neighbour edge
///   at a corner, as true arcs may), which keeps its classification. The corner program still
///   decides: the templates only restrict it.
/// - a chamfer keeps its two vertices and their angles, each restricted to END or SIDE (CORNER
///   or SIDE where the chamfer cuts a reflex corner): an END
///   in the middle of a straight chamfer (the paper's Fig. 5e) would again be a 180-degree corner.
///   Its angle-based types (for the angle-only classifier) are END at the sharper vertex, SIDE
///   at the other.
/// \returns false, changing nothing, if the chain has fewer vertices than the treatment needs.
template <class K>
bool apply_feature(Submap_boundary_2<K>& b, Feature_2& f, std::size_t index)
{
  if(f.kind == Feature_kind::RING) {
    for(std::size_t v : f.chain) {
      auto& x = b.vertices[v];
      x.feature = static_cast<long>(index);
      if(x.user_fixed || v == f.chain.front() || v == f.chain.back()) continue; // the ends meet the radial edges
      x.effective_angle_deg = 180.0;
      x.angle_type = x.min_type = x.max_type = 0;
    }
    return true;
  }
  if(f.kind == Feature_kind::CHAMFER) {
    // For the angle-only classifier, which decides nothing, the sharper vertex is the END (the
    // CORNER of a concave chamfer).
    const bool concave = f.turning_deg < 0;
    const auto bend = [&](std::size_t i) { return std::abs(180.0 - b.vertices[f.chain[i]].angle_deg); };
    const std::size_t sharper = bend(1) > bend(0) ? 1 : 0;
    for(std::size_t i = 0; i < f.chain.size(); ++i) {
      auto& x = b.vertices[f.chain[i]];
      x.feature = static_cast<long>(index);
      if(x.user_fixed) continue;
      x.min_type = concave ? std::max(x.min_type, -1) : 0;
      x.max_type = concave ? 0 : std::min(x.max_type, 1);
      x.angle_type = i == sharper ? (concave ? -1 : 1) : 0;
    }
    return true;
  }
  // The position of each chain vertex: arc length along the chain, or, for a run placed by
  // turning, the turning before it plus half its own.
  const std::size_t m = f.chain.size();
  std::vector<double> s(m + (f.whole_loop ? 1 : 0), 0.0);
  for(std::size_t j = 1; j < s.size(); ++j) {
    if(f.placed_by_turning) {
      s[j] = s[j - 1] + 0.5 * std::abs(internal::turning_deg(b, f.chain[j - 1]) + internal::turning_deg(b, f.chain[j % m]));
      continue;
    }
    const auto p = internal::xy(b, f.chain[j - 1]), q = internal::xy(b, f.chain[j % m]);
    s[j] = s[j - 1] + std::hypot(q[0] - p[0], q[1] - p[1]);
  }
  const double total = s.back();
  std::vector<std::size_t> picked;
  for(int j = 1; j <= f.corners; ++j) {
    const double target = (2.0 * j - 1) / (2.0 * f.corners) * total;
    // The nearest chain vertex; of two as near (to rounding), on an arc the one nearer its
    // middle, so that a symmetric arc gets symmetric corners, and on a whole loop the first, so
    // that the corners stay evenly spaced.
    const double tie = internal::relative_tie * total;
    std::size_t best = 0;
    for(std::size_t i = 1; i < m; ++i) {
      const double d = std::abs(s[i] - target), e = std::abs(s[best] - target);
      const double dm = std::abs(s[i] - total / 2), em = std::abs(s[best] - total / 2);
      if(d < e - tie || (!f.whole_loop && d <= e + tie && dm < em - tie)) best = i;
    }
    if((!f.whole_loop && (best == 0 || best + 1 == m)) || std::find(picked.begin(), picked.end(), best) != picked.end())
      return false;
    picked.push_back(best);
  }
  f.virtual_vertices.clear();
  const double corner_angle = 180.0 - f.turning_deg / f.corners;
  double inner_turning = 0; // the most an inner vertex of the chain turns
  for(std::size_t i = 1; i + 1 < m; ++i) inner_turning = std::max(inner_turning, std::abs(internal::turning_deg(b, f.chain[i])));
  for(std::size_t i = 0; i < m; ++i) {
    auto& x = b.vertices[f.chain[i]];
    x.feature = static_cast<long>(index);
    const bool corner = std::find(picked.begin(), picked.end(), i) != picked.end();
    if(corner) f.virtual_vertices.push_back(f.chain[i]);
    x.template_corner = corner;
    x.on_round_loop = f.whole_loop;
    // An end where the arc meets its neighbour edge at a corner (not tangentially, as a fillet
    // does) keeps its own classification: one whose angle-based type is not SIDE, or that
    // turns by more than the arc's own vertices do (an arched top on a wall, at 140 degrees).
    const bool corner_end = !f.whole_loop && !corner && (i == 0 || i + 1 == m) &&
                            (x.angle_type != 0 || std::abs(internal::turning_deg(b, f.chain[i])) > inner_turning + 10);
    if(x.user_fixed || corner_end) continue;
    x.effective_angle_deg = corner ? corner_angle : 180.0;
    x.angle_type = corner ? (f.turning_deg > 0 ? 1 : -1) : 0;
    x.min_type = corner ? -2 : 0;
    x.max_type = corner ? (corner_angle >= 180 ? 0 : 1) : 0;
  }
  return true;
}

namespace internal {

using Built_in_templates = std::tuple<Arc_template, Chamfer_template, Smooth_run_template>;

// `feature_templates`, or the built-in ones.
template <class NamedParameters>
auto feature_templates(const NamedParameters& np)
{
  return typed_parameter<Built_in_templates>(np, internal_np::feature_templates);
}

template <class K, class Traits, class... Templates>
std::vector<Feature_2> match_features(Submap_boundary_2<K>& b, const Options& parameters, std::vector<std::string>& warnings,
                                      const std::tuple<Templates...>& templates, const Traits& traits)
{
  CGAL_precondition(b.has_consistent_loops());
  std::vector<Feature_2> found;
  for(const auto& mark : parameters.marked_features) {
    const auto find = [&](std::size_t index) {
      for(std::size_t v = 0; v < b.vertices.size(); ++v)
        if(b.vertices[v].loop == mark.loop && b.vertices[v].input_index == index && !b.vertices[v].is_virtual) return v;
      throw Invalid_input("marked feature: ring " + std::to_string(mark.loop) + " has no vertex " + std::to_string(index));
    };
    Feature_2 f;
    f.source = "user";
    f.loop = mark.loop;
    // Marks walk the ring forward as given; validation reverses a ring that was given the
    // other way round, and then the chain runs from the last vertex to the first.
    std::size_t first = find(mark.first), last = find(mark.last);
    if(b.loop_reversed(mark.loop)) std::swap(first, last);
    f.whole_loop = first == last; // a mark from a vertex to itself: the whole ring
    for(std::size_t v = first;; v = b.next(v)) {
      f.chain.push_back(v);
      if(b.next(v) == (f.whole_loop ? first : b.next(last))) break;
    }
    internal::describe_chain(b, f, traits);
    internal::use_sweep_of_marked_arc(b, f);
    found.push_back(f);
  }
  internal::pair_concentric_arcs(found, 0, Arc_template().circle_tolerance); // marked rings too
  if(parameters.use_feature_templates) std::apply([&](const auto&... t) { (t.detect(b, found, traits), ...); }, templates);
  std::vector<Feature_2> applied;
  // Which kind of feature took a vertex (1: a template's, 2: a mark's), and whether as one of
  // its inner vertices.
  std::vector<std::uint8_t> taken(b.vertices.size(), 0), inside(b.vertices.size(), 0);
  for(auto& f : found) {
    // Features may share an end vertex (two arcs that meet, a slot's quarter arcs); they may
    // not share more.
    const auto inner = [&](std::size_t v) { return f.whole_loop || (v != f.chain.front() && v != f.chain.back()); };
    const bool overlaps = std::any_of(f.chain.begin(), f.chain.end(), [&](std::size_t v) { return inside[v] || (taken[v] && inner(v)); });
    const bool under_mark = std::all_of(f.chain.begin(), f.chain.end(), [&](std::size_t v) { return taken[v] == 2; });
    if(overlaps && under_mark) continue; // a template finding what the user marked: the mark wins
    const std::string name = std::string(feature_kind_name(f.kind)) + " (" + f.source + ") at vertices " +
                             std::to_string(b.vertices[f.chain.front()].input_index) + "-" +
                             std::to_string(b.vertices[f.chain.back()].input_index) + " of ring " + std::to_string(f.loop);
    if(overlaps) { warnings.push_back(name + " overlaps an earlier feature; ignored"); continue; }
    if(!apply_feature(b, f, applied.size())) {
      warnings.push_back(name + " has too few vertices for its " + std::to_string(f.corners) + " template corner(s); ignored");
      continue;
    }
    for(std::size_t v : f.chain) {
      taken[v] = f.source == "user" ? 2 : 1;
      inside[v] = inner(v);
    }
    applied.push_back(f);
  }
  return applied;
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Stage 2: finds the features (the marks of `marked_features` first, then, if
/// `use_feature_templates`, those of the `feature_templates`), drops any that overlaps an
/// earlier one, and applies each. Returns the applied features; `warnings` says which were
/// dropped and why.
///
/// \submap_named_parameters{marked_features use_feature_templates feature_templates geom_traits}
/// \throws Invalid_input if a mark names a vertex that does not exist.
template <class K, class NamedParameters = parameters::Default_named_parameters>
std::vector<Feature_2> match_features(Submap_boundary_2<K>& b, std::vector<std::string>& warnings,
                                      const NamedParameters& np = parameters::default_values())
{
  return internal::match_features(b, internal::options(np), warnings, internal::feature_templates(np), internal::geom_traits<K>(np));
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_MATCH_FEATURES_H
