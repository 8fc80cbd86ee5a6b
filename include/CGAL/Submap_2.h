// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: structured quad meshing of planar faces by submapping. Umbrella header and the
// one-call entry point that runs the stages in order.
#ifndef CGAL_SUBMAP_2_H
#define CGAL_SUBMAP_2_H

#include <CGAL/Submap_2/Curve_polygon_2.h>
#include <CGAL/Submap_2/GLPK_mixed_integer_program_traits.h>
#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/Named_function_parameters.h>
#include <CGAL/Submap_2/Submap_traits_2.h>
#include <CGAL/Submap_2/Vertex_type.h>

#include <CGAL/Submap_2/curve_polygon_from_circle_segments.h>
#include <CGAL/Submap_2/validate_curve_polygon.h>
#include <CGAL/Submap_2/sample_arcs.h>
#include <CGAL/Submap_2/validate_polygon.h>
#include <CGAL/Submap_2/composite_smooth_runs.h>
#include <CGAL/Submap_2/classify_vertices.h>
#include <CGAL/Submap_2/match_features.h>
#include <CGAL/Submap_2/place_virtual_vertices.h>
#include <CGAL/Submap_2/assign_corners.h>
#include <CGAL/Submap_2/parameterize_sides.h>
#include <CGAL/Submap_2/assign_intervals.h>
#include <CGAL/Submap_2/discretize_boundary.h>
#include <CGAL/Submap_2/fill_interior.h>
#include <CGAL/Submap_2/untangle_mesh.h>
#include <CGAL/Submap_2/smooth_mesh.h>
#include <CGAL/Submap_2/measure_quality.h>
#include <CGAL/Submap_2/check_mesh.h>
#include <CGAL/Submap_2/build_face_graph.h>
#include <CGAL/Submap_2/internal/deadline.h>
#include <CGAL/Submap_2/internal/limits.h>
#include <CGAL/Submap_2/internal/local_frame.h>
#include <CGAL/Submap_2/internal/memory_budget.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <climits>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// Everything the pipeline produced and measured.
template <class K>
struct Submap_result_2
{
  Submap_boundary_2<K> boundary;       ///< the classified boundary, with types, directions and intervals
  std::vector<Feature_2> features;     ///< what the feature templates and the user's marks found
  std::size_t number_of_sides = 0;     ///< logical sides of all loops (`parameterize_sides()`)
  Quad_mesh_2<K> mesh;                 ///< the structured mesh, which passed `check_mesh()`
  Corner_assignment_report corners;    ///< stage 3
  Interval_assignment_report intervals; ///< stage 4b
  Untangling_report untangling;        ///< stage 5b
  Smoothing_report smoothing;          ///< stage 5c
  Quality_report quality;              ///< stage 6
  Mesh_check check;                    ///< stage 7
  std::vector<std::string> warnings;   ///< what was done that the user may not expect, in order
  /// Whether built-in feature templates placed the mesh's corners (see `submap_2()`).
  bool templates_used = false;
  /// Curved input, per arc (in ring order): the angle spanned by the chords at its template
  /// corners, 0 for uniform sampling.
  std::vector<double> arc_corner_spans_deg;
  /// With the `composite_tolerance` named parameter, when the composite face's mesh was kept: the
  /// input vertices that are no mesh nodes, sorted, and the largest distance of one from the
  /// mesh's boundary.
  std::vector<Loop_index> composite_dropped;
  double composite_deviation = 0; ///< the largest distance of a dropped vertex from the mesh's boundary
  /// Wall time of every stage, in pipeline order, in seconds.
  std::vector<std::pair<std::string, double>> seconds;
  /// The run's work in reference seconds: its MIP solver iterations and subproblems, Newton
  /// steps, filled nodes and smoothing sweeps, each weighted by its time on the development
  /// machine. Unlike `seconds` it is the same on every run and under any load; the package's
  /// own budgets are counted in it (doc/pipeline.md, "Robustness"). A model's face: the work of
  /// the passes over it (alone, at the model's counts).
  double work = 0;

  /// The sum of `seconds`: the time of the meshing, without reading and writing.
  double meshing_seconds() const
  {
    double total = 0;
    for(const auto& s : seconds) total += s.second;
    return total;
  }
};

namespace internal {

// Times each stage into `out`, and reports its start and its end to the run's progress callback.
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
    report_progress(stage, 0);
    if constexpr(std::is_void_v<decltype(f())>) {
      f();
      report_progress(stage, 1);
    } else {
      auto result = f();
      report_progress(stage, 1);
      return result;
    }
  }
private:
  std::vector<std::pair<std::string, double>>& m_out;
};

inline void check_parameters(const Options& p)
{
  if(!std::isfinite(p.element_size) || p.element_size <= 0)
    throw Invalid_input("the element size must be a finite positive number, got " + std::to_string(p.element_size));
  if(!std::isfinite(p.epsilon) || p.epsilon < 0 || p.epsilon >= 90)
    throw Invalid_input("epsilon must be in [0, 90) degrees, got " + std::to_string(p.epsilon));
  if(p.number_of_iterations < 0)
    throw Invalid_input("the number of smoothing iterations must not be negative");
  if(p.corner_attempts < 1)
    throw Invalid_input("the number of corner attempts must be at least 1, got " + std::to_string(p.corner_attempts));
  if(!(p.time_limit > 0))
    throw Invalid_input("the time limit must be a positive number of seconds, got " + shortest_text(p.time_limit));
  if(!(p.memory_limit >= 0) || !std::isfinite(p.memory_limit))
    throw Invalid_input("the memory limit must be a finite number of bytes (0: the machine's), got " + shortest_text(p.memory_limit));
  if(p.number_of_threads < 0)
    throw Invalid_input("the number of threads must be at least 0 (0: one per core), got " + std::to_string(p.number_of_threads));
  if(!(p.composite_tolerance >= 0) || !std::isfinite(p.composite_tolerance))
    throw Invalid_input("the composite tolerance must be a finite distance, at least 0 (0: off), got " + shortest_text(p.composite_tolerance));
}

// Refuses, before any stage allocates by the size, a mesh that cannot fit: at least area / h^2
// quads, and a boundary node per goal interval; and goals beyond the ints of the interval stage.
// `lengths`: the length of every boundary edge.
inline void check_size_before_meshing(double area, const std::vector<double>& lengths, const Options& p)
{
  double boundary = 0, largest = 0;
  for(double length : lengths) {
    const double goal = std::max(1.0, length / p.element_size);
    boundary += goal;
    largest = std::max(largest, goal);
  }
  const std::string at = "at element size " + shortest_text(p.element_size);
  if(largest > max_edge_intervals || boundary > max_boundary_intervals)
    throw Invalid_input(at + " an edge would need " + count_text(largest) + " intervals and the boundary " +
                        count_text(boundary) + ", more than the interval assignment counts (1e8 and 1e9); use a larger size");
  check_memory(area / (p.element_size * p.element_size), 0, boundary, p.memory_limit, at);
}

template <class K, class Traits>
void check_size_before_meshing(const Submap_boundary_2<K>& b, const Options& p, const Traits& traits)
{
  std::vector<double> lengths;
  const auto squared_distance = traits.compute_squared_distance_2_object();
  for(std::size_t v = 0; v < b.vertices.size(); ++v)
    lengths.push_back(std::sqrt(CGAL::to_double(squared_distance(b.vertices[v].point, b.vertices[b.next(v)].point))));
  check_size_before_meshing(b.signed_area(), lengths, p);
}

