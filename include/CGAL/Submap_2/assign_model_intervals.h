// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 model stage 4b: one interval program over every face of a model, shared edges
// sharing their count.
#ifndef CGAL_SUBMAP_2_ASSIGN_MODEL_INTERVALS_H
#define CGAL_SUBMAP_2_ASSIGN_MODEL_INTERVALS_H

#include <CGAL/Submap_2/assign_intervals.h>
#include <CGAL/Submap_2/internal/parallel_for.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// Counts for every variable of `system` (its faces' sides parameterized, their corners fixed):
// the minimax program of assign_intervals() over all faces at once, and each face's logical
// polygon checked exactly after every solve, its overlaps added as that face's constraints,
// until no face overlaps. The LP-tight rounds, and where they run out, as for a face alone, the
// constraints found at a finer size (each face's embedding there guiding the side of every
// constraint found after). A model whose face needs the disjunctive search of a face alone is
// refused, naming the face (`face_name(f)`).
// The per-face work around the solves (goals, hole estimates, the embedding checks) runs on
// `threads` threads, each face's results at its index (`parallel_for()`).
template <class MIPTraits, class K, class Traits, class FaceName>
Interval_assignment_report assign_model_intervals(Interval_system<K>& system, const Options& parameters, const Traits& traits,
                                                  FaceName face_name, unsigned threads)
{
  Interval_assignment_report report;
  const std::size_t faces = system.faces.size();
  const auto for_each_face = [&](auto task) { parallel_for(faces, threads, task, [] {}); };
  for_each_face([&](std::size_t f) {
    Submap_boundary_2<K>& b = *system.faces[f];
    measure_edges(b, traits);
    if(f < system.one_interval.size())
      for(std::size_t e : system.one_interval[f]) {
        b.edges[e].intervals = 1;
        b.edges[e].user_fixed = true;
      }
  });
  const auto at_size = [&](double size) {
    for_each_face([&](std::size_t f) {
      set_goals(*system.faces[f], size);
      system.estimate[f] = estimate_origins(*system.faces[f], size, traits);
    });
  };
  std::vector<std::vector<std::array<int, 2>>> guide; // per face: its embedding at a finer size
  // The rounds of solves and checks: the reason if they end without an embedding.
  const auto embed = [&]() -> std::string {
    for(report.rounds = 1; report.rounds <= parameters.max_embedding_rounds; ++report.rounds) {
      const std::optional<double> z = solve_minimax<MIPTraits>(system, [] { return 0.0; }, report);
      if(!z)
        return "model interval assignment is infeasible: no positive interval counts make opposite sides of every face match" +
               std::string(report.embedding_constraints == 0 ? "" : " without a face's logical polygon overlapping itself");
      raise_lower_bound(system, *z);
      std::vector<std::vector<std::array<int, 2>>> ik(faces);
      std::vector<std::size_t> added(faces, 0);
      for_each_face([&](std::size_t f) {
        auto& constraints = system.constraints[f];
        const bool guided_face = !guide.empty() && system.faces[f]->period == 0;
        const auto add = [&](const std::vector<Embedding_constraint>& found) {
          std::size_t fresh = 0;
          for(const auto& c : found)
            if(std::find(constraints.begin(), constraints.end(), c) == constraints.end()) {
              constraints.push_back(guided_face ? guided(c, guide[f]) : c);
              ++fresh;
            }
          added[f] += fresh;
          return fresh;
        };
        ik[f] = logical_coordinates(*system.faces[f]);
        add_violated_constraints(*system.faces[f], ik[f], traits, add, face_name(f), " at the model's interval counts");
      });
      const std::size_t fresh = std::accumulate(added.begin(), added.end(), std::size_t(0));
      report.embedding_constraints += int(fresh);
      if(fresh > 0) continue;
      report.status = Interval_status::OPTIMAL;
      report.max_relative_deviation = 0;
      report.total_intervals = 0;
      for(std::size_t f = 0; f < faces; ++f)
        for(std::size_t e = 0; e < system.faces[f]->edges.size(); ++e) system.faces[f]->edges[e].logical_source = ik[f][e];
      for(std::size_t x = 0; x < system.number_of_variables(); ++x) {
        const auto& edge = system.edge(x);
        report.total_intervals += edge.intervals;
        if(edge.user_fixed) continue;
        report.max_relative_deviation = std::max(report.max_relative_deviation, relative_deviation(edge.intervals, edge.goal));
      }
      return std::string();
    }
    return "model interval assignment: a face's logical polygon still overlaps itself after " +
           std::to_string(parameters.max_embedding_rounds) + " rounds of embedding constraints";
  };
  at_size(parameters.element_size);
  const std::string why = embed();
  if(why.empty()) return report;
  const bool constrained = std::any_of(system.constraints.begin(), system.constraints.end(), [](const auto& c) { return !c.empty(); });
  if(!constrained) throw Not_submappable(why); // no choice of constraint to revisit
  // As for a face alone (assign_intervals()): the constraints at a finer size, whose solution is
  // nearer the drawing, then the given size guided by it. The faces' lower bound is the given
  // size's, so it is set aside there.
  const auto coarse = system.constraints;
  const std::optional<double> bound = system.lower_bound;
  for(double factor : finer_sizes) {
    for(auto& c : system.constraints) c.clear();
    system.lower_bound.reset();
    at_size(parameters.element_size / factor);
    const bool found = embed().empty();
    if(found)
      for(std::size_t f = 0; f < faces; ++f) guide.push_back(logical_coordinates(*system.faces[f]));
    system.lower_bound = bound;
    at_size(parameters.element_size);
    const bool meshed = found && embed().empty();
    guide.clear();
    if(meshed) {
      report.status = Interval_status::OPTIMAL_FROM_FINER_SIZE;
      report.finer_size_factor = factor;
      return report;
    }
  }
  system.constraints = coarse;
  throw Not_submappable(why);
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_ASSIGN_MODEL_INTERVALS_H
