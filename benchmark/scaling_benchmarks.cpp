// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 benchmarks: how the corner MIP, the interval MIP, the fill with its Surface_mesh, the
// quality and the smoothing scale with the size of the problem; and Surface_mesh::add_face() for
// comparison.
#include "submap_benchmark.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace Submap_2_benchmark;

enum class Through { classify_vertices, parameterize_sides, discretize_boundary };

// Runs the stages up to `last` (the templates with the classification) outside the timed loop. A stage that throws (it should not on
// these shapes) marks the benchmark as failed instead of aborting the program.
bool prepare(benchmark::State& state, const Polygon& polygon, const Sized& parameters, Through last,
             Boundary& boundary, Boundary_nodes* nodes = nullptr)
{
  try {
    std::vector<std::string> warnings;
    boundary = S2::validate_polygon(polygon, warnings);
    S2::classify_vertices(boundary, parameters);
    S2::match_features(boundary, warnings, parameters);
    if(last == Through::classify_vertices) return true;
    S2::assign_corners<MIP>(boundary, parameters);
    S2::parameterize_sides(boundary);
    if(last == Through::parameterize_sides) return true;
    S2::assign_intervals<MIP>(boundary, parameters);
    *nodes = S2::discretize_boundary(boundary);
    return true;
  } catch(const S2::Submap_error& error) {
    state.SkipWithError(error.what());
    return false;
  }
}

// An n x n grid of unit quads: the rectangle [0, n]^2 at element size 1.
bool prepare_grid(benchmark::State& state, Boundary& boundary, Boundary_nodes& nodes)
{
  const double n = double(state.range(0));
  const Sized parameters = S2::parameters::element_size(1.0);
  return prepare(state, rectangle(n, n), parameters, Through::discretize_boundary, boundary, &nodes);
}

// Corner MIP against the number of vertices. assign_corners() only writes the final types, so
// it runs again on the same classified boundary.
void BM_assign_corners_ngon(benchmark::State& state)
{
  const Sized parameters = S2::parameters::element_size(1.0);
  Boundary b;
  if(!prepare(state, jittered_ngon(std::size_t(state.range(0))), parameters, Through::classify_vertices, b)) return;
  S2::Corner_assignment_report report;
  time_or_skip(state, [&] { return report = S2::assign_corners<MIP>(b, parameters); });
  state.counters["vertices"] = double(b.vertices.size());
  state.counters["solver_calls"] = report.solver_calls;
  state.counters["solver_s"] = report.seconds; // MIPTraits::solve(): copy into GLPK, glp_intopt
  state.counters["beta_deg"] = report.max_deviation_deg;
}

// Every boundary stage on a zigzag strip of n vertices, each timed on its own: a counter per
// stage with its seconds, to see which one grows faster than n log n (doc/benchmarks.md).
void BM_boundary_stages_zigzag(benchmark::State& state)
{
  const Polygon polygon = zigzag_strip(std::size_t(state.range(0)));
  const Sized parameters = S2::parameters::element_size(0.1);
  std::vector<std::pair<std::string, double>> seconds;
  const auto timed = [&](const char* stage, auto&& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto it = std::find_if(seconds.begin(), seconds.end(), [&](const auto& x) { return x.first == stage; });
    if(it == seconds.end()) seconds.emplace_back(stage, s); else it->second += s;
  };
  for(auto _ : state) {
    try {
      std::vector<std::string> warnings;
      Boundary b;
      timed("validate", [&] { b = S2::validate_polygon(polygon, warnings); });
      timed("classify", [&] { S2::classify_vertices(b, parameters); });
      timed("match_features", [&] { S2::match_features(b, warnings, parameters); });
      timed("assign_corners", [&] { S2::assign_corners<MIP>(b, parameters); });
      timed("parameterize_sides", [&] { S2::parameterize_sides(b); });
      timed("assign_intervals", [&] { S2::assign_intervals<MIP>(b, parameters); });
      timed("discretize", [&] { benchmark::DoNotOptimize(S2::discretize_boundary(b)); });
    } catch(const S2::Submap_error& error) {
      state.SkipWithError(error.what());
      return;
    }
  }
  state.counters["vertices"] = double(polygon.size());
  for(const auto& [stage, s] : seconds) state.counters[stage + "_s"] = benchmark::Counter(s, benchmark::Counter::kAvgIterations);
}