// The same for a curved face, before its arcs are sampled: arcs by their length, and the area
// of the chords' polygon with each arc's circular segment.
template <class K>
void check_size_before_meshing(const Curve_polygon_2<K>& face, const Options& p)
{
  std::vector<double> lengths;
  double area = 0;
  for(std::size_t r = 0; r < face.rings.size(); ++r) {
    for(const auto& s : face.rings[r])
      lengths.push_back(s.is_arc ? arc_geometry(s).r * std::abs(arc_geometry(s).sweep)
                                 : std::hypot(CGAL::to_double(s.target.x()) - CGAL::to_double(s.source.x()),
                                              CGAL::to_double(s.target.y()) - CGAL::to_double(s.source.y())));
    const double ring_area = std::abs(curve_ring_signed_area(face.rings[r]));
    area += r == 0 ? ring_area : -ring_area;
  }
  check_size_before_meshing(area, lengths, p);
}

// The size of the fill once the intervals are known: the exact number of quads (the area of the
// logical region, integer shoelace; for an O-grid the same sum taken on the cylinder), the
// cells of the lattice the fill rasterizes, and the boundary nodes.
struct Fill_size
{
  double quads = 0, lattice_cells = 0, boundary_nodes = 0;
  Fill_size refined(int factor) const { return {quads * factor * factor, lattice_cells * factor * factor, boundary_nodes * factor}; }
};

template <class K>
Fill_size fill_size(const Submap_boundary_2<K>& b)
{
  long long area = 0, boundary = 0;
  long long lo[2] = {LLONG_MAX, LLONG_MAX}, hi[2] = {LLONG_MIN, LLONG_MIN};
  for(std::size_t e = 0; e < b.edges.size(); ++e) {
    const auto& edge = b.edges[e];
    const auto step = logical_step(edge.direction);
    area -= (long long)edge.logical_source[1] * step[0] * edge.intervals;
    boundary += edge.intervals;
    for(int a = 0; a < 2; ++a) {
      const long long end = edge.logical_source[a] + (long long)step[a] * edge.intervals;
      lo[a] = std::min({lo[a], (long long)edge.logical_source[a], end});
      hi[a] = std::max({hi[a], (long long)edge.logical_source[a], end});
    }
  }
  const double width = b.period > 0 ? double(b.period) : double(hi[0] - lo[0]);
  return {double(area), width * double(hi[1] - lo[1]), double(boundary)};
}

// The memory check of check_size_before_meshing(), once the intervals are known, before the fill.
template <class K>
void check_size_before_fill(const Submap_boundary_2<K>& b, const Options& p)
{
  const Fill_size s = fill_size(b);
  check_memory(s.quads, s.lattice_cells, s.boundary_nodes, p.memory_limit,
               "with the " + count_text(s.boundary_nodes) + " boundary intervals assigned,");
}

// A mesh far finer than the size asks for: every boundary vertex is a node, so a finely sampled
// curve forces its spacing on the mesh.
template <class K>
std::string oversize_warning(const Submap_result_2<K>& r, const Options& p)
{
  const double asked = r.boundary.signed_area() / (p.element_size * p.element_size);
  const double quads = double(r.mesh.number_of_quads());
  if(!(quads > 10 * asked + 100)) return std::string();
  return "the mesh has " + count_text(quads) + " quads where the size asks for about " + count_text(asked) +
         ": its " + std::to_string(r.boundary.vertices.size()) +
         " boundary vertices are all nodes, so their spacing sets the mesh's: simplify the boundary for a coarser mesh";
}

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

// The vertices that a fill which stays folded is put down to, by index before the unused
// virtual vertices went (`kept`: the index after, or -1): those inside the logical box of the
// inverted quads grown by its own size and at least four cells each way, and the candidates
// removed beside them. The runners-up that only move a corner elsewhere fold alike; a cut that
// names these vertices skips them. Empty (every vertex) for an O-grid, whose i wraps, and where
// the box holds no corner.
template <class K>
std::vector<std::uint8_t> blamed_for_folds(const Submap_result_2<K>& r, const std::vector<long>& kept)
{
  if(r.boundary.period > 0) return {};
  std::array<long, 2> lo{{LONG_MAX, LONG_MAX}}, hi{{LONG_MIN, LONG_MIN}};
  for(std::size_t q = 0; q < r.mesh.number_of_quads(); ++q) {
    if(r.quality.scaled_jacobian[q] > 0) continue;
    for(std::uint32_t node : r.mesh.quads[q])
      for(int a = 0; a < 2; ++a) { lo[a] = std::min<long>(lo[a], r.mesh.logical[node][a]); hi[a] = std::max<long>(hi[a], r.mesh.logical[node][a]); }
  }
  if(lo[0] > hi[0]) return {};
  for(int a = 0; a < 2; ++a) {
    const long grow = std::max(4L, hi[a] - lo[a]);
    lo[a] -= grow;
    hi[a] += grow;
  }
  std::vector<std::uint8_t> blamed(kept.size(), 0);
  bool corner = false;
  for(std::size_t old = 0; old < kept.size(); ++old) {
    if(kept[old] < 0) continue;
    const auto& at = r.boundary.edges[std::size_t(kept[old])].logical_source;
    if(at[0] < lo[0] || at[0] > hi[0] || at[1] < lo[1] || at[1] > hi[1]) continue;
    blamed[old] = 1;
    corner |= r.boundary.vertices[std::size_t(kept[old])].type != 0;
  }
  for(std::size_t old = 1; old < kept.size(); ++old) // a candidate sits after its edge's source
    if(kept[old] < 0 && blamed[old - 1]) blamed[old] = 1;
  if(!corner) return {};
  return blamed;
}

inline const char* ordinal_suffix(int n) { return n % 100 / 10 == 1 ? "th" : n % 10 == 1 ? "st" : n % 10 == 2 ? "nd" : n % 10 == 3 ? "rd" : "th"; }

// The `rank`-th best as messages name a corner assignment: "best", "2nd best", ...
inline std::string ranked_best(int rank) { return rank == 1 ? "best" : std::to_string(rank) + ordinal_suffix(rank) + " best"; }

// The refinements tried when the fill at the program's counts folds (refine_intervals()), each
// twice the last, while the refined mesh has at most `max_refined_quads` quads and fits the
// memory limit: beyond that one would cost more than every corner attempt together.
constexpr int max_refinement = 4;
constexpr double max_refined_quads = 1e6;

