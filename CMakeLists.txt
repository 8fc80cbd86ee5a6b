cmake_minimum_required(VERSION 3.16)
project(Submap_2 VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SUBMAP_2_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SUBMAP_2_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SUBMAP_2_BUILD_EXAMPLES "Build the examples" ON)
option(SUBMAP_2_BUILD_FUZZERS "Build the libFuzzer harnesses (clang only; make fuzz)" OFF)

find_package(CGAL 5.5 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${CGAL_MODULES_DIR})
find_package(GLPK REQUIRED)
include(CGAL_GLPK_support)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
find_package(Threads REQUIRED) # a model's faces are meshed in parallel

# The project's programs, and with them every header they instantiate, build clean at these.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wshadow)
endif()

# The package: header-only.
add_library(Submap_2 INTERFACE)
add_library(Submap_2::Submap_2 ALIAS Submap_2)
target_include_directories(Submap_2 INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(Submap_2 INTERFACE CGAL::CGAL CGAL::GLPK_support CGAL::Eigen3_support Threads::Threads)
target_compile_features(Submap_2 INTERFACE cxx_std_17)

# A Debian library that one part of the package needs, as the INTERFACE target Submap_2::PART
# for the programs that include that part.
function(submap_2_library part header library package)
  find_path(SUBMAP_2_${part}_INCLUDE_DIR ${header})
  find_library(SUBMAP_2_${part}_LIBRARY ${library})
  if(NOT SUBMAP_2_${part}_INCLUDE_DIR OR NOT SUBMAP_2_${part}_LIBRARY)
    message(FATAL_ERROR "${library} not found: install ${package} (scripts/install-deps.sh)")
  endif()
  add_library(Submap_2_${part} INTERFACE)
  add_library(Submap_2::${part} ALIAS Submap_2_${part})
  target_include_directories(Submap_2_${part} INTERFACE ${SUBMAP_2_${part}_INCLUDE_DIR})
  target_link_libraries(Submap_2_${part} INTERFACE Submap_2 ${SUBMAP_2_${part}_LIBRARY})
endfunction()
# Exodus II output (IO/write_Exodus.h): the SEACAS C library.
submap_2_library(Exodus exodusII.h exoIIv2c libexodusii-dev)
# DXF input (IO/read_DXF.h): QCAD's reader.
submap_2_library(DXF dxflib/dl_dxf.h dxflib libdxflib-dev)

# The command-line tool.
add_executable(submap src/submap.cpp src/output_files.cpp src/allocation.cpp)
target_link_libraries(submap PRIVATE Submap_2 Submap_2_Exodus Submap_2_DXF)

if(SUBMAP_2_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SUBMAP_2_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(SUBMAP_2_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(SUBMAP_2_BUILD_FUZZERS)
  add_subdirectory(test/fuzz)
endif()

# Installation: headers, the CLI and a CMake package, for find_package(Submap_2).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Submap_2 Submap_2_Exodus Submap_2_DXF EXPORT Submap_2Targets)
install(TARGETS submap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT Submap_2Targets NAMESPACE Submap_2:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Submap_2)
configure_package_config_file(cmake/Submap_2Config.cmake.in ${CMAKE_BINARY_DIR}/Submap_2Config.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Submap_2)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/Submap_2ConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/Submap_2Config.cmake ${CMAKE_BINARY_DIR}/Submap_2ConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Submap_2)
