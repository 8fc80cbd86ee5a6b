# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer harnesses (clang only): `make fuzz FUZZ_SECONDS=N` builds and runs them, seeded from
# test/corpus (test/fuzz/dxf for the DXF reader) and test/fuzz/regressions; findings land in build-fuzz/findings/.
foreach(harness fuzz_read_wkt fuzz_read_dxf fuzz_submap)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE Submap_2 Submap_2_DXF)
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer,address,undefined,float-cast-overflow -fno-sanitize-recover=all)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer,address,undefined,float-cast-overflow)
endforeach()