// Stages 4c to 7 at the boundary's interval counts: nodes, fill, untangling, smoothing, quality
// and the self-check, into `r`, their times into `seconds`.
template <class K>
void mesh_at_counts(Submap_result_2<K>& r, const Options& parameters, std::vector<std::pair<std::string, double>>& seconds)
{
  Stage_timer time(seconds);
  const auto nodes = time("discretize", [&] { return discretize_boundary(r.boundary); });
  r.mesh = time("fill", [&] { return fill_interior(nodes, r.boundary.period); });
  // The fill's quality counts its inverted quads, and stays the mesh's unless the untangler or
  // the smoothing moves its nodes: each measure costs a pass over the quads with four square
  // roots each, most of what the stages after a valid fill take.
  Quality_report fill_quality;
  r.untangling = time("untangle", [&] {
    fill_quality = measure_quality(r.mesh);
    return untangle_mesh(r.mesh, fill_quality);
  });
  // The untangler leaves a fold pinned by the boundary as it is, and the self-check refuses it:
  // smoothing it would only cost time, its pattern search pushing the inverted corner's free
  // nodes far away.
  const bool pinned = r.untangling.pinned_by_boundary, smooth = parameters.do_smooth && !pinned;
  r.smoothing = Smoothing_report();
  if(smooth) r.smoothing = time("smooth", [&] { return smooth_mesh(r.mesh, parameters); });
  const bool moved = (r.untangling.inverted_before > 0 && !pinned) || smooth;
  r.quality = time("measure_quality", [&] { return moved ? measure_quality(r.mesh) : std::move(fill_quality); });
  r.check = time("check", [&] { return check_mesh(r.mesh, r.boundary, r.quality); });
  if(!r.check.valid() && r.untangling.stopped_by_time_limit) throw time_limit_error("the untangling of a folded fill");
}

// Stages 3 to 7, from the classified boundary and its features in `r`. Throws Not_submappable
// if any stage fails or the mesh fails the self-check.
// `assigned` receives the corner assignment tried (over the boundary with every virtual vertex
// offered), for excluding it if it does not mesh. With `refine_folds`, a fill that stays folded
// is tried again at 2 and 4 times the counts (refine_intervals()).
template <class MIPTraits, class K, class Traits>
void submap_from_corners(Submap_result_2<K>& r, const Options& parameters, const Traits& traits,
                         const std::vector<Corner_assignment>& excluded, Corner_assignment& assigned, bool refine_folds = false)
{
  Stage_timer time(r.seconds);
  r.corners = time("assign_corners", [&] { return assign_corners<MIPTraits>(r.boundary, parameters, excluded, traits); });
  assigned = corner_assignment_of(r.boundary);
  const std::vector<long> kept = remove_unused_virtual_vertices(r.boundary, r.features);
  for(auto& f : r.features) // round loops run around the O-grid, with no corners
    if(f.whole_loop && r.boundary.is_periodic_loop(f.loop)) f.virtual_vertices.clear();
  r.number_of_sides = time("parameterize_sides", [&] { return parameterize_sides(r.boundary, Submap_2::parameters::geom_traits(traits)); });
  r.intervals = time("assign_intervals", [&] { return assign_intervals<MIPTraits>(r.boundary, parameters, traits); });
  check_size_before_fill(r.boundary, parameters);
  std::vector<std::pair<std::string, double>> seconds;
  mesh_at_counts(r, parameters, seconds);
  if(!r.check.valid()) {
    // A fold the untangler cannot undo is most often a quad whose nodes the boundary pins (a
    // serif one interval thick, a counter two across). The same corners and the same logical
    // polygon at twice the counts give such quads free nodes.
    const std::string failures = r.check.failures() + (r.untangling.pinned_by_boundary ? "; an inverted corner has three boundary nodes" : "");
    assigned.blamed = blamed_for_folds(r, kept);
    const bool user_counts = std::any_of(r.boundary.edges.begin(), r.boundary.edges.end(), [](const Boundary_edge_2& e) { return e.user_fixed; });
    double folded_seconds = 0;
    while(refine_folds && !r.check.valid() && !user_counts && r.intervals.refinement < max_refinement) {
      const bool folded_only = r.check.inverted > 0 && r.check.structured() && r.check.nonconforming_edges == 0 && r.check.nodes_off_boundary == 0;
      const Fill_size refined = fill_size(r.boundary).refined(2);
      if(!folded_only || refined.quads > max_refined_quads ||
         !(memory_estimate(refined.quads, refined.lattice_cells, refined.boundary_nodes) <= allowed_memory(parameters.memory_limit)))
        break;
      for(const auto& s : seconds) folded_seconds += s.second;
      seconds.clear();
      refine_intervals(r.boundary, 2, r.intervals);
      mesh_at_counts(r, parameters, seconds);
    }
    if(!r.check.valid())
      throw Not_submappable("the structured mesh failed the self-check (" + failures +
                            "); the corner and interval assignment admit no valid mesh with this fill");
    r.seconds.emplace_back("folded_fills", folded_seconds);
    r.warnings.push_back("the fill at the assigned interval counts folded (" + failures + "); meshed with every count " +
                         std::to_string(r.intervals.refinement) + " times as large, the same corners");
  }
  r.seconds.insert(r.seconds.end(), seconds.begin(), seconds.end());
  if(r.smoothing.stopped_by_time_limit)
    r.warnings.push_back("smoothing stopped at the time limit after " + std::to_string(r.smoothing.sweeps) +
                         " sweeps; the mesh is valid but less smooth");
  const std::string oversize = oversize_warning(r, parameters);
  if(!oversize.empty()) r.warnings.push_back(oversize);
}

// Stages 1 and 2 on the validated boundary in `r`: classification, features, virtual vertices.
// `np` is the caller's pack, for the names whose types the caller chooses (the traits, the
// templates); `parameters` the options resolved from it.
template <class K, class NamedParameters>
void classify_and_match(Submap_result_2<K>& r, const Options& parameters, const NamedParameters& np)
{
  Stage_timer time(r.seconds);
  const auto traits = geom_traits<K>(np);
  time("classify", [&] { classify_vertices(r.boundary, np); });
  r.features = time("match_features", [&] { return match_features(r.boundary, parameters, r.warnings, feature_templates(np), traits); });
  place_virtual_vertices(r.boundary, r.features, parameters.element_size, Submap_2::parameters::geom_traits(traits));
}

// The retries of the corner assignment: the first `exactly_cut_attempts` assignments that do
// not mesh are excluded alone. Past them a fill that stays folded excludes every assignment
// that agrees with it near the fold (`blamed_for_folds()`), and those later attempts are made
// only while the run's work is less than `late_attempts_within_work` (reference seconds,
// add_work()), whatever `corner_attempts` allows: a face whose first six already did that much
// is refused as soon as it was before, and a later attempt adds at most its own work to that.
// Work, not time, so that a face meshes alike under any load.
constexpr int exactly_cut_attempts = 6;
constexpr double late_attempts_within_work = 10;

// The warning of a mesh made with the `rank`-th best corner assignment, the best having been
// refused for `first_error`.
template <class K>
std::string later_assignment_warning(const Submap_result_2<K>& t, const std::string& first_error, int rank)
{
  return "the best corner assignment did not mesh (" + first_error + "); meshed with the " + ranked_best(rank) + " (" +
         (t.boundary.number_of_holes() > 0 ? t.corners.embedding + ", " : std::string()) + "beta " +
         std::to_string(t.corners.max_deviation_deg) + " deg)";
}

// What a way's retries leave for a refinement when none of its assignments meshed: the
// assignments excluded in turn, how many of them were excluded when each assignment whose fill
// folded came (best first), the first refusal (for the warning) and the whole refusal.
struct Folded_attempt
{
  std::vector<Corner_assignment> failed;
  std::vector<std::size_t> folds;
  std::string first_error, error;
};

// Past each way's first, and beside a later assignment that meshed (later_or_refined()), a
// folded assignment is refined only while the run's work is below this (reference seconds,
// add_work()). One refinement may cost tens of seconds: its fill has up to 16 times the quads,
// and the untangler works where it still folds (FreeMono "m": 68 s for the best assignment,
// whose fill still folds at 4 times the counts, then its 5th best meshes). A face refused in
// the end takes at most about one more refinement past this.
constexpr double later_refinements_within_work = 100;

