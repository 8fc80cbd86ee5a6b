// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 benchmarks: a model of many faces (submap_model_2()), on one thread and on two.
#include "submap_benchmark.h"

#include <CGAL/Submap_2/submap_model_2.h>

#include <string>
#include <vector>

namespace {

using namespace Submap_2_benchmark;

// An nx x ny array of unit cells, each with a round inclusion (a 32-gon of radius 0.25) that is
// a polygon of its own: 2 nx ny faces, every inclusion's ring shared by two. At size 0.05 a cell
// has 400 quads. Arguments: nx, ny, threads. Counters: the faces, quads, and the wall-clock
// seconds of the model's stages.
void BM_submap_model_cells_with_inclusions(benchmark::State& state)
{
  const std::size_t nx = std::size_t(state.range(0)), ny = std::size_t(state.range(1));
  std::vector<CGAL::Polygon_with_holes_2<K>> parts;
  for(std::size_t i = 0; i < nx; ++i)
    for(std::size_t j = 0; j < ny; ++j) {
      CGAL::Polygon_2<K> cell;
      for(const auto& [x, y] : {std::pair<double, double>{0, 0}, {1, 0}, {1, 1}, {0, 1}}) cell.push_back(Point(double(i) + x, double(j) + y));
      CGAL::Polygon_with_holes_2<K> plate(cell);
      plate.add_hole(ngon(32, double(i) + 0.5, double(j) + 0.5, 0.25, true));
      parts.push_back(plate);
      parts.emplace_back(ngon(32, double(i) + 0.5, double(j) + 0.5, 0.25, false));
    }
  const auto parameters = S2::parameters::element_size(0.05).number_of_threads(int(state.range(2)));
  S2::Submap_model_result_2<K> r;
  Surface_mesh sm;
  time_or_skip(state, [&] { return r = S2::submap_model_2<MIP>(parts, sm, parameters), 0; });
  state.counters["faces"] = double(r.faces.size());
  state.counters["quads"] = double(sm.number_of_faces());
  for(const auto& [stage, seconds] : r.seconds) state.counters[stage + "_s"] = seconds;
}

} // namespace

BENCHMARK(BM_submap_model_cells_with_inclusions)
  ->Args({5, 4, 1})->Args({5, 4, 2})->Args({25, 40, 1})->Args({25, 40, 2})
  ->Unit(benchmark::kMillisecond)->UseRealTime();
