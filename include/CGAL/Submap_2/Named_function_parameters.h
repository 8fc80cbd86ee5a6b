// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the options of the pipeline as CGAL named parameters. The table below is the one
// place that names them, with their types, defaults and documentation: the tags, the functions
// that chain them, the pipeline's resolved options and the reference docs
// (doc/Submap_2/expand_named_parameters.py) are all generated from it.
#ifndef CGAL_SUBMAP_2_NAMED_FUNCTION_PARAMETERS_H
#define CGAL_SUBMAP_2_NAMED_FUNCTION_PARAMETERS_H

#include <CGAL/Submap_2/Feature_2.h>
#include <CGAL/Submap_2/Vertex_type.h>

#include <CGAL/Named_function_parameters.h>

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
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
/// Features marked by hand (the `marked_features` named parameter).
using Feature_marks = std::vector<Feature_mark>;
/// Vertex types fixed by the user (the `fixed_vertex_types` named parameter).
using Fixed_vertex_types = std::map<Loop_index, Vertex_type>;
/// Interval counts fixed by the user, for the edge that leaves the named vertex (the
/// `fixed_intervals` named parameter).
using Fixed_intervals = std::map<Loop_index, int>;
/// What a run reports as it goes (the `progress` named parameter): the stage running, as the
/// report's `seconds` names it, and how far it got, from 0 to 1. Returning false cancels the run,
/// which throws `Cancelled`. Called from the thread that runs the stage (a model's faces run on
/// threads of their own), never from two threads at once.
using Progress_callback = std::function<bool(const std::string& stage, double fraction)>;

// X(owner, name, type, default, description): one entry a line, no comma in the default.
// `owner` is `own` for a tag of this package, `cgal` for one of CGAL's that means the same.
#define CGAL_SUBMAP_2_NAMED_PARAMETERS(X) \
  X(own, element_size, double, 1.0, "the target element size, in the units of the input; finite and positive") \
  X(own, epsilon, double, 10.0, "the angle tolerance of Eqs. 6-7, in degrees, in [0, 90): a vertex of at least 180 - epsilon cannot be END, one of at least 360 - epsilon cannot be SIDE either") \
  X(own, classifier, Corner_classifier, Corner_classifier::OPTIMAL, "how the vertex types are chosen") \
  X(own, embedding, Embedding_choice, Embedding_choice::AUTOMATIC, "how the holes sit in the map") \
  X(own, use_feature_templates, bool, true, "whether fillets, rounds and chamfers are recognised by the feature templates") \
  X(own, marked_features, Feature_marks, Feature_marks(), "features marked by hand, treated as arcs whether or not a template finds them") \
  X(own, fixed_vertex_types, Fixed_vertex_types, Fixed_vertex_types(), "vertex types fixed by the user; they override the classification and the templates") \
  X(own, fixed_intervals, Fixed_intervals, Fixed_intervals(), "interval counts fixed by the user, for the edge that leaves the named vertex") \
  X(own, do_smooth, bool, true, "whether the interior nodes are smoothed after the fill (never inverting an element)") \
  X(cgal, number_of_iterations, int, 200, "the upper bound of smoothing sweeps; at least 0") \
  X(own, smoothing_tolerance, double, 1e-2, "smoothing stops once no node moves more than this fraction of the element size in a sweep") \
  X(own, max_embedding_rounds, int, 50, "the upper bound of solve / add-embedding-constraint rounds of the interval assignment") \
  X(own, corner_attempts, int, 20, "the corner assignments tried, best first, until one meshes; at least 1. The first 6 that do not mesh are excluded alone; past them a fill that stays folded excludes every assignment that agrees with it near the fold, and those later attempts are made only while the run's work is under 10 reference seconds (about 10 s here; work, not time, so that the outcome is the same under any load)") \
  X(own, time_limit, double, 600, "the wall-clock seconds a run may take (positive, or infinity); every MIP solve gets the time that is left, smoothing ends early with a warning, and a run with no mesh yet throws Time_limit_reached") \
  X(own, memory_limit, double, 0, "the bytes of memory a run may take, 0 for the machine's (physical memory, or a smaller cgroup or address-space limit); a run whose estimate exceeds it is refused before any large allocation") \
  X(own, keep_going, bool, false, "with `submap_model_2()`, a face that cannot be submapped is left out of the mesh, with the reason in `Submap_model_result_2::left_out`, rather than refusing the model") \
  X(own, progress, Progress_callback, Progress_callback(), "called at the start and end of every stage, and as the fill and the smoothing go, with the stage and the fraction done; returning false cancels the run (`Cancelled`)") \
  X(own, number_of_threads, int, 0, "the threads `submap_model_2()` meshes a model's faces on, 0 for one per core of the machine; the mesh is the same for any number") \
  X(own, composite_tolerance, double, 0, "with D > 0, a polygon's vertices on smooth runs need not be nodes: the face is also meshed with them dropped while each stays within D of the mesh's boundary, and the better worst quad is kept; 0 is off")