// The `j`-th folded assignment of `fold` again, its fill tried at 2 and 4 times the counts: the
// result, or Not_submappable with how far the refinement got.
template <class MIPTraits, class K, class Traits>
Submap_result_2<K> submap_refined(const Submap_result_2<K>& r, const Options& parameters, const Traits& traits,
                                  const Folded_attempt& fold, std::size_t j)
{
  Submap_result_2<K> t = r;
  Corner_assignment assigned;
  const std::vector<Corner_assignment> excluded(fold.failed.begin(), fold.failed.begin() + std::ptrdiff_t(fold.folds[j]));
  const int rank = int(excluded.size()) + 1;
  try {
    submap_from_corners<MIPTraits>(t, parameters, traits, excluded, assigned, true);
  } catch(const Time_limit_reached&) {
    throw;
  } catch(const Not_submappable&) {
    throw Not_submappable(t.intervals.refinement == 1 ? std::string() :
                          "the fill of the " + ranked_best(rank) + " assignment still folded at " + std::to_string(t.intervals.refinement) +
                            " times the interval counts");
  }
  if(rank > 1)
    t.warnings.push_back(later_assignment_warning(t, fold.first_error, rank));
  return t;
}

// Whether the mesh `other` is better than `kept`, the one of the corners preferred (the
// templates', or the smaller beta): a better worst quad, and, at the same refinement of the
// counts, a mean scaled Jacobian at most `mean_slack` lower. The worst quad alone is not
// enough: on the paper's Fig. 14 face (a chamfer, a fillet and a round), the face's own
// corners make the L a 4-sided map, worst quad 0.64 against the templates' 0.26 but mean 0.895
// against 0.984, visibly distorted. A refined mesh's mean counts more interior quads, near 1,
// and is no measure against a coarser one's: Liberation Sans "d" with its templates' corners at
// 4 times the counts has mean 0.761 and worst quad 0.058, its own corners 0.703 and 0.140.
template <class K>
bool better_mesh(const Submap_result_2<K>& other, const Submap_result_2<K>& kept)
{
  constexpr double mean_slack = 0.05;
  return other.quality.min > kept.quality.min &&
         (other.intervals.refinement != kept.intervals.refinement || other.quality.mean >= kept.quality.mean - mean_slack);
}

// A mesh's quality as a warning quotes it: "min scaled Jacobian 0.162, mean 0.808".
inline std::string quality_text(const Quality_report& q)
{
  const auto fixed = [](double x) {
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof(buffer), x, std::chars_format::fixed, 3).ptr);
  };
  return "min scaled Jacobian " + fixed(q.min) + ", mean " + fixed(q.mean);
}

