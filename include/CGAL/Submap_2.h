// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: structured quad meshing of planar faces by submapping. Umbrella header and the
// one-call entry point that runs the stages in order.
#ifndef CGAL_SUBMAP_2_H
#define CGAL_SUBMAP_2_H

#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/Submap_parameters.h>
#include <CGAL/Submap_2/Submap_traits_2.h>
#include <CGAL/Submap_2/Vertex_type.h>

#include <CGAL/Submap_2/curve_polygon_from_circle_segments.h>
#include <CGAL/Submap_2/validate_curve_polygon.h>
#include <CGAL/Submap_2/sample_arcs.h>
#include <CGAL/Submap_2/validate_polygon.h>
#include <CGAL/Submap_2/classify_vertices.h>
#include <CGAL/Submap_2/match_features.h>
#include <CGAL/Submap_2/assign_corners.h>
#include <CGAL/Submap_2/parameterize_sides.h>
#include <CGAL/Submap_2/assign_intervals.h>
#include <CGAL/Submap_2/discretize_boundary.h>
#include <CGAL/Submap_2/fill_interior.h>
#include <CGAL/Submap_2/untangle_mesh.h>
#include <CGAL/Submap_2/smooth_mesh.h>
#include <CGAL/Submap_2/measure_quality.h>
#include <CGAL/Submap_2/check_mesh.h>
#include <CGAL/Submap_2/build_surface_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/GLPK_mixed_integer_program_traits.h>

#include <chrono>
#include <optional>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// Everything the pipeline produced and measured.
template <class K>
struct Submap_result_2
{
  Submap_boundary_2<K> boundary;
  std::vector<Feature_2> features;
  std::size_t number_of_sides = 0;
  Quad_mesh_2<K> mesh;
  Corner_assignment_report corners;
  Interval_assignment_report intervals;
  Untangling_report untangling;
  Smoothing_report smoothing;
  Quality_report quality;
  Mesh_check check;
  std::vector<std::string> warnings;
  /// Curved input, per arc (in ring order): the angle spanned by the chords at its template
  /// corners, 0 for uniform sampling.
  std::vector<double> arc_corner_spans_deg;
  /// Wall time of every stage, in pipeline order, in seconds.
  std::vector<std::pair<std::string, double>> seconds;

  double meshing_seconds() const
  {
    double total = 0;
    for(const auto& s : seconds) total += s.second;
    return total;
  }
};