// Interval MIP against the number of sides. The element size 0.3 divides no edge length, so
// every interval count is rounded and opposite sides compete.
void BM_assign_intervals_comb(benchmark::State& state)
{
  const Sized parameters = S2::parameters::element_size(0.3);
  Boundary b;
  if(!prepare(state, comb(std::size_t(state.range(0))), parameters, Through::parameterize_sides, b)) return;
  S2::Interval_assignment_report report;
  time_or_skip(state, [&] { return report = S2::assign_intervals<MIP>(b, parameters); });
  state.counters["sides"] = double(b.edges.size());
  state.counters["solver_calls"] = report.solver_calls;
  state.counters["solver_s"] = report.seconds;
  state.counters["max_rel_dev"] = report.max_relative_deviation;
}

void set_throughput(benchmark::State& state, std::size_t nodes, std::size_t quads, long faults_before)
{
  state.counters["nodes"] = double(nodes);
  state.counters["quads"] = double(quads);
  state.counters["nodes_per_s"] = benchmark::Counter(double(nodes), benchmark::Counter::kIsIterationInvariantRate);
  count_page_faults(state, faults_before);
}

// What a user of submap_2(polygon, sm) waits for after the boundary is known.
void BM_fill_and_surface_mesh(benchmark::State& state)
{
  Boundary b;
  Boundary_nodes nodes;
  if(!prepare_grid(state, b, nodes)) return;
  std::size_t n_nodes = 0, n_quads = 0;
  const long faults = minor_page_faults();
  for(auto _ : state) {
    const Mesh mesh = S2::fill_interior(nodes);
    Surface_mesh sm;
    S2::build_surface_mesh(mesh, b, sm);
    n_nodes = sm.number_of_vertices();
    n_quads = sm.number_of_faces();
  }
  set_throughput(state, n_nodes, n_quads, faults);
}

// The whole submap_2() of the n x n square at size 1 without smoothing (the CLI's --no-smooth),
// the run issue 12 compares with Gmsh's transfinite mesh (benchmark/gmsh_transfinite.py).
void BM_submap_2_square(benchmark::State& state)
{
  const Polygon square = rectangle(double(state.range(0)), double(state.range(0)));
  std::size_t n_nodes = 0, n_quads = 0;
  const long faults = minor_page_faults();
  for(auto _ : state) {
    const auto r = S2::submap_2(square, S2::parameters::element_size(1.0).do_smooth(false));
    n_nodes = r.mesh.number_of_nodes();
    n_quads = r.mesh.number_of_quads();
  }
  set_throughput(state, n_nodes, n_quads, faults);
}

// The floor of the above: one copy, at memory bandwidth, of as many bytes as the fill's output
// arrays of the n x n grid hold (points 16, logical 8, boundary vertex 8, flag 1 a node; quad
// and neighbours 32 a quad), between arrays already mapped.
void BM_copy_output_arrays(benchmark::State& state)
{
  const std::size_t n = std::size_t(state.range(0)), bytes = (n + 1) * (n + 1) * 33 + n * n * 32;
  std::vector<char> from(bytes, 1), to(bytes, 0);
  for(auto _ : state) {
    std::memcpy(to.data(), from.data(), bytes);
    benchmark::ClobberMemory();
  }
  state.counters["bytes"] = double(bytes);
  state.counters["bytes_per_s"] = benchmark::Counter(double(bytes), benchmark::Counter::kIsIterationInvariantRate);
}

