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

# map_meshes M1 M2 --out PREFIX [options]; tested by
# test/Surface_mesh_cross_parameterization/test_map_meshes_tool.cmake.
add_executable(map_meshes map_meshes.cpp)
target_link_libraries(map_meshes PRIVATE CGAL::Surface_mesh_cross_parameterization)

# geometry_image MESH --out PREFIX [options] (octahedral parameterization); tested by
# test/Surface_mesh_cross_parameterization/test_geometry_image_tool.cmake.
add_executable(geometry_image geometry_image.cpp)
target_link_libraries(geometry_image PRIVATE CGAL::Surface_mesh_cross_parameterization)
