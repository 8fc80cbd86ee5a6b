/*!
\ingroup PkgSubmap2Concepts
\cgalConcept

A feature template recognises features (fillets, rounds, rings, chamfers, smooth runs, or any
kind a user defines in its terms) on a classified boundary, stage 2 of the pipeline. It only
identifies: what a feature does to the corner program is decided by its kind alone, in
`CGAL::Submap_2::apply_feature()`, so a template cannot break the guarantees of the later stages.
`CGAL::Submap_2::match_features()` runs the user's marks first, then the templates of the
`feature_templates` named parameter, a `std::tuple` of models (or the built-in ones), and drops
a feature that overlaps an earlier one other than at a shared end vertex. `submap_2()` takes the
same named parameter and hands it to stage 2.

\cgalHasModel `CGAL::Submap_2::Arc_template`
\cgalHasModel `CGAL::Submap_2::Chamfer_template`
\cgalHasModel `CGAL::Submap_2::Smooth_run_template`
*/
class SubmapFeatureTemplate_2
{
public:
  /// Appends to `out` the features found on `b`, a boundary whose vertices `classify_vertices()`
  /// has classified: for each, its kind, loop, chain of consecutive vertex indices and turning
  /// (and, for arcs, centre and radius). Features already in `out` come from the user's marks
  /// and earlier templates. `traits` is the run's model of `SubmapTraits_2` (the `geom_traits`
  /// named parameter), for the predicates a template applies to the points.
  template <class K, class Traits>
  void detect(const CGAL::Submap_2::Submap_boundary_2<K>& b, std::vector<CGAL::Submap_2::Feature_2>& out,
              const Traits& traits) const;
};
