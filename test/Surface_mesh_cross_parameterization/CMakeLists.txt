# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Tests of Surface_mesh_cross_parameterization. The CGAL demo meshes are extracted at configure
# time into ${CMAKE_BINARY_DIR}/data/meshes by the tests of Advancing_front_meshing (added
# before this directory); that directory is passed as argv[1].

set(SMCP_MESH_DIR ${CMAKE_BINARY_DIR}/data/meshes)
set(SMCP_TEST_TIMEOUT 600 CACHE STRING "Timeout in seconds of each Surface_mesh_cross_parameterization test")

add_executable(test_consistent_partition test_consistent_partition.cpp)
target_link_libraries(test_consistent_partition PRIVATE CGAL::Surface_mesh_cross_parameterization)
add_test(NAME test_consistent_partition COMMAND test_consistent_partition ${SMCP_MESH_DIR})
set_tests_properties(test_consistent_partition PROPERTIES
  LABELS "Surface_mesh_cross_parameterization;unit"
  TIMEOUT ${SMCP_TEST_TIMEOUT})

# helper E: constrained simplification / progressive meshes
add_executable(test_progressive_mesh test_progressive_mesh.cpp)
target_link_libraries(test_progressive_mesh PRIVATE CGAL::Surface_mesh_cross_parameterization)
add_test(NAME test_progressive_mesh COMMAND test_progressive_mesh ${SMCP_MESH_DIR})
set_tests_properties(test_progressive_mesh PROPERTIES
  LABELS "Surface_mesh_cross_parameterization;unit"
  TIMEOUT ${SMCP_TEST_TIMEOUT})

# end to end: compute_intersurface_map(), morph, attribute transfer
add_executable(test_compute_intersurface_map test_compute_intersurface_map.cpp)
target_link_libraries(test_compute_intersurface_map PRIVATE CGAL::Surface_mesh_cross_parameterization)
add_test(NAME test_compute_intersurface_map COMMAND test_compute_intersurface_map ${SMCP_MESH_DIR})
set_tests_properties(test_compute_intersurface_map PROPERTIES
  LABELS "Surface_mesh_cross_parameterization;unit"
  TIMEOUT ${SMCP_TEST_TIMEOUT})

# the command-line tool
if(TARGET map_meshes)
  add_test(NAME test_map_meshes_tool
           COMMAND ${CMAKE_COMMAND}
             -DTOOL=$<TARGET_FILE:map_meshes>
             -DDATA_DIR=${SMCP_MESH_DIR}
             -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/map_meshes_tool
             -P ${CMAKE_CURRENT_SOURCE_DIR}/test_map_meshes_tool.cmake)
  set_tests_properties(test_map_meshes_tool PROPERTIES
    LABELS "Surface_mesh_cross_parameterization;tool"
    TIMEOUT ${SMCP_TEST_TIMEOUT})
endif()

# helper I: compute_intersurface_map() on meshes with boundaries
add_executable(test_map_with_boundaries test_map_with_boundaries.cpp)
target_link_libraries(test_map_with_boundaries PRIVATE CGAL::Surface_mesh_cross_parameterization)
add_test(NAME test_map_with_boundaries COMMAND test_map_with_boundaries ${SMCP_MESH_DIR})
set_tests_properties(test_map_with_boundaries PROPERTIES
  LABELS "Surface_mesh_cross_parameterization;unit"
  TIMEOUT ${SMCP_TEST_TIMEOUT})

add_executable(test_intersurface_map test_intersurface_map.cpp)
target_link_libraries(test_intersurface_map PRIVATE CGAL::Surface_mesh_cross_parameterization)
add_test(NAME test_intersurface_map COMMAND test_intersurface_map ${SMCP_MESH_DIR})
set_tests_properties(test_intersurface_map PROPERTIES
  LABELS "Surface_mesh_cross_parameterization;unit"
  TIMEOUT ${SMCP_TEST_TIMEOUT})

# helper H: meshes of positive genus (partition, simplification, map) on generated tori and
# CGAL's knot1/knot (genus 1) and eight/joint (genus 2)
add_executable(test_genus test_genus.cpp)
target_link_libraries(test_genus PRIVATE CGAL::Surface_mesh_cross_parameterization)
add_test(NAME test_genus COMMAND test_genus ${SMCP_MESH_DIR})
set_tests_properties(test_genus PROPERTIES
  LABELS "Surface_mesh_cross_parameterization;unit"
  TIMEOUT ${SMCP_TEST_TIMEOUT})

# lead: the octahedral parameterization and its geometry image (Section 3.5.3)
add_executable(test_octahedral_parameterization test_octahedral_parameterization.cpp)
target_link_libraries(test_octahedral_parameterization PRIVATE CGAL::Surface_mesh_cross_parameterization)
add_test(NAME test_octahedral_parameterization COMMAND test_octahedral_parameterization ${SMCP_MESH_DIR})
set_tests_properties(test_octahedral_parameterization PROPERTIES
  LABELS "Surface_mesh_cross_parameterization;unit"
  TIMEOUT ${SMCP_TEST_TIMEOUT})
if(TARGET geometry_image)
  add_test(NAME test_geometry_image_tool
           COMMAND ${CMAKE_COMMAND}
             -DTOOL=$<TARGET_FILE:geometry_image>
             -DDATA_DIR=${SMCP_MESH_DIR}
             -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/geometry_image_tool
             -P ${CMAKE_CURRENT_SOURCE_DIR}/test_geometry_image_tool.cmake)
  set_tests_properties(test_geometry_image_tool PROPERTIES
    LABELS "Surface_mesh_cross_parameterization;tool"
    TIMEOUT ${SMCP_TEST_TIMEOUT})
endif()

# lead: the issue's pairs of CGAL demo meshes mapped end to end, one CTest test per pair
add_executable(test_demo_pairs test_demo_pairs.cpp)
target_link_libraries(test_demo_pairs PRIVATE CGAL::Surface_mesh_cross_parameterization)
foreach(pair bear cow-triceratops knot eight-joint lion-mannequin)
  add_test(NAME test_demo_pair_${pair} COMMAND test_demo_pairs ${SMCP_MESH_DIR} ${pair})
  set_tests_properties(test_demo_pair_${pair} PROPERTIES
    LABELS "Surface_mesh_cross_parameterization;demo"
    TIMEOUT ${SMCP_TEST_TIMEOUT})
endforeach()
