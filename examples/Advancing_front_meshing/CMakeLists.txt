# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Examples of Advancing_front_meshing. Built as part of the top-level project (which provides the
# CGAL::Advancing_front_meshing target), or stand-alone against an installed copy.

if(NOT TARGET CGAL::Advancing_front_meshing)
  cmake_minimum_required(VERSION 3.14)
  project(Advancing_front_meshing_Examples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(CGAL REQUIRED)
  find_package(Eigen3 3.1.0 QUIET)
  include(CGAL_Eigen3_support)
  add_library(Advancing_front_meshing INTERFACE)
  add_library(CGAL::Advancing_front_meshing ALIAS Advancing_front_meshing)
  target_include_directories(Advancing_front_meshing INTERFACE
                             ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
  target_link_libraries(Advancing_front_meshing INTERFACE CGAL::CGAL)
  if(TARGET CGAL::Eigen3_support)
    target_link_libraries(Advancing_front_meshing INTERFACE CGAL::Eigen3_support)
  endif()
endif()

# remesh INPUT OUTPUT [options]; not registered as a CTest test here: it needs arguments.
# test/Advancing_front_meshing/test_remesh_tool.cmake runs it on good and bad inputs.
set(_afm_include ${CMAKE_CURRENT_SOURCE_DIR}/../../include/CGAL/Advancing_front_meshing)
set(_afm_missing)
foreach(_h remesh.h mesh_surface.h Triangle_mesh_surface.h Sma_stream_output.h)
  if(NOT EXISTS ${_afm_include}/${_h})
    list(APPEND _afm_missing ${_h})
  endif()
endforeach()
if(_afm_missing)
  message(WARNING "remesh is not built: missing headers ${_afm_missing}")
else()
  add_executable(remesh remesh.cpp)
  target_link_libraries(remesh PRIVATE CGAL::Advancing_front_meshing)
endif()

# Isosurface tools (issue 4): mesh_implicit FUNCTION OUTPUT [options] and
# mesh_isosurface VOLUME ISOVALUE OUTPUT [options]; tested by test/.../test_mesh_*_tool.cmake.
foreach(_tool mesh_implicit mesh_isosurface)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_tool}.cpp)
    add_executable(${_tool} ${_tool}.cpp)
    target_link_libraries(${_tool} PRIVATE CGAL::Advancing_front_meshing)
  endif()
endforeach()