namespace internal {

class Stage_timer
{
public:
  explicit Stage_timer(std::vector<std::pair<std::string, double>>& out) : m_out(out) {}
  template <class F>
  auto operator()(const char* stage, F&& f)
  {
    const auto start = std::chrono::steady_clock::now();
    struct Record {
      Stage_timer* t; const char* s; std::chrono::steady_clock::time_point start;
      ~Record() { t->m_out.emplace_back(s, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()); }
    } record{this, stage, start};
    return f();
  }
private:
  std::vector<std::pair<std::string, double>>& m_out;
};

inline void check_parameters(const Submap_parameters& p)
{
  if(!std::isfinite(p.size) || p.size <= 0)
    throw Invalid_input("the element size must be a finite positive number, got " + std::to_string(p.size));
  if(!std::isfinite(p.eps_deg) || p.eps_deg < 0 || p.eps_deg >= 90)
    throw Invalid_input("eps must be in [0, 90) degrees, got " + std::to_string(p.eps_deg));
  if(p.smoothing_iterations < 0)
    throw Invalid_input("the number of smoothing iterations must not be negative");
  if(p.corner_attempts < 1)
    throw Invalid_input("the number of corner attempts must be at least 1, got " + std::to_string(p.corner_attempts));
}

// Curved faces: the chord angle at widened template corners.
constexpr double widened_corner_span_deg = 30;

// The worst scaled Jacobian of the quads that touch the vertices of an arc (a marked chain).
template <class K>
double worst_quad_along(const Submap_result_2<K>& r, const Feature_mark& arc)
{
  const std::size_t first = arc.first, last = arc.last;
  const auto on_arc = [&](long v) {
    if(v < 0 || r.boundary.vertices[v].loop != arc.loop) return false;
    const std::size_t i = r.boundary.vertices[v].input_index;
    return first == last || (first < last ? i >= first && i <= last : i >= first || i <= last);
  };
  double worst = 1;
  for(std::size_t q = 0; q < r.mesh.number_of_quads(); ++q) {
    bool touches = false;
    for(std::uint32_t n : r.mesh.quads[q]) touches |= on_arc(r.mesh.boundary_vertex[n]);
    if(!touches) continue;
    std::array<double, 4> x, y;
    quad_coordinates(r.mesh, q, x, y);
    worst = std::min(worst, scaled_jacobian(x, y));
  }
  return worst;
}

inline const char* ordinal_suffix(int n) { return n % 100 / 10 == 1 ? "th" : n % 10 == 1 ? "st" : n % 10 == 2 ? "nd" : n % 10 == 3 ? "rd" : "th"; }

// Stages 3 to 7, from the classified boundary and its features in `r`. Throws Not_submappable
// if any stage fails or the mesh fails the self-check.
template <class MIPTraits, class K>
void submap_from_corners(Submap_result_2<K>& r, const Submap_parameters& parameters,
                         const std::vector<Corner_assignment>& excluded)
{
  Stage_timer time(r.seconds);
  r.corners = time("assign_corners", [&] { return assign_corners<MIPTraits>(r.boundary, parameters, excluded); });
  for(auto& f : r.features) // round loops run around the O-grid, with no corners
    if(f.whole_loop && r.boundary.is_periodic_loop(f.loop)) f.virtual_vertices.clear();
  r.number_of_sides = time("parameterize_sides", [&] { return parameterize_sides(r.boundary); });
  r.intervals = time("assign_intervals", [&] { return assign_intervals<MIPTraits>(r.boundary, parameters); });
  const auto nodes = time("discretize", [&] { return discretize_boundary(r.boundary); });
  r.mesh = time("fill", [&] { return fill_interior(nodes, r.boundary.period); });
  r.untangling = time("untangle", [&] { return untangle_mesh(r.mesh); });
  if(parameters.smooth) r.smoothing = time("smooth", [&] { return smooth_mesh(r.mesh, parameters); });
  r.quality = time("measure_quality", [&] { return measure_quality(r.mesh); });
  r.check = time("check", [&] { return check_mesh(r.mesh, r.boundary); });
  if(!r.check.valid())
    throw Not_submappable("the structured mesh failed the self-check (" + r.check.failures() +
                          "); the corner and interval assignment admit no valid mesh with this fill");
}

// Stages 1 to 7 from the validated boundary in `r`, with the retries of the corner assignment.
template <class MIPTraits, class K>
Submap_result_2<K> submap_validated(Submap_result_2<K> r, const Submap_parameters& parameters)
{
  Stage_timer time(r.seconds);
  // Refuse sizes that would make an unreasonably large mesh before any work is done.
  const double estimate = r.boundary.signed_area() / (parameters.size * parameters.size);
  if(estimate > 2e8)
    throw Invalid_input("the element size " + std::to_string(parameters.size) + " would give about " +
                        std::to_string(static_cast<long long>(estimate)) + " quads; the limit is 2e8");
  time("classify", [&] { classify_vertices(r.boundary, parameters); });
  r.features = time("match_features", [&] { return match_features(r.boundary, parameters, r.warnings); });
  // The corner objective does not see the later stages: when the best assignment does not mesh
  // (no embedding of the intervals, a fold the untangler cannot undo, an O-grid whose loops
  // cannot share one period), it is excluded and the next best is tried.
  std::vector<Corner_assignment> failed;
  std::string first_error;
  for(int attempt = 1;; ++attempt) {
    Submap_result_2<K> t = r;
    try {
      submap_from_corners<MIPTraits>(t, parameters, failed);
      if(!failed.empty())
        t.warnings.push_back("the best corner assignment did not mesh (" + first_error + "); meshed with the " +
                             std::to_string(attempt) + ordinal_suffix(attempt) + " best (" +
                             (t.boundary.number_of_holes() > 0 ? t.corners.embedding + ", " : std::string()) + "beta " +
                             std::to_string(t.corners.max_deviation_deg) + " deg)");
      return t;
    } catch(const Not_submappable& e) {
      if(failed.empty()) first_error = e.what();
      const bool corners_failed = t.corners.status == "not run"; // nothing was assigned to exclude
      if(corners_failed || attempt >= parameters.corner_attempts) {
        if(attempt == 1) throw;
        const int others = corners_failed ? attempt - 2 : attempt - 1; // tried after the best
        throw Not_submappable(first_error + " (" +
                              (others > 0 ? "the next " + std::to_string(others) + " best corner assignments did not mesh either" : "") +
                              (others > 0 && corners_failed ? ", and " : "") +
                              (corners_failed ? "no other corner assignment is admissible" : "") + ")");
      }
      failed.push_back(corner_assignment_of(t.boundary));
    }
  }
}

} // namespace internal

