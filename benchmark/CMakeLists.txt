# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark programs of Submap_2; results and how to run them: doc/benchmarks.md.
find_package(benchmark REQUIRED)

# Four translation units (each ~20 s and ~1 GB to compile): the stages on one mid-size shape,
# the scaling of the two MIPs, the fill and the smoothing with the problem size, a model, and
# the writers.
add_executable(submap_benchmarks stage_benchmarks.cpp scaling_benchmarks.cpp model_benchmarks.cpp writer_benchmarks.cpp)
target_link_libraries(submap_benchmarks PRIVATE Submap_2 benchmark::benchmark)