// The names whose type the caller chooses, as above with the type and default in words: they
// are read where they are used, not resolved into the options. CGAL's are read with CGAL's tags.
#define CGAL_SUBMAP_2_TYPED_NAMED_PARAMETERS(X) \
  X(cgal, geom_traits, "a model of `SubmapTraits_2`", "`Submap_traits_2<K>`", "the predicates and constructions every stage applies to the boundary's points, and the exact kernel of the angle ties of Eq. 1") \
  X(own, vertex_classifier, "a model of `SubmapVertexClassifier_2`", "`Angle_rule_classifier` (Eq. 1, Eqs. 6-8)", "decides each vertex's angle-based type and admissible types in stage 1 (`Threshold_classifier`: the thresholds a user sets)") \
  X(own, feature_templates, "a `std::tuple` of models of `SubmapFeatureTemplate_2`", "`std::tuple<Arc_template, Chamfer_template, Smooth_run_template>`", "the feature templates run in stage 2, in order, in place of the built-in ones") \
  X(cgal, vertex_point_map, "a `ReadWritePropertyMap` from the graph's vertex descriptor to its `Point_3`", "`get(CGAL::vertex_point, g)`", "where the nodes' points are written, at z = 0") \
  X(own, vertex_type_map, "a `WritablePropertyMap` from the graph's vertex descriptor to `Vertex_type`", "none: not written (`build_surface_mesh()`: the property `v:vertex_type`)", "receives END, SIDE, CORNER or REVERSAL on border vertices, `INTERIOR` elsewhere") \
  X(own, logical_coordinates_map, "a `WritablePropertyMap` from the graph's vertex descriptor to `std::array<int, 2>`", "none: not written (`build_surface_mesh()`: the property `v:logical`)", "receives the logical (i, k) of every vertex") \
  X(own, face_quality_map, "a `WritablePropertyMap` from the graph's face descriptor to `double`", "none: not written", "receives the scaled Jacobian of every quad, as `measure_quality()` measures it")

namespace internal_np {
#define CGAL_SUBMAP_2_TAG_own(name) enum name##_t { name };
#define CGAL_SUBMAP_2_TAG_cgal(name) using CGAL::internal_np::name##_t; using CGAL::internal_np::name;
#define CGAL_SUBMAP_2_TAG(owner, name, type, value, doc) CGAL_SUBMAP_2_TAG_##owner(name)
#define CGAL_SUBMAP_2_TYPED_TAG(owner, name, type, value, doc) CGAL_SUBMAP_2_TYPED_TAG_##owner(name)
#define CGAL_SUBMAP_2_TYPED_TAG_own(name) enum name##_t { name };
#define CGAL_SUBMAP_2_TYPED_TAG_cgal(name)
CGAL_SUBMAP_2_NAMED_PARAMETERS(CGAL_SUBMAP_2_TAG)
CGAL_SUBMAP_2_TYPED_NAMED_PARAMETERS(CGAL_SUBMAP_2_TYPED_TAG)
#undef CGAL_SUBMAP_2_TYPED_TAG_cgal
#undef CGAL_SUBMAP_2_TYPED_TAG_own
#undef CGAL_SUBMAP_2_TYPED_TAG
#undef CGAL_SUBMAP_2_TAG
#undef CGAL_SUBMAP_2_TAG_cgal
#undef CGAL_SUBMAP_2_TAG_own
} // namespace internal_np

/// \ingroup PkgSubmap2Ref
/// A pack of named parameters, as `CGAL::Named_function_parameters`, that also chains this
/// package's names: `parameters::element_size(0.5).corner_attempts(10)`. It chains all of CGAL's
/// names too, so a chain may start with any of them from `CGAL::Submap_2::parameters`. The
/// functions of this package also take CGAL's own packs (`CGAL::parameters::number_of_iterations(5)`).
template <class T, class Tag, class Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::internal_np::Named_params_impl<T, Tag, Base>
{
  /// The level of the chain this one adds, as CGAL's `Named_function_parameters` names it.
  using base = CGAL::internal_np::Named_params_impl<T, Tag, Base>;
  /// \cond SKIP_IN_MANUAL
  using self = Named_function_parameters<T, Tag, Base>;
  Named_function_parameters() : base(T()) {}
  Named_function_parameters(const T& x) : base(x) {}
  Named_function_parameters(const T& x, const Base& b) : base(x, b) {}

#define CGAL_add_named_parameter(X, Y, Z) \
  template <class V> Named_function_parameters<V, CGAL::internal_np::X, self> Z(const V& x) const { return {x, *this}; }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_SUBMAP_2_MEMBER_own(name) \
  template <class V> Named_function_parameters<V, internal_np::name##_t, self> name(const V& x) const { return {x, *this}; }
#define CGAL_SUBMAP_2_MEMBER_cgal(name)
#define CGAL_SUBMAP_2_MEMBER(owner, name, type, value, doc) CGAL_SUBMAP_2_MEMBER_##owner(name)
  CGAL_SUBMAP_2_NAMED_PARAMETERS(CGAL_SUBMAP_2_MEMBER)
  CGAL_SUBMAP_2_TYPED_NAMED_PARAMETERS(CGAL_SUBMAP_2_MEMBER)
  /// \endcond
};