/// \ingroup PkgSubmap2Ref
/// Meshes a polygon with holes by submapping: validate, classify the vertices, match feature
/// templates, assign corners
/// (MIP), parameterize the sides, assign intervals (MIP), discretize the boundary, fill,
/// smooth, measure and check. The returned mesh has passed `check_mesh()`. If the best corner
/// assignment does not mesh (a later stage refuses it), the next best is tried, up to
/// `parameters.corner_attempts` in all, with a warning; an O-grid that cannot be built thus
/// gives way to a logical hole.
///
/// \tparam MIPTraits a model of `MixedIntegerProgramTraits`; GLPK by default.
/// \throws Invalid_input for a bad polygon or bad parameters, Not_submappable for a valid
///         polygon that cannot be submapped (the message says why). Never returns a mesh that
///         failed the self-check.
template <class MIPTraits = CGAL::GLPK_mixed_integer_program_traits<double>, class K, class Container>
Submap_result_2<K> submap_2(const CGAL::Polygon_with_holes_2<K, Container>& polygon,
                            const Submap_parameters& parameters = Submap_parameters())
{
  internal::check_parameters(parameters);
  Submap_result_2<K> r;
  {
    internal::Stage_timer time(r.seconds);
    r.boundary = time("validate", [&] { return validate_polygon(polygon, r.warnings); });
  }
  return internal::submap_validated<MIPTraits>(std::move(r), parameters);
}

/// \ingroup PkgSubmap2Ref
/// Same for a polygon without holes.
template <class MIPTraits = CGAL::GLPK_mixed_integer_program_traits<double>, class K, class Container>
Submap_result_2<K> submap_2(const CGAL::Polygon_2<K, Container>& polygon,
                            const Submap_parameters& parameters = Submap_parameters())
{
  return submap_2<MIPTraits>(CGAL::Polygon_with_holes_2<K, Container>(polygon), parameters);
}