// `later`, a later assignment, meshed at the program's counts, but the fill of a better one
// (the first of `fold`) folded. That one is refined (submap_refined()) and kept unless the later
// mesh is better (better_mesh()): the best corners do not always make the better mesh (FreeSans
// "3": its 2nd best assignment gives a worst quad of 0.70, its best refined 2x 0.16), nor the
// program's counts (FreeMono "U": 0.115 against the best refined's 0.138). The kept mesh's
// warning says what the other gave; `later`'s last warning is its later_assignment_warning().
template <class MIPTraits, class K, class Traits>
Submap_result_2<K> later_or_refined(Submap_result_2<K> later, const Submap_result_2<K>& r, const Options& parameters, const Traits& traits,
                                    const Folded_attempt& fold)
{
  const int rank = int(fold.folds.front()) + 1;
  const std::string best = ranked_best(rank);
  const auto start = std::chrono::steady_clock::now();
  std::optional<Submap_result_2<K>> refined;
  try {
    refined = submap_refined<MIPTraits>(r, parameters, traits, fold, 0);
  } catch(const Time_limit_reached&) { // the later mesh is valid, and is kept
    later.warnings.back() += "; the time limit was reached refining the " + best;
  } catch(const Not_submappable& e) {
    if(*e.what()) later.warnings.back() += "; " + std::string(e.what());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(!refined || better_mesh(later, *refined)) {
    if(refined)
      later.warnings.back() += "; the " + best + " refined " + std::to_string(refined->intervals.refinement) +
                               " times meshed too, with " + quality_text(refined->quality) + ", and was not kept";
    later.seconds.emplace_back(refined ? "refinement_not_kept" : "failed_refinements", seconds);
    return later;
  }
  double later_seconds = 0; // every attempt after the classification, up to the later mesh
  for(std::size_t s = r.seconds.size(); s < later.seconds.size(); ++s) later_seconds += later.seconds[s].second;
  refined->seconds.emplace_back("later_assignment_not_kept", later_seconds);
  const int later_rank = int(fold.failed.size()) + 1;
  refined->warnings.push_back("the " + ranked_best(later_rank) + " corner assignment meshed at the interval program's counts, with " +
                              quality_text(later.quality) + ", and was not kept");
  return std::move(*refined);
}

// One way of meshing a face, for refining its folds: the result to start from, its options and
// what its retries left (none if no fill folded).
template <class K>
struct Way_to_refine
{
  const Submap_result_2<K>& start;
  const Options& parameters;
  const std::optional<Folded_attempt>& fold;
};

// The folded assignments of every way refined in turn: each way's best folded assignment first,
// as it always was, then the later ones while the run's work is within
// `later_refinements_within_work`. The mesh and its way's index, or none. `errors` receives
// each way's refusal with what its refinements reached (empty for a way without folds).
template <class MIPTraits, class K, class Traits>
std::optional<std::pair<Submap_result_2<K>, std::size_t>> submap_refined_folds(const std::vector<Way_to_refine<K>>& ways, const Traits& traits,
                                                                               std::vector<std::string>& errors)
{
  errors.assign(ways.size(), std::string());
  std::vector<std::size_t> refined(ways.size(), 0), reached(ways.size(), 0);
  double failed_seconds = 0; // the refinements that folded still, for the kept mesh's stage times
  for(std::size_t w = 0; w < ways.size(); ++w)
    if(ways[w].fold) errors[w] = ways[w].fold->error;
  for(std::size_t j = 0;; ++j) {
    bool tried = false;
    for(std::size_t w = 0; w < ways.size(); ++w) {
      const auto& fold = ways[w].fold;
      if(!fold || j >= fold->folds.size() || (j > 0 && work_done() > later_refinements_within_work)) continue;
      tried = true;
      ++refined[w];
      const auto start = std::chrono::steady_clock::now();
      try {
        auto meshed = std::make_pair(submap_refined<MIPTraits>(ways[w].start, ways[w].parameters, traits, *fold, j), w);
        if(failed_seconds > 0) meshed.first.seconds.emplace_back("failed_refinements", failed_seconds);
        return meshed;
      } catch(const Not_submappable& e) {
        failed_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if(*e.what()) errors[w] += (reached[w]++ == 0 ? "; " : ", and ") + std::string(e.what());
      }
    }
    if(tried) continue;
    for(std::size_t w = 0; w < ways.size(); ++w) {
      const std::size_t left = ways[w].fold ? ways[w].fold->folds.size() - refined[w] : 0;
      if(left > 0)
        errors[w] += " (" + std::to_string(left) + " later folded assignment" + (left > 1 ? "s were" : " was") +
                     " not refined: the run's work passed the limit of refinements after the first, " +
                     shortest_text(later_refinements_within_work) + " s on the reference machine)";
    }
    return std::nullopt;
  }
}

// Stages 3 to 7 from the classified boundary in `r`, with the retries of the corner assignment.
// When none meshes, the assignments whose fills folded are refined (submap_refined_folds()),
// or, with `deferred`, left there for the caller to refine if no other way meshes.
template <class MIPTraits, class K, class Traits>
Submap_result_2<K> submap_with_retries(const Submap_result_2<K>& r, const Options& parameters, const Traits& traits,
                                       std::optional<Folded_attempt>* deferred = nullptr)
{
  // The corner objective does not see the later stages: when the best assignment does not mesh
  // (no embedding of the intervals, a fold the untangler cannot undo, an O-grid whose loops
  // cannot share one period), it is excluded and the next best is tried. A fold is refined
  // only after a later assignment meshed at the program's counts (later_or_refined()), or none
  // did (submap_refined_folds()): refining at the first fold would lose the better meshes the
  // program's counts give some faces.
  std::vector<Corner_assignment> failed;
  std::string first_error;
  std::vector<std::size_t> folds; // how many were excluded when each fold came
  double best_folded_beta = 0;    // of the first fold
  // Every attempt's time: the stage times of those that did not mesh are gone with them.
  std::vector<std::pair<std::string, double>> attempts;
  for(int attempt = 1;; ++attempt) {
    Submap_result_2<K> t = r;
    Corner_assignment assigned;
    try {
      Stage_timer time(attempts);
      time("failed_corner_attempts", [&] { submap_from_corners<MIPTraits>(t, parameters, traits, failed, assigned); });
      attempts.pop_back(); // this one meshed: its stages are in t.seconds
      if(!failed.empty()) {
        double failed_seconds = 0;
        for(const auto& a : attempts) failed_seconds += a.second;
        t.seconds.emplace(t.seconds.begin() + std::ptrdiff_t(r.seconds.size()), attempts.front().first, failed_seconds); // before its own stages
        t.warnings.push_back(later_assignment_warning(t, first_error, attempt));
        if(!folds.empty() && !within_beta(t.corners.max_deviation_deg, best_folded_beta) && work_done() <= later_refinements_within_work)
          return later_or_refined<MIPTraits>(std::move(t), r, parameters, traits, Folded_attempt{std::move(failed), std::move(folds), first_error, {}});
      }
      return t;
    } catch(const Time_limit_reached&) {
      throw;
    } catch(const Not_submappable& e) {
      if(failed.empty()) first_error = e.what();
      if(t.check.inverted > 0) {
        if(folds.empty()) best_folded_beta = t.corners.max_deviation_deg;
        folds.push_back(failed.size());
      }
      const bool corners_failed = assigned.types.empty(); // nothing was assigned to exclude
      const bool spent = attempt >= exactly_cut_attempts && work_done() > late_attempts_within_work;
      if(corners_failed || attempt >= parameters.corner_attempts || spent) {
        const int others = corners_failed ? attempt - 2 : attempt - 1; // tried after the best
        const std::string error = attempt == 1 ? std::string(e.what()) :
                                    first_error + " (" +
                                    (others > 0 ? "the next " + std::to_string(others) + " best corner assignments did not mesh either" : "") +
                                    (spent && !corners_failed && attempt > exactly_cut_attempts
                                       ? " within the work limit of attempts past the " + std::to_string(exactly_cut_attempts) +
                                           "th, " + shortest_text(late_attempts_within_work) + " s on the reference machine"
                                       : "") +
                                    (others > 0 && corners_failed ? ", and " : "") +
                                    (corners_failed ? "no other corner assignment is admissible" : "") + ")";
        if(folds.empty()) throw Not_submappable(error);
        std::optional<Folded_attempt> fold = Folded_attempt{std::move(failed), std::move(folds), first_error, error};
        if(deferred) {
          *deferred = std::move(fold);
          throw Not_submappable(error);
        }
        std::vector<std::string> errors;
        auto refined = submap_refined_folds<MIPTraits>(std::vector<Way_to_refine<K>>{{r, parameters, fold}}, traits, errors);
        if(!refined) throw Not_submappable(errors.front());
        return std::move(refined->first);
      }
      if(attempt < exactly_cut_attempts) assigned.blamed.clear();
      failed.push_back(assigned);
      if(out_of_time())
        throw Time_limit_reached(first_error + " (the time limit was reached before the next best corner assignment)");
    }
  }
}

// The largest deviation of the types from the vertices' own angles (Eq. 9's beta without the
// templates' effective angles): on a polyline every vertex is a node, so a template corner's
// quad keeps the vertex's angle, and this is the angle the mesh has there.
template <class K>
double realized_deviation_deg(const Submap_boundary_2<K>& b)
{
  double worst = 0;
  for(const auto& v : b.vertices) worst = std::max(worst, angle_deviation_deg(v.angle_deg, v.type));
  return worst;
}

// The best corner assignment of a classified boundary (the types set), or none.
template <class MIPTraits, class K, class Traits>
std::optional<Submap_boundary_2<K>> best_corners(Submap_boundary_2<K> b, const Options& parameters, const Traits& traits)
{
  try {
    assign_corners<MIPTraits>(b, parameters, {}, traits);
  } catch(const Time_limit_reached&) {
    throw;
  } catch(const Not_submappable&) {
    return std::nullopt;
  }
  return b;
}

// Whether the face's own corners put more corners (vertices that are not SIDE) on the chain of
// a template feature than the templates do. Fewer is sound: a glyph's shoulder then is part of a
// bent strip. More is a shear: two corners on the coarsest quarter round of a rounded rectangle
// and none on the finest bend one logical side through 90 deg (mean SJ 0.71 against 0.99).
template <class K>
bool crowds_a_feature(const Submap_boundary_2<K>& own, const Submap_boundary_2<K>& with, const std::vector<Feature_2>& features)
{
  std::map<std::pair<std::size_t, std::size_t>, int> own_type; // (loop, input index) -> type
  for(const auto& v : own.vertices)
    if(!v.is_virtual) own_type[{v.loop, v.input_index}] = v.type;
  for(const auto& f : features) {
    if(f.source == "user") continue;
    int theirs = 0, ours = 0;
    for(std::size_t v : f.chain) {
      const auto& x = with.vertices[v];
      theirs += x.type != 0;
      const auto it = own_type.find({x.loop, x.input_index});
      ours += !x.is_virtual && it != own_type.end() && it->second != 0;
    }
    if(ours > theirs) return true;
  }
  return false;
}

// Stages 1 to 7 from the validated boundary in `r`. Where the templates found features, the
// face is also classified without them, and meshed that way when the templates' mesh fails or
// may lose: on a polyline a template's corners are vertices of its run and keep their angles
// (a glyph's round stroke end puts an END at a 170 deg vertex, min SJ 0.17), where the face's
// own corners may be sharp ones. Then both are meshed and measured (doc/pipeline.md, stage 3).
// Curved faces are meshed without the templates only when theirs fail: there a widened chord
// changes the angle at a template corner.
template <class MIPTraits, class K, class NamedParameters>
Submap_result_2<K> submap_validated(Submap_result_2<K> r, const Options& parameters, const NamedParameters& np)
{
  const auto traits = geom_traits<K>(np);
  check_size_before_meshing(r.boundary, parameters, traits);
  Submap_result_2<K> plain = r;
  classify_and_match(r, parameters, np);
  const bool templates_found = std::any_of(r.features.begin(), r.features.end(), [](const Feature_2& f) { return f.source != "user"; });
  if(!templates_found) return submap_with_retries<MIPTraits>(r, parameters, traits);
  r.templates_used = true;
  // Each way's time, added to the stage times of the mesh that is kept when the other way is.
  std::vector<std::pair<std::string, double>> with_time, own_time;
  std::optional<Submap_result_2<K>> with;
  std::string with_error;
  std::optional<Folded_attempt> with_fold, own_fold; // refined only if neither way meshes
  try {
    with = Stage_timer(with_time)("mesh_with_templates", [&] { return submap_with_retries<MIPTraits>(r, parameters, traits, &with_fold); });
  } catch(const Time_limit_reached&) {
    throw;
  } catch(const Not_submappable& e) {
    with_error = e.what();
  }
  if(with && !with->boundary.circles.empty()) return *with;

  Options without = parameters;
  without.use_feature_templates = false;
  std::optional<Submap_boundary_2<K>> own_corners;
  try {
    classify_and_match(plain, without, np);
    if(with) own_corners = best_corners<MIPTraits>(plain.boundary, without, traits);
  } catch(const Time_limit_reached&) { // the templates' mesh passed the self-check, and is kept
    if(!with) throw;
    with->warnings.push_back("the time limit was reached before the face's own corners were compared with the feature templates'");
    return *with;
  }
  // The face's own corners may only win where they deviate less and crowd no feature.
  if(with && (!own_corners || within_beta(realized_deviation_deg(with->boundary), realized_deviation_deg(*own_corners)) ||
              crowds_a_feature(*own_corners, with->boundary, with->features)))
    return *with;
  std::optional<Submap_result_2<K>> own;
  std::string own_error;
  try {
    own = Stage_timer(own_time)("mesh_without_templates", [&] { return submap_with_retries<MIPTraits>(plain, without, traits, &own_fold); });
  } catch(const Time_limit_reached&) {
    if(!with) throw;
    with->warnings.push_back("the time limit was reached meshing with the face's own corners, to compare with the feature templates'");
  } catch(const Not_submappable& e) {
    own_error = e.what();
  }
  if(with && !(own && better_mesh(*own, *with))) {
    with->seconds.insert(with->seconds.end(), own_time.begin(), own_time.end());
    return *with;
  }
  if(!own && !with) { // neither way meshed: the folded assignments at finer counts, templates' first
    std::vector<std::string> errors;
    auto refined = submap_refined_folds<MIPTraits>(std::vector<Way_to_refine<K>>{{r, parameters, with_fold}, {plain, without, own_fold}}, traits, errors);
    if(refined) {
      refined->first.seconds.insert(refined->first.seconds.end(), with_time.begin(), with_time.end());
      refined->first.seconds.insert(refined->first.seconds.end(), own_time.begin(), own_time.end());
      if(refined->second == 1) refined->first.warnings.push_back("meshed without the feature templates, whose corners did not mesh (" + (with_fold ? errors[0] : with_error) + ")");
      return std::move(refined->first);
    }
    if(with_fold) with_error = errors[0];
    if(own_fold) own_error = errors[1];
  }
  if(!own) throw Not_submappable(with_error + "; without the feature templates: " + own_error);
  own->seconds.insert(own->seconds.end(), with_time.begin(), with_time.end());
  if(!with) own->warnings.push_back("meshed without the feature templates, whose corners did not mesh (" + with_error + ")");
  return *own;
}

// The input vertices the user's parameters name, which must stay nodes: fixed types, both ends
// of an edge with fixed intervals (its end is the next vertex in input order), a mark's ends.
template <class K>
std::set<Loop_index> named_vertices(const Submap_boundary_2<K>& b, const Options& p)
{
  std::set<Loop_index> named;
  for(const auto& t : p.fixed_vertex_types) named.insert(t.first);
  for(const auto& m : p.marked_features) { named.insert({m.loop, m.first}); named.insert({m.loop, m.last}); }
  for(std::size_t v = 0; v < b.vertices.size(); ++v) {
    const Loop_index at{b.vertices[v].loop, b.vertices[v].input_index};
    if(!p.fixed_intervals.count(at)) continue;
    const std::size_t end = b.loop_reversed(at.first) ? b.prev(v) : b.next(v);
    named.insert(at);
    named.insert({at.first, b.vertices[end].input_index});
  }
  return named;
}

// With a composite tolerance the face is meshed as given and with the vertices of its smooth
// runs dropped (composite_smooth_runs()); the better worst quad wins, as between the samplings
// of arcs, and either way may mesh where the other fails. Each way's time is recorded under its
// name in the mesh that is kept.
template <class MIPTraits, class K, class NamedParameters>
Submap_result_2<K> submap_composite(Submap_result_2<K> r, const Options& parameters, const NamedParameters& np)
{
  Submap_result_2<K> coarse;
  const Composite_polygon_2<K> composite = Stage_timer(r.seconds)("composite", [&] {
    return composite_smooth_runs(r.boundary, parameters.composite_tolerance, named_vertices(r.boundary, parameters), np);
  });
  if(composite.dropped.empty()) return submap_validated<MIPTraits>(std::move(r), parameters, np);
  coarse.seconds = r.seconds;
  coarse.boundary = validate_polygon(composite.polygon, coarse.warnings, np);
  for(auto& v : coarse.boundary.vertices) v.input_index = composite.input_index[v.loop][v.input_index];
  coarse.composite_dropped = composite.dropped;
  coarse.composite_deviation = composite.max_deviation;

  std::vector<std::pair<std::string, double>> given_time, composite_time;
  std::optional<Submap_result_2<K>> given, merged;
  std::string given_error, composite_error;
  try {
    given = Stage_timer(given_time)("mesh_as_given", [&] { return submap_validated<MIPTraits>(std::move(r), parameters, np); });
  } catch(const Time_limit_reached&) {
    throw;
  } catch(const Not_submappable& e) {
    given_error = e.what();
  }
  try {
    merged = Stage_timer(composite_time)("mesh_composite", [&] { return submap_validated<MIPTraits>(std::move(coarse), parameters, np); });
  } catch(const Time_limit_reached&) {
    if(!given) throw;
    given->warnings.push_back("the time limit ended the meshing of the composite smooth runs; the mesh as given is kept");
  } catch(const Not_submappable& e) {
    composite_error = e.what();
  }
  if(given && !(merged && merged->quality.min > given->quality.min)) {
    given->seconds.insert(given->seconds.end(), composite_time.begin(), composite_time.end());
    return *given;
  }
  if(!merged) throw Not_submappable(given_error + "; with its smooth runs as composite curves: " + composite_error);
  merged->seconds.insert(merged->seconds.end(), given_time.begin(), given_time.end());
  if(!given) merged->warnings.push_back("meshed with its smooth runs as composite curves only: as given, " + given_error);
  return *merged;
}

// The result moved back from the local frame to the input's coordinates, and checked there: the
// mesh handed back is the one that passed the check.
template <class K>
void to_input_frame(Submap_result_2<K>& r, const Local_frame_2<K>& frame)
{
  if(frame.is_identity()) return;
  Stage_timer time(r.seconds);
  time("translate", [&] {
    for(auto& v : r.boundary.vertices) v.point = frame.to_input(v.point);
    for(auto& c : r.boundary.circles) { c.cx += frame.dx; c.cy += frame.dy; }
    for(auto& p : r.mesh.points) p = frame.to_input(p);
    r.quality = measure_quality(r.mesh);
    r.check = check_mesh(r.mesh, r.boundary, r.quality);
  });
  if(!r.check.valid())
    throw Not_submappable("the mesh is valid in local coordinates, but not once moved back to the input's (by (" +
                          shortest_text(frame.dx) + ", " + shortest_text(frame.dy) + ")): " + r.check.failures() +
                          "; a coarser size gives quads that rounding cannot invert");
}

// The chords of the sampled arcs, found on the validated boundary by their end samples' input
// indices (validation may have reversed a ring): their nodes go on the arcs' circles.
template <class K>
void put_chords_on_circles(const Sampled_curve_polygon_2<K>& sampled, Submap_boundary_2<K>& b)
{
  std::map<std::pair<std::size_t, std::pair<std::size_t, std::size_t>>, long> circle_of; // (ring, {i, j}) -> circle
  for(std::size_t a = 0; a < sampled.chords.size(); ++a) {
    const auto& c = sampled.chords[a];
    const std::size_t n = c.ring == 0 ? sampled.polygon.outer_boundary().size()
                                      : std::next(sampled.polygon.holes_begin(), long(c.ring) - 1)->size();
    for(std::size_t j = 0; j < c.count; ++j) {
      const std::size_t u = (c.first + j) % n, v = (c.first + j + 1) % n;
      circle_of[{c.ring, {std::min(u, v), std::max(u, v)}}] = long(b.circles.size());
    }
    b.circles.push_back({sampled.circles[a].cx, sampled.circles[a].cy, sampled.circles[a].r});
  }
  for(std::size_t v = 0; v < b.vertices.size(); ++v) {
    const std::size_t i = b.vertices[v].input_index, j = b.vertices[b.next(v)].input_index;
    const auto it = circle_of.find({b.vertices[v].loop, {std::min(i, j), std::max(i, j)}});
    if(it != circle_of.end()) b.vertices[v].circle = it->second;
  }
}

// A face whose arcs are sampled: its chords' polygon validated (Invalid_input if it is not
// valid), and its boundary nodes put on the circles.
template <class K, class NamedParameters>
Submap_result_2<K> validate_sampled(const Sampled_curve_polygon_2<K>& sampled, const NamedParameters& np)
{
  Submap_result_2<K> validated;
  Stage_timer time(validated.seconds);
  validated.boundary = time("validate", [&] { return validate_polygon(sampled.polygon, validated.warnings, np); });
  put_chords_on_circles(sampled, validated.boundary);
  return validated;
}

// Then meshed, each arc a marked feature and each widened chord fixed to one interval.
template <class MIPTraits, class K, class NamedParameters>
Submap_result_2<K> submap_sampled(Submap_result_2<K> validated, const Sampled_curve_polygon_2<K>& sampled, const Options& parameters,
                                  const NamedParameters& np)
{
  Options p = parameters;
  p.marked_features.insert(p.marked_features.end(), sampled.arcs.begin(), sampled.arcs.end());
  p.fixed_intervals.insert(sampled.chord_intervals.begin(), sampled.chord_intervals.end());
  return submap_validated<MIPTraits>(std::move(validated), p, np);
}

// The refusal of chords that cross, at this size, where the arcs do not.
inline Not_submappable chords_cross(double size, const Invalid_input& e)
{
  return Not_submappable("at element size " + std::to_string(size) + " the chords that sample the arcs do not bound a valid polygon (" +
                         e.what() + "); a smaller size follows the arcs more closely");
}

template <class K>
Local_frame_2<K> local_frame(const Submap_boundary_2<K>& b)
{
  std::vector<typename K::Point_2> points;
  for(const auto& v : b.vertices) points.push_back(v.point);
  return local_frame<K>(points);
}

} // namespace internal

