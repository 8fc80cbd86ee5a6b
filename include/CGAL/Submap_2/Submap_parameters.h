// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the knobs of the pipeline. CGAL 5.5 cannot take new named parameters, so the
// package-specific ones live in this plain struct (see STYLE.md).
#ifndef CGAL_SUBMAP_2_SUBMAP_PARAMETERS_H
#define CGAL_SUBMAP_2_SUBMAP_PARAMETERS_H

#include <CGAL/Submap_2/Feature_2.h>
#include <CGAL/Submap_2/Vertex_type.h>

#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// How vertex types are decided from the angle-based classification.
enum class Corner_classifier {
  OPTIMAL,    ///< the paper's MIP: minimise the largest angle deviation (Eqs. 19-30)
  ANGLE,      ///< angle only (Whiteley et al.): Eq. 1, fails when the types do not sum to 4 - 4g
  RESTRICTED  ///< the same MIP with every type within one of Eq. 1 (Ruiz-Girones et al.)
};

/// \ingroup PkgSubmap2Ref
/// Which embedding of the loops (`Map_embedding`) the corner assignment may use.
enum class Embedding_choice {
  AUTOMATIC,     ///< a face with holes: the best by the corner objective
  LOGICAL_HOLES, ///< every hole a hole of the map
  O_GRID         ///< i periodic around one hole, the best of them (refused without a hole)
};

/// A boundary vertex or edge named by its ring (0 = outer boundary, h = hole h) and its index
/// in that ring as given in the input (the closing duplicate of WKT not counted).
using Loop_index = std::pair<std::size_t, std::size_t>;

/// \ingroup PkgSubmap2Ref
/// The options of `submap_2()` and of the stages that take them, with their defaults.
struct Submap_parameters
{
  /// Target element size, in the units of the input. Must be finite and positive.
  double size = 1.0;
  /// Angle tolerance of Eqs. 6-7, in degrees: a vertex of at least `180 - eps_deg` cannot be
  /// END, one of at least `360 - eps_deg` cannot be SIDE either.
  double eps_deg = 10.0;
  Corner_classifier classifier = Corner_classifier::OPTIMAL; ///< how the vertex types are chosen
  Embedding_choice embedding = Embedding_choice::AUTOMATIC;  ///< how the holes sit in the map
  /// Recognise fillets, rounds and chamfers by the built-in templates (match_features.h).
  bool use_templates = true;
  /// Features marked by hand, treated as arcs whether or not a template finds them.
  std::vector<Feature_mark> marked_features;
  /// Vertex types fixed by the user; they override the classification and the templates.
  std::map<Loop_index, Vertex_type> fixed_types;
  /// Interval counts fixed by the user, for the edge that leaves the named vertex.
  std::map<Loop_index, int> fixed_intervals;
  /// Smooth the interior nodes after the fill (never inverting an element).
  bool smooth = true;
  /// Upper bound of smoothing sweeps.
  int smoothing_iterations = 200;
  /// Smoothing stops once no node moves more than this fraction of `size` in a sweep.
  double smoothing_tolerance = 1e-2;
  /// Upper bound of solve / add-embedding-constraint rounds of the interval assignment.
  int max_embedding_rounds = 50;
  /// Corner assignments tried, best first, until one meshes (`submap_2()`); at least 1.
  int corner_attempts = 6;
  /// Wall-clock seconds `submap_2()` may take (finite and positive, or infinity). Every MIP
  /// solve gets the time that is left; when it runs out, smoothing ends early (the mesh is valid
  /// at every sweep) with a warning, and a run that has no mesh yet is refused with
  /// `Time_limit_reached`, naming the stage.
  double time_limit = 600;
  /// Bytes of memory a run may take; 0: the machine's (physical memory, or a smaller cgroup or
  /// address-space limit). Runs whose estimate exceeds it are refused before any large allocation.
  double memory_limit = 0;
  /// Composite curves (`composite_smooth_runs()`): with a distance D > 0, a polygon's vertices
  /// on smooth runs need not be nodes; the face is also meshed with them dropped as long as
  /// each stays within D of the mesh's boundary, and the better worst quad is kept. 0: off,
  /// every input vertex is a node. Polygons only.
  double composite_tolerance = 0;
};

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_SUBMAP_PARAMETERS_H
