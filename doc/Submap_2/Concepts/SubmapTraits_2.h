/*!
\ingroup PkgSubmap2Concepts
\cgalConcept

The geometric traits of the vertex classification, stage 1: the input's point type, and an exact
kernel with a converter into it, with which the angle ties of Eq. 1 (exactly 135, 225 or 315
degrees) are decided on the input points rather than on rounded angles. It reaches
`CGAL::Submap_2::classify_vertices()`, and every classification `CGAL::Submap_2::submap_2()`
makes, through the `geom_traits` named parameter.

The other stages call CGAL's global predicates on the kernel of the input points (orientation,
squared distance, intersection tests) and convert to `double` where they compute in floating
point; they do not go through this concept yet.

\cgalHasModel `CGAL::Submap_2::Submap_traits_2`
*/
class SubmapTraits_2
{
public:
  /// The point type of the input, that of `Submap_boundary_2<K>::Point_2`.
  typedef unspecified_type Point_2;
  /// A CGAL kernel whose field type is exact (`CGAL::Simple_cartesian<CGAL::Exact_rational>`).
  typedef unspecified_type Exact_kernel;
  /// A functor from `Point_2` to `Exact_kernel::Point_2` that converts exactly
  /// (`CGAL::Cartesian_converter`).
  typedef unspecified_type To_exact;
  /// The converter; called once per vertex whose angle lies within rounding of a tie.
  To_exact to_exact_object() const;
};
