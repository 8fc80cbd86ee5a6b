// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 4b: interval assignment, an integer program with lazily added embedding
// constraints.
#ifndef CGAL_SUBMAP_2_ASSIGN_INTERVALS_H
#define CGAL_SUBMAP_2_ASSIGN_INTERVALS_H

#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/Submap_traits_2.h>
#include <CGAL/Submap_2/internal/logical_lattice.h>
#include <CGAL/Submap_2/internal/overlap_search_tree.h>
#include <CGAL/Submap_2/internal/resolution.h>
#include <CGAL/Submap_2/internal/solve_program.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// How the interval assignment ended: every status but `NOT_RUN` is an optimal assignment whose
/// logical polygon embeds; they differ in how its embedding constraints were found.
enum class Interval_status {
  NOT_RUN,                   ///< the stage has not run
  OPTIMAL,                   ///< each constraint with the separation found violated
  OPTIMAL_CHOSEN_BY_PROGRAM, ///< the program chose among every constraint's alternatives
  OPTIMAL_FROM_FINER_SIZE    ///< the constraints were found at a finer size (`finer_size_factor`)
};

/// \ingroup PkgSubmap2Ref
/// What the interval assignment did.
struct Interval_assignment_report
{
  Interval_status status = Interval_status::NOT_RUN; ///< how it ended
  double finer_size_factor = 1;      ///< `OPTIMAL_FROM_FINER_SIZE`: the constraints were found at the size over this
  double seconds = 0;                ///< time spent in the MIP solver
  int solver_calls = 0;              ///< programs handed to the MIP solver
  int rounds = 0;                    ///< solve / check-embedding rounds
  int embedding_constraints = 0;     ///< constraints added because the logical polygon overlapped
  double max_relative_deviation = 0; ///< max |n_e - g_e| / g_e
  int total_intervals = 0;           ///< the sum of the intervals over the edges
  /// Every count was multiplied by this after the program (`refine_intervals()`): the fill at the
  /// counts it chose folded. 1 if not.
  int refinement = 1;
};

/// The status in words, as the report writes it: "optimal", "optimal, embedding constraints
/// found at 1/2 of the size", ...
inline std::string status_text(const Interval_assignment_report& r)
{
  switch(r.status) {
  case Interval_status::NOT_RUN: return "not run";
  case Interval_status::OPTIMAL: return "optimal";
  case Interval_status::OPTIMAL_CHOSEN_BY_PROGRAM: return "optimal, embedding constraints chosen by the program";
  case Interval_status::OPTIMAL_FROM_FINER_SIZE:
    return "optimal, embedding constraints found at 1/" + internal::shortest_text(r.finer_size_factor) + " of the size";
  }
  return std::string();
}