// The two halves of the above, to see which one dominates.
void BM_fill_interior_grid(benchmark::State& state)
{
  Boundary b;
  Boundary_nodes nodes;
  if(!prepare_grid(state, b, nodes)) return;
  std::size_t n_nodes = 0, n_quads = 0;
  const long faults = minor_page_faults();
  for(auto _ : state) {
    const Mesh mesh = S2::fill_interior(nodes);
    n_nodes = mesh.number_of_nodes();
    n_quads = mesh.number_of_quads();
  }
  set_throughput(state, n_nodes, n_quads, faults);
}

// The scaled Jacobians of the n x n grid's fill, its interior nodes moved by up to 0.3 (a fixed
// seed) so that the quads differ: the pass over the quads that submap_2() makes once a mesh.
void BM_measure_quality_grid(benchmark::State& state)
{
  Boundary b;
  Boundary_nodes nodes;
  if(!prepare_grid(state, b, nodes)) return;
  Mesh mesh = S2::fill_interior(nodes);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for(std::size_t v = 0; v < mesh.number_of_nodes(); ++v)
    if(!mesh.on_boundary[v]) mesh.points[v] = Point(mesh.points[v].x() + jitter(rng), mesh.points[v].y() + jitter(rng));
  double min = 0;
  for(auto _ : state) min = S2::measure_quality(mesh).min;
  state.counters["quads"] = double(mesh.number_of_quads());
  state.counters["sj_min"] = min;
}

// The output graph built from the n x n grid's fill by `build(mesh, boundary)`, which returns
// its number of faces.
template <class Build>
void output_graph(benchmark::State& state, Build build)
{
  Boundary b;
  Boundary_nodes nodes;
  if(!prepare_grid(state, b, nodes)) return;
  const Mesh mesh = S2::fill_interior(nodes);
  const long faults = minor_page_faults();
  for(auto _ : state) benchmark::DoNotOptimize(build(mesh, b));
  set_throughput(state, mesh.number_of_nodes(), mesh.number_of_quads(), faults);
}

void BM_build_surface_mesh_grid(benchmark::State& state)
{
  output_graph(state, [](const Mesh& mesh, const Boundary& b) {
    Surface_mesh sm;
    S2::build_surface_mesh(mesh, b, sm);
    return sm.number_of_faces();
  });
}

// The same, taking a copy of the fill's mesh apart as it goes (the CLI's build); the copy is
// made outside the timing.
void BM_build_surface_mesh_taking_apart_grid(benchmark::State& state)
{
  Boundary b;
  Boundary_nodes nodes;
  if(!prepare_grid(state, b, nodes)) return;
  const Mesh mesh = S2::fill_interior(nodes);
  const long faults = minor_page_faults();
  for(auto _ : state) {
    state.PauseTiming();
    Mesh copy = mesh;
    Surface_mesh sm;
    state.ResumeTiming();
    S2::build_surface_mesh(std::move(copy), b, sm);
    benchmark::DoNotOptimize(sm.number_of_faces());
  }
  set_throughput(state, mesh.number_of_nodes(), mesh.number_of_quads(), faults);
}

// The same Surface_mesh (points and quads, without the two property maps) built the generic
// way: add_face() searches the halfedges around each vertex to link the new face.
void BM_add_face_grid(benchmark::State& state)
{
  using V = Surface_mesh::Vertex_index;
  Boundary b;
  Boundary_nodes nodes;
  if(!prepare_grid(state, b, nodes)) return;
  const Mesh mesh = S2::fill_interior(nodes);
  std::size_t border = 0;
  for(const auto& loop : mesh.boundary_loops) border += loop.size();
  const auto nv = Surface_mesh::size_type(mesh.number_of_nodes()), nq = Surface_mesh::size_type(mesh.number_of_quads());
  const auto ne = Surface_mesh::size_type((4 * mesh.number_of_quads() + border) / 2);
  std::size_t refused = 0;
  const long faults = minor_page_faults();
  for(auto _ : state) {
    Surface_mesh sm;
    sm.reserve(nv, ne, nq);
    for(const auto& p : mesh.points) sm.add_vertex(K::Point_3(p.x(), p.y(), 0));
    for(const auto& q : mesh.quads)
      refused += sm.add_face(V(q[0]), V(q[1]), V(q[2]), V(q[3])) == Surface_mesh::null_face();
  }
  if(refused) state.SkipWithError("Surface_mesh::add_face() refused a quad");
  set_throughput(state, mesh.number_of_nodes(), mesh.number_of_quads(), faults);
}

