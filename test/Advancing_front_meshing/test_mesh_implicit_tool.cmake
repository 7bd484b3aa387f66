# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Command-line test of the `mesh_implicit` example, run by CTest as
#   cmake -DTOOL=<mesh_implicit executable> -DDATA_DIR=<build>/data -DWORK_DIR=<scratch dir>
#         -P test_mesh_implicit_tool.cmake
#
# Bad parameters and levels without a surface must give a non-zero exit code (1 for no surface
# or a failed run, 2 for a bad command line), exactly one line "mesh_implicit: error: ..." on
# stderr, and leave no output file (nor temporary file) behind. `--help` and `--list` exit 0.
# A good run exits 0, writes the output and ends its stdout with the key=value statistics line.
# DATA_DIR is not used (the functions are built in).

cmake_minimum_required(VERSION 3.14)

foreach(_var TOOL DATA_DIR WORK_DIR)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "test_mesh_implicit_tool.cmake: -D${_var}=... is required")
  endif()
endforeach()

set(TOOL_EXE "${TOOL}")
set(TOOL_NAME mesh_implicit)
set(_num "[0-9]+[.]?[0-9]*") # no groups: CMake allows only 9 per expression
set(_sci "[0-9][.][0-9]+e[-+][0-9]+")
set(TOOL_STATS_REGEX "^faces=([0-9]+) vertices=([0-9]+) time_s=${_num} samples=[0-9]+ samples_trimmed=[0-9]+ min_angle_deg=${_num} q_min=${_num} q_median=${_num} error_bound_pct=${_num} q_p05=${_num} cells=([0-9]+) leaves=[0-9]+ uncertified=[0-9]+ boundary_loops=[0-9]+ seeds=[0-9]+ time_sampling_s=${_num} time_boundaries_s=${_num} time_seeds_s=${_num} time_guidance_field_s=${_num} time_trimming_s=${_num} time_triangulation_s=${_num} time_flips_s=${_num} time_total_s=${_num} max_distance=${_sci}( certified_error_bound_pct=${_num} proved_faces=[0-9]+ proved_error_bound_pct=${_num})?$")
include("${CMAKE_CURRENT_LIST_DIR}/tool_test_common.cmake")

set(_o "${WORK_DIR}/out.off")

# ---------------------------------------------------------------------------------------------
# No surface, failed runs (exit code 1)
# ---------------------------------------------------------------------------------------------
expect_error(isovalue_above_range 1 "${_o}" sphere "${_o}" --isovalue 10)
expect_error(isovalue_below_range 1 "${_o}" torus "${_o}" --isovalue -100 --quiet)
expect_error(output_dir_missing 1 "${WORK_DIR}/no_such_dir/out.off"
             sphere "${WORK_DIR}/no_such_dir/out.off" --quiet)

# ---------------------------------------------------------------------------------------------
# Bad command lines (exit code 2)
# ---------------------------------------------------------------------------------------------
expect_error(unknown_function 2 "${_o}" no_such_function "${_o}")
expect_error(rho_zero 2 "${_o}" sphere "${_o}" --rho 0)
expect_error(rho_too_large 2 "${_o}" sphere "${_o}" --rho 3)
expect_error(rho_not_a_number 2 "${_o}" sphere "${_o}" --rho abc)
expect_error(eta_one 2 "${_o}" sphere "${_o}" --eta 1)
expect_error(eta_two 2 "${_o}" sphere "${_o}" --eta 2)
expect_error(depth_negative 2 "${_o}" sphere "${_o}" --depth -1)
expect_error(depth_too_large 2 "${_o}" sphere "${_o}" --depth 31)
expect_error(depth_fraction 2 "${_o}" sphere "${_o}" --depth 2.5)
expect_error(isovalue_nan 2 "${_o}" sphere "${_o}" --isovalue nan)
expect_error(min_edge_negative 2 "${_o}" sphere "${_o}" --min-edge -1)
expect_error(max_edge_negative 2 "${_o}" sphere "${_o}" --max-edge -1)
expect_error(max_error_zero 2 "${_o}" sphere "${_o}" --max-error 0)
expect_error(min_above_max 2 "${_o}" sphere "${_o}" --min-edge 1 --max-edge 0.5)
expect_error(option_without_value 2 "${_o}" sphere "${_o}" --rho)
expect_error(unknown_option 2 "${_o}" sphere "${_o}" --bogus)
expect_error(no_arguments 2 "${_o}")
expect_error(one_argument 2 "${_o}" sphere)
expect_error(list_with_arguments 2 "${_o}" --list sphere "${_o}")
expect_error(unsupported_output_format 2 "${WORK_DIR}/out.xyz" sphere "${WORK_DIR}/out.xyz")
expect_error(stream_needs_sma 2 "${_o}" sphere "${_o}" --stream)
expect_error(sma_needs_stream 2 "${WORK_DIR}/out.sma" sphere "${WORK_DIR}/out.sma")

