// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 benchmarks: the types, input shapes and counters shared by the benchmark programs.
#ifndef SUBMAP_2_BENCHMARK_SUBMAP_BENCHMARK_H
#define SUBMAP_2_BENCHMARK_SUBMAP_BENCHMARK_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Submap_2/GLPK_mixed_integer_program_traits.h>
#include <CGAL/Submap_2.h>

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace Submap_2_benchmark {

namespace S2 = CGAL::Submap_2;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using MIP = CGAL::Submap_2::GLPK_mixed_integer_program_traits<>;
using Point = K::Point_2;
using Polygon = CGAL::Polygon_2<K>;
using Boundary = S2::Submap_boundary_2<K>;
using Boundary_nodes = std::vector<std::vector<S2::Boundary_node_2<K>>>;
using Mesh = S2::Quad_mesh_2<K>;
using Surface_mesh = CGAL::Surface_mesh<K::Point_3>;
// The named parameters the benchmarks pass: an element size, the rest at their defaults.
using Sized = decltype(S2::parameters::element_size(1.0));

/// The letter E of examples/data/letter_E.wkt: 12 vertices, 8 x 12.
inline Polygon letter_E()
{
  const double xy[][2] = {{0, 0}, {8, 0}, {8, 2}, {2, 2}, {2, 5}, {6, 5}, {6, 7}, {2, 7}, {2, 10}, {8, 10}, {8, 12}, {0, 12}};
  Polygon p;
  for(const auto& c : xy) p.push_back(Point(c[0], c[1]));
  return p;
}

/// An axis-parallel rectangle `[0, w] x [0, h]`.
inline Polygon rectangle(double w, double h)
{
  Polygon p;
  p.push_back(Point(0, 0)); p.push_back(Point(w, 0)); p.push_back(Point(w, h)); p.push_back(Point(0, h));
  return p;
}

/// A regular `n`-gon of radius 1 whose radii are jittered by up to a quarter of the edge
/// length (fixed seed). Star-shaped about the origin, hence simple; its interior angles spread
/// by about +-20 degrees around `180 - 360 / n`, so beta is far from 0 and the sharpest and most
/// reflex vertices have a choice of type.
inline Polygon jittered_ngon(std::size_t n)
{
  std::mt19937 random(12345);
  const double amplitude = 0.25 * 2 * CGAL_PI / n;
  std::uniform_real_distribution<double> jitter(-amplitude, amplitude);
  Polygon p;
  for(std::size_t i = 0; i < n; ++i) {
    const double phi = 2 * CGAL_PI * i / n, r = 1 + jitter(random);
    p.push_back(Point(r * std::cos(phi), r * std::sin(phi)));
  }
  return p;
}

/// A regular n-gon of radius r about (cx, cy), counter-clockwise or (a hole) clockwise.
inline Polygon ngon(std::size_t n, double cx, double cy, double r, bool clockwise)
{
  Polygon p;
  for(std::size_t i = 0; i < n; ++i) {
    const double phi = 2 * CGAL_PI * i / n;
    p.push_back(Point(cx + r * std::cos(phi), cy + r * std::sin(phi)));
  }
  if(clockwise) p.reverse_orientation();
  return p;
}

/// A comb: a base bar of height 1 under `teeth` rectangular teeth of width 1, height 3 and
/// gap 1. It has `4 * teeth` vertices, all of 90 or 270 degrees, hence `4 * teeth` sides.
inline Polygon comb(std::size_t teeth)
{
  const double length = 2.0 * teeth - 1, top = 4;
  Polygon p;
  p.push_back(Point(0, 0));
  p.push_back(Point(length, 0));
  for(std::size_t j = teeth; j-- > 0;) { // right to left, the face on the left
    const double right = 2.0 * j + 1, left = 2.0 * j;
    if(j + 1 < teeth) p.push_back(Point(right, 1));
    p.push_back(Point(right, top));
    p.push_back(Point(left, top));
    if(j > 0) p.push_back(Point(left, 1));
  }
  return p;
}

/// A strip of height 1 whose bottom is a zigzag of `n - 2` vertices, 0.1 apart, 0.05 deep: a
/// long boundary whose every vertex is a corner (90 or 270 degrees) and a node.
inline Polygon zigzag_strip(std::size_t n)
{
  const std::size_t teeth = std::max<std::size_t>(n, 4) - 3; // bottom vertices 0..teeth
  Polygon p;
  for(std::size_t i = 0; i <= teeth; ++i) p.push_back(Point(0.1 * double(i), i % 2 == 0 ? 0.0 : -0.05));
  p.push_back(Point(0.1 * double(teeth), 1));
  p.push_back(Point(0, 1));
  return p;
}

/// Runs `stage` once per iteration; a stage that throws marks the benchmark as failed.
template <class Stage>
void time_or_skip(benchmark::State& state, Stage stage)
{
  for(auto _ : state) {
    try {
      benchmark::DoNotOptimize(stage());
    } catch(const S2::Submap_error& error) {
      state.SkipWithError(error.what());
      break;
    }
  }
}

/// Minor page faults of the process so far: first touches of memory that the allocator got
/// fresh from the kernel, which must zero and map it. They dominate the large benchmarks on a
/// virtual machine (doc/benchmarks.md).
inline long minor_page_faults()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

/// Sets the counter "page_faults" to the page faults per iteration since `before`.
inline void count_page_faults(benchmark::State& state, long before)
{
  state.counters["page_faults"] = benchmark::Counter(double(minor_page_faults() - before), benchmark::Counter::kAvgIterations);
}

/// The counters of a smoothing run: sweeps done, and the largest node move of the last
/// sweep in units of the element size (smoothing stops early once it is below 1e-4).
inline void count_smoothing(benchmark::State& state, const S2::Smoothing_report& report, double size)
{
  state.counters["sweeps"] = report.sweeps;
  state.counters["last_move"] = report.last_max_move / size;
}

} // namespace Submap_2_benchmark

#endif // SUBMAP_2_BENCHMARK_SUBMAP_BENCHMARK_H