// build_face_graph()'s generic path, Euler::add_face() per quad: into a Surface_mesh (against
// the direct build above), and into a Polyhedron_3.
void BM_face_graph_by_Euler_grid(benchmark::State& state)
{
  output_graph(state, [](const Mesh& mesh, const Boundary&) {
    Surface_mesh sm;
    S2::internal::connect_by_Euler(mesh, sm, get(CGAL::vertex_point, sm));
    return sm.number_of_faces();
  });
}

void BM_face_graph_Polyhedron_3_grid(benchmark::State& state)
{
  output_graph(state, [](const Mesh& mesh, const Boundary& b) {
    CGAL::Polyhedron_3<K> polyhedron;
    S2::build_face_graph(mesh, b, polyhedron);
    return polyhedron.size_of_facets();
  });
}

// Smoothing with the default parameters, each iteration on a fresh copy of the fill.
void smooth(benchmark::State& state, const Mesh& filled, double size)
{
  S2::Smoothing_report report;
  for(auto _ : state) {
    state.PauseTiming();
    Mesh mesh = filled;
    state.ResumeTiming();
    report = S2::smooth_mesh(mesh, S2::parameters::element_size(size));
  }
  state.counters["quads"] = double(filled.number_of_quads());
  count_smoothing(state, report, size);
}

// The grid map as filled is already a fixed point of Winslow's equations: this is the price
// of one sweep that moves nothing and of the scan for poor quads.
void BM_smooth_mesh_grid(benchmark::State& state)
{
  Boundary b;
  Boundary_nodes nodes;
  if(!prepare_grid(state, b, nodes)) return;
  smooth(state, S2::fill_interior(nodes), 1.0);
}

// The letter E at ~10^6 quads: its fill is not uniform, so the nodes do move.
void BM_smooth_mesh_E_1M(benchmark::State& state)
{
  const double size = 0.0075;
  Boundary b;
  Boundary_nodes nodes;
  if(!prepare(state, letter_E(), S2::parameters::element_size(size), Through::discretize_boundary, b, &nodes)) return;
  smooth(state, S2::fill_interior(nodes), size);
}

// The corner stage on a strip with `holes` round holes (12-gons) in a row: logical holes, and an
// O-grid around each of the 8 largest holes, each a corner program of its own.
void BM_assign_corners_plate_with_holes(benchmark::State& state)
{
  const std::size_t holes = std::size_t(state.range(0));
  CGAL::Polygon_with_holes_2<K> plate(rectangle(3.0 * holes + 1, 3));
  for(std::size_t j = 0; j < holes; ++j) plate.add_hole(ngon(12, 3.0 * j + 2, 1.5, 1, true));
  const Sized parameters = S2::parameters::element_size(0.25);
  Boundary b;
  try {
    std::vector<std::string> warnings;
    b = S2::validate_polygon(plate, warnings);
    S2::classify_vertices(b, parameters);
    S2::match_features(b, warnings, parameters);
  } catch(const S2::Submap_error& error) {
    state.SkipWithError(error.what());
    return;
  }
  S2::Corner_assignment_report report;
  time_or_skip(state, [&] { Boundary copy = b; return report = S2::assign_corners<MIP>(copy, parameters); });
  state.counters["vertices"] = double(b.vertices.size());
  state.counters["solver_calls"] = report.solver_calls;
}

