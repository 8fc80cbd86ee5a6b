// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 3: the corner assignment mixed-integer program (paper, Eqs. 19-30).
#ifndef CGAL_SUBMAP_2_ASSIGN_CORNERS_H
#define CGAL_SUBMAP_2_ASSIGN_CORNERS_H

#include <CGAL/Submap_2/Submap_boundary_2.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/Submap_traits_2.h>
#include <CGAL/Submap_2/internal/resolution.h>
#include <CGAL/Submap_2/internal/solve_program.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <queue>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// How the corner assignment ended.
enum class Corner_status {
  NOT_RUN,                    ///< the stage has not run
  OPTIMAL,                    ///< the least beta, then the least sum of deviations
  OPTIMAL_AMONG_NOT_EXCLUDED, ///< the same over the assignments not excluded (those that did not mesh)
  ANGLE_BASED_TYPES           ///< the `ANGLE` classifier: the angle-based types, which sum as the face needs
};

/// \ingroup PkgSubmap2Ref
/// How an optimal corner assignment chose among assignments of equal deviations.
enum class Corner_tie_breaking {
  NONE,           ///< there was no tie, or the loop program closed the sides
  LEFT_TO_SOLVER, ///< a face with holes: the solver's choice
  EDGE_DIRECTIONS ///< the types whose logical directions follow the edges' physical ones
};

/// \ingroup PkgSubmap2Ref
/// What the corner assignment did.
struct Corner_assignment_report
{
  std::string classifier;         ///< "optimal", "angle" or "restricted"
  Corner_status status = Corner_status::NOT_RUN; ///< how it ended
  bool sides_closed_by_loop_program = false;     ///< the solver's types did not close a loop's sides; the loop program's do
  Corner_tie_breaking ties = Corner_tie_breaking::NONE; ///< how ties were broken
  double seconds = 0;             ///< time spent in the MIP solver
  int solver_calls = 0;           ///< programs handed to the MIP solver
  double max_deviation_deg = 0;   ///< beta: the largest |theta - (180 - 90 alpha)|
  double sum_deviation_deg = 0;   ///< the sum of |theta - (180 - 90 alpha)| over the vertices
  std::string embedding = "logical holes"; ///< the chosen `Map_embedding`
  /// Faces with one hole: how the other embedding did ("O-grid: beta 90 deg, sum 360 deg, 4
  /// corners", or why it is infeasible); empty otherwise.
  std::string alternative;
  int corners = 0;                ///< vertices that are not SIDE
};

/// The status in words, as the report writes it: "optimal", "optimal (sides closed by the loop
/// program)", "optimal, ties broken by edge directions", "angle-based types are valid", ...
inline std::string status_text(const Corner_assignment_report& r)
{
  switch(r.status) {
  case Corner_status::NOT_RUN: return "not run";
  case Corner_status::ANGLE_BASED_TYPES: return "angle-based types are valid";
  case Corner_status::OPTIMAL:
  case Corner_status::OPTIMAL_AMONG_NOT_EXCLUDED: break;
  }
  std::string text = r.status == Corner_status::OPTIMAL ? "optimal" : "optimal among those not excluded";
  if(r.sides_closed_by_loop_program) text += " (sides closed by the loop program)";
  if(r.ties == Corner_tie_breaking::LEFT_TO_SOLVER) text += " (ties left to the solver)";
  if(r.ties == Corner_tie_breaking::EDGE_DIRECTIONS) text += ", ties broken by edge directions";
  return text;
}

/// \ingroup PkgSubmap2Ref
/// A corner assignment: the embedding and the type of every boundary vertex, in the order of
/// `Submap_boundary_2::vertices`.
struct Corner_assignment
{
  Map_embedding embedding = Map_embedding::LOGICAL_HOLES; ///< how the loops sit in the map
  std::size_t o_grid_hole = 0;                            ///< for an O-grid, the loop it runs around
  std::vector<int> types;                                 ///< alpha of every vertex
  /// For an assignment that did not mesh: the vertices its failure is put down to, so that
  /// every assignment that agrees with it there is excluded too; empty: all of them.
  std::vector<std::uint8_t> blamed;
  /// The same embedding, types and blame.
  bool operator==(const Corner_assignment& o) const
  {
    return embedding == o.embedding && o_grid_hole == o.o_grid_hole && types == o.types && blamed == o.blamed;
  }
};

/// \ingroup PkgSubmap2Ref
/// The embedding and the types that `assign_corners()` left in `b`.
template <class K>
Corner_assignment corner_assignment_of(const Submap_boundary_2<K>& b)
{
  Corner_assignment a;
  a.embedding = b.embedding;
  a.o_grid_hole = b.o_grid_hole;
  for(const auto& v : b.vertices) a.types.push_back(v.type);
  return a;
}

/// Deviation of the angle `theta` from the ideal angle of type `alpha`.
inline double angle_deviation_deg(double theta, int alpha) { return std::abs(theta - (180.0 - 90.0 * alpha)); }