namespace internal {

// "coordinate `axis` of vertex a minus that of vertex b, plus `periods` times the period of an
// O-grid, >= 1", as coefficients on the edges (and the period).
struct Separation
{
  std::size_t a = 0, b = 0;
  int axis = 0;
  int periods = 0;
  bool operator==(const Separation& o) const { return a == o.a && b == o.b && axis == o.axis && periods == o.periods; }
};

// The ends of edge e with the least and the greatest coordinate along `axis`.
template <class K>
std::pair<std::size_t, std::size_t> edge_ends(const Submap_boundary_2<K>& b, std::size_t e, int axis)
{
  const bool forward = logical_step(b.edges[e].direction)[axis] >= 0;
  return forward ? std::make_pair(e, b.next(e)) : std::make_pair(b.next(e), e);
}

// An overlap to remove, as separations of which one must hold: a vertex inside an edge's range
// may leave it across the edge, or beyond either end, as it need not stay in the range it was
// found in (a V's serifs, a glyph's counters); two edges that touch come apart along i or k.
// `chosen` is all the LP-tight program sees, the disjunctive program sees every alternative:
// for a vertex, across the edge; for two edges, the separation the solution at hand was
// nearest to meeting (ties: the first). Choosing the nearest for vertices too made 36 of the
// 490 real outlines infeasible that mesh with "across" (a vertex just past an edge's end is
// pushed further along, and the glyph's other sides cannot follow).
struct Embedding_constraint
{
  std::vector<Separation> alternatives;
  std::size_t chosen = 0;
  bool operator==(const Embedding_constraint& o) const { return alternatives == o.alternatives; }
};

// How far the embedding at `ik` is past meeting separation s (>= 0: it meets it); not for an
// O-grid's separations across the period.
inline int slack(const Separation& s, const std::vector<std::array<int, 2>>& ik) { return ik[s.a][s.axis] - ik[s.b][s.axis] - 1; }

inline Embedding_constraint embedding_constraint(std::vector<Separation> alternatives, const std::vector<std::array<int, 2>>& ik)
{
  Embedding_constraint c{std::move(alternatives), 0};
  for(std::size_t k = 1; k < c.alternatives.size(); ++k)
    if(slack(c.alternatives[k], ik) > slack(c.alternatives[c.chosen], ik)) c.chosen = k;
  return c;
}

// The constraint with the alternative chosen that a known embedding at `guide` meets, so that
// the LP-tight program keeps that embedding among its solutions: the one chosen already if the
// guide meets it, else the one the guide meets with most room.
inline Embedding_constraint guided(Embedding_constraint c, const std::vector<std::array<int, 2>>& guide)
{
  if(slack(c.alternatives[c.chosen], guide) >= 0) return c;
  for(std::size_t k = 0; k < c.alternatives.size(); ++k)
    if(slack(c.alternatives[k], guide) > slack(c.alternatives[c.chosen], guide)) c.chosen = k;
  return c;
}

// An index modulo `period` (> 0), or as it is.
inline int cyclic_index(int c, int period) { return period > 0 ? ((c % period) + period) % period : c; }

// Floor division, for positions modulo the period.
inline int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

template <class K>
std::vector<std::array<int, 2>> logical_coordinates(const Submap_boundary_2<K>& boundary)
{
  std::vector<std::array<int, 2>> ik(boundary.vertices.size());
  for(std::size_t l = 0; l < boundary.number_of_loops(); ++l) {
    std::array<int, 2> p = boundary.loop_origin[l];
    for(std::size_t v = boundary.loop_begin[l]; v < boundary.loop_begin[l + 1]; ++v) {
      ik[v] = p;
      const auto step = logical_step(boundary.edges[v].direction);
      p[0] += step[0] * boundary.edges[v].intervals;
      p[1] += step[1] * boundary.edges[v].intervals;
    }
  }
  return ik;
}

// Whether vertex v sees edge e across the face: the segment from v to the nearest point of e
// crosses no other boundary edge. (A vertex on the face side of e's line may lie behind another
// part of the boundary; then e is no constraint on it.)
template <class K, class Traits>
bool sees_edge(const Submap_boundary_2<K>& b, std::size_t v, std::size_t e, const Traits& traits)
{
  const auto segment = traits.construct_segment_2_object();
  const auto do_intersect = traits.do_intersect_2_object();
  const auto& p = b.vertices[e].point;
  const auto& q = b.vertices[b.next(e)].point;
  const auto& x = b.vertices[v].point;
  const double dx = CGAL::to_double(q.x()) - CGAL::to_double(p.x()), dy = CGAL::to_double(q.y()) - CGAL::to_double(p.y());
  const double t = std::clamp(((CGAL::to_double(x.x()) - CGAL::to_double(p.x())) * dx +
                               (CGAL::to_double(x.y()) - CGAL::to_double(p.y())) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  const auto sight = segment(x, typename K::Point_2(CGAL::to_double(p.x()) + t * dx, CGAL::to_double(p.y()) + t * dy));
  for(std::size_t f = 0; f < b.edges.size(); ++f) {
    if(f == e || f == v || b.next(f) == v || b.next(f) == e || f == b.next(e)) continue;
    if(do_intersect(sight, segment(b.vertices[f].point, b.vertices[b.next(f)].point))) return false;
  }
  return true;
}

// Which side of an edge `find_overlaps()` keeps a vertex on.
enum class Edge_side { FACE, EXTERIOR };

// The logical polygon must not overlap itself where the physical one does not. For every edge
// e and vertex v (of any loop, not an end of e) strictly inside e's logical range or on one of
// its ends (touching: sides of unit-interval chords have no vertex strictly inside any edge),
// physically on the face side of e and in sight of it (`sees_edge()`), v must be at least one
// interval into the face from e. In an O-grid (period P > 0) i is taken modulo P: against an i
// edge every copy of v counts, against a k edge the nearest. Returns the violated separations.
// With `Edge_side::EXTERIOR`, the same for a vertex that sees e across the exterior (a serif
// facing another across a gap, the far wall of a hole): it stays at least one interval outside;
// not in an O-grid.
template <class K, class Traits>
std::vector<Embedding_constraint> find_overlaps(const Submap_boundary_2<K>& boundary, const std::vector<std::array<int, 2>>& ik,
                                                int period, const Traits& traits, Edge_side side = Edge_side::FACE)
{
  const auto orientation = traits.orientation_2_object();
  if(side == Edge_side::EXTERIOR && period > 0) return {};
  const int outward = side == Edge_side::FACE ? 1 : -1;
  const CGAL::Orientation seen_from = side == Edge_side::FACE ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN;
  // The vertices in a tree over (i modulo the period, k, x, y), so that each edge visits only
  // the few that may overlap it (internal::Overlap_query): O(n log n) for a grid of holes.
  std::vector<internal::Overlap_point> points(ik.size());
  double reach = 0; // the largest |x| + |y|
  for(std::size_t v = 0; v < ik.size(); ++v) {
    const double x = CGAL::to_double(boundary.vertices[v].point.x()), y = CGAL::to_double(boundary.vertices[v].point.y());
    points[v] = internal::Overlap_point{{double(cyclic_index(ik[v][0], period)), double(ik[v][1]), x, y}, v};
    reach = std::max(reach, std::abs(x) + std::abs(y));
  }
  const internal::Overlap_search_tree tree(points);
  std::vector<Embedding_constraint> found;
  std::vector<std::pair<std::size_t, int>> near; // (v, the copy of v in periods), in that order
  for(std::size_t e = 0; e < boundary.edges.size(); ++e) {
    if(e % 1024 == 0) check_time("the interval assignment (embedding check)");
    const std::size_t t = boundary.next(e);
    const auto dir = boundary.edges[e].direction;
    const auto step = logical_step(dir);
    const int along = step[0] != 0 ? 0 : 1;
    const int across = 1 - along;
    const int sign = logical_step(turn(dir, 1))[across]; // the face is on the left
    // Walked from e's source, so that an O-grid loop's last edge is not cut by the period.
    const int end = ik[e][along] + step[along] * boundary.edges[e].intervals;
    const int lo = std::min(ik[e][along], end), hi = std::max(ik[e][along], end);
    // Along an O-grid's i every copy of a vertex inside the range counts: the range is cut
    // into windows of one period each.
    const bool cyclic = period > 0 && along == 0;
    internal::Overlap_query query;
    query.along = along;
    query.across = across;
    query.prune_across = period == 0 || across == 1;
    query.level = ik[e][across];
    query.wrong = outward * sign;
    query.from = {points[e].c[2], points[e].c[3]};
    query.to = {points[t].c[2], points[t].c[3]};
    query.seen_from = side == Edge_side::FACE ? 1 : -1;
    query.margin = 1e-9 * (std::abs(query.to[0] - query.from[0]) + std::abs(query.to[1] - query.from[1])) * 4 * reach;
    // The copies of vertices that lie logically on the wrong side of e, or on it: strictly
    // inside its range, or on an end of e itself (touching it).
    near.clear();
    for(int block = cyclic ? floor_div(lo, period) : 0; block <= (cyclic ? floor_div(hi, period) : 0); ++block) {
      const int offset = cyclic ? block * period : 0;
      query.bottom = (cyclic ? std::max(lo, offset) : lo) - offset;
      query.top = (cyclic ? std::min(hi, offset + period - 1) : hi) - offset;
      tree.for_each(query, [&](const internal::Overlap_point& point) {
        const std::size_t v = point.v;
        if(v == e || v == t) return;
        const int m = cyclic ? (int(point.c[along]) + offset - ik[v][0]) / period
                    : period > 0 ? -floor_div(sign * (ik[v][0] - ik[e][0]) + period / 2, period) * sign // nearest, across e
                    : 0;
        const int v_along = ik[v][along] + (along == 0 ? m * period : 0);
        const int v_across = ik[v][across] + (across == 0 ? m * period : 0);
        const bool inside = v_along > lo && v_along < hi;
        const bool touching = (v_along == lo || v_along == hi) && v_across == ik[e][across];
        if((inside || touching) && outward * sign * (v_across - ik[e][across]) < 1) near.emplace_back(v, m);
      });
    }
    std::sort(near.begin(), near.end());
    for(const auto& [v, m] : near) {
      if(orientation(boundary.vertices[e].point, boundary.vertices[t].point, boundary.vertices[v].point) != seen_from ||
         !sees_edge(boundary, v, e, traits))
        continue;
      const int periods = across == 0 ? m : 0;
      const Separation across_e = outward * sign > 0 ? Separation{v, e, across, periods} : Separation{e, v, across, -periods};
      if(period > 0) { found.push_back(Embedding_constraint{{across_e}, 0}); continue; }
      const auto [low, high] = edge_ends(boundary, e, along);
      found.push_back(Embedding_constraint{{across_e, Separation{low, v, along}, Separation{v, high, along}}, 0});
    }
  }
  return found;
}

// Pairs of edges whose logical segments touch or cross within one interval of `at` (where the
// exact check found an overlap), each as the separation that parts them: not in an O-grid (i wraps), and not
// for edges of one loop less than three steps apart, or next to a REVERSAL, whose slit makes
// nearby edges touch by design.
template <class K>
std::vector<Embedding_constraint> edges_touching_near(const Submap_boundary_2<K>& b, const std::vector<std::array<int, 2>>& ik,
                                                     const std::array<int, 2>& at)
{
  std::vector<Embedding_constraint> found;
  if(b.period > 0) return found;
  const auto box = [&](std::size_t e, int axis) {
    return std::make_pair(std::min(ik[e][axis], ik[b.next(e)][axis]), std::max(ik[e][axis], ik[b.next(e)][axis]));
  };
  const auto near_at = [&](std::size_t e) {
    for(int a = 0; a < 2; ++a) {
      const auto [lo, hi] = box(e, a);
      if(at[a] < lo - 1 || at[a] > hi + 1) return false;
    }
    return true;
  };
  const auto steps_apart = [&](std::size_t e, std::size_t f) {
    if(b.loop_of(e) != b.loop_of(f)) return std::size_t(1000);
    const std::size_t n = b.loop_begin[b.loop_of(e) + 1] - b.loop_begin[b.loop_of(e)];
    const std::size_t d = e > f ? e - f : f - e;
    return std::min(d, n - d);
  };
  const auto by_slit = [&](std::size_t e) {
    std::size_t v = e;
    for(int k = 0; k < 2; ++k) v = b.prev(v);
    for(int k = 0; k < 5; ++k, v = b.next(v))
      if(b.vertices[v].type == -2) return true;
    return false;
  };
  std::vector<std::size_t> close;
  for(std::size_t e = 0; e < b.edges.size(); ++e)
    if(near_at(e) && !by_slit(e)) close.push_back(e);
  for(std::size_t i = 0; i < close.size(); ++i)
    for(std::size_t j = i + 1; j < close.size(); ++j) {
      const std::size_t e = close[i], f = close[j];
      if(steps_apart(e, f) < 3) continue;
      bool touch = true;
      for(int a = 0; a < 2 && touch; ++a) {
        const auto [elo, ehi] = box(e, a);
        const auto [flo, fhi] = box(f, a);
        touch = std::max(elo, flo) <= std::min(ehi, fhi);
      }
      if(!touch) continue;
      std::vector<Separation> sides; // f wholly before or after e, along i or k
      for(int a = 0; a < 2; ++a) {
        const auto [e_low, e_high] = edge_ends(b, e, a);
        const auto [f_low, f_high] = edge_ends(b, f, a);
        sides.push_back(Separation{e_low, f_high, a});
        sides.push_back(Separation{f_low, e_high, a});
      }
      found.push_back(embedding_constraint(sides, ik));
    }
  return found;
}

// The disjunctive interval program may do this much work (reference seconds, add_work()) for
// one corner assignment, all its solves together (its binaries choose between embedding
// constraints, and GLPK's branch and bound can run on; the LP-tight program closes at the root).
constexpr double max_disjunctive_work = 3;

// The sizes, as fractions of the given one, at which `assign_intervals()` looks for the
// constraints that the given size alone does not find.
constexpr double finer_sizes[] = {2, 4};

// Compressed lattices larger than this are not checked here (the fill checks the real one).
constexpr double max_compressed_cells = 2e7;

// Whether a face of one loop has a strictly simple, counter-clockwise logical polygon (the
// vertices at `ik`): no two of its maximal straight runs meet, but consecutive ones at their
// common end. Such a polygon bounds a region the fill meshes, so embedding_overlap() needs no
// lattice, whose compressed cells are (distinct i) x (distinct k): n^2 / 4 for a staircase of n
// vertices. A sweep along i over the runs, O(n log n). Any touching (a slit, a pinch, runs along
// one line) says no, as a crossing does, and the lattice decides.
template <class K>
bool is_simple_counterclockwise(const Submap_boundary_2<K>& b, const std::vector<std::array<int, 2>>& ik)
{
  if(b.number_of_loops() != 1 || b.period != 0) return false;
  // The runs' ends, where the direction changes; a run that turns back is a slit.
  const std::size_t n = b.edges.size();
  std::vector<std::size_t> ends;
  for(std::size_t e = 0; e < n; ++e) {
    const Logical_direction before = b.edges[(e + n - 1) % n].direction, here = b.edges[e].direction;
    if(here == turn(before, 2)) return false;
    if(here != before) ends.push_back(e);
  }
  const std::size_t m = ends.size();
  if(m < 4) return false;
  struct Run { int at, from, to; std::size_t id; }; // along a line at `at`, from <= to
  std::vector<Run> across_i, across_k;               // runs along i (at k) and along k (at i)
  for(std::size_t r = 0; r < m; ++r) {
    const auto& p = ik[ends[r]];
    const auto& q = ik[ends[(r + 1) % m]];
    if(p[1] == q[1]) across_i.push_back({p[1], std::min(p[0], q[0]), std::max(p[0], q[0]), r});
    else across_k.push_back({p[0], std::min(p[1], q[1]), std::max(p[1], q[1]), r});
  }
  const auto consecutive = [&](std::size_t r, std::size_t s) { return (r + 1) % m == s || (s + 1) % m == r; };
  // Events along i: runs along i start, runs along k are met, runs along i end, in that order
  // at one i, so that touching counts.
  struct Event { int i, kind; std::size_t run; };
  std::vector<Event> events;
  for(std::size_t h = 0; h < across_i.size(); ++h) {
    events.push_back({across_i[h].from, 0, h});
    events.push_back({across_i[h].to, 2, h});
  }
  for(std::size_t v = 0; v < across_k.size(); ++v) events.push_back({across_k[v].at, 1, v});
  std::sort(events.begin(), events.end(), [](const Event& x, const Event& y) { return std::tie(x.i, x.kind, x.run) < std::tie(y.i, y.kind, y.run); });
  std::set<std::pair<int, std::size_t>> open; // runs along i that span the sweep's i: (k, run)
  for(std::size_t e = 0; e < events.size();) {
    std::size_t f = e;
    std::vector<const Run*> at_i; // the runs along k at this i
    for(; f < events.size() && events[f].i == events[e].i; ++f) {
      if(events[f].kind == 0) {
        const Run& h = across_i[events[f].run];
        const auto same_line = open.lower_bound({h.at, 0});
        if(same_line != open.end() && same_line->first == h.at) return false; // two runs along one line meet
        open.insert({h.at, h.id});
      } else if(events[f].kind == 1) {
        const Run& v = across_k[events[f].run];
        for(auto it = open.lower_bound({v.from, 0}); it != open.end() && it->first <= v.to; ++it)
          if(!consecutive(it->second, v.id)) return false;
        at_i.push_back(&v);
      } else {
        open.erase({across_i[events[f].run].at, across_i[events[f].run].id});
      }
    }
    std::sort(at_i.begin(), at_i.end(), [](const Run* r, const Run* t) { return r->from < t->from; });
    for(std::size_t r = 1; r < at_i.size(); ++r)
      if(at_i[r]->from <= at_i[r - 1]->to) return false; // two runs along one line meet
    e = f;
  }
  // Simple: counter-clockwise if the run leaving its lowest corner of least i goes along +i.
  std::size_t first = 0;
  for(std::size_t r = 1; r < m; ++r)
    if(ik[ends[r]] < ik[ends[first]]) first = r;
  return b.edges[ends[first]].direction == Logical_direction::PLUS_I;
}

// Exactly whether the logical polygon (the vertices at `ik`, i modulo `period` if > 0) bounds
// a region the fill can mesh: the fill's own rasterization and node building, run on the
// lattice compressed to the distinct coordinates of the vertices and one point between each
// two (the region is the same product of intervals between them). Returns the place of the
// first overlap found, in logical coordinates, or nothing.
template <class K>
std::optional<std::array<int, 2>> compressed_lattice_overlap(const Submap_boundary_2<K>& b, const std::vector<std::array<int, 2>>& ik,
                                                             int period)
{
  // Distinct coordinates (i modulo the period), and each value's compressed index 2 * rank.
  std::array<std::vector<int>, 2> values;
  const auto wrapped = [&](int i) { return period > 0 ? ((i % period) + period) % period : i; };
  for(const auto& p : ik) { values[0].push_back(wrapped(p[0])); values[1].push_back(p[1]); }
  for(auto& v : values) { std::sort(v.begin(), v.end()); v.erase(std::unique(v.begin(), v.end()), v.end()); }
  if(double(2 * values[0].size() + 1) * double(2 * values[1].size() + 1) > max_compressed_cells) return std::nullopt;
  const auto rank = [&](int axis, int x) { return int(std::lower_bound(values[axis].begin(), values[axis].end(), x) - values[axis].begin()); };
  const int compressed_period = period > 0 ? 2 * int(values[0].size()) : 0;
  // Each loop as compressed unit steps: an edge of n intervals along an axis passes every
  // distinct value on its way, two compressed steps from one to the next.
  std::vector<std::vector<std::array<int, 2>>> loops(b.number_of_loops());
  for(std::size_t l = 0; l < b.number_of_loops(); ++l)
    for(std::size_t e = b.loop_begin[l]; e < b.loop_begin[l + 1]; ++e) {
      const auto step = logical_step(b.edges[e].direction);
      const int axis = step[0] != 0 ? 0 : 1, sign = step[axis];
      const bool cyclic = axis == 0 && period > 0;
      const std::vector<int>& v = values[axis];
      std::array<int, 2> c{{2 * rank(0, wrapped(ik[e][0])), 2 * rank(1, ik[e][1])}};
      int j = c[axis] / 2, travelled = 0; // the value the walk is at, and the intervals covered
      const int length = b.edges[e].intervals, m = int(v.size());
      while(travelled < length) {
        loops[l].push_back(c);
        const int next = cyclic ? ((j + sign) % m + m) % m : j + sign;
        const int gap = cyclic ? (m == 1 ? period : ((sign * (v[next] - v[j])) % period + period) % period) : sign * (v[next] - v[j]);
        travelled += gap;
        c[axis] += sign;
        if(cyclic) c[axis] = ((c[axis] % compressed_period) + compressed_period) % compressed_period;
        loops[l].push_back(c);
        c[axis] += sign;
        if(cyclic) c[axis] = ((c[axis] % compressed_period) + compressed_period) % compressed_period;
        j = next;
      }
    }
  struct Overlap { std::array<int, 2> at; };
  try {
    Quad_mesh_2<K> topology;
    lattice_topology(loops, compressed_period, topology, [](const std::array<int, 2>& at) { return Overlap{at}; },
                     [](std::uint32_t) {}, [](std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, const void*) {});
  } catch(const Overlap& o) {
    std::array<int, 2> at;
    for(int a = 0; a < 2; ++a) {
      const int c = cyclic_index(o.at[a], a == 0 ? compressed_period : 0);
      at[a] = values[a][std::min<std::size_t>(c / 2, values[a].size() - 1)] + (c % 2);
    }
    return at;
  }
  return std::nullopt;
}

// The same, at once where the polygon is one simple counter-clockwise loop.
template <class K>
std::optional<std::array<int, 2>> embedding_overlap(const Submap_boundary_2<K>& b, const std::vector<std::array<int, 2>>& ik,
                                                    int period)
{
  if(period == 0 && is_simple_counterclockwise(b, ik)) return std::nullopt;
  return compressed_lattice_overlap(b, ik, period);
}

// Where each hole's first vertex goes in logical space, estimated from the geometry: the
// least-squares affine map from physical to logical coordinates of the outer loop's vertices
// (logical coordinates walked with the goals), applied to the hole. Feeds a weak placement
// objective; the separations, not this, keep the holes inside.
template <class K, class Traits>
std::vector<std::array<double, 2>> estimate_origins(const Submap_boundary_2<K>& b, double size, const Traits& traits)
{
  std::vector<std::array<double, 2>> estimate(b.number_of_loops(), {{0, 0}});
  if(b.number_of_loops() < 2) return estimate;
  // Normal equations of [x y 1] -> i and -> k over the outer loop, centred for conditioning.
  double mx = 0, my = 0;
  const std::size_t m = b.loop_begin[1];
  for(std::size_t v = 0; v < m; ++v) { mx += CGAL::to_double(b.vertices[v].point.x()) / m; my += CGAL::to_double(b.vertices[v].point.y()) / m; }
  double sxx = 0, sxy = 0, syy = 0, si[2] = {0, 0}, sxi[2] = {0, 0}, syi[2] = {0, 0};
  std::array<double, 2> walk{{0, 0}};
  for(std::size_t v = 0; v < m; ++v) {
    const double x = CGAL::to_double(b.vertices[v].point.x()) - mx, y = CGAL::to_double(b.vertices[v].point.y()) - my;
    sxx += x * x; sxy += x * y; syy += y * y;
    for(int a = 0; a < 2; ++a) { si[a] += walk[a]; sxi[a] += x * walk[a]; syi[a] += y * walk[a]; }
    const auto step = logical_step(b.edges[v].direction);
    for(int a = 0; a < 2; ++a) walk[a] += step[a] * b.edges[v].goal;
  }
  if(b.embedding == Map_embedding::O_GRID) {
    // Polar, around the O-grid's hole: each hole's first vertex sits across from the outer
    // vertex nearest to it in angle, its distance in sizes further in k. Its i is a fraction of
    // the period (the walk with the goals does not know the period the program will choose).
    const std::array<double, 2> c = b.loop_centroid(b.o_grid_hole);
    const auto angle = [&](std::size_t v) {
      return std::atan2(CGAL::to_double(b.vertices[v].point.y()) - c[1], CGAL::to_double(b.vertices[v].point.x()) - c[0]);
    };
    std::vector<std::array<double, 2>> outer_walk(m);
    walk = {{0, 0}};
    for(std::size_t v = 0; v < m; ++v) {
      outer_walk[v] = walk;
      const auto step = logical_step(b.edges[v].direction);
      for(int a = 0; a < 2; ++a) walk[a] += step[a] * b.edges[v].goal;
    }
    for(std::size_t l = 1; l < b.number_of_loops(); ++l) {
      const std::size_t h = b.loop_begin[l];
      std::size_t nearest = 0;
      double gap = 1e300;
      for(std::size_t v = 0; v < m; ++v) {
        const double d = std::abs(std::remainder(angle(v) - angle(h), 2 * CGAL_PI));
        if(d < gap) { gap = d; nearest = v; }
      }
      const double depth = std::sqrt(CGAL::to_double(traits.compute_squared_distance_2_object()(b.vertices[nearest].point, b.vertices[h].point))) / size;
      estimate[l] = {{walk[0] > 0 ? outer_walk[nearest][0] / walk[0] : 0.0, outer_walk[nearest][1] + depth}};
    }
    return estimate;
  }
  const double det = sxx * syy - sxy * sxy;
  if(!(std::abs(det) > 0)) return estimate;
  for(std::size_t l = 1; l < b.number_of_loops(); ++l) {
    const auto& p = b.vertices[b.loop_begin[l]].point;
    const double x = CGAL::to_double(p.x()) - mx, y = CGAL::to_double(p.y()) - my;
    for(int a = 0; a < 2; ++a) {
      const double cx = (syy * sxi[a] - sxy * syi[a]) / det, cy = (sxx * syi[a] - sxy * sxi[a]) / det;
      estimate[l][a] = quantize(si[a] / m + cx * x + cy * y, goal_quantum); // a centred hole's .5 stays a tie
    }
  }
  return estimate;
}

// Relative deviation of n intervals from the goal g.
inline double relative_deviation(int n, double g) { return std::abs(n - g) / g; }

// Every edge's length, and no count fixed yet.
template <class K, class Traits>
void measure_edges(Submap_boundary_2<K>& b, const Traits& traits)
{
  for(std::size_t e = 0; e < b.edges.size(); ++e) {
    auto& edge = b.edges[e];
    edge.length = std::sqrt(CGAL::to_double(traits.compute_squared_distance_2_object()(b.vertices[e].point, b.vertices[b.next(e)].point)));
    edge.user_fixed = false;
  }
}

// Every edge's goal at element size `size`: its length in elements, at least 1.
template <class K>
void set_goals(Submap_boundary_2<K>& b, double size)
{
  for(auto& edge : b.edges) edge.goal = std::max(1.0, quantize(edge.length / size, goal_quantum));
}

// The faces of one interval program and the count variable of each of their edges: a face
// alone, with a variable per edge, or the faces of a model, whose shared edges share one.
template <class K>
struct Interval_system
{
  std::vector<Submap_boundary_2<K>*> faces;
  std::vector<std::vector<std::size_t>> variable;            // [face][edge]: its count's variable
  std::vector<std::pair<std::size_t, std::size_t>> edge_of;  // per variable, a (face, edge) of it
  std::vector<std::vector<Embedding_constraint>> constraints; // per face
  std::vector<std::vector<std::array<double, 2>>> estimate;   // per face: where its holes go
  std::vector<std::vector<std::size_t>> one_interval;          // per face: its edges fixed to one interval (a model's widened chords)
  // No counts that meet the faces' constraints deviate less than this (a model's: the largest
  // optimum of a face alone whose embedding needed no constraint); solve_minimax() tries it first.
  std::optional<double> lower_bound;

  explicit Interval_system(Submap_boundary_2<K>& boundary) : faces{&boundary}, variable(1), constraints(1), estimate(1)
  {
    for(std::size_t e = 0; e < boundary.edges.size(); ++e) {
      edge_of.emplace_back(0, e);
      variable[0].push_back(e);
    }
  }
  Interval_system() = default;
  std::size_t number_of_variables() const { return edge_of.size(); }
  const Boundary_edge_2& edge(std::size_t x) const { return faces[edge_of[x].first]->edges[edge_of[x].second]; }
};

// No count, and no O-grid's period, exceeds this; a period is at least 3.
constexpr double most_intervals = 1e8;
constexpr int least_period = 3;

// Interval counts within z of every goal: [lo_x, hi_x] for every variable (fixed edges: their count).
template <class K>
bool bounds_at(const Interval_system<K>& system, double z, std::vector<int>& lo, std::vector<int>& hi)
{
  const std::size_t n = system.number_of_variables();
  lo.resize(n); hi.resize(n);
  for(std::size_t e = 0; e < n; ++e) {
    const auto& edge = system.edge(e);
    if(edge.user_fixed) { lo[e] = hi[e] = edge.intervals; continue; }
    const double slack = z * edge.goal * (1 + 1e-12) + 1e-12;
    lo[e] = static_cast<int>(std::max(1.0, std::ceil(edge.goal - slack))); // slack may pass any int: clamp first
    hi[e] = static_cast<int>(std::min(most_intervals, std::floor(edge.goal + slack)));
    if(lo[e] > hi[e]) return false;
  }
  return true;
}

// The interval program for counts within [lo, hi]: closure per loop and axis, the separations,
// and (if `minimise`) the sum of relative deviations, as the convex interpolation of
// |n - g| / g between consecutive integers. Closure rows have one +-1 per variable, so with
// integer breakpoints the LP relaxation is integral but for the separations: GLPK closes it at
// the root. Returns false if infeasible; sets the counts of every face on success.
template <class MIPTraits, class K>
bool solve_interval_program(Interval_system<K>& system, const std::vector<int>& lo, const std::vector<int>& hi,
                            double disjunctive_work, bool minimise, Interval_assignment_report& report)
{
  using Variable = typename MIPTraits::Variable;
  const std::size_t n = system.number_of_variables();
  MIPTraits program;
  std::vector<Variable*> x(n);
  auto* objective = program.create_objective(MIPTraits::Linear_objective::MINIMIZE);
  // weight * |x - target| for an integer x in [lo, hi], as its interpolation between integers:
  // x = a + up1 + up2 - down with a = floor(target) clamped into [lo, hi]. The row adds unit
  // columns to rows that are differences of coordinates, so it keeps the matrix totally
  // unimodular and the right-hand side integral: the LP relaxation's optimum is integral.
  const auto deviation = [&](Variable* count, double low, double high, double target, double weight) {
    const double a = std::min(high, std::max(low, std::floor(target)));
    auto* split = program.create_constraint(a, a);
    split->add_coefficient(count, 1.0);
    Variable* up1 = program.create_variable(Variable::CONTINUOUS, 0, std::min(1.0, high - a));
    Variable* up2 = program.create_variable(Variable::CONTINUOUS, 0, std::max(0.0, high - a - 1));
    Variable* down = program.create_variable(Variable::CONTINUOUS, 0, a - low);
    split->add_coefficient(up1, -1.0);
    split->add_coefficient(up2, -1.0);
    split->add_coefficient(down, 1.0);
    objective->add_coefficient(up1, weight * (std::abs(a + 1 - target) - std::abs(a - target)));
    objective->add_coefficient(up2, weight);
    objective->add_coefficient(down, weight);
  };
  for(std::size_t e = 0; e < n; ++e) {
    x[e] = program.create_variable(Variable::INTEGER, lo[e], hi[e], "n" + std::to_string(e));
    const auto& edge = system.edge(e);
    if(!minimise || edge.user_fixed || lo[e] == hi[e]) continue;
    deviation(x[e], lo[e], hi[e], edge.goal, 1.0 / edge.goal);
  }
  const bool disjunctive = disjunctive_work > 0;
  // Each face's rows, over the variables of its edges.
  std::vector<Variable*> period(system.faces.size(), nullptr);
  std::vector<std::vector<std::array<Variable*, 2>>> origin(system.faces.size());
  for(std::size_t f = 0; f < system.faces.size(); ++f) {
    const Submap_boundary_2<K>& boundary = *system.faces[f];
    const auto count = [&](std::size_t e) { return x[system.variable[f][e]]; };
    const auto& estimate = system.estimate[f];
    // An O-grid's outer loop goes once round the period P in +i, its hole once in -i.
    const bool o_grid = boundary.embedding == Map_embedding::O_GRID;
    if(o_grid) period[f] = program.create_variable(Variable::INTEGER, least_period, most_intervals, "period");
    for(std::size_t l = 0; l < boundary.number_of_loops(); ++l)
      for(int axis = 0; axis < 2; ++axis) {
        auto* closure = program.create_constraint(0, 0);
        for(std::size_t e = boundary.loop_begin[l]; e < boundary.loop_begin[l + 1]; ++e)
          if(const int s = logical_step(boundary.edges[e].direction)[axis]) closure->add_coefficient(count(e), s);
        if(axis == 0 && boundary.is_periodic_loop(l)) closure->add_coefficient(period[f], l == 0 ? -1.0 : 1.0);
      }
    // No two coordinates of an embedding are further apart than the boundary is long.
    double extent = 4;
    for(std::size_t e = 0; e < boundary.edges.size(); ++e) extent += hi[system.variable[f][e]];
    // The placement of each hole: integer origins, pulled (weakly) toward the least-squares
    // estimate from the geometry so that the mesh is not sheared.
    const double placement_weight = 1e-3;
    origin[f].assign(boundary.number_of_loops(), {{nullptr, nullptr}});
    for(std::size_t l = 1; l < boundary.number_of_loops(); ++l)
      for(int axis = 0; axis < 2; ++axis) {
        Variable*& o = origin[f][l][axis];
        o = program.create_variable(Variable::INTEGER, -extent, extent, "origin" + std::to_string(l) + "_" + std::to_string(axis));
        if(!minimise) continue;
        if(!(o_grid && axis == 0)) { deviation(o, -extent, extent, estimate[l][axis], placement_weight); continue; }
        // The estimate is a fraction of the period: gap >= |origin - estimate * P|.
        Variable* gap = program.create_variable(Variable::CONTINUOUS, 0, Variable::infinity());
        for(double sign : {1.0, -1.0}) {
          auto* row = program.create_constraint(0.0, Variable::infinity());
          row->add_coefficient(gap, 1.0);
          row->add_coefficient(o, -sign);
          row->add_coefficient(period[f], sign * estimate[l][axis]);
        }
        objective->add_coefficient(gap, placement_weight);
      }
    // coordinate(a) - coordinate(b) (+ periods P) >= 1: origins plus the steps from the start of
    // each loop; in the disjunctive program relaxed by `extent` unless its binary `on` is 1.
    const auto separate = [&](const Separation& s, Variable* on) {
      auto* c = program.create_constraint(on ? 1 - 2 * extent : 1, Variable::infinity());
      std::map<std::size_t, double> coefficient; // per variable
      for(const auto& [v, sign] : {std::make_pair(s.a, 1.0), std::make_pair(s.b, -1.0)}) {
        const std::size_t l = boundary.loop_of(v);
        for(std::size_t e = boundary.loop_begin[l]; e < v; ++e)
          coefficient[system.variable[f][e]] += sign * logical_step(boundary.edges[e].direction)[s.axis];
        if(origin[f][l][s.axis]) c->add_coefficient(origin[f][l][s.axis], sign); // the same loop's cancel out
      }
      for(const auto& [e, value] : coefficient)
        if(value != 0) c->add_coefficient(x[e], value);
      if(s.periods != 0) c->add_coefficient(period[f], s.periods);
      if(on) c->add_coefficient(on, -2 * extent);
    };
    for(const auto& c : system.constraints[f]) {
      if(!disjunctive || c.alternatives.size() == 1) { separate(c.alternatives[c.chosen], nullptr); continue; }
      auto* some = program.create_constraint(1, Variable::infinity());
      for(const Separation& s : c.alternatives) {
        Variable* on = program.create_variable(Variable::BINARY, 0, 1);
        some->add_coefficient(on, 1.0);
        separate(s, on);
      }
    }
  }
  std::string message;
  ++report.solver_calls;
  if(!solve_program(program, report.seconds, message, "the interval assignment",
                    disjunctive ? disjunctive_work : std::numeric_limits<double>::infinity()))
    return false;
  for(std::size_t f = 0; f < system.faces.size(); ++f) {
    Submap_boundary_2<K>& boundary = *system.faces[f];
    for(std::size_t e = 0; e < boundary.edges.size(); ++e) boundary.edges[e].intervals = integer_value(x[system.variable[f][e]]);
    boundary.period = period[f] ? integer_value(period[f]) : 0;
    boundary.loop_origin.assign(boundary.number_of_loops(), {{0, 0}});
    for(std::size_t l = 1; l < boundary.number_of_loops(); ++l)
      for(int axis = 0; axis < 2; ++axis) boundary.loop_origin[l][axis] = integer_value(origin[f][l][axis]);
  }
  return true;
}

// Whether the program is the closure rows alone: one face (a model's faces share counts) with
// a variable per edge and no embedding constraint. Its feasibility within bounds is then a sum
// per loop and axis (`closes()`), exact and linear: every first round of a face, and the whole
// program of a long boundary that needs no constraint (a zigzag, a finely sampled curve).
template <class K>
bool closure_only(const Interval_system<K>& system)
{
  return system.faces.size() == 1 && system.constraints[0].empty() && system.number_of_variables() == system.faces[0]->edges.size();
}

// The least and the greatest sum of loop l's signed steps along `axis` with counts within
// [lo, hi]; every integer between them is a sum too, each count taking every integer in its
// range.
template <class K>
std::array<long long, 2> sum_range(const Interval_system<K>& system, const std::vector<int>& lo, const std::vector<int>& hi,
                                   std::size_t l, int axis)
{
  const Submap_boundary_2<K>& b = *system.faces[0];
  std::array<long long, 2> range{0, 0};
  for(std::size_t e = b.loop_begin[l]; e < b.loop_begin[l + 1]; ++e) {
    const int s = logical_step(b.edges[e].direction)[axis];
    const std::size_t x = system.variable[0][e];
    if(s > 0) { range[0] += lo[x]; range[1] += hi[x]; }
    if(s < 0) { range[0] -= hi[x]; range[1] -= lo[x]; }
  }
  return range;
}

// The periods, at least 3, that an O-grid's two periodic loops can both go round along i with
// counts within [lo, hi] (the outer loop in +i, the hole in -i); empty if the first passes the
// second. Any period for a face that is no O-grid.
template <class K>
std::array<long long, 2> period_range(const Interval_system<K>& system, const std::vector<int>& lo, const std::vector<int>& hi)
{
  const Submap_boundary_2<K>& b = *system.faces[0];
  std::array<long long, 2> range{least_period, static_cast<long long>(most_intervals)};
  if(b.embedding != Map_embedding::O_GRID) return range;
  const auto outer = sum_range(system, lo, hi, 0, 0), hole = sum_range(system, lo, hi, b.o_grid_hole, 0);
  return {std::max({range[0], outer[0], -hole[1]}), std::min({range[1], outer[1], -hole[0]})};
}

// Whether counts within [lo, hi] close every loop of a closure-only system: each loop and axis
// whose sum range holds 0, and an O-grid's periodic loops along i one common period.
template <class K>
bool closes(const Interval_system<K>& system, const std::vector<int>& lo, const std::vector<int>& hi)
{
  const Submap_boundary_2<K>& b = *system.faces[0];
  for(std::size_t l = 0; l < b.number_of_loops(); ++l)
    for(int axis = 0; axis < 2; ++axis) {
      if(axis == 0 && b.is_periodic_loop(l)) continue;
      const auto range = sum_range(system, lo, hi, l, axis);
      if(range[0] > 0 || range[1] < 0) return false;
    }
  const auto periods = period_range(system, lo, hi);
  return periods[0] <= periods[1];
}

// The nearest integer to x, a tie to the lower one: where the interval program's
// interpolation of |n - x| leaves its count when nothing pulls it.
inline int nearest_integer(double x) { return static_cast<int>(std::ceil(x - 0.5)); }

// The optimum of a closure-only program without the solver. Each loop and axis is one equality
// with unit coefficients over counts of its own, a separable convex program: every count starts
// at the integer nearest its goal within [lo, hi], and the loop's imbalance is removed by the
// cheapest unit changes of count, cheapest first (at one cost, lowering counts before raising
// them), changes of one cost and sense shared evenly; the relative deviation's slope is 1 / goal
// past the first change, so each count offers two runs of changes. An O-grid's period P ties its
// two periodic loops along i (the outer one sums to P, the hole to -P): the cost of each as a
// function of P is convex, so their sum's least P is found by bisection on its slope, and the
// integers near it are searched for the least objective with the holes' placement, which in an
// O-grid is a fraction of P (`solve_interval_program()`: weight 1e-3 times each hole's distance
// to its estimate; the least such P at a tie). No constraint places the holes otherwise: each
// origin is the integer nearest its estimate. Linear after a sort, where GLPK's simplex is
// quadratic in the edges (5.8 s at 2 x 10^4; an O-grid of 10^4 edges whose counts have room:
// 4.8 s).
template <class K>
void solve_closure(Interval_system<K>& system, const std::vector<int>& lo, const std::vector<int>& hi)
{
  CGAL_precondition(closure_only(system));
  Submap_boundary_2<K>& b = *system.faces[0];
  const auto& x = system.variable[0];
  const auto& estimate = system.estimate[0];
  const auto movable = [&](std::size_t e) { return !b.edges[e].user_fixed && lo[x[e]] < hi[x[e]]; };
  for(std::size_t e = 0; e < b.edges.size(); ++e)
    b.edges[e].intervals = std::clamp(movable(e) ? nearest_integer(b.edges[e].goal) : lo[x[e]], lo[x[e]], hi[x[e]]);
  const auto sum = [&](std::size_t l, int axis) {
    long long total = 0;
    for(std::size_t e = b.loop_begin[l]; e < b.loop_begin[l + 1]; ++e) total += logical_step(b.edges[e].direction)[axis] * b.edges[e].intervals;
    return total;
  };
  // The unit changes of count that move loop l's sum along `axis` by one in `sense` (+-1), as runs
  // of one cost, sorted: cheapest first, at one cost lowering a count before raising one.
  struct Run { double cost; std::size_t edge; int units; int change; };
  const auto runs_of = [&](std::size_t l, int axis, int sense) {
    std::vector<Run> runs;
    for(std::size_t e = b.loop_begin[l]; e < b.loop_begin[l + 1]; ++e) {
      const int step = logical_step(b.edges[e].direction)[axis];
      if(step == 0 || !movable(e)) continue;
      const int n = b.edges[e].intervals, d = sense * step, room = d > 0 ? hi[x[e]] - n : n - lo[x[e]];
      const double g = b.edges[e].goal;
      if(room > 0) runs.push_back(Run{(std::abs(n + d - g) - std::abs(n - g)) / g, e, 1, d});
      if(room > 1) runs.push_back(Run{1 / g, e, room - 1, d});
    }
    std::stable_sort(runs.begin(), runs.end(), [](const Run& r, const Run& s) { return std::make_pair(r.cost, r.change) < std::make_pair(s.cost, s.change); });
    return runs;
  };
  // Moves loop l's sum along `axis` by `amount`.
  const auto shift = [&](std::size_t l, int axis, long long amount) {
    if(amount == 0) return;
    const std::vector<Run> runs = runs_of(l, axis, amount > 0 ? 1 : -1);
    long long left = amount > 0 ? amount : -amount;
    for(std::size_t r = 0; r < runs.size() && left > 0;) {
      // Runs of one cost and sense share the units as evenly as their room allows (the
      // remainder to the lower edges), so that a symmetric face's equal edges get equal
      // counts; an edge whose two runs cost the same is one run here.
      std::vector<Run> tie;
      for(const auto key = std::make_pair(runs[r].cost, runs[r].change); r < runs.size() && std::make_pair(runs[r].cost, runs[r].change) == key; ++r) {
        if(!tie.empty() && tie.back().edge == runs[r].edge) tie.back().units += runs[r].units;
        else tie.push_back(runs[r]);
      }
      std::vector<int> room;
      for(const Run& t : tie) room.push_back(t.units);
      std::sort(room.begin(), room.end());
      long long share = left, level = 0; // every run gets min(its room, level), then one more
      std::size_t full = 0;               // runs whose room is below the level
      while(full < room.size() && (room[full] - level) * static_cast<long long>(room.size() - full) <= share) {
        share -= (room[full] - level) * static_cast<long long>(room.size() - full);
        level = room[full++];
      }
      if(full < room.size()) { level += share / static_cast<long long>(room.size() - full); share %= static_cast<long long>(room.size() - full); }
      for(const Run& t : tie) {
        long long units = std::min<long long>(t.units, level);
        if(t.units > level && share > 0) { ++units; --share; }
        b.edges[t.edge].intervals += t.change * static_cast<int>(units);
        left -= units;
      }
    }
    CGAL_assertion(left == 0); // closes() said the bounds allow it
  };
  b.period = 0;
  b.loop_origin.assign(b.number_of_loops(), {{0, 0}});
  for(std::size_t l = 1; l < b.number_of_loops(); ++l)
    for(int axis = 0; axis < 2; ++axis) b.loop_origin[l][axis] = nearest_integer(estimate[l][axis]);
  for(std::size_t l = 0; l < b.number_of_loops(); ++l)
    for(int axis = 0; axis < 2; ++axis)
      if(!(axis == 0 && b.is_periodic_loop(l))) shift(l, axis, -sum(l, axis));
  if(b.embedding != Map_embedding::O_GRID) return;
  // The cost of moving a periodic loop's sum by t units (either sense), from its runs' prefix sums.
  struct Curve { std::vector<long long> units; std::vector<double> cost; };
  const auto curve = [&](std::size_t l, int sense) {
    Curve c{{0}, {0.0}};
    for(const Run& r : runs_of(l, 0, sense)) {
      c.units.push_back(c.units.back() + r.units);
      c.cost.push_back(c.cost.back() + r.cost * r.units);
    }
    return c;
  };
  const auto cost_of = [](const Curve& c, long long t) { // t within the curve's units
    const std::size_t r = std::upper_bound(c.units.begin(), c.units.end(), t) - c.units.begin() - 1;
    if(r + 1 >= c.units.size()) return c.cost[r];
    return c.cost[r] + (c.cost[r + 1] - c.cost[r]) / double(c.units[r + 1] - c.units[r]) * double(t - c.units[r]);
  };
  const std::size_t h = b.o_grid_hole;
  const long long outer = sum(0, 0), hole = -sum(h, 0); // each loop's period at its nearest counts
  const std::array<Curve, 2> outer_curve{curve(0, -1), curve(0, 1)}, hole_curve{curve(h, -1), curve(h, 1)};
  const auto periods = period_range(system, lo, hi);
  const long long low = periods[0], high = periods[1];
  CGAL_assertion(low <= high); // closes() said the bounds allow it
  const auto counts_cost = [&](long long p) {
    return cost_of(outer_curve[p > outer], p > outer ? p - outer : outer - p) + cost_of(hole_curve[p < hole], p > hole ? p - hole : hole - p);
  };
  const auto placement = [&](long long p) {
    double total = 0;
    for(std::size_t l = 1; l < b.number_of_loops(); ++l) {
      const double at = estimate[l][0] * double(p);
      total += std::abs(at - nearest_integer(at));
    }
    return 1e-3 * total;
  };
  long long a = std::clamp(std::min(outer, hole), low, high), z = std::clamp(std::max(outer, hole), low, high);
  while(a < z) { // the least P where the counts' cost stops falling
    const long long m = a + (z - a) / 2;
    if(counts_cost(m + 1) - counts_cost(m) >= -1e-12) z = m;
    else a = m + 1;
  }
  // The placement costs at most half of 1e-3 a hole: no P whose counts cost more than that over
  // the least can be better.
  const double least = counts_cost(a), reach = 0.5e-3 * double(b.number_of_loops()) + 1e-12;
  long long best = a;
  double best_cost = least + placement(a);
  for(int sense : {-1, 1})
    for(long long p = a + sense; p >= low && p <= high; p += sense) {
      const double counts = counts_cost(p);
      if(counts > least + reach) break;
      const double c = counts + placement(p);
      if(c < best_cost - 1e-12 || (c <= best_cost + 1e-12 && p < best)) { best = p; best_cost = c; }
    }
  shift(0, 0, best - outer);
  shift(h, 0, hole - best);
  b.period = static_cast<int>(best);
  for(std::size_t l = 1; l < b.number_of_loops(); ++l) b.loop_origin[l][0] = nearest_integer(estimate[l][0] * double(best));
}

// The least z for which counts within z of their goals satisfy the constraints: a binary
// search over the candidate deviations, each step a feasibility program (a sum test where the
// program is `closure_only()`). (The minimax MIP itself has a relaxation of 0 against, on a
// polyline disk, 0.32, and GLPK's branch and bound does not finish on 32 symmetric edges.)
// Returns a negative value if no z is feasible.
template <class MIPTraits, class K>
double smallest_feasible_deviation(Interval_system<K>& system, double disjunctive_work, Interval_assignment_report& report)
{
  std::vector<double> candidates{0.0};
  for(std::size_t x = 0; x < system.number_of_variables(); ++x) {
    const auto& edge = system.edge(x);
    if(edge.user_fixed) continue;
    const int top = static_cast<int>(std::ceil(2 * edge.goal)) + 1;
    for(int m = std::max(1, static_cast<int>(std::floor(edge.goal)) - 1); m <= top; ++m)
      candidates.push_back(relative_deviation(m, edge.goal));
    candidates.push_back(relative_deviation(1, edge.goal));
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  if(system.lower_bound) // none below it can be met (solve_minimax() tried the bound itself)
    candidates.erase(candidates.begin(), std::lower_bound(candidates.begin(), candidates.end(), *system.lower_bound * (1 - 1e-9)));
  std::vector<int> lo, hi;
  if(closure_only(system)) {
    const auto closing = [&](double z) { return bounds_at(system, z, lo, hi) && closes(system, lo, hi); };
    if(!candidates.empty() && closing(candidates.back())) return least_feasible(candidates, closing);
    // Sides that match only far beyond twice their goals (a staircase of many steps against a
    // short side): bisection on z itself, whose feasibility changes only where a bound does,
    // up to the deviation at which every count may reach its largest value.
    double low = candidates.empty() ? 0.0 : candidates.back(), high = most_intervals;
    if(!closing(high)) return -1;
    for(double mid = low + (high - low) / 2; mid > low && mid < high; mid = low + (high - low) / 2)
      (closing(mid) ? high : low) = mid;
    return high;
  }
  candidates.push_back(1e3); // last resort, for embedding constraints that need far more than 2g
  const auto feasible = [&](double z) {
    return bounds_at(system, z, lo, hi) && solve_interval_program<MIPTraits>(system, lo, hi, disjunctive_work, false, report);
  };
  if(!feasible(candidates.back())) return -1;
  return least_feasible(candidates, feasible);
}

// The counts of least largest, then least total, relative deviation that meet every face's
// constraints; returns that largest deviation, or nothing if no counts meet them.
// `disjunctive_work()` gives each of the two searches the work the disjunctive program has
// left (0: the LP-tight program).
template <class MIPTraits, class K, class Budget>
std::optional<double> solve_minimax(Interval_system<K>& system, Budget disjunctive_work, Interval_assignment_report& report)
{
  std::vector<int> lo, hi;
  // A lower bound that counts can meet is the least deviation: then one solve, of the total,
  // does both criteria. Where a model's faces agree on their own counts, it is met, and so is
  // mostly the last round's deviation when a round's new constraints did not raise it.
  if(system.lower_bound && bounds_at(system, *system.lower_bound, lo, hi) &&
     solve_interval_program<MIPTraits>(system, lo, hi, disjunctive_work(), true, report))
    return system.lower_bound;
  const double z = smallest_feasible_deviation<MIPTraits>(system, disjunctive_work(), report);
  if(!(z >= 0 && bounds_at(system, z, lo, hi))) return std::nullopt;
  if(closure_only(system)) {
    solve_closure(system, lo, hi);
    return z;
  }
  if(!solve_interval_program<MIPTraits>(system, lo, hi, disjunctive_work(), true, report)) return std::nullopt;
  return z;
}

// The rounds of one embedding search add constraints and change nothing else, so no round's
// least deviation is below the last one's: the next round tries it first (solve_minimax()).
template <class K>
void raise_lower_bound(Interval_system<K>& system, double z)
{
  system.lower_bound = std::max(system.lower_bound.value_or(z), z);
}

// One check of the embedding at `ik`, adding the constraints it violates through `add` (which
// returns how many were new). The separations look at vertices against edges, and a disjunctive
// solution may meet a constraint by another alternative than the one found violated: once
// nothing new applies, the whole polygon is checked exactly, so that the fill never meets an
// overlap let through here; then the edges that touch where it overlaps are parted, or, if none
// is left to part, what faces across the exterior is kept apart (only then: an embedding may
// well bring such parts nearer than the drawing has them, and each such separation taken
// "across" can leave the LP-tight program with no solution, a serif H among the real outlines).
// Returns whether constraints were added; throws Not_submappable, with `where` first, for an
// overlap that no constraint parts.
template <class K, class Traits, class Add>
bool add_violated_constraints(const Submap_boundary_2<K>& b, const std::vector<std::array<int, 2>>& ik, const Traits& traits, Add add,
                              const std::string& where, const std::string& when = "")
{
  if(add(find_overlaps(b, ik, b.period, traits)) > 0) return true;
  const auto at = embedding_overlap(b, ik, b.period);
  if(!at) return false;
  if(add(edges_touching_near(b, ik, *at)) > 0 || add(find_overlaps(b, ik, b.period, traits, Edge_side::EXTERIOR)) > 0) return true;
  throw Not_submappable(where + ": the logical polygon overlaps itself near (i,k) = (" + std::to_string((*at)[0]) + ", " +
                        std::to_string((*at)[1]) + ")" + when + ", where no separation of a vertex from an edge applies");
}

// The stage, with the options resolved and the traits given.
template <class MIPTraits, class K, class Traits>
Interval_assignment_report assign_intervals(Submap_boundary_2<K>& boundary, const Options& parameters, const Traits& traits)
{
  CGAL_precondition(boundary.has_consistent_loops());
  Interval_assignment_report report;
  const std::size_t n = boundary.edges.size();

  measure_edges(boundary, traits);
  for(const auto& [where, count] : parameters.fixed_intervals) {
    bool found = false;
    for(std::size_t e = 0; e < n; ++e) {
      const auto& v = boundary.vertices[e];
      if(v.loop != where.first || v.input_index != where.second || v.is_virtual) continue;
      if(count < 1)
        throw Invalid_input("fixed intervals: edge " + std::to_string(where.second) + " needs at least 1, got " +
                            std::to_string(count));
      boundary.edges[e].intervals = count;
      boundary.edges[e].user_fixed = found = true;
    }
    if(!found)
      throw Invalid_input("fixed intervals: ring " + std::to_string(where.first) + " has no edge " +
                          std::to_string(where.second));
  }

  // Solve, check the embedding, add constraints for what overlaps, until nothing does: first
  // with each constraint's chosen separation alone (an LP-tight program), then, if that ends
  // without an embedding, from the constraints found at a finer size, and last with every
  // alternative of every constraint found (binaries).
  // The goals, and where the holes go, for a size: the given one but where the search below
  // looks at a finer one.
  Interval_system<K> system(boundary);
  std::vector<Embedding_constraint>& constraints = system.constraints[0];
  std::vector<std::array<double, 2>>& estimate = system.estimate[0];
  const auto at_size = [&](double size) {
    set_goals(boundary, size);
    estimate = estimate_origins(boundary, size, traits);
  };
  at_size(parameters.element_size);
  std::optional<std::vector<std::array<int, 2>>> guide; // an embedding found at a finer size
  const auto add = [&](const std::vector<Embedding_constraint>& found) { // the new ones, counted
    std::size_t added = 0;
    for(const auto& c : found)
      if(std::find(constraints.begin(), constraints.end(), c) == constraints.end()) {
        constraints.push_back(guide && boundary.period == 0 ? guided(c, *guide) : c);
        ++report.embedding_constraints;
        ++added;
      }
    return added;
  };
  const auto embed = [&](bool disjunctive) {
    const double start = work_done();
    const auto budget = [&] { // work left to the disjunctive program (0: the LP-tight one)
      if(!disjunctive) return 0.0;
      const double left = max_disjunctive_work - (work_done() - start);
      if(left <= 0) throw Not_submappable("interval assignment: the disjunctive embedding constraints found no embedding within their "
                                          "work limit (" + shortest_text(max_disjunctive_work) + " s on the reference machine)");
      return left;
    };
    system.lower_bound.reset(); // of another size's, or of the LP-tight program's rounds
    for(report.rounds = 1; report.rounds <= parameters.max_embedding_rounds; ++report.rounds) {
      const std::optional<double> z = solve_minimax<MIPTraits>(system, budget, report);
      if(!z)
        throw Not_submappable("interval assignment is infeasible: no positive interval counts make opposite sides "
                              "match" + std::string(constraints.empty() ? "" : " without the logical polygon overlapping itself") +
                              (parameters.fixed_intervals.empty() ? "" : " with the fixed intervals"));
      raise_lower_bound(system, *z);
      const auto ik = logical_coordinates(boundary);
      if(add_violated_constraints(boundary, ik, traits, add, "interval assignment")) continue;
      for(std::size_t e = 0; e < n; ++e) boundary.edges[e].logical_source = ik[e];
      report.status = disjunctive ? Interval_status::OPTIMAL_CHOSEN_BY_PROGRAM : Interval_status::OPTIMAL;
      report.max_relative_deviation = 0; // of this solve alone: a finer size's may come first
      report.total_intervals = 0;
      for(const auto& edge : boundary.edges) {
        report.max_relative_deviation = std::max(report.max_relative_deviation, std::abs(edge.intervals - edge.goal) / edge.goal);
        report.total_intervals += edge.intervals;
      }
      return;
    }
    throw Not_submappable("interval assignment: the logical polygon still overlaps itself after " +
                          std::to_string(parameters.max_embedding_rounds) + " rounds of embedding constraints");
  };
  const auto embeds = [&] { // embed(false), a refusal as false
    try {
      embed(false);
      return true;
    } catch(const Time_limit_reached&) {
      throw;
    } catch(const Not_submappable&) {
      return false;
    }
  };
  // Where the LP-tight program runs out of solutions at the given size, find the constraints at
  // a finer one and start from them: at one or two intervals a serif or a sampled curve's
  // vertices share logical coordinates, so "across" is often the wrong side to part them on,
  // while at half the size the first solution is near the drawing and its overlaps are the
  // drawing's own. Every constraint is a separation of vertices, the same at any size; the fine
  // embedding meets them all, and guides the side of every one added after, so the program at
  // the given size keeps it among its solutions.
  const auto from_finer = [&] {
    const std::vector<Embedding_constraint> coarse = constraints;
    for(double factor : finer_sizes) {
      constraints.clear();
      at_size(parameters.element_size / factor);
      const bool found = embeds();
      if(found) guide = logical_coordinates(boundary);
      at_size(parameters.element_size);
      const bool meshed = found && embeds();
      guide.reset();
      if(meshed) {
        report.status = Interval_status::OPTIMAL_FROM_FINER_SIZE;
        report.finer_size_factor = factor;
        return true;
      }
    }
    constraints = coarse;
    return false;
  };
  try {
    embed(false);
  } catch(const Time_limit_reached&) {
    throw;
  } catch(const Not_submappable&) {
    if(constraints.empty()) throw; // no choice of constraint to revisit
    if(from_finer()) return report;
    try {
      embed(true);
    } catch(const Time_limit_reached&) {
      throw;
    } catch(const Not_submappable& e) {
      throw Not_submappable(std::string(e.what()) + " (with every choice of embedding constraint open too)");
    }
  }
  return report;
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Gives every edge its number of intervals `n_e >= 1` (`Boundary_edge_2::intervals`): per loop,
/// the +i intervals equal the -i ones and the +k the -k ones. The objective follows Mitchell's
/// interval assignment: minimise the largest relative deviation `|n_e - g_e| / g_e` from the goal
/// `g_e = max(1, length / element_size)` (user-fixed edges aside), then the sum of relative
/// deviations. Intervals fixed by `fixed_intervals` are kept. Where the resulting logical polygon
/// overlaps itself (the prongs of a comb pushed through its back), a separation constraint is
/// added and the program solved again, at most `max_embedding_rounds` times.
///
/// \submap_named_parameters{element_size fixed_intervals max_embedding_rounds geom_traits}
/// \pre `boundary` passed `parameterize_sides()`.
/// \throws Not_submappable if the constraints cannot be met, Invalid_input if a fixed interval
///         names an edge that does not exist or is not positive.
template <class MIPTraits, class K, class NamedParameters = parameters::Default_named_parameters>
Interval_assignment_report assign_intervals(Submap_boundary_2<K>& boundary, const NamedParameters& np = parameters::default_values())
{
  return internal::assign_intervals<MIPTraits>(boundary, internal::options(np), internal::geom_traits<K>(np));
}

/// \ingroup PkgSubmap2Stages
/// Multiplies every interval count, every logical coordinate and the period of an O-grid by
/// `factor`: the same corners and the same logical polygon, `factor` times finer. Opposite sides
/// still match and the polygon still embeds, so what the interval program proved holds; the
/// pipeline uses it when the fill at the program's counts folds (doc/pipeline.md, stage 5b).
/// The report's deviation and total are those of the refined counts.
/// \pre `boundary` passed `assign_intervals()`, no edge's count was fixed by the user, and `factor >= 1`.
template <class K>
void refine_intervals(Submap_boundary_2<K>& boundary, int factor, Interval_assignment_report& report)
{
  CGAL_precondition(factor >= 1 && std::none_of(boundary.edges.begin(), boundary.edges.end(), [](const Boundary_edge_2& e) { return e.user_fixed; }));
  report.refinement *= factor;
  report.max_relative_deviation = 0;
  report.total_intervals = 0;
  for(auto& edge : boundary.edges) {
    edge.intervals *= factor;
    for(int& c : edge.logical_source) c *= factor;
    report.max_relative_deviation = std::max(report.max_relative_deviation, std::abs(edge.intervals - edge.goal) / edge.goal);
    report.total_intervals += edge.intervals;
  }
  for(auto& origin : boundary.loop_origin)
    for(int& c : origin) c *= factor;
  boundary.period *= factor;
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_ASSIGN_INTERVALS_H
