// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 model stage 4b: one interval program over every face of a model, shared edges
// sharing their count.
#ifndef CGAL_SUBMAP_2_ASSIGN_MODEL_INTERVALS_H
#define CGAL_SUBMAP_2_ASSIGN_MODEL_INTERVALS_H

#include <CGAL/Submap_2/assign_intervals.h>

#include <algorithm>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace internal {

// Counts for every variable of `system` (its faces' sides parameterized, their corners fixed):
// the minimax program of assign_intervals() over all faces at once, and each face's logical
// polygon checked exactly after every solve, its overlaps added as that face's constraints,
// until no face overlaps. Only the LP-tight rounds: a model whose face needs the finer-size or
// disjunctive search of a face alone is refused, naming the face (`face_name(f)`).
template <class MIPTraits, class K, class Traits, class FaceName>
Interval_assignment_report assign_model_intervals(Interval_system<K>& system, const Options& parameters, const Traits& traits,
                                                  FaceName face_name)
{
  Interval_assignment_report report;
  for(std::size_t f = 0; f < system.faces.size(); ++f) {
    Submap_boundary_2<K>& b = *system.faces[f];
    for(std::size_t e = 0; e < b.edges.size(); ++e) {
      auto& edge = b.edges[e];
      edge.length = std::sqrt(CGAL::to_double(traits.compute_squared_distance_2_object()(b.vertices[e].point, b.vertices[b.next(e)].point)));
      edge.goal = std::max(1.0, quantize(edge.length / parameters.element_size, goal_quantum));
      edge.user_fixed = false;
    }
    system.estimate[f] = estimate_origins(b, parameters.element_size, traits);
  }
  for(report.rounds = 1; report.rounds <= parameters.max_embedding_rounds; ++report.rounds) {
    if(!solve_minimax<MIPTraits>(system, 0, report))
      throw Not_submappable("model interval assignment is infeasible: no positive interval counts make opposite sides of every "
                            "face match" + std::string(report.embedding_constraints == 0 ? "" : " without a face's logical polygon overlapping itself"));
    std::size_t added = 0;
    for(std::size_t f = 0; f < system.faces.size(); ++f) {
      const Submap_boundary_2<K>& b = *system.faces[f];
      auto& constraints = system.constraints[f];
      const auto ik = logical_coordinates(b);
      const auto add = [&](const std::vector<Embedding_constraint>& found) {
        std::size_t fresh = 0;
        for(const auto& c : found)
          if(std::find(constraints.begin(), constraints.end(), c) == constraints.end()) { constraints.push_back(c); ++fresh; }
        report.embedding_constraints += int(fresh);
        added += fresh;
        return fresh;
      };
      if(add(find_overlaps(b, ik, b.period, traits)) > 0) continue;
      if(const auto at = embedding_overlap(b, ik, b.period)) {
        if(add(edges_touching_near(b, ik, *at)) > 0 || add(find_overlaps(b, ik, b.period, traits, Edge_side::EXTERIOR)) > 0) continue;
        throw Not_submappable(face_name(f) + ": the logical polygon overlaps itself near (i,k) = (" + std::to_string((*at)[0]) + ", " +
                              std::to_string((*at)[1]) + ") at the model's interval counts, where no separation of a vertex from an edge applies");
      }
    }
    if(added > 0) continue;
    report.status = Interval_status::OPTIMAL;
    for(auto* b : system.faces) {
      const auto ik = logical_coordinates(*b);
      for(std::size_t e = 0; e < b->edges.size(); ++e) b->edges[e].logical_source = ik[e];
    }
    for(std::size_t x = 0; x < system.number_of_variables(); ++x) {
      const auto& edge = system.edge(x);
      report.max_relative_deviation = std::max(report.max_relative_deviation, relative_deviation(edge.intervals, edge.goal));
      report.total_intervals += edge.intervals;
    }
    return report;
  }
  throw Not_submappable("model interval assignment: a face's logical polygon still overlaps itself after " +
                        std::to_string(parameters.max_embedding_rounds) + " rounds of embedding constraints");
}

} // namespace internal
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_ASSIGN_MODEL_INTERVALS_H