/// \ingroup PkgSubmap2Ref
/// Meshes a polygon with holes by submapping: validate, classify the vertices, match feature
/// templates, assign corners
/// (MIP), parameterize the sides, assign intervals (MIP), discretize the boundary, fill,
/// smooth, measure and check. The returned mesh has passed `check_mesh()`. If the best corner
/// assignment does not mesh (a later stage refuses it), the next best is tried, up to
/// `corner_attempts` in all, with a warning; an O-grid that cannot be built thus
/// gives way to a logical hole. Where feature templates matched, the face is also meshed with
/// its own corners if the templates' fail, or if its own deviate less from the vertices' angles;
/// then the better mesh is kept (`Submap_result_2::templates_used` says which).
///
/// \tparam MIPTraits a model of `MixedIntegerProgramTraits`; GLPK by default.
/// \submap_named_parameters{element_size epsilon classifier embedding use_feature_templates feature_templates marked_features fixed_vertex_types fixed_intervals do_smooth number_of_iterations smoothing_tolerance max_embedding_rounds corner_attempts time_limit progress memory_limit composite_tolerance geom_traits}
/// \throws Invalid_input for a bad polygon or bad parameters, Not_submappable for a valid
///         polygon that cannot be submapped (the message says why). Never returns a mesh that
///         failed the self-check.
template <class MIPTraits = CGAL::Submap_2::GLPK_mixed_integer_program_traits<>, class K, class Container, class NamedParameters = parameters::Default_named_parameters>
Submap_result_2<K> submap_2(const CGAL::Polygon_with_holes_2<K, Container>& polygon,
                            const NamedParameters& np = parameters::default_values())
{
  const internal::Options parameters = internal::options(np);
  internal::check_parameters(parameters);
  const internal::Deadline_scope deadline(parameters.time_limit, parameters.progress);
  Submap_result_2<K> r;
  {
    internal::Stage_timer time(r.seconds);
    r.boundary = time("validate", [&] { return validate_polygon(polygon, r.warnings, np); });
  }
  // Meshed in local coordinates, so that the face meshes the same wherever it lies.
  const internal::Local_frame_2<K> frame = internal::local_frame(r.boundary);
  for(auto& v : r.boundary.vertices) v.point = frame.to_local(v.point);
  r = parameters.composite_tolerance > 0 ? internal::submap_composite<MIPTraits>(std::move(r), parameters, np)
                                         : internal::submap_validated<MIPTraits>(std::move(r), parameters, np);
  internal::check_cancelled();
  internal::to_input_frame(r, frame);
  r.work = internal::work_done();
  return r;
}

