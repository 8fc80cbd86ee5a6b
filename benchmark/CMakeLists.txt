# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark programs of Submap_2; results and how to run them: doc/benchmarks.md.
find_package(benchmark REQUIRED)

# Four translation units (each ~20 s and ~1 GB to compile): the stages on one mid-size shape,
# the scaling of the two MIPs, the fill and the smoothing with the problem size, a model, and
# the writers.
# With the CLI's allocation (src/allocation.cpp: freed blocks up to 32 MiB kept, huge pages
# advised), so that a stage timed in a loop writes into memory as the CLI's later stages do, and
# is compared with BM_copy_output_arrays's copy between mapped arrays like for like.
add_executable(submap_benchmarks stage_benchmarks.cpp scaling_benchmarks.cpp model_benchmarks.cpp writer_benchmarks.cpp
                                 ${PROJECT_SOURCE_DIR}/src/allocation.cpp)
target_link_libraries(submap_benchmarks PRIVATE Submap_2 benchmark::benchmark)
target_compile_definitions(submap_benchmarks PRIVATE SUBMAP_BENCHMARK_REAL="${PROJECT_SOURCE_DIR}/test/real")