// submap_2() end to end on an annulus (radii 2 and 1, polygons with edges of about the size):
// the O-grid, from the corner choice to the checked mesh.
void BM_submap_2_annulus(benchmark::State& state)
{
  const double size = 1.0 / double(state.range(0));
  const std::size_t n = std::size_t(std::lround(2 * CGAL_PI * 2 / size));
  CGAL::Polygon_with_holes_2<K> annulus(ngon(n, 0, 0, 2, false));
  annulus.add_hole(ngon(n, 0, 0, 1, true));
  const Sized parameters = S2::parameters::element_size(size);
  S2::Submap_result_2<K> r;
  time_or_skip(state, [&] { return r = S2::submap_2<MIP>(annulus, parameters); });
  state.counters["quads"] = double(r.mesh.number_of_quads());
  state.counters["o_grid"] = r.boundary.embedding == S2::Map_embedding::O_GRID;
  state.counters["sj_min"] = r.quality.min;
}

// submap_2() end to end on a perforated plate: nx x ny round holes (16-gons, radius 0.3, pitch
// 1, half a pitch of margin) at size 0.12, about 53 quads a hole; counters with the seconds of
// the stages that grow with the holes.
void BM_submap_2_perforated_plate(benchmark::State& state)
{
  const std::size_t nx = std::size_t(state.range(0)), ny = std::size_t(state.range(1));
  CGAL::Polygon_with_holes_2<K> plate(rectangle(double(nx), double(ny)));
  for(std::size_t i = 0; i < nx; ++i)
    for(std::size_t j = 0; j < ny; ++j) plate.add_hole(ngon(16, i + 0.5, j + 0.5, 0.3, true));
  const Sized parameters = S2::parameters::element_size(0.12);
  S2::Submap_result_2<K> r;
  time_or_skip(state, [&] { return r = S2::submap_2<MIP>(plate, parameters); });
  state.counters["holes"] = double(nx * ny);
  state.counters["quads"] = double(r.mesh.number_of_quads());
  state.counters["sj_min"] = r.quality.min;
  for(const auto& [stage, seconds] : r.seconds)
    if(stage != "fill" && stage != "smooth" && stage != "measure_quality" && stage != "check") state.counters[stage + "_s"] = seconds;
}

} // namespace

BENCHMARK(BM_submap_2_perforated_plate)->Args({1, 1})->Args({4, 4})->Args({10, 10})->Args({25, 20})->Args({50, 40})
  ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_assign_corners_plate_with_holes)->Arg(1)->Arg(8)->Arg(64)->Arg(512)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_submap_2_annulus)->Arg(10)->Arg(30)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_boundary_stages_zigzag)->RangeMultiplier(10)->Range(100, 100000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_assign_corners_ngon)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_assign_intervals_comb)->Arg(10)->Arg(20)->Arg(50)->Arg(100)->Arg(200)->Arg(500)->Unit(benchmark::kMillisecond);
// At least 1 s each, so that the 10^6-quad cases average several iterations, not one cold one.
BENCHMARK(BM_fill_and_surface_mesh)->Arg(100)->Arg(316)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(1);
BENCHMARK(BM_fill_interior_grid)->Arg(100)->Arg(316)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(1);
BENCHMARK(BM_measure_quality_grid)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(1);
BENCHMARK(BM_submap_2_square)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(1);
BENCHMARK(BM_copy_output_arrays)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(1);
BENCHMARK(BM_build_surface_mesh_grid)->Arg(100)->Arg(316)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(1);
BENCHMARK(BM_build_surface_mesh_taking_apart_grid)->Arg(100)->Arg(316)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(1);
BENCHMARK(BM_add_face_grid)->Arg(100)->Arg(316)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(1);
BENCHMARK(BM_face_graph_by_Euler_grid)->Arg(100)->Arg(316)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(1);
BENCHMARK(BM_face_graph_Polyhedron_3_grid)->Arg(100)->Arg(316)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(1);
BENCHMARK(BM_smooth_mesh_grid)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_smooth_mesh_E_1M)->Unit(benchmark::kMillisecond);
