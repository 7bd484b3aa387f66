# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Examples of Surface_mesh_cross_parameterization. Built as part of the top-level project (which
# provides the CGAL::Surface_mesh_cross_parameterization target), or stand-alone against an
# installed copy.

if(NOT TARGET CGAL::Surface_mesh_cross_parameterization)
  cmake_minimum_required(VERSION 3.14)
  project(Surface_mesh_cross_parameterization_Examples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(CGAL REQUIRED)
  add_library(Surface_mesh_cross_parameterization INTERFACE)
  add_library(CGAL::Surface_mesh_cross_parameterization ALIAS Surface_mesh_cross_parameterization)
  target_include_directories(Surface_mesh_cross_parameterization INTERFACE
                             ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
  target_link_libraries(Surface_mesh_cross_parameterization INTERFACE CGAL::CGAL)
endif()

# cross_parameterize MESH1 MESH2 OUTPUT_PREFIX [options]; tested by
# test/Surface_mesh_cross_parameterization/test_cross_parameterize_tool.cmake.
add_executable(cross_parameterize cross_parameterize.cpp)
target_link_libraries(cross_parameterize PRIVATE CGAL::Surface_mesh_cross_parameterization)
