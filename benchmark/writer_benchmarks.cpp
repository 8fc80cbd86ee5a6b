// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh writers on an n x n map (10^6 quads at n = 1000), each to a file in the temporary
// directory (the page cache: what a disk that keeps up would see), in bytes written per second.
#include "submap_benchmark.h"

#include <CGAL/Submap_2/IO/write_MSH.h>
#include <CGAL/Submap_2/IO/write_OBJ.h>
#include <CGAL/Submap_2/IO/write_OFF.h>
#include <CGAL/Submap_2/IO/write_PLY.h>
#include <CGAL/Submap_2/IO/write_VTK.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

namespace {

using namespace Submap_2_benchmark;

// The n x n square's mesh with the maps of build_surface_mesh(), made once per size.
const Surface_mesh& square(int n)
{
  static std::map<int, Surface_mesh> made;
  auto [it, fresh] = made.try_emplace(n);
  if(fresh) S2::submap_2(rectangle(n, n), it->second, S2::parameters::element_size(1.0).do_smooth(false));
  return it->second;
}

// `write(stream, mesh)` into a file, once per iteration; the counter "bytes_per_second".
template <class Write>
void write_file(benchmark::State& state, Write write)
{
  const Surface_mesh& sm = square(int(state.range(0)));
  const char* dir = std::getenv("TMPDIR");
  const std::string path = std::string(dir ? dir : "/tmp") + "/submap_writer_benchmark";
  std::size_t bytes = 0;
  for(auto _ : state) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if(!write(out, sm) || !out.flush()) { state.SkipWithError("write failed"); break; }
    bytes = std::size_t(out.tellp());
  }
  std::remove(path.c_str());
  state.SetBytesProcessed(std::int64_t(bytes) * state.iterations());
  state.counters["quads"] = double(sm.number_of_faces());
  state.counters["MB"] = double(bytes) / 1e6;
}

void BM_write_OFF(benchmark::State& state) { write_file(state, [](std::ostream& o, const Surface_mesh& sm) { return S2::IO::write_OFF(o, sm); }); }
// CGAL's own OFF writer, 17 digits through the stream, for comparison.
void BM_write_OFF_CGAL(benchmark::State& state)
{
  write_file(state, [](std::ostream& o, const Surface_mesh& sm) { return CGAL::IO::write_OFF(o, sm, CGAL::parameters::stream_precision(17)); });
}
void BM_write_OBJ(benchmark::State& state) { write_file(state, [](std::ostream& o, const Surface_mesh& sm) { return S2::IO::write_OBJ(o, sm); }); }
void BM_write_PLY_binary(benchmark::State& state) { write_file(state, [](std::ostream& o, const Surface_mesh& sm) { return S2::IO::write_PLY(o, sm); }); }
void BM_write_VTK_legacy(benchmark::State& state) { write_file(state, [](std::ostream& o, const Surface_mesh& sm) { return S2::IO::write_VTK_legacy(o, sm); }); }
void BM_write_VTK_legacy_binary(benchmark::State& state)
{
  write_file(state, [](std::ostream& o, const Surface_mesh& sm) { return S2::IO::write_VTK_legacy(o, sm, CGAL::parameters::use_binary_mode(true)); });
}
void BM_write_VTU(benchmark::State& state) { write_file(state, [](std::ostream& o, const Surface_mesh& sm) { return S2::IO::write_VTU(o, sm); }); }
void BM_write_MSH(benchmark::State& state) { write_file(state, [](std::ostream& o, const Surface_mesh& sm) { return S2::IO::write_MSH(o, sm); }); }
void BM_write_MSH_binary(benchmark::State& state)
{
  write_file(state, [](std::ostream& o, const Surface_mesh& sm) { return S2::IO::write_MSH(o, sm, {}, CGAL::parameters::use_binary_mode(true)); });
}

} // namespace

BENCHMARK(BM_write_OFF)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_OFF_CGAL)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_OBJ)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_PLY_binary)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_VTK_legacy)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_VTK_legacy_binary)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_VTU)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_MSH)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_MSH_binary)->Arg(1000)->Unit(benchmark::kMillisecond);