/// \ingroup PkgSubmap2Ref
/// Same for a face bounded by segments and circular arcs (from `IO::read_curve_polygon_WKT_text()`):
/// the true curves are checked by `validate_curve_polygon()`, the arcs are sampled by
/// `sample_arcs()`, each arc is a marked feature, and every boundary node lies on its circle
/// (to rounding).
/// \throws Invalid_input for a bad face (named on its curves), Not_submappable also when the
///         chords of the sampled arcs would cross at this size although the arcs do not.
template <class MIPTraits = CGAL::GLPK_mixed_integer_program_traits<double>, class K>
Submap_result_2<K> submap_2(const Curve_polygon_2<K>& face, const Submap_parameters& parameters = Submap_parameters())
{
  internal::check_parameters(parameters);
  validate_curve_polygon(face);
  // Two treatments per arc, measured: uniform sampling, or the chords at its template corners
  // widened. Both are meshed; each arc takes the one whose quads along it are better, and the
  // mixed choice is meshed too; the best worst quad of the three wins (doc/pipeline.md).
  std::optional<Submap_error> first_error;
  const auto attempt = [&](const Sampled_curve_polygon_2<K>& sampled,
                           const std::vector<double>& spans) -> std::optional<Submap_result_2<K>> {
    const bool uniform = std::none_of(spans.begin(), spans.end(), [](double d) { return d > 0; });
    Submap_result_2<K> validated;
    try {
      internal::Stage_timer time(validated.seconds);
      validated.boundary = time("validate", [&] { return validate_polygon(sampled.polygon, validated.warnings); });
    } catch(const Invalid_input& e) {
      if(!uniform) return std::nullopt; // widened chords that cross: that treatment is out
      throw Not_submappable("at element size " + std::to_string(parameters.size) +
                            " the chords that sample the arcs do not bound a valid polygon (" + e.what() +
                            "); a smaller size follows the arcs more closely");
    }
    Submap_parameters p = parameters;
    p.marked_features.insert(p.marked_features.end(), sampled.arcs.begin(), sampled.arcs.end());
    p.fixed_intervals.insert(sampled.chord_intervals.begin(), sampled.chord_intervals.end());
    try {
      auto r = internal::submap_validated<MIPTraits>(std::move(validated), p);
      r.arc_corner_spans_deg = spans;
      return r;
    } catch(const Invalid_input&) {
      throw;
    } catch(const Submap_error& e) {
      if(!first_error) first_error = e;
      return std::nullopt;
    }
  };
  const Sampled_curve_polygon_2<K> plain = sample_arcs(face, parameters.size);
  const std::size_t arcs = plain.arcs.size();
  auto best = attempt(plain, std::vector<double>(arcs, 0.0));
  const std::vector<double> all(arcs, internal::widened_corner_span_deg);
  const Sampled_curve_polygon_2<K> wide = sample_arcs(face, parameters.size, all);
  if(std::any_of(wide.widened.begin(), wide.widened.end(), [](bool w) { return w; })) {
    auto widened = attempt(wide, all);
    if(best && widened) {
      std::vector<double> mixed(arcs, 0.0);
      for(std::size_t a = 0; a < arcs; ++a)
        if(wide.widened[a] && internal::worst_quad_along(*widened, wide.arcs[a]) > internal::worst_quad_along(*best, plain.arcs[a]))
          mixed[a] = internal::widened_corner_span_deg;
      if(mixed != all && std::any_of(mixed.begin(), mixed.end(), [](double d) { return d > 0; })) {
        auto r = attempt(sample_arcs(face, parameters.size, mixed), mixed);
        if(r && r->quality.min > best->quality.min && r->quality.min >= widened->quality.min) best = std::move(r);
      }
    }
    if(widened && (!best || widened->quality.min > best->quality.min)) best = std::move(widened);
  }
  if(!best) throw Not_submappable(first_error->what());
  return *best;
}

/// \ingroup PkgSubmap2Ref
/// Same for a face of CGAL's Boolean set operations over circle segments
/// (`CGAL::Gps_circle_segment_traits_2<GpsKernel>::Polygon_with_holes_2`), converted by
/// `curve_polygon_from_circle_segments()`. The mesh is built in `K`, whose points hold the
/// one-root coordinates of the arcs' end points rounded to `double`.
template <class MIPTraits = CGAL::GLPK_mixed_integer_program_traits<double>,
          class K = CGAL::Exact_predicates_inexact_constructions_kernel, class ArrTraits>
Submap_result_2<K> submap_2(const CGAL::General_polygon_with_holes_2<CGAL::General_polygon_2<ArrTraits>>& face,
                            const Submap_parameters& parameters = Submap_parameters())
{
  return submap_2<MIPTraits>(curve_polygon_from_circle_segments<K>(face), parameters);
}

/// \ingroup PkgSubmap2Ref
/// Convenience: meshes `polygon` straight into a `Surface_mesh` (see `build_surface_mesh()`
/// for its property maps) and returns the rest of the result.
template <class MIPTraits = CGAL::GLPK_mixed_integer_program_traits<double>, class Polygon, class Point_3>
auto submap_2(const Polygon& polygon, CGAL::Surface_mesh<Point_3>& sm,
              const Submap_parameters& parameters = Submap_parameters())
{
  auto r = submap_2<MIPTraits>(polygon, parameters);
  build_surface_mesh(r.mesh, r.boundary, sm);
  return r;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_H
