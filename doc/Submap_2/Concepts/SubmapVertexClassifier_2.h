/*!
\ingroup PkgSubmap2Concepts
\cgalConcept

A vertex classifier decides, in stage 1, the angle-based type of every boundary vertex (Eq. 1
of the paper: END, SIDE, CORNER or REVERSAL by its interior angle) and the types the corner
program may give it (Eqs. 6-8). `CGAL::Submap_2::classify_vertices()`, and every classification
`CGAL::Submap_2::submap_2()` makes, takes one through the `vertex_classifier` named parameter.
A type fixed by the user (`fixed_vertex_types`) still replaces the admissible range.

The corner program's modes (`Corner_classifier`: the optimal program, the angle-based types as
they are, or the restricted program within one of them) apply to the types a classifier gives,
so any classifier composes with each of them.

Types are integers: 1 END, 0 SIDE, -1 CORNER, -2 REVERSAL.

\cgalHasModel `CGAL::Submap_2::Angle_rule_classifier`
\cgalHasModel `CGAL::Submap_2::Threshold_classifier`
*/
class SubmapVertexClassifier_2
{
public:
  /// The angle-based type of the vertex `p` between its neighbours `a` (before) and `b`
  /// (after), the face on the left of `a -> p -> b`, whose interior angle is `theta` degrees;
  /// `traits`, a model of `SubmapTraits_2`, may decide ties exactly on the points.
  template <class Traits>
  int angle_type(const typename Traits::Point_2& a, const typename Traits::Point_2& p, const typename Traits::Point_2& b,
                 double theta, const Traits& traits) const;
  /// The least and the largest type the corner program may give a vertex of interior angle
  /// `theta` and angle-based type `angle_type`, with the `epsilon` named parameter in degrees;
  /// a non-empty range within -2..1.
  std::pair<int, int> admissible_types(double theta, int angle_type, double epsilon) const;
};
