# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Benchmark of Surface_mesh_cross_parameterization. Built by the top-level project with
# -DSMCP_BUILD_BENCHMARKS=ON (which provides the CGAL::Surface_mesh_cross_parameterization
# target), or stand-alone against an installed copy. A program that prints tables, not a test.

if(NOT TARGET CGAL::Surface_mesh_cross_parameterization)
  cmake_minimum_required(VERSION 3.14)
  project(Surface_mesh_cross_parameterization_Benchmarks LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release by default)" FORCE)
  endif()
  find_package(CGAL REQUIRED)
  find_package(Eigen3 3.1.0 QUIET)
  include(CGAL_Eigen3_support)
  add_library(Surface_mesh_cross_parameterization INTERFACE)
  add_library(CGAL::Surface_mesh_cross_parameterization ALIAS Surface_mesh_cross_parameterization)
  target_include_directories(Surface_mesh_cross_parameterization INTERFACE
                             ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
  target_link_libraries(Surface_mesh_cross_parameterization INTERFACE CGAL::CGAL)
  if(TARGET CGAL::Eigen3_support)
    target_link_libraries(Surface_mesh_cross_parameterization INTERFACE CGAL::Eigen3_support)
  endif()
endif()

# The baseline (Orbifold_Tutte_parameterizer_3) needs Eigen's sparse solvers.
if(NOT TARGET CGAL::Eigen3_support)
  message(WARNING "benchmark_cross_parameterization needs Eigen3 (the Orbifold Tutte baseline); "
                  "not built")
  return()
endif()

# ---------------------------------------------------------------------------------------------
# Data: CGAL's meshes from Debian's libcgal-demo, in <build>/data/meshes (the tests extract them
# there too; extract here when the tests are not configured).
# ---------------------------------------------------------------------------------------------
set(SMCP_BENCHMARK_DATA_TARBALL "/usr/share/doc/libcgal-demo/data.tar.gz" CACHE FILEPATH
    "CGAL's data archive (Debian package libcgal-demo) used by the benchmark")
set(SMCP_BENCHMARK_MESH_DIR ${CMAKE_BINARY_DIR}/data/meshes)
if(NOT EXISTS ${SMCP_BENCHMARK_MESH_DIR}/bear_bis.off)
  if(EXISTS ${SMCP_BENCHMARK_DATA_TARBALL})
    message(STATUS "Extracting benchmark data from ${SMCP_BENCHMARK_DATA_TARBALL}")
    execute_process(COMMAND tar -xzf ${SMCP_BENCHMARK_DATA_TARBALL} -C ${CMAKE_BINARY_DIR}
                            data/meshes
                    RESULT_VARIABLE _smcp_bench_tar_result)
    if(NOT _smcp_bench_tar_result EQUAL 0)
      message(WARNING "Extracting ${SMCP_BENCHMARK_DATA_TARBALL} failed")
    endif()
  else()
    message(WARNING "Benchmark data ${SMCP_BENCHMARK_DATA_TARBALL} is missing: install the "
                    "Debian package libcgal-demo, or pass another data directory to the program")
  endif()
endif()

# ---------------------------------------------------------------------------------------------
# benchmark_cross_parameterization DATA_DIR [--quick] [--pair NAME] [--landmarks N] ...
#   compute_intersurface_map() vs. Orbifold Tutte embeddings composed (Markdown tables)
# ---------------------------------------------------------------------------------------------
add_executable(benchmark_cross_parameterization benchmark_cross_parameterization.cpp)
target_link_libraries(benchmark_cross_parameterization PRIVATE CGAL::Surface_mesh_cross_parameterization)

# `cmake --build <dir> --target run_benchmark_cross_parameterization` runs the full benchmark;
# `..._quick` skips the two big pairs.
add_custom_target(run_benchmark_cross_parameterization
  COMMAND benchmark_cross_parameterization ${SMCP_BENCHMARK_MESH_DIR}
  DEPENDS benchmark_cross_parameterization
  USES_TERMINAL
  COMMENT "Running benchmark_cross_parameterization on ${SMCP_BENCHMARK_MESH_DIR}"
  VERBATIM)
add_custom_target(run_benchmark_cross_parameterization_quick
  COMMAND benchmark_cross_parameterization ${SMCP_BENCHMARK_MESH_DIR} --quick
  DEPENDS benchmark_cross_parameterization
  USES_TERMINAL
  COMMENT "Running benchmark_cross_parameterization --quick on ${SMCP_BENCHMARK_MESH_DIR}"
  VERBATIM)