namespace internal {

// Work bound (edges x partial sums) of the tie-break's dynamic program.
constexpr double max_tie_break_work = 2e7;

// Angles come from floating point: deviations within this of beta count as equal to it, so that
// rounding noise does not decide between assignments that are ties.
inline bool within_beta(double deviation, double beta) { return deviation <= beta + 1e-9 * (1 + beta); }

inline const char* classifier_name(Corner_classifier c)
{
  return c == Corner_classifier::OPTIMAL ? "optimal" : c == Corner_classifier::ANGLE ? "angle" : "restricted";
}

// Eqs. 19-30 with the angles as data: the conditional constraints (Eqs. 23-26) are bounds on
// each type, and for a given beta the types within beta of a vertex's angle form an interval
// (the deviation is convex in alpha). So the smallest feasible beta is a threshold: the least
// candidate deviation at which sum(lo) <= target <= sum(hi). Searching it directly is exact
// and O(N log N); as a MIP (Eq. 19's min beta) its LP relaxation is 0 on symmetric faces and
// GLPK's branch and bound ran past 60 s on a 32-gon disk (doc/pipeline.md).
// The types vertex i may take within beta, as the interval [first, second] (the deviation is
// convex in the type); empty (first > second) if none.
inline std::pair<int, int> types_within_beta(double theta, int lo, int hi, double beta)
{
  std::pair<int, int> range{hi + 1, lo - 1};
  for(int a = lo; a <= hi; ++a)
    if(within_beta(angle_deviation_deg(theta, a), beta)) { range.first = std::min(range.first, a); range.second = std::max(range.second, a); }
  return range;
}

inline double smallest_feasible_beta(const std::vector<double>& theta, const std::vector<int>& lo,
                                     const std::vector<int>& hi, const std::vector<std::size_t>& loop,
                                     const std::vector<int>& target)
{
  std::vector<double> candidates;
  for(std::size_t i = 0; i < theta.size(); ++i)
    for(int a = lo[i]; a <= hi[i]; ++a) candidates.push_back(angle_deviation_deg(theta[i], a));
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  const auto feasible = [&](double beta) { // per loop, since each loop has its own sum
    std::vector<long> sum_lo(target.size(), 0), sum_hi(target.size(), 0);
    for(std::size_t i = 0; i < theta.size(); ++i) {
      const auto [l, h] = types_within_beta(theta[i], lo[i], hi[i], beta);
      if(l > h) return false;
      sum_lo[loop[i]] += l; sum_hi[loop[i]] += h;
    }
    for(std::size_t k = 0; k < target.size(); ++k)
      if(sum_lo[k] > target[k] || target[k] > sum_hi[k]) return false;
    return true;
  };
  return least_feasible(candidates, feasible); // the largest candidate admits every type
}

// In an excluded assignment, a vertex whose type does not matter to the exclusion.
constexpr int any_type = INT_MIN;

// Whether `type` is one of the assignments `cut` excludes: it agrees on every vertex the cut names.
inline bool excluded_by(const std::vector<int>& cut, const std::vector<int>& type)
{
  for(std::size_t i = 0; i < cut.size(); ++i)
    if(cut[i] != any_type && cut[i] != type[i]) return false;
  return true;
}

inline bool excluded_by_any(const std::vector<std::vector<int>>& cuts, const std::vector<int>& type)
{
  return std::any_of(cuts.begin(), cuts.end(), [&](const std::vector<int>& c) { return excluded_by(c, type); });
}

// The choice program without cuts separates by loop, each loop a separable convex program
// with one sum (a resource allocation problem: the deviation is convex in the type): every
// vertex starts at its least deviation within beta, then the cheapest unit moves toward the
// loop's sum are taken one at a time, which is optimal for convex costs (the greedy of
// Ibaraki and Katoh, "Resource Allocation Problems", 1988). Ties go to the lower type, then
// the lower vertex. O(N log N); GLPK's branch and bound took 12 s on a plate with 2,000 holes,
// a coupling row per loop. Returns false if a loop cannot reach its sum within beta.
template <class K>
bool allocate_types(Submap_boundary_2<K>& boundary, const std::vector<double>& theta, const std::vector<int>& lo,
                    const std::vector<int>& hi, double beta)
{
  check_time("the corner assignment");
  const std::size_t n = boundary.vertices.size();
  std::vector<int> type(n), top(n), bottom(n);
  for(std::size_t i = 0; i < n; ++i) {
    std::tie(bottom[i], top[i]) = types_within_beta(theta[i], lo[i], hi[i], beta);
    if(bottom[i] > top[i]) return false;
    type[i] = bottom[i];
    for(int a = bottom[i] + 1; a <= top[i]; ++a)
      if(angle_deviation_deg(theta[i], a) < angle_deviation_deg(theta[i], type[i])) type[i] = a;
  }
  for(std::size_t l = 0; l < boundary.number_of_loops(); ++l) {
    long sum = 0;
    for(std::size_t i = boundary.loop_begin[l]; i < boundary.loop_begin[l + 1]; ++i) sum += type[i];
    const int target = boundary.required_loop_sum(l), d = sum < target ? 1 : -1;
    using Move = std::pair<double, std::size_t>; // marginal cost, vertex
    std::priority_queue<Move, std::vector<Move>, std::greater<Move>> moves;
    const auto push = [&](std::size_t i) {
      if(d > 0 ? type[i] < top[i] : type[i] > bottom[i])
        moves.emplace(angle_deviation_deg(theta[i], type[i] + d) - angle_deviation_deg(theta[i], type[i]), i);
    };
    for(std::size_t i = boundary.loop_begin[l]; i < boundary.loop_begin[l + 1]; ++i) push(i);
    for(; sum != target; sum += d) {
      if(moves.empty()) return false;
      const std::size_t i = moves.top().second;
      moves.pop();
      type[i] += d;
      push(i);
    }
  }
  for(std::size_t i = 0; i < n; ++i) boundary.vertices[i].type = type[i];
  return true;
}

// The MIP over one binary per vertex and admissible type (Eq. 27's d_i), one type per vertex
// and Eq. 9's sum: among the assignments of largest deviation beta, the one with the least sum
// of deviations; `allocate_types()` where no assignment is excluded. Assignments in
// `excluded` are cut off (no-good cuts: at least one vertex they name differs), which couples
// the loops.
// Returns false if no assignment is left at this beta.
template <class MIPTraits, class K>
bool solve_choice_program(Submap_boundary_2<K>& boundary, const std::vector<double>& theta, const std::vector<int>& lo,
                          const std::vector<int>& hi, double beta, const std::vector<std::vector<int>>& excluded,
                          Corner_assignment_report& report)
{
  if(excluded.empty()) return allocate_types(boundary, theta, lo, hi, beta);
  using Variable = typename MIPTraits::Variable;
  const std::size_t n = boundary.vertices.size();
  MIPTraits program;
  auto* objective = program.create_objective(MIPTraits::Linear_objective::MINIMIZE);
  std::vector<typename MIPTraits::Linear_constraint*> loop_sum;
  for(std::size_t l = 0; l < boundary.number_of_loops(); ++l)
    loop_sum.push_back(program.create_constraint(boundary.required_loop_sum(l), boundary.required_loop_sum(l),
                                                 "type_sum_" + std::to_string(l)));
  std::vector<std::vector<std::pair<int, Variable*>>> choice(n);
  for(std::size_t i = 0; i < n; ++i) {
    auto* sum = loop_sum[boundary.vertices[i].loop];
    auto* one = program.create_constraint(1, 1, "one_type_" + std::to_string(i));
    for(int a = lo[i]; a <= hi[i]; ++a) {
      const double dev = angle_deviation_deg(theta[i], a);
      if(!within_beta(dev, beta)) continue;
      Variable* y = program.create_variable(Variable::BINARY, 0, 1, "y" + std::to_string(i) + "_" + std::to_string(a + 2));
      choice[i].emplace_back(a, y);
      one->add_coefficient(y, 1.0);
      sum->add_coefficient(y, a);
      objective->add_coefficient(y, dev);
    }
  }
  for(const auto& types : excluded) {
    std::vector<Variable*> chosen;
    std::size_t named = 0;
    for(std::size_t i = 0; i < n; ++i) {
      if(types[i] == any_type) continue;
      ++named;
      for(const auto& [a, y] : choice[i]) if(a == types[i]) chosen.push_back(y);
    }
    if(chosen.size() < named) continue; // not admissible at this beta anyway
    auto* cut = program.create_constraint(-Variable::infinity(), double(named) - 1);
    for(Variable* y : chosen) cut->add_coefficient(y, 1.0);
  }
  std::string message;
  ++report.solver_calls;
  if(!solve_program(program, report.seconds, message, "the corner assignment")) {
    if(!excluded.empty()) return false;
    throw Not_submappable("corner assignment: the MIP solver failed (" + message + ")");
  }
  for(std::size_t i = 0; i < n; ++i)
    for(const auto& [a, y] : choice[i])
      if(integer_value(y) == 1) boundary.vertices[i].type = a;
  return true;
}

// The optimal assignments of a separable convex program with one sum constraint are those
// whose every type minimises dev_i(a) - lambda a, for one multiplier lambda. Returns, per
// vertex, the interval of such types at the solution `type`: single types where the optimum is
// unique, so an empty result means no ties.
inline std::vector<std::pair<int, int>> tied_types(const std::vector<double>& theta, const std::vector<int>& type,
                                                   const std::vector<int>& lo, const std::vector<int>& hi, double beta)
{
  const std::size_t n = theta.size();
  const auto allowed = [&](std::size_t i, int a) { return a >= lo[i] && a <= hi[i] && within_beta(angle_deviation_deg(theta[i], a), beta); };
  double up = 1e300, down = 1e300; // cheapest +1 and -1 moves
  for(std::size_t i = 0; i < n; ++i) {
    const double here = angle_deviation_deg(theta[i], type[i]);
    if(allowed(i, type[i] + 1)) up = std::min(up, angle_deviation_deg(theta[i], type[i] + 1) - here);
    if(allowed(i, type[i] - 1)) down = std::min(down, angle_deviation_deg(theta[i], type[i] - 1) - here);
  }
  const double tolerance = 1e-9 * (1 + beta);
  if(up > 1e299 || down > 1e299 || up + down > tolerance) return {};
  const double lambda = up;
  std::vector<std::pair<int, int>> range(n);
  for(std::size_t i = 0; i < n; ++i) {
    const double best = angle_deviation_deg(theta[i], type[i]) - lambda * type[i];
    range[i] = {type[i], type[i]};
    for(int a = type[i] - 1; allowed(i, a) && angle_deviation_deg(theta[i], a) - lambda * a <= best + tolerance; --a) range[i].first = a;
    for(int a = type[i] + 1; allowed(i, a) && angle_deviation_deg(theta[i], a) - lambda * a <= best + tolerance; ++a) range[i].second = a;
  }
  return range;
}

// Tie-break among the optimal assignments of a one-loop face: the one whose logical edge
// directions follow the physical ones, min sum_e length_e |phi_e - 90 S_e - c|, where phi_e is
// the physical turning and S_e the sum of types from the first edge to edge e, and c the free
// rotation. For a given c an exact dynamic program over (edge, S_e); c is tried at the weighted
// median for the solver's assignment and at eighths of a quarter turn around it. (As a MIP the
// relaxation is weak: GLPK did not finish on the corpus's 32-gon disk.) Two SIDE vertices of a
// regular hexagon then sit opposite, not side by side. Skipped beyond `max_tie_break_work`.
template <class K, class Traits>
void break_ties(Submap_boundary_2<K>& boundary, const std::vector<std::pair<int, int>>& range, int target, const Traits& traits)
{
  const std::size_t n = boundary.vertices.size();
  std::vector<double> phi(n, 0), length(n);
  for(std::size_t e = 0; e < n; ++e) {
    if(e > 0) phi[e] = phi[e - 1] + 180.0 - boundary.vertices[e].effective_angle_deg;
    length[e] = std::sqrt(CGAL::to_double(traits.compute_squared_distance_2_object()(boundary.vertices[e].point,
                                                                                    boundary.vertices[boundary.next(e)].point)));
  }
  // Costs closer than this are ties, kept in the order found, not decided by rounding noise.
  double tie = 0;
  for(double l : length) tie += internal::relative_tie * 10 * l;
  int smin = 0, smax = 0; // bounds of every partial sum S_e
  for(std::size_t e = 1; e < n; ++e) { smin += std::min(0, range[e].first); smax += std::max(0, range[e].second); }
  const std::size_t width = static_cast<std::size_t>(smax - smin + 1);
  if(double(n) * double(width) > max_tie_break_work) return;

  // Cost of an assignment at its best rotation c (a weighted median).
  const auto cost_of = [&](const std::vector<int>& type, double* best_c) {
    std::vector<std::pair<double, double>> offsets;
    int S = 0;
    for(std::size_t e = 0; e < n; ++e) { if(e > 0) S += type[e]; offsets.emplace_back(phi[e] - 90.0 * S, length[e]); }
    std::vector<std::pair<double, double>> sorted = offsets;
    std::sort(sorted.begin(), sorted.end());
    double half = 0, acc = 0, c = sorted.back().first;
    for(const auto& o : sorted) half += o.second / 2;
    for(const auto& o : sorted) if((acc += o.second) >= half) { c = o.first; break; }
    double cost = 0;
    for(const auto& o : offsets) cost += o.second * std::abs(o.first - c);
    if(best_c) *best_c = c;
    return cost;
  };
  // The best assignment for a fixed rotation c.
  std::vector<std::vector<std::int8_t>> from(n, std::vector<std::int8_t>(width, 0));
  const auto best_for = [&](double c, std::vector<int>& type) {
    constexpr double inf = 1e300;
    std::vector<double> cost(width, inf), next(width);
    cost[-smin] = length[0] * std::abs(phi[0] - c);
    for(std::size_t e = 1; e < n; ++e) {
      std::fill(next.begin(), next.end(), inf);
      for(std::size_t s = 0; s < width; ++s) {
        if(cost[s] >= inf) continue;
        for(int a = range[e].first; a <= range[e].second; ++a) {
          const long t = long(s) + a;
          if(t < 0 || t >= long(width)) continue;
          const double value = cost[s] + length[e] * std::abs(phi[e] - 90.0 * (t + smin) - c);
          if(value < next[t] - tie) { next[t] = value; from[e][t] = static_cast<std::int8_t>(a); }
        }
      }
      cost.swap(next);
    }
    long end = -1;
    for(std::size_t s = 0; s < width; ++s) {
      const int a0 = target - (int(s) + smin);
      if(a0 >= range[0].first && a0 <= range[0].second && cost[s] < inf && (end < 0 || cost[s] < cost[end] - tie)) end = long(s);
    }
    if(end < 0) return false;
    type[0] = target - (int(end) + smin);
    for(std::size_t e = n - 1; e >= 1; --e) { type[e] = from[e][end]; end -= type[e]; }
    return true;
  };

  std::vector<int> best(n), candidate(n);
  for(std::size_t i = 0; i < n; ++i) best[i] = boundary.vertices[i].type;
  double c0 = 0;
  double best_cost = cost_of(best, &c0);
  for(int k = -4; k <= 4; ++k)
    if(best_for(c0 + k * 11.25, candidate)) {
      const double cost = cost_of(candidate, nullptr);
      if(cost < best_cost - tie) { best_cost = cost; best = candidate; }
    }
  for(std::size_t i = 0; i < n; ++i) boundary.vertices[i].type = best[i];
}

// Candidate betas searched above the least one, once assignments are excluded or do not close.
constexpr std::size_t max_beta_steps = 24;

// The directions of a loop's edges, as a set of quarter turns (bit d: some edge runs in
// direction d), its first edge taken as +i: edge e turns from the one before by the type of its
// source vertex.
template <class K>
unsigned loop_directions(const Submap_boundary_2<K>& b, std::size_t l, const std::vector<int>& type)
{
  unsigned mask = 1;
  int turns = 0;
  for(std::size_t v = b.loop_begin[l] + 1; v < b.loop_begin[l + 1]; ++v) {
    turns += type[v];
    mask |= 1u << (((turns % 4) + 4) % 4);
  }
  return mask;
}

// Whether edges in these directions can close: on each axis, both ways or neither (a loop
// once round an O-grid's cylinder needs that on one axis only, the other being the period's).
inline bool closable(unsigned mask, bool periodic)
{
  const bool i_axis = ((mask >> 0) & 1) == ((mask >> 2) & 1), k_axis = ((mask >> 1) & 1) == ((mask >> 3) & 1);
  return periodic ? i_axis || k_axis : i_axis && k_axis;
}

// Work bound (vertices x partial sums x direction sets) of the dynamic program below.
constexpr double max_closing_work = 5e7;

// The assignment of loop `l`'s types, within beta of their angles and in [lo, hi], that sums
// to the loop's target and whose edge directions close (`closable()`), with the least sum of
// deviations: a dynamic program over the loop's vertices with the partial sum of types and the
// set of directions so far as state. The angle-sum program alone may put a REVERSAL where a
// side then has no opposite side (a triangular hole: one REVERSAL and two CORNERs sum to -4,
// yet leave one axis with a single edge). Returns false, changing nothing, if there is none or
// the work would exceed `max_closing_work`.
template <class K>
bool close_loop(const Submap_boundary_2<K>& b, std::size_t l, const std::vector<double>& theta, const std::vector<int>& lo,
                const std::vector<int>& hi, double beta, std::vector<int>& type)
{
  const std::size_t first = b.loop_begin[l], m = b.loop_begin[l + 1] - first;
  std::vector<int> a_lo(m), a_hi(m);
  int range = 1;
  for(std::size_t i = 0; i < m; ++i) {
    a_lo[i] = hi[first + i] + 1; a_hi[i] = lo[first + i] - 1;
    for(int a = lo[first + i]; a <= hi[first + i]; ++a)
      if(within_beta(angle_deviation_deg(theta[first + i], a), beta)) { a_lo[i] = std::min(a_lo[i], a); a_hi[i] = std::max(a_hi[i], a); }
    if(a_lo[i] > a_hi[i]) return false;
    if(i > 0) range += a_hi[i] - a_lo[i];
  }
  if(double(m) * double(range) * 16 > max_closing_work) return false;
  // Layer i: the partial sum of types of vertices 1..i (offset by the least it can be) and the
  // set of directions of edges 0..i.
  constexpr double inf = 1e300;
  int offset = 0; // the least partial sum
  std::vector<double> cost(16 * range, inf), next;
  cost[0 * 16 + 1] = 0; // before vertex 1: sum 0, edge 0 in direction +i
  std::vector<std::vector<std::int8_t>> chosen(m), from_mask(m);
  double tie = 0;
  for(std::size_t i = 0; i < m; ++i) tie += relative_tie * (1 + angle_deviation_deg(theta[first + i], a_lo[i]));
  int width = 1; // partial sums reached so far: offset .. offset + width - 1
  for(std::size_t i = 1; i < m; ++i) {
    const int new_offset = offset + a_lo[i], new_width = width + a_hi[i] - a_lo[i];
    next.assign(16 * new_width, inf);
    chosen[i].assign(16 * new_width, 0);
    from_mask[i].assign(16 * new_width, 0);
    for(int s = 0; s < width; ++s)
      for(unsigned mask = 0; mask < 16; ++mask) {
        const double c = cost[16 * s + mask];
        if(c >= inf) continue;
        for(int a = a_lo[i]; a <= a_hi[i]; ++a) {
          const int sum = offset + s + a;
          const unsigned to = mask | (1u << (((sum % 4) + 4) % 4));
          const std::size_t at = 16 * std::size_t(sum - new_offset) + to;
          const double value = c + angle_deviation_deg(theta[first + i], a);
          if(value < next[at] - tie) { next[at] = value; chosen[i][at] = std::int8_t(a); from_mask[i][at] = std::int8_t(mask); }
        }
      }
    cost.swap(next);
    offset = new_offset;
    width = new_width;
  }
  const int target = b.required_loop_sum(l);
  const bool periodic = b.is_periodic_loop(l);
  double best = inf;
  int best_s = -1;
  unsigned best_mask = 0;
  for(int s = 0; s < width; ++s)
    for(unsigned mask = 0; mask < 16; ++mask) {
      const int a0 = target - (offset + s);
      if(cost[16 * s + mask] >= inf || a0 < a_lo[0] || a0 > a_hi[0] || !closable(mask, periodic)) continue;
      const double value = cost[16 * s + mask] + angle_deviation_deg(theta[first], a0);
      if(value < best - tie) { best = value; best_s = s; best_mask = mask; }
    }
  if(best_s < 0) return false;
  type[first] = target - (offset + best_s);
  int sum = offset + best_s;
  unsigned mask = best_mask;
  for(std::size_t i = m - 1; i >= 1; --i) {
    // Offsets of the earlier layers, recomputed backwards.
    const std::size_t at = 16 * std::size_t(sum - offset) + mask;
    const int a = chosen[i][at];
    const unsigned previous = static_cast<unsigned char>(from_mask[i][at]);
    type[first + i] = a;
    sum -= a;
    offset -= a_lo[i];
    mask = previous;
  }
  return true;
}

// Makes every loop of `type` close, each by `close_loop()` where it does not. Returns false if
// a loop cannot close at this beta.
template <class K>
bool close_loops(const Submap_boundary_2<K>& b, const std::vector<double>& theta, const std::vector<int>& lo,
                 const std::vector<int>& hi, double beta, std::vector<int>& type)
{
  for(std::size_t l = 0; l < b.number_of_loops(); ++l)
    if(!closable(loop_directions(b, l, type), b.is_periodic_loop(l)) && !close_loop(b, l, theta, lo, hi, beta, type))
      return false;
  return true;
}

// Returns false, with `report.max_deviation_deg` the least beta it has reached, once that is
// above `beta_limit` (the best another embedding reached): the comparison is decided without
// the choice program.
template <class MIPTraits, class K, class Traits>
bool solve_corner_program(Submap_boundary_2<K>& boundary, const std::vector<int>& lo, const std::vector<int>& hi,
                          const std::vector<std::vector<int>>& excluded, double beta_limit, Corner_assignment_report& report,
                          const Traits& traits)
{
  const std::size_t n = boundary.vertices.size();
  std::vector<double> theta(n);
  for(std::size_t i = 0; i < n; ++i) theta[i] = boundary.vertices[i].effective_angle_deg;
  std::vector<std::size_t> loop(n);
  std::vector<int> target;
  for(std::size_t i = 0; i < n; ++i) loop[i] = boundary.vertices[i].loop;
  for(std::size_t l = 0; l < boundary.number_of_loops(); ++l) target.push_back(boundary.required_loop_sum(l));
  double beta = smallest_feasible_beta(theta, lo, hi, loop, target);
  const auto beaten = [&] {
    if(within_beta(beta, beta_limit)) return false;
    report.max_deviation_deg = beta;
    return true;
  };
  if(beaten()) return false;
  // The best assignment left may need a larger beta, when assignments are excluded or when
  // none at this one closes: the next candidates.
  std::vector<double> larger;
  for(std::size_t i = 0; i < n; ++i)
    for(int a = lo[i]; a <= hi[i]; ++a)
      if(angle_deviation_deg(theta[i], a) > beta && !within_beta(angle_deviation_deg(theta[i], a), beta))
        larger.push_back(angle_deviation_deg(theta[i], a));
  std::sort(larger.begin(), larger.end());
  larger.erase(std::unique(larger.begin(), larger.end(), [](double a, double b) { return within_beta(b, a); }), larger.end());
  std::vector<int> type(n);
  bool reclosed = false;
  for(std::size_t step = 0;; ++step) {
    if(solve_choice_program<MIPTraits>(boundary, theta, lo, hi, beta, excluded, report)) {
      for(std::size_t i = 0; i < n; ++i) type[i] = boundary.vertices[i].type;
      const std::vector<int> solved = type;
      if(close_loops(boundary, theta, lo, hi, beta, type) &&
         !excluded_by_any(excluded, type)) {
        reclosed = type != solved;
        break;
      }
    }
    if(step >= larger.size() || step >= max_beta_steps)
      throw Not_submappable("corner assignment: no admissible assignment whose sides close is left" +
                            (excluded.empty() ? std::string() : " once the " + std::to_string(excluded.size()) +
                                                                " that did not mesh are excluded"));
    beta = larger[step];
    if(beaten()) return false;
  }
  for(std::size_t i = 0; i < n; ++i) boundary.vertices[i].type = type[i];
  report.status = excluded.empty() ? Corner_status::OPTIMAL : Corner_status::OPTIMAL_AMONG_NOT_EXCLUDED;
  report.sides_closed_by_loop_program = reclosed;
  const auto range = tied_types(theta, type, lo, hi, beta);
  if(range.empty() || reclosed) return true;
  if(boundary.number_of_loops() > 1) { report.ties = Corner_tie_breaking::LEFT_TO_SOLVER; return true; }
  break_ties(boundary, range, boundary.required_type_sum(), traits);
  std::vector<int> broken(n);
  for(std::size_t i = 0; i < n; ++i) broken[i] = boundary.vertices[i].type;
  if(excluded_by_any(excluded, broken) || // keep the solver's
     !closable(loop_directions(boundary, 0, broken), boundary.is_periodic_loop(0))) {
    for(std::size_t i = 0; i < n; ++i) boundary.vertices[i].type = type[i];
    return true;
  }
  report.ties = Corner_tie_breaking::EDGE_DIRECTIONS;
  return true;
}

// How reports name an embedding: "logical holes", "O-grid", or "O-grid around hole h" when
// the face has several holes.
template <class K>
std::string embedding_label(const Submap_boundary_2<K>& b)
{
  std::string label = embedding_name(b.embedding);
  if(b.embedding == Map_embedding::O_GRID && b.number_of_holes() > 1) label += " around hole " + std::to_string(b.o_grid_hole);
  return label;
}

// The corner assignment for the embedding already set in `boundary`, into `report`. False, with
// the least beta reached in `report.max_deviation_deg`, when it cannot stay within `beta_limit`.
template <class MIPTraits, class K, class Traits>
bool assign_corners_in(Submap_boundary_2<K>& boundary, const Options& parameters,
                       const std::vector<Corner_assignment>& excluded, const Traits& traits, Corner_assignment_report& report,
                       double beta_limit = std::numeric_limits<double>::infinity())
{
  std::vector<std::vector<int>> cut;
  for(const auto& a : excluded) {
    if(a.embedding != boundary.embedding || a.o_grid_hole != boundary.o_grid_hole) continue;
    cut.push_back(a.types);
    for(std::size_t i = 0; i < a.blamed.size(); ++i)
      if(!a.blamed[i]) cut.back()[i] = any_type;
  }
  report = Corner_assignment_report();
  report.embedding = embedding_label(boundary);
  report.classifier = internal::classifier_name(parameters.classifier);
  const std::size_t n = boundary.vertices.size();
  const int target = boundary.required_type_sum();

  std::vector<int> lo(n), hi(n);
  for(std::size_t i = 0; i < n; ++i) {
    const auto& v = boundary.vertices[i];
    lo[i] = v.min_type;
    hi[i] = v.max_type;
    if(parameters.classifier == Corner_classifier::ANGLE && !v.user_fixed) lo[i] = hi[i] = v.angle_type;
    if(parameters.classifier == Corner_classifier::RESTRICTED && !v.user_fixed) {
      lo[i] = std::max(lo[i], v.angle_type - 1);
      hi[i] = std::min(hi[i], v.angle_type + 1);
      if(lo[i] > hi[i]) lo[i] = hi[i] = v.max_type; // Eq. 1 type itself not admissible
    }
  }
  // Each loop must reach its own sum: check the bounds first, so infeasibility is explained.
  for(std::size_t l = 0; l < boundary.number_of_loops(); ++l) {
    int sum_lo = 0, sum_hi = 0;
    const std::size_t count = boundary.loop_begin[l + 1] - boundary.loop_begin[l];
    for(std::size_t i = boundary.loop_begin[l]; i < boundary.loop_begin[l + 1]; ++i) { sum_lo += lo[i]; sum_hi += hi[i]; }
    const int loop_target = boundary.required_loop_sum(l);
    const bool holes = boundary.number_of_holes() > 0;
    const bool o_grid = boundary.is_periodic_loop(l);
    const std::string need = !holes ? "a face with 0 hole(s) needs 4"
                           : o_grid ? "a loop of an O-grid needs 0"
                           : l == 0 ? "the outer boundary of a map with holes needs 4" : "a hole of the map needs -4";
    const std::string where = !holes ? "" : l == 0 ? "outer boundary: " : "hole " + std::to_string(l) + ": ";
    if(parameters.classifier == Corner_classifier::ANGLE) {
      if(sum_lo != loop_target)
        throw Not_submappable("corner assignment (angle): " + where + "the angle-based vertex types sum to " +
                              std::to_string(sum_lo) + ", but " + need +
                              "; the optimal classifier (--classifier optimal) can repair this");
      continue;
    }
    if(sum_hi < loop_target || sum_lo > loop_target) {
      const std::string what = parameters.classifier == Corner_classifier::RESTRICTED
                                 ? "types within one of the angle-based type"
                                 : "admissible types (Eqs. 6-8, eps = " + std::to_string(parameters.epsilon) + " deg)";
      throw Not_submappable("corner assignment (" + report.classifier + "): " + where + "the " + what + " can sum to " +
                            (sum_hi < loop_target ? "at most " + std::to_string(sum_hi) : "no less than " + std::to_string(sum_lo)) +
                            " over " + std::to_string(count) + " vertices, but " + need +
                            (sum_hi < loop_target ? " (a vertex is at most END, +1; a feature template or a virtual vertex would add one)"
                                                  : ""));
    }
  }

  if(parameters.classifier == Corner_classifier::ANGLE) {
    if(excluded_by_any(cut, lo))
      throw Not_submappable("corner assignment (angle): the angle-based types are the only assignment, and they did not mesh");
    for(std::size_t i = 0; i < n; ++i) boundary.vertices[i].type = lo[i];
    report.status = Corner_status::ANGLE_BASED_TYPES;
  } else if(!internal::solve_corner_program<MIPTraits>(boundary, lo, hi, cut, beta_limit, report, traits)) {
    return false;
  }

  int sum = 0;
  for(std::size_t i = 0; i < n; ++i) {
    const auto& v = boundary.vertices[i];
    sum += v.type;
    const double dev = angle_deviation_deg(v.effective_angle_deg, v.type);
    report.max_deviation_deg = std::max(report.max_deviation_deg, dev);
    report.sum_deviation_deg += dev;
    report.corners += v.type != 0;
  }
  if(sum != target)
    throw Not_submappable("corner assignment: the solver returned types that sum to " + std::to_string(sum) + ", but the face needs " +
                          std::to_string(target));
  return true;
}

// The O-grid version of a boundary: an arc that is a whole loop (a round hole, a disk's rim)
// runs around the periodic direction, so its template corners go and it is all SIDE.
template <class K>
Submap_boundary_2<K> as_o_grid(Submap_boundary_2<K> b, std::size_t hole)
{
  b.embedding = Map_embedding::O_GRID;
  b.o_grid_hole = hole;
  for(auto& v : b.vertices)
    if(v.on_round_loop && !v.user_fixed && b.is_periodic_loop(v.loop)) {
      v.template_corner = false;
      v.effective_angle_deg = 180.0;
      v.angle_type = v.min_type = v.max_type = 0;
    }
  return b;
}

// Holes tried as the axis of an O-grid: the largest by area.
constexpr std::size_t max_o_grid_holes = 8;

template <class K>
std::vector<std::size_t> largest_holes(const Submap_boundary_2<K>& b)
{
  // Holes are clockwise: the largest first; areas equal to the resolution keep the holes' order.
  double largest = 0;
  for(std::size_t l = 1; l < b.number_of_loops(); ++l) largest = std::max(largest, -b.loop_signed_area(l));
  std::vector<std::pair<double, std::size_t>> by_area;
  for(std::size_t l = 1; l < b.number_of_loops(); ++l)
    by_area.emplace_back(quantize(b.loop_signed_area(l), largest * relative_tie), l);
  std::sort(by_area.begin(), by_area.end());
  std::vector<std::size_t> holes;
  for(std::size_t i = 0; i < by_area.size() && i < max_o_grid_holes; ++i) holes.push_back(by_area[i].second);
  return holes;
}

inline std::string one_decimal(double x)
{
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << x;
  return s.str();
}

inline std::string describe(const Corner_assignment_report& r)
{
  return r.embedding + ": beta " + one_decimal(r.max_deviation_deg) + " deg, sum " + one_decimal(r.sum_deviation_deg) +
         " deg, " + std::to_string(r.corners) + " corners";
}

// The stage, without the assignments in `excluded` (those that did not mesh, in submap_2()):
// the best of the others, at the least beta that admits one.
template <class MIPTraits, class K, class Traits>
Corner_assignment_report assign_corners(Submap_boundary_2<K>& boundary, const Options& parameters,
                                        const std::vector<Corner_assignment>& excluded, const Traits& traits)
{
  CGAL_precondition(boundary.has_consistent_loops());
  boundary.embedding = Map_embedding::LOGICAL_HOLES;
  boundary.o_grid_hole = 0;
  const Embedding_choice choice = parameters.embedding;
  const std::size_t g = boundary.number_of_holes();
  if(choice == Embedding_choice::O_GRID && g == 0)
    throw Not_submappable("an O-grid needs a face with a hole; this one has none");
  std::vector<Submap_boundary_2<K>> candidates;
  if(choice != Embedding_choice::O_GRID) candidates.push_back(boundary);
  if(choice != Embedding_choice::LOGICAL_HOLES)
    for(std::size_t h : internal::largest_holes(boundary)) candidates.push_back(internal::as_o_grid(boundary, h));
  if(candidates.size() == 1) {
    boundary = std::move(candidates.front());
    Corner_assignment_report report;
    internal::assign_corners_in<MIPTraits>(boundary, parameters, excluded, traits, report); // no limit to beat
    return report;
  }
  // Each candidate is solved only if its least beta does not exceed the best so far. `scores`
  // says how each did, for the report's runner-up.
  std::vector<std::optional<Corner_assignment_report>> reports(candidates.size());
  std::vector<std::string> errors(candidates.size()), scores(candidates.size());
  double best_beta = std::numeric_limits<double>::infinity();
  for(std::size_t c = 0; c < candidates.size(); ++c) {
    try {
      Corner_assignment_report report;
      if(!internal::assign_corners_in<MIPTraits>(candidates[c], parameters, excluded, traits, report, best_beta)) {
        scores[c] = internal::embedding_label(candidates[c]) + ": beta " + internal::one_decimal(report.max_deviation_deg) + " deg";
        continue;
      }
      reports[c] = report;
      best_beta = std::min(best_beta, report.max_deviation_deg);
      scores[c] = internal::describe(report);
    } catch(const Not_submappable& e) {
      errors[c] = e.what();
      scores[c] = internal::embedding_label(candidates[c]) + ": " + errors[c];
    }
  }
  // Lexicographic: beta, sum (both to rounding), corners, an O-grid before logical holes, the
  // candidates' order (largest hole first).
  const auto differ = [](double x, double y) { return !internal::within_beta(x, y) || !internal::within_beta(y, x); };
  const auto better = [&](std::size_t a, std::size_t b) {
    const auto& x = *reports[a];
    const auto& y = *reports[b];
    if(differ(x.max_deviation_deg, y.max_deviation_deg)) return x.max_deviation_deg < y.max_deviation_deg;
    if(differ(x.sum_deviation_deg, y.sum_deviation_deg)) return x.sum_deviation_deg < y.sum_deviation_deg;
    if(x.corners != y.corners) return x.corners < y.corners;
    const bool xo = candidates[a].embedding == Map_embedding::O_GRID, yo = candidates[b].embedding == Map_embedding::O_GRID;
    return xo != yo ? xo : a < b;
  };
  std::vector<std::size_t> order;
  for(std::size_t c = 0; c < candidates.size(); ++c) if(reports[c]) order.push_back(c);
  if(order.empty())
    throw Not_submappable(errors[0] + (choice == Embedding_choice::O_GRID ? "" : "; as an O-grid: " + errors[1]));
  std::sort(order.begin(), order.end(), better);
  Corner_assignment_report best = *reports[order[0]];
  // The runner-up: the next solved one, else the first other candidate (beaten or infeasible).
  best.alternative = scores[order.size() > 1 ? order[1] : order[0] == 0 ? 1 : 0];
  boundary = std::move(candidates[order[0]]);
  return best;
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Decides the type of every vertex (`Boundary_vertex_2::type`) with the `classifier`:
/// - `OPTIMAL`: minimise beta, the largest angle deviation, over the admissible types of
///   `classify_vertices()`, subject to sum of types = 4 - 4g split over the loops by the
///   embedding; among the optimal assignments, the one with the smallest sum of deviations
///   (solved by `MIPTraits`).
/// - `RESTRICTED`: the same program with every type within one of its angle-based type.
/// - `ANGLE`: the angle-based types as they are.
///
/// With `embedding` automatic, a face with holes is solved in each embedding
/// (`Map_embedding`): logical holes (outer 4, each hole -4), and an O-grid around each of its
/// `max_o_grid_holes` largest holes (that hole and the outer loop 0, whole-loop arcs on them
/// all SIDE, other holes -4). The smaller beta wins, then the smaller sum of deviations, then
/// fewer non-SIDE vertices (fewer singular points in the mesh), then an O-grid (it has no
/// corners to place), around the largest hole. `boundary.embedding` and
/// `boundary.o_grid_hole` say which; the report's `alternative` how the runner-up scored.
///
/// \tparam MIPTraits a model of `MixedIntegerProgramTraits`, e.g.
///         `CGAL::GLPK_mixed_integer_program_traits<double>`.
/// \submap_named_parameters{classifier embedding geom_traits}
/// \throws Not_submappable when no admissible assignment sums to 4 - 4g in any embedding, with
///         the reason of the logical-holes embedding (and of the first O-grid's).
template <class MIPTraits, class K, class NamedParameters = parameters::Default_named_parameters>
Corner_assignment_report assign_corners(Submap_boundary_2<K>& boundary, const NamedParameters& np = parameters::default_values())
{
  return internal::assign_corners<MIPTraits>(boundary, internal::options(np), {}, internal::geom_traits<K>(np));
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_ASSIGN_CORNERS_H