# ---------------------------------------------------------------------------------------------
# --help, --list
# ---------------------------------------------------------------------------------------------
run_tool(--help)
math(EXPR _checks "${_checks} + 1")
if(NOT _rc STREQUAL "0")
  fail(help "exit code '${_rc}', expected 0")
elseif(NOT _out MATCHES "^usage: mesh_implicit FUNCTION OUTPUT")
  fail(help "stdout does not start with the usage:\n${_out}")
else()
  foreach(_opt --list --rho --eta --isovalue --depth --no-flips --stream --min-edge --max-edge --max-error
          --certify-error --quiet --help max_distance)
    if(NOT _out MATCHES "${_opt}")
      fail(help "the usage does not mention ${_opt}")
    endif()
  endforeach()
  message(STATUS "ok [help]")
endif()

run_tool(--list)
math(EXPR _checks "${_checks} + 1")
if(NOT _rc STREQUAL "0")
  fail(list "exit code '${_rc}', expected 0")
else()
  foreach(_f sphere torus genus2 tangle ellipsoid clipped_sphere half_torus)
    if(NOT _out MATCHES "(^|\n)${_f} +components=[0-9]+ genus=[0-9]+ boundary_loops=[0-9]+")
      fail(list "--list does not describe ${_f}:\n${_out}")
    endif()
  endforeach()
  message(STATUS "ok [list]")
endif()

# ---------------------------------------------------------------------------------------------
# Good runs
# ---------------------------------------------------------------------------------------------
expect_success(good_off "${_o}" FALSE sphere "${_o}" --rho 0.5)
if(EXISTS "${_o}")
  file(READ "${_o}" _head LIMIT 16)
  if(NOT _head MATCHES "^OFF")
    fail(good_off "the output does not start with OFF")
  endif()
  # An existing output is replaced on success and kept on failure.
  expect_error(keeps_existing_output_on_error 2 "${WORK_DIR}/unused.off"
               sphere "${_o}" --eta 5)
  if(NOT EXISTS "${_o}")
    fail(keeps_existing_output_on_error "an existing output file was removed by a failed run")
  endif()
endif()
# the vertices lie on the level set
if(_stats MATCHES "max_distance=([0-9.e+-]+)$")
  if(CMAKE_MATCH_1 GREATER 1e-12)
    fail(good_off "max_distance ${CMAKE_MATCH_1} > 1e-12")
  endif()
endif()

expect_success(good_boundaries_stream "${WORK_DIR}/out.sma" TRUE
               clipped_sphere "${WORK_DIR}/out.sma" --stream --quiet --rho 1.0 --eta 1.25)
if(_stats AND NOT _stats MATCHES " boundary_loops=6 ")
  fail(good_boundaries_stream "expected boundary_loops=6: '${_stats}'")
endif()
expect_success(good_obj_no_flips "${WORK_DIR}/out.obj" TRUE
               torus "${WORK_DIR}/out.obj" --no-flips --quiet --rho 1.0 --depth 8)
expect_success(good_ply_isovalue "${WORK_DIR}/out.ply" TRUE
               sphere "${WORK_DIR}/out.ply" --quiet --isovalue -0.75 --max-edge 0.2)
# 2.0944, the upper end of --rho as the usage prints it, means 2pi/3 (2.09439...)
expect_success(rho_printed_maximum "${WORK_DIR}/out.off" TRUE
               sphere "${WORK_DIR}/out.off" --quiet --rho 2.0944)
expect_error(rho_above_printed_maximum 2 "${_o}" sphere "${_o}" --rho 2.0945)
expect_success(good_max_error "${WORK_DIR}/out.off" TRUE
               genus2 "${WORK_DIR}/out.off" --quiet --rho 2 --max-error 0.01)
# --certify-error: the proved mesh-to-surface bound ends the statistics line; it needs the mesh
# in memory, so not with --stream
expect_success(good_certify "${WORK_DIR}/cert.off" TRUE
               torus "${WORK_DIR}/cert.off" --quiet --rho 1.0 --certify-error)
check_certified_statistics(good_certify "${_stats}")
expect_error(certify_with_stream 2 "${WORK_DIR}/cert.sma"
             torus "${WORK_DIR}/cert.sma" --stream --certify-error)

finish_tool_test()