/// \ingroup PkgSubmap2Ref
/// Same for a polygon without holes.
template <class MIPTraits = CGAL::Submap_2::GLPK_mixed_integer_program_traits<>, class K, class Container, class NamedParameters = parameters::Default_named_parameters>
Submap_result_2<K> submap_2(const CGAL::Polygon_2<K, Container>& polygon, const NamedParameters& np = parameters::default_values())
{
  return submap_2<MIPTraits>(CGAL::Polygon_with_holes_2<K, Container>(polygon), np);
}

/// \ingroup PkgSubmap2Ref
/// Same for a face bounded by segments and circular arcs (from `IO::read_curve_polygon_WKT_text()`):
/// the true curves are checked by `validate_curve_polygon()`, the arcs are sampled by
/// `sample_arcs()`, each arc is a marked feature, and every boundary node lies on its circle
/// (to rounding).
/// \throws Invalid_input for a bad face (named on its curves), Not_submappable also when the
///         chords of the sampled arcs would cross at this size although the arcs do not.
template <class MIPTraits = CGAL::Submap_2::GLPK_mixed_integer_program_traits<>, class K, class NamedParameters = parameters::Default_named_parameters>
Submap_result_2<K> submap_2(const Curve_polygon_2<K>& face, const NamedParameters& np = parameters::default_values())
{
  const internal::Options parameters = internal::options(np);
  internal::check_parameters(parameters);
  if(parameters.composite_tolerance > 0)
    throw Invalid_input("the composite tolerance applies to polygons; a face with arcs is meshed on its arcs");
  const internal::Deadline_scope deadline(parameters.time_limit, parameters.progress);
  validate_curve_polygon(face);
  // Sampled and meshed in local coordinates, as a polygon is.
  std::vector<typename K::Point_2> points;
  for(const auto& ring : face.rings)
    for(const auto& s : ring) { points.push_back(s.source); if(s.is_arc) points.push_back(s.through); }
  const internal::Local_frame_2<K> frame = internal::local_frame<K>(points);
  Curve_polygon_2<K> local = face;
  for(auto& ring : local.rings)
    for(auto& s : ring) {
      s.source = frame.to_local(s.source);
      s.target = frame.to_local(s.target);
      if(s.is_arc) s.through = frame.to_local(s.through);
    }
  internal::check_size_before_meshing(local, parameters);
  // Two treatments per arc, measured: uniform sampling, or the chords at its template corners
  // widened. Both are meshed; each arc takes the one whose quads along it are better, and the
  // mixed choice is meshed too; the best worst quad of the three wins (doc/pipeline.md).
  std::optional<Submap_error> first_error;
  const auto attempt = [&](const Sampled_curve_polygon_2<K>& sampled,
                           const std::vector<double>& spans) -> std::optional<Submap_result_2<K>> {
    const bool uniform = std::none_of(spans.begin(), spans.end(), [](double d) { return d > 0; });
    Submap_result_2<K> validated;
    try {
      validated = internal::validate_sampled(sampled, np);
    } catch(const Invalid_input& e) {
      if(!uniform) return std::nullopt; // widened chords that cross: that treatment is out
      throw internal::chords_cross(parameters.element_size, e);
    }
    try {
      auto r = internal::submap_sampled<MIPTraits>(std::move(validated), sampled, parameters, np);
      r.arc_corner_spans_deg = spans;
      return r;
    } catch(const Invalid_input&) {
      throw;
    } catch(const Time_limit_reached&) {
      if(uniform) throw; // no mesh yet
      return std::nullopt; // the uniform sampling's mesh stands
    } catch(const Submap_error& e) {
      if(!first_error) first_error = e;
      return std::nullopt;
    }
  };
  const Sampled_curve_polygon_2<K> plain = sample_arcs(local, parameters.element_size);
  const std::size_t arcs = plain.arcs.size();
  auto best = attempt(plain, std::vector<double>(arcs, 0.0));
  const std::vector<double> all(arcs, internal::widened_corner_span_deg);
  const Sampled_curve_polygon_2<K> wide = sample_arcs(local, parameters.element_size, all);
  if(std::any_of(wide.widened.begin(), wide.widened.end(), [](bool w) { return w; })) {
    auto widened = attempt(wide, all);
    if(best && widened) {
      std::vector<double> mixed(arcs, 0.0);
      for(std::size_t a = 0; a < arcs; ++a)
        if(wide.widened[a] && internal::worst_quad_along(*widened, wide.arcs[a]) > internal::worst_quad_along(*best, plain.arcs[a]))
          mixed[a] = internal::widened_corner_span_deg;
      if(mixed != all && std::any_of(mixed.begin(), mixed.end(), [](double d) { return d > 0; })) {
        auto r = attempt(sample_arcs(local, parameters.element_size, mixed), mixed);
        if(r && r->quality.min > best->quality.min && r->quality.min >= widened->quality.min) best = std::move(r);
      }
    }
    if(widened && (!best || widened->quality.min > best->quality.min)) best = std::move(widened);
  }
  if(!best) throw Not_submappable(first_error->what());
  internal::check_cancelled();
  if(internal::out_of_time())
    best->warnings.push_back("the time limit ended the comparison of arc samplings; the best mesh found is kept");
  internal::to_input_frame(*best, frame);
  best->work = internal::work_done();
  return *best;
}

