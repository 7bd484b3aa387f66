# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Benchmarks of Advancing_front_meshing. Built by the top-level project with
# -DAFM_BUILD_BENCHMARKS=ON (which provides the CGAL::Advancing_front_meshing target), or
# stand-alone against an installed copy. They are programs that print tables, not tests.

if(NOT TARGET CGAL::Advancing_front_meshing)
  cmake_minimum_required(VERSION 3.14)
  project(Advancing_front_meshing_Benchmarks LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release by default)" FORCE)
  endif()
  find_package(CGAL REQUIRED)
  find_package(Eigen3 3.1.0 QUIET)
  include(CGAL_Eigen3_support)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  add_library(Advancing_front_meshing INTERFACE)
  add_library(CGAL::Advancing_front_meshing ALIAS Advancing_front_meshing)
  target_include_directories(Advancing_front_meshing INTERFACE
                             ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
  target_link_libraries(Advancing_front_meshing INTERFACE CGAL::CGAL)
  if(TARGET CGAL::Eigen3_support)
    target_link_libraries(Advancing_front_meshing INTERFACE CGAL::Eigen3_support)
  endif()
  if(TARGET CGAL::TBB_support)
    target_link_libraries(Advancing_front_meshing INTERFACE CGAL::TBB_support)
  endif()
endif()

# ---------------------------------------------------------------------------------------------
# Data: CGAL's meshes from Debian's libcgal-demo, in <build>/data/meshes (the tests extract them
# there too; extract here when the tests are not configured).
# ---------------------------------------------------------------------------------------------
set(AFM_BENCHMARK_DATA_TARBALL "/usr/share/doc/libcgal-demo/data.tar.gz" CACHE FILEPATH
    "CGAL's data archive (Debian package libcgal-demo) used by the benchmarks")
set(AFM_BENCHMARK_MESH_DIR ${CMAKE_BINARY_DIR}/data/meshes)
if(NOT EXISTS ${AFM_BENCHMARK_MESH_DIR}/bunny00.off)
  if(EXISTS ${AFM_BENCHMARK_DATA_TARBALL})
    message(STATUS "Extracting benchmark data from ${AFM_BENCHMARK_DATA_TARBALL}")
    execute_process(COMMAND tar -xzf ${AFM_BENCHMARK_DATA_TARBALL} -C ${CMAKE_BINARY_DIR}
                            data/meshes
                    RESULT_VARIABLE _afm_bench_tar_result)
    if(NOT _afm_bench_tar_result EQUAL 0)
      message(WARNING "Extracting ${AFM_BENCHMARK_DATA_TARBALL} failed")
    endif()
  else()
    message(WARNING "Benchmark data ${AFM_BENCHMARK_DATA_TARBALL} is missing: install the "
                    "Debian package libcgal-demo, or pass another data directory to the programs")
  endif()
endif()

# ---------------------------------------------------------------------------------------------
# Performance/benchmark_remesh DATA_DIR [--rho R] [--eta E] [--big]
#   this package vs. PMP::isotropic_remeshing vs. Mesh_3 surface meshing (Markdown table)
# ---------------------------------------------------------------------------------------------
add_executable(benchmark_remesh Performance/benchmark_remesh.cpp)
target_link_libraries(benchmark_remesh PRIVATE CGAL::Advancing_front_meshing)

# `cmake --build <dir> --target run_benchmark_remesh` runs the default benchmark (no --big).
add_custom_target(run_benchmark_remesh
  COMMAND benchmark_remesh ${AFM_BENCHMARK_MESH_DIR}
  DEPENDS benchmark_remesh
  USES_TERMINAL
  COMMENT "Running benchmark_remesh on ${AFM_BENCHMARK_MESH_DIR}"
  VERBATIM)

# ---------------------------------------------------------------------------------------------
# Performance/benchmark_isosurface DATA_DIR [--rho R] [--eta E] [--grid N] [--functions a,b]
#   this package vs. Marching Cubes vs. Mesh_3 (Labeled_mesh_domain_3) on skull_2.9.inr and the
#   built-in implicit functions (Markdown table); DATA_DIR holds meshes/ and images/
# ---------------------------------------------------------------------------------------------
if(NOT EXISTS ${CMAKE_BINARY_DIR}/data/images/skull_2.9.inr AND EXISTS ${AFM_BENCHMARK_DATA_TARBALL})
  execute_process(COMMAND tar -xzf ${AFM_BENCHMARK_DATA_TARBALL} -C ${CMAKE_BINARY_DIR}
                          data/images/skull_2.9.inr)
endif()
add_executable(benchmark_isosurface Performance/benchmark_isosurface.cpp)
target_link_libraries(benchmark_isosurface PRIVATE CGAL::Advancing_front_meshing)
add_custom_target(run_benchmark_isosurface
  COMMAND benchmark_isosurface ${CMAKE_BINARY_DIR}/data
  DEPENDS benchmark_isosurface
  USES_TERMINAL
  COMMENT "Running benchmark_isosurface on ${CMAKE_BINARY_DIR}/data"
  VERBATIM)
