find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# One executable over the stage tests: a CGAL translation unit is expensive, so they share a
# precompiled header and link once.
add_executable(submap_tests
  test_validate_polygon.cpp
  test_classify_vertices.cpp
  test_match_features.cpp
  test_assign_corners.cpp
  test_assign_intervals.cpp
  test_fill_interior.cpp
  test_holes.cpp
  test_curves.cpp
  test_output.cpp
  test_read_curve_WKT.cpp
  test_limits.cpp
  test_realize.cpp
  test_model.cpp
  test_sweep.cpp)
target_link_libraries(submap_tests PRIVATE Submap_2 Submap_2_Exodus Submap_2_DXF GTest::gtest GTest::gtest_main)
target_precompile_headers(submap_tests PRIVATE test_support.h)
target_compile_definitions(submap_tests PRIVATE SUBMAP_TEST_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
include(GoogleTest)
gtest_discover_tests(submap_tests DISCOVERY_TIMEOUT 60)

# The CLI contract, and the copied public corpus judged by the independent checker.
add_test(NAME cli_contract
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py $<TARGET_FILE:submap> ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# Hostile input (exit codes, messages, files left as they were, bounded time), and the corpus
# moved far from the origin.
# The .msh output read back by Gmsh (python3-gmsh: Debian's, under /usr/bin/python3).
add_test(NAME msh_read_by_gmsh
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_msh.py $<TARGET_FILE:submap> ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# The same input, the same bytes: run after run, on any number of threads.
add_test(NAME determinism
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_determinism.py $<TARGET_FILE:submap>
          ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${PROJECT_SOURCE_DIR}/examples/data/models ${CMAKE_CURRENT_SOURCE_DIR}/real)
# Every mesh format read back by meshio (python3-meshio): the same points, cells and data.
add_test(NAME writers_read_by_meshio
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_writers.py $<TARGET_FILE:submap> ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# DXF drawings written by ezdxf (python3-ezdxf), read back through Gmsh and meshio.
add_test(NAME dxf_input
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_dxf.py $<TARGET_FILE:submap> ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
add_test(NAME hostile_input
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_hostile_input.py $<TARGET_FILE:submap> ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
add_test(NAME translated_corpus
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_translated_corpus.py $<TARGET_FILE:submap> ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
add_test(NAME public_corpus
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/check_corpus.py $<TARGET_FILE:submap> ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# Real outlines (glyphs of FreeFont, faces of Gmsh's examples), judged the same way.
add_test(NAME real_outlines
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/check_corpus.py $<TARGET_FILE:submap> ${CMAKE_CURRENT_SOURCE_DIR}/real)
# The named parameters' table in doc/pipeline.md is the one their header generates.
add_test(NAME named_parameters_doc
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/doc/Submap_2/expand_named_parameters.py --check ${PROJECT_SOURCE_DIR}/doc/pipeline.md)

# cmake --install, then a separate project that does find_package(Submap_2).
add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake)
set_tests_properties(install_and_find_package PROPERTIES TIMEOUT 600)

# Every header compiles on its own, as CGAL's check_headers targets check: one generated source
# per header, compiled with -fsyntax-only by a target outside the default build, which the test
# builds (so a header that needs an include it lacks fails here, not in a user's program).
file(GLOB_RECURSE SUBMAP_2_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/include CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/CGAL/*.h)
set(header_sources)
foreach(header ${SUBMAP_2_HEADERS})
  string(MAKE_C_IDENTIFIER ${header} name)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/headers/${name}.cpp CONTENT "#include <${header}>\n")
  list(APPEND header_sources ${CMAKE_CURRENT_BINARY_DIR}/headers/${name}.cpp)
endforeach()
add_library(header_checks OBJECT EXCLUDE_FROM_ALL ${header_sources})
target_link_libraries(header_checks PRIVATE Submap_2)
target_compile_options(header_checks PRIVATE -fsyntax-only)
add_test(NAME headers_compile_alone COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target header_checks --parallel 2)
set_tests_properties(headers_compile_alone PROPERTIES TIMEOUT 1200)