/// \ingroup PkgSubmap2Ref
/// Same for a face of CGAL's Boolean set operations over circle segments
/// (`CGAL::Gps_circle_segment_traits_2<GpsKernel>::Polygon_with_holes_2`), converted by
/// `curve_polygon_from_circle_segments()`. The mesh is built in `K`, whose points hold the
/// one-root coordinates of the arcs' end points rounded to `double`.
template <class MIPTraits = CGAL::Submap_2::GLPK_mixed_integer_program_traits<>,
          class K = CGAL::Exact_predicates_inexact_constructions_kernel, class ArrTraits, class NamedParameters = parameters::Default_named_parameters>
Submap_result_2<K> submap_2(const CGAL::General_polygon_with_holes_2<CGAL::General_polygon_2<ArrTraits>>& face,
                            const NamedParameters& np = parameters::default_values())
{
  return submap_2<MIPTraits>(curve_polygon_from_circle_segments<K>(face), np);
}

/// \ingroup PkgSubmap2Ref
/// Convenience: meshes `polygon` (any face the overloads above take) straight into the empty
/// graph `g` with `build_face_graph()`, and returns the rest of the result. A `Surface_mesh`
/// given neither `vertex_type_map` nor `logical_coordinates_map` is cleared and gets the property
/// maps of `build_surface_mesh()` instead.
///
/// \tparam FaceGraph a model of `MutableFaceGraph`.
/// \submap_named_parameters{vertex_point_map vertex_type_map logical_coordinates_map face_quality_map}
/// and those of the overloads above.
/// \throws Invalid_input, before any meshing, if `g` has a vertex (a `Surface_mesh` that gets the
///         maps of `build_surface_mesh()` aside).
template <class MIPTraits = CGAL::Submap_2::GLPK_mixed_integer_program_traits<>, class Polygon, class FaceGraph,
          class NamedParameters = parameters::Default_named_parameters,
          std::enable_if_t<!internal::is_named_parameters<std::remove_cv_t<FaceGraph>>::value, int> = 0>
auto submap_2(const Polygon& polygon, FaceGraph& g, const NamedParameters& np = parameters::default_values())
{
  constexpr bool own_maps = internal::is_surface_mesh<FaceGraph>::value &&
                            !internal::is_given_v<NamedParameters, internal_np::vertex_type_map_t> &&
                            !internal::is_given_v<NamedParameters, internal_np::logical_coordinates_map_t>;
  if(!own_maps) internal::require_empty(g);
  auto r = submap_2<MIPTraits>(polygon, np);
  if constexpr(own_maps) build_surface_mesh(r.mesh, r.boundary, g);
  else build_face_graph(r.mesh, r.boundary, g, np);
  return r;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_H
