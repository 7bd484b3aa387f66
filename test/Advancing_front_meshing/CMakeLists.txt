# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Tests of Advancing_front_meshing: one executable per test_*.cpp, run with the data directory
# as argv[1], plus the command-line test of the `remesh` tool (test_remesh_tool.cmake).

# ---------------------------------------------------------------------------------------------
# Test data: CGAL's meshes from Debian's libcgal-demo, extracted at configure time into the build
# tree (never committed).
# ---------------------------------------------------------------------------------------------
set(AFM_CGAL_DATA_TARBALL "/usr/share/doc/libcgal-demo/data.tar.gz" CACHE FILEPATH
    "CGAL's data archive (Debian package libcgal-demo)")
set(AFM_DATA_DIR ${CMAKE_BINARY_DIR}/data)
set(AFM_MESH_DIR ${AFM_DATA_DIR}/meshes)
set(_afm_data_stamp ${AFM_DATA_DIR}/.extracted)

if(NOT EXISTS ${_afm_data_stamp})
  if(NOT EXISTS ${AFM_CGAL_DATA_TARBALL})
    message(FATAL_ERROR
      "The test data archive ${AFM_CGAL_DATA_TARBALL} is missing. Install the Debian package "
      "libcgal-demo (scripts/install_deps.sh does), set AFM_CGAL_DATA_TARBALL to another copy "
      "of CGAL's data.tar.gz, or configure with -DBUILD_TESTING=OFF.")
  endif()
  message(STATUS "Extracting test data from ${AFM_CGAL_DATA_TARBALL} into ${AFM_DATA_DIR}")
  execute_process(
    COMMAND tar -xzf ${AFM_CGAL_DATA_TARBALL} -C ${CMAKE_BINARY_DIR}
            data/meshes data/images/skull_2.9.inr
    RESULT_VARIABLE _afm_tar_result
    ERROR_VARIABLE _afm_tar_error)
  if(NOT _afm_tar_result EQUAL 0 OR NOT EXISTS ${AFM_MESH_DIR}/bunny00.off)
    message(FATAL_ERROR "Extracting ${AFM_CGAL_DATA_TARBALL} failed: ${_afm_tar_error}")
  endif()
  file(WRITE ${_afm_data_stamp} "${AFM_CGAL_DATA_TARBALL}\n")
endif()

# ---------------------------------------------------------------------------------------------
# C++ tests
# ---------------------------------------------------------------------------------------------
set(AFM_TEST_TIMEOUT 1800 CACHE STRING "Timeout in seconds of each C++ test")

file(GLOB _afm_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(SORT _afm_test_sources)
foreach(_src ${_afm_test_sources})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE CGAL::Advancing_front_meshing)
  add_test(NAME ${_name} COMMAND ${_name} ${AFM_MESH_DIR})
  set_tests_properties(${_name} PROPERTIES
    LABELS "Advancing_front_meshing;unit"
    TIMEOUT ${AFM_TEST_TIMEOUT})
endforeach()

# ---------------------------------------------------------------------------------------------
# Command-line test of the remesh tool
# ---------------------------------------------------------------------------------------------
if(TARGET remesh)
  add_test(NAME test_remesh_tool
    COMMAND ${CMAKE_COMMAND}
            -DREMESH=$<TARGET_FILE:remesh>
            -DDATA_DIR=${AFM_MESH_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/remesh_tool
            -P ${CMAKE_CURRENT_SOURCE_DIR}/test_remesh_tool.cmake)
  set_tests_properties(test_remesh_tool PROPERTIES
    LABELS "Advancing_front_meshing;cli"
    TIMEOUT 600)
endif()

# ---------------------------------------------------------------------------------------------
# Command-line tests of the isosurface tools
# ---------------------------------------------------------------------------------------------
foreach(_tool mesh_implicit mesh_isosurface)
  if(TARGET ${_tool} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${_tool}_tool.cmake)
    add_test(NAME test_${_tool}_tool
      COMMAND ${CMAKE_COMMAND}
              -DTOOL=$<TARGET_FILE:${_tool}>
              -DDATA_DIR=${AFM_DATA_DIR}
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${_tool}_tool
              -P ${CMAKE_CURRENT_SOURCE_DIR}/test_${_tool}_tool.cmake)
    set_tests_properties(test_${_tool}_tool PROPERTIES
      LABELS "Advancing_front_meshing;cli"
      TIMEOUT 600)
  endif()
endforeach()
