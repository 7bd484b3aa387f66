# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Header-only CGAL packages: Advancing_front_meshing and (planned)
# Surface_mesh_cross_parameterization.

cmake_minimum_required(VERSION 3.14)
project(Advancing_front_meshing VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release by default)" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# CTest must be included before CGAL: CGAL's CMake helpers look at BUILD_TESTING.
include(CTest)

find_package(CGAL REQUIRED)

find_package(Eigen3 3.1.0 QUIET)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)

include(GNUInstallDirs)

# ---------------------------------------------------------------------------------------------
# Package targets (INTERFACE: header-only)
# ---------------------------------------------------------------------------------------------
add_library(Advancing_front_meshing INTERFACE)
add_library(CGAL::Advancing_front_meshing ALIAS Advancing_front_meshing)
target_include_directories(Advancing_front_meshing INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Advancing_front_meshing INTERFACE cxx_std_17)
target_link_libraries(Advancing_front_meshing INTERFACE CGAL::CGAL)
if(TARGET CGAL::Eigen3_support)
  # CGAL::Eigen3_support defines CGAL_EIGEN3_ENABLED, as CGAL's own packages expect.
  target_link_libraries(Advancing_front_meshing INTERFACE CGAL::Eigen3_support)
  message(STATUS "Advancing_front_meshing: Eigen3 ${EIGEN3_VERSION} found (CGAL_EIGEN3_ENABLED)")
else()
  message(STATUS "Advancing_front_meshing: Eigen3 not found; "
                 "curvature estimation by jet fitting needs it")
endif()
if(TARGET CGAL::TBB_support)
  target_link_libraries(Advancing_front_meshing INTERFACE CGAL::TBB_support)
  message(STATUS "Advancing_front_meshing: TBB found (CGAL_LINKED_WITH_TBB)")
endif()

# The second package (inter-surface mapping).
add_library(Surface_mesh_cross_parameterization INTERFACE)
add_library(CGAL::Surface_mesh_cross_parameterization ALIAS Surface_mesh_cross_parameterization)
target_include_directories(Surface_mesh_cross_parameterization INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(Surface_mesh_cross_parameterization INTERFACE CGAL::CGAL)
if(TARGET CGAL::Eigen3_support)
  target_link_libraries(Surface_mesh_cross_parameterization INTERFACE CGAL::Eigen3_support)
endif()
if(TARGET CGAL::TBB_support)
  target_link_libraries(Surface_mesh_cross_parameterization INTERFACE CGAL::TBB_support)
endif()

# ---------------------------------------------------------------------------------------------
# Install: the headers (the INTERFACE targets only carry the include directory; users of an
# installed copy call find_package(CGAL) and add ${prefix}/include to their include path).
# ---------------------------------------------------------------------------------------------
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")

# ---------------------------------------------------------------------------------------------
# Examples, tests, benchmarks
# ---------------------------------------------------------------------------------------------
add_subdirectory(examples/Advancing_front_meshing)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/Surface_mesh_cross_parameterization/CMakeLists.txt)
  add_subdirectory(examples/Surface_mesh_cross_parameterization)
endif()

if(BUILD_TESTING)
  add_subdirectory(test/Advancing_front_meshing)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/Surface_mesh_cross_parameterization/CMakeLists.txt)
    add_subdirectory(test/Surface_mesh_cross_parameterization)
  endif()
endif()

option(AFM_BUILD_BENCHMARKS "Build the programs in benchmark/Advancing_front_meshing" OFF)
if(AFM_BUILD_BENCHMARKS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/Advancing_front_meshing/CMakeLists.txt)
    add_subdirectory(benchmark/Advancing_front_meshing)
  else()
    message(WARNING "AFM_BUILD_BENCHMARKS is ON but benchmark/Advancing_front_meshing "
                    "has no CMakeLists.txt")
  endif()
endif()

option(SMCP_BUILD_BENCHMARKS "Build the programs in benchmark/Surface_mesh_cross_parameterization" OFF)
if(SMCP_BUILD_BENCHMARKS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/Surface_mesh_cross_parameterization/CMakeLists.txt)
    add_subdirectory(benchmark/Surface_mesh_cross_parameterization)
  else()
    message(WARNING "SMCP_BUILD_BENCHMARKS is ON but benchmark/Surface_mesh_cross_parameterization "
                    "has no CMakeLists.txt")
  endif()
endif()

# ---------------------------------------------------------------------------------------------
# Documentation: `cmake --build <dir> --target doc` (Debian doxygen; warnings are errors)
# ---------------------------------------------------------------------------------------------
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(AFM_DOC_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  set(AFM_DOC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/doc/Advancing_front_meshing)
  file(MAKE_DIRECTORY ${AFM_DOC_OUTPUT_DIR})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/doc/Advancing_front_meshing/Doxyfile.in
                 ${AFM_DOC_OUTPUT_DIR}/Doxyfile @ONLY)
  set(SMCP_DOC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/doc/Surface_mesh_cross_parameterization)
  file(MAKE_DIRECTORY ${SMCP_DOC_OUTPUT_DIR})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/doc/Surface_mesh_cross_parameterization/Doxyfile.in
                 ${SMCP_DOC_OUTPUT_DIR}/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND ${DOXYGEN_EXECUTABLE} ${AFM_DOC_OUTPUT_DIR}/Doxyfile
    COMMAND ${CMAKE_COMMAND} -E chdir ${SMCP_DOC_OUTPUT_DIR} ${DOXYGEN_EXECUTABLE}
            ${SMCP_DOC_OUTPUT_DIR}/Doxyfile
    WORKING_DIRECTORY ${AFM_DOC_OUTPUT_DIR}
    COMMENT "Building the documentation in ${AFM_DOC_OUTPUT_DIR}/html and ${SMCP_DOC_OUTPUT_DIR}/html"
    VERBATIM)
else()
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E echo "doxygen not found: install the Debian package doxygen"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
endif()