/// The named parameters of this package. A function of the package reads the names it lists;
/// each has its default where it is not given.
namespace parameters {

/// \cond SKIP_IN_MANUAL
using Default_named_parameters = Named_function_parameters<bool, CGAL::internal_np::all_default_t>;

inline Default_named_parameters default_values() { return Default_named_parameters(); }

#define CGAL_add_named_parameter(X, Y, Z) \
  template <class V> Named_function_parameters<V, CGAL::internal_np::X> Z(const V& x) { return Named_function_parameters<V, CGAL::internal_np::X>(x); }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_SUBMAP_2_FREE_own(name) \
  template <class V> Named_function_parameters<V, internal_np::name##_t> name(const V& x) { return Named_function_parameters<V, internal_np::name##_t>(x); }
#define CGAL_SUBMAP_2_FREE_cgal(name)
#define CGAL_SUBMAP_2_FREE(owner, name, type, value, doc) CGAL_SUBMAP_2_FREE_##owner(name)
CGAL_SUBMAP_2_NAMED_PARAMETERS(CGAL_SUBMAP_2_FREE)
CGAL_SUBMAP_2_TYPED_NAMED_PARAMETERS(CGAL_SUBMAP_2_FREE)
/// \endcond

} // namespace parameters

#undef CGAL_SUBMAP_2_FREE
#undef CGAL_SUBMAP_2_FREE_cgal
#undef CGAL_SUBMAP_2_FREE_own
#undef CGAL_SUBMAP_2_MEMBER
#undef CGAL_SUBMAP_2_MEMBER_cgal
#undef CGAL_SUBMAP_2_MEMBER_own

namespace internal {

// The value of `tag` in a pack of this package or of CGAL, or Param_not_found.
template <class NamedParameters, class Tag>
decltype(auto) lookup(const NamedParameters& np, Tag tag)
{
  return CGAL::internal_np::get_parameter_impl(static_cast<const typename NamedParameters::base&>(np), tag);
}

// The named parameters of a run, resolved once at the entry point: the stages take this too,
// so the pipeline hands its (adjusted) options on without building packs.
struct Options
{
#define CGAL_SUBMAP_2_FIELD(owner, name, type, value, doc) type name = value;
  CGAL_SUBMAP_2_NAMED_PARAMETERS(CGAL_SUBMAP_2_FIELD)
#undef CGAL_SUBMAP_2_FIELD
};

template <class NamedParameters>
Options options(const NamedParameters& np)
{
  Options o;
#define CGAL_SUBMAP_2_READ(owner, name, type, value, doc) o.name = CGAL::parameters::choose_parameter(lookup(np, internal_np::name), o.name);
  CGAL_SUBMAP_2_NAMED_PARAMETERS(CGAL_SUBMAP_2_READ)
#undef CGAL_SUBMAP_2_READ
  return o;
}

inline const Options& options(const Options& o) { return o; }

// A name whose type the caller chooses (the typed table above), or `Default`; the resolved
// options carry none of them.
template <class Default, class NamedParameters, class Tag>
auto typed_parameter(const NamedParameters& np, Tag tag)
{
  return CGAL::parameters::choose_parameter<Default>(lookup(np, tag));
}

template <class Default, class Tag>
Default typed_parameter(const Options&, Tag) { return Default(); }

// Whether a pack of type NamedParameters gives a value for the tag of type Tag.
template <class NamedParameters, class Tag>
constexpr bool is_given_v = !std::is_same_v<std::decay_t<decltype(lookup(std::declval<const NamedParameters&>(), Tag()))>,
                                            CGAL::internal_np::Param_not_found>;

// Whether T is a pack of named parameters (this package's or CGAL's), not an output graph.
template <class T> struct is_named_parameters : std::false_type {};
template <class T, class Tag, class Base>
struct is_named_parameters<Submap_2::Named_function_parameters<T, Tag, Base>> : std::true_type {};
template <class T, class Tag, class Base>
struct is_named_parameters<CGAL::Named_function_parameters<T, Tag, Base>> : std::true_type {};

} // namespace internal

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_NAMED_FUNCTION_PARAMETERS_H
