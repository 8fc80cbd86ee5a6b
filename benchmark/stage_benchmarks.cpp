// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 benchmarks: every stage of the pipeline, and the whole of submap_2(), on the letter
// E at an element size that divides none of its edge lengths, so that the interval MIP has to
// round, the fill is not a uniform grid and smoothing moves nodes (~28k quads); and the
// untangler on a fill that folds, which the E's does not.
#include "submap_benchmark.h"

#include <CGAL/Submap_2/IO/read_curve_WKT.h>

#include <memory>
#include <string>
#include <vector>

namespace {

using namespace Submap_2_benchmark;

// The input of every stage, computed once by running the pipeline on the E.
struct E_pipeline
{
  Polygon polygon = letter_E();
  static constexpr double size = 0.045;
  Sized parameters = S2::parameters::element_size(size);
  Boundary validated, classified, with_corners, with_sides, with_intervals;
  Boundary_nodes nodes;
  Mesh filled, smoothed;

  E_pipeline()
  {
    std::vector<std::string> warnings;
    validated = S2::validate_polygon(polygon, warnings);
    classified = validated;
    S2::classify_vertices(classified, parameters);
    S2::match_features(classified, warnings, parameters);
    with_corners = classified;
    S2::assign_corners<MIP>(with_corners, parameters);
    with_sides = with_corners;
    S2::parameterize_sides(with_sides);
    with_intervals = with_sides;
    S2::assign_intervals<MIP>(with_intervals, parameters);
    nodes = S2::discretize_boundary(with_intervals);
    filled = S2::fill_interior(nodes);
    smoothed = filled;
    S2::untangle_mesh(smoothed);
    S2::smooth_mesh(smoothed, parameters);
  }
};

// Built on the first call, which every benchmark makes before its timed loop. If a stage
// throws, every benchmark of this file is marked as failed and gets nullptr.
const E_pipeline* e(benchmark::State& state)
{
  static std::string error;
  static const std::unique_ptr<const E_pipeline> pipeline = []() -> std::unique_ptr<const E_pipeline> {
    try {
      return std::make_unique<const E_pipeline>();
    } catch(const S2::Submap_error& x) {
      error = x.what();
      return nullptr;
    }
  }();
  if(!pipeline) state.SkipWithError(error.c_str());
  return pipeline.get();
}

void count_quads(benchmark::State& state, const E_pipeline& p) { state.counters["quads"] = double(p.filled.number_of_quads()); }

void BM_validate_polygon(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  for(auto _ : state) {
    std::vector<std::string> warnings;
    benchmark::DoNotOptimize(S2::validate_polygon(p->polygon, warnings));
  }
}

// The stages that only write their own fields run again on the same boundary.
void BM_classify_vertices(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  Boundary b = p->validated;
  for(auto _ : state) {
    S2::classify_vertices(b, p->parameters);
    benchmark::ClobberMemory();
  }
}

void BM_assign_corners(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  Boundary b = p->classified;
  for(auto _ : state) benchmark::DoNotOptimize(S2::assign_corners<MIP>(b, p->parameters));
}

void BM_parameterize_sides(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  Boundary b = p->with_corners;
  for(auto _ : state) benchmark::DoNotOptimize(S2::parameterize_sides(b));
}

void BM_assign_intervals(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  Boundary b = p->with_sides;
  for(auto _ : state) benchmark::DoNotOptimize(S2::assign_intervals<MIP>(b, p->parameters));
}

void BM_discretize_boundary(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  for(auto _ : state) benchmark::DoNotOptimize(S2::discretize_boundary(p->with_intervals));
}

void BM_fill_interior(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  const long faults = minor_page_faults();
  for(auto _ : state) benchmark::DoNotOptimize(S2::fill_interior(p->nodes));
  count_page_faults(state, faults);
  count_quads(state, *p);
}

// Untangling and smoothing change the mesh: each iteration starts from a fresh copy.
void BM_untangle_mesh(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  for(auto _ : state) {
    state.PauseTiming();
    Mesh m = p->filled;
    state.ResumeTiming();
    benchmark::DoNotOptimize(S2::untangle_mesh(m));
  }
  count_quads(state, *p);
}

// FreeSans "4" (test/real) at its corpus size 20: its fill at the program's counts folds (9 of
// 721 quads inverted), and the untangler's Newton steps are most of its meshing time.
void BM_untangle_folded_fill(benchmark::State& state)
{
  static std::string error;
  static const Mesh folded = []() -> Mesh {
    try {
      S2::Curve_polygon_2<K> face;
      S2::IO::read_curve_polygon_WKT_file(SUBMAP_BENCHMARK_REAL "/free_sans_4.wkt", face);
      const auto r = S2::submap_2<MIP>(S2::polygon_with_holes(face), S2::parameters::element_size(20).do_smooth(false));
      Mesh m = S2::fill_interior(S2::discretize_boundary(r.boundary), r.boundary.period);
      if(S2::measure_quality(m).min > 0) error = "the fill of FreeSans \"4\" no longer folds";
      return m;
    } catch(const S2::Submap_error& x) {
      error = x.what();
      return Mesh();
    }
  }();
  if(!error.empty()) return state.SkipWithError(error.c_str());
  S2::Untangling_report report;
  for(auto _ : state) {
    state.PauseTiming();
    Mesh m = folded;
    state.ResumeTiming();
    report = S2::untangle_mesh(m);
  }
  state.counters["quads"] = double(folded.number_of_quads());
  state.counters["newton_steps"] = double(report.newton_steps);
  state.counters["inverted_after"] = double(report.inverted_after);
}

void BM_smooth_mesh(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  S2::Smoothing_report report;
  for(auto _ : state) {
    state.PauseTiming();
    Mesh m = p->filled;
    state.ResumeTiming();
    report = S2::smooth_mesh(m, p->parameters);
  }
  count_quads(state, *p);
  count_smoothing(state, report, E_pipeline::size);
}

void BM_measure_quality(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  const long faults = minor_page_faults();
  for(auto _ : state) benchmark::DoNotOptimize(S2::measure_quality(p->smoothed));
  count_page_faults(state, faults);
  count_quads(state, *p);
}

void BM_check_mesh(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  const long faults = minor_page_faults();
  for(auto _ : state) benchmark::DoNotOptimize(S2::check_mesh(p->smoothed, p->with_intervals));
  count_page_faults(state, faults);
  count_quads(state, *p);
}

void BM_build_surface_mesh(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  const long faults = minor_page_faults();
  for(auto _ : state) {
    Surface_mesh sm;
    S2::build_surface_mesh(p->smoothed, p->with_intervals, sm);
    benchmark::DoNotOptimize(sm.number_of_faces());
  }
  count_page_faults(state, faults);
  count_quads(state, *p);
}

void BM_submap_2(benchmark::State& state)
{
  const E_pipeline* p = e(state);
  if(!p) return;
  const long faults = minor_page_faults();
  time_or_skip(state, [&] { return S2::submap_2<MIP>(p->polygon, p->parameters); });
  count_page_faults(state, faults);
  count_quads(state, *p);
}

} // namespace

BENCHMARK(BM_validate_polygon)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_classify_vertices)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_assign_corners)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_parameterize_sides)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_assign_intervals)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_discretize_boundary)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_fill_interior)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_untangle_mesh)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_untangle_folded_fill)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_smooth_mesh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_measure_quality)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_check_mesh)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_build_surface_mesh)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_submap_2)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
