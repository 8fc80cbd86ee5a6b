/*!
\ingroup PkgSubmap2Concepts
\cgalConcept

The geometric traits of the pipeline: the predicates and constructions that the stages apply to
the boundary's points, and an exact kernel with a converter into it, with which the angle ties
of Eq. 1 (exactly 135, 225 or 315 degrees) are decided on the input points rather than on
rounded angles. The traits reach every stage through the `geom_traits` named parameter, from
`CGAL::Submap_2::submap_2()` and from each stage called alone:

| stage | asks the traits for |
|---|---|
| `validate_polygon()` | what `CGAL::is_simple_2()`, `CGAL::orientation_2()` and `CGAL::bounded_side_2()` need; collinearity, order along a line, segment intersection for the rings against each other |
| `composite_smooth_runs()` | orientation and order along a line (the turning), squared distance (the deviation) |
| `classify_vertices()` | orientation and order along a line (the angle's side of 180 degrees), the exact kernel (the ties) |
| `match_features()` and the templates | collinearity (fitting a circle), squared distance (lengths) |
| `place_virtual_vertices()` | squared distance, midpoint |
| `assign_corners()` | squared distance (the edge lengths that break ties) |
| `parameterize_sides()` | squared distance (the tolerance of the rotation) |
| `assign_intervals()` | squared distance (the goals), orientation and segment intersection (which vertex sees which edge) |

The stages that follow (discretize, fill, untangle, smooth, measure, check) compute on the
mesh nodes' own `double` coordinates, which the fill made; they take no traits. Where a stage
needs a number in floating point (an angle, a length), it converts the traits' `FT` with
`CGAL::to_double()`, which `FT` provides as a model of `RealEmbeddable`, as in CGAL's kernels.
The point type is the input's: `Point_2` must be `K::Point_2` of the polygon's kernel `K`.
The triangulation that `composite_smooth_runs()` simplifies with is CGAL's, over `K`.
`validate_curve_polygon()` checks the true arcs of a curved face before any sampling, in CGAL's
exact circle-segment traits, whose points are algebraic; the sampled face is then validated as
a polygon, through these traits.

\cgalRefines{PolygonTraits_2}

\cgalHasModel `CGAL::Submap_2::Submap_traits_2`
*/
class SubmapTraits_2
{
public:
  /// \name Types
  /// @{

  /// The number type, a model of `RealEmbeddable`.
  typedef unspecified_type FT;
  /// The point type of the input, that of `Submap_boundary_2<K>::Point_2`; constructible from
  /// two `double`s.
  typedef unspecified_type Point_2;
  /// The segment type.
  typedef unspecified_type Segment_2;
  /// A CGAL kernel whose field type is exact (`CGAL::Simple_cartesian<CGAL::Exact_rational>`).
  typedef unspecified_type Exact_kernel;
  /// A functor from `Point_2` to `Exact_kernel::Point_2` that converts exactly
  /// (`CGAL::Cartesian_converter`).
  typedef unspecified_type To_exact;
  /// @}

  /// \name Predicates and constructions, as the kernel's of the same names
  /// @{

  /// A model of `Kernel::Orientation_2`.
  typedef unspecified_type Orientation_2;
  /// A model of `Kernel::Collinear_2`.
  typedef unspecified_type Collinear_2;
  /// A model of `Kernel::CollinearAreStrictlyOrderedAlongLine_2`.
  typedef unspecified_type Collinear_are_strictly_ordered_along_line_2;
  /// A model of `Kernel::ComputeSquaredDistance_2`, between points and from a point to a segment.
  typedef unspecified_type Compute_squared_distance_2;
  /// A model of `Kernel::DoIntersect_2` for two segments.
  typedef unspecified_type Do_intersect_2;
  /// A model of `Kernel::Intersect_2` for two segments (to say where rings meet, in messages).
  typedef unspecified_type Intersect_2;
  /// A model of `Kernel::ConstructSegment_2`.
  typedef unspecified_type Construct_segment_2;
  /// A model of `Kernel::ConstructMidpoint_2`.
  typedef unspecified_type Construct_midpoint_2;
  /// @}

  /// \name Operations
  /// @{

  Orientation_2 orientation_2_object() const; ///< the orientation predicate
  Collinear_2 collinear_2_object() const; ///< the collinearity predicate
  /// The predicate of order along a line.
  Collinear_are_strictly_ordered_along_line_2 collinear_are_strictly_ordered_along_line_2_object() const;
  Compute_squared_distance_2 compute_squared_distance_2_object() const; ///< the squared distance
  Do_intersect_2 do_intersect_2_object() const; ///< the segment intersection test
  Intersect_2 intersect_2_object() const; ///< the segment intersection
  Construct_segment_2 construct_segment_2_object() const; ///< the segment construction
  Construct_midpoint_2 construct_midpoint_2_object() const; ///< the midpoint construction
  /// The converter; called once per vertex whose angle lies within rounding of a tie.
  To_exact to_exact_object() const;
  /// @}
};
