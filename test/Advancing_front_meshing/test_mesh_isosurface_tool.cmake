# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Command-line test of the `mesh_isosurface` example, run by CTest as
#   cmake -DTOOL=<mesh_isosurface executable> -DDATA_DIR=<build>/data -DWORK_DIR=<scratch dir>
#         -P test_mesh_isosurface_tool.cmake
#
# Bad volumes and bad parameters must give a non-zero exit code (1 for bad input, 2 for a bad
# command line), exactly one line "mesh_isosurface: error: ..." on stderr, and leave no output
# file (nor temporary file) behind. `--help` exits 0 with the usage. Good runs (on skull_2.9.inr
# and on small raw and NRRD volumes written here) exit 0, write the output and end their stdout
# with the key=value statistics line.

cmake_minimum_required(VERSION 3.14)

foreach(_var TOOL DATA_DIR WORK_DIR)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "test_mesh_isosurface_tool.cmake: -D${_var}=... is required")
  endif()
endforeach()

set(TOOL_EXE "${TOOL}")
set(TOOL_NAME mesh_isosurface)
set(_num "[0-9]+[.]?[0-9]*") # no groups: CMake allows only 9 per expression
set(_sci "[0-9][.][0-9]+e[-+][0-9]+")
set(TOOL_STATS_REGEX "^faces=([0-9]+) vertices=([0-9]+) time_s=${_num} samples=[0-9]+ samples_trimmed=[0-9]+ min_angle_deg=${_num} q_min=${_num} q_median=${_num} error_bound_pct=${_num} q_p05=${_num} cells=([0-9]+) leaves=[0-9]+ uncertified=[0-9]+ boundary_loops=[0-9]+ seeds=[0-9]+ time_sampling_s=${_num} time_boundaries_s=${_num} time_seeds_s=${_num} time_guidance_field_s=${_num} time_trimming_s=${_num} time_triangulation_s=${_num} time_flips_s=${_num} time_total_s=${_num} max_distance=${_sci}( certified_error_bound_pct=${_num} proved_faces=[0-9]+ proved_error_bound_pct=${_num})?$")
set(TOOL_STATS_NONZERO 3)
include("${CMAKE_CURRENT_LIST_DIR}/tool_test_common.cmake")

# ---------------------------------------------------------------------------------------------
# Volumes made on the fly (uint8 samples that are printable letters, so that file(WRITE) writes
# them byte for byte): a ball of 8x8x8 samples, 'A' (65) outside to 'Z' (90) in the middle.
# ---------------------------------------------------------------------------------------------
set(_ball "")
foreach(_k RANGE 7)
  foreach(_j RANGE 7)
    foreach(_i RANGE 7)
      # 26 - 3 * squared distance / 4 to (3.5, 3.5, 3.5), clamped to [0, 25]
      math(EXPR _d2 "(2*${_i}-7)*(2*${_i}-7) + (2*${_j}-7)*(2*${_j}-7) + (2*${_k}-7)*(2*${_k}-7)")
      math(EXPR _v "25 - (${_d2} * 3) / 16")
      if(_v LESS 0)
        set(_v 0)
      endif()
      math(EXPR _code "65 + ${_v}")
      string(ASCII ${_code} _c)
      string(APPEND _ball "${_c}")
    endforeach()
  endforeach()
endforeach()
string(LENGTH "${_ball}" _ball_size)
if(NOT _ball_size EQUAL 512)
  message(FATAL_ERROR "internal: the ball volume has ${_ball_size} bytes")
endif()
file(WRITE "${WORK_DIR}/ball.raw" "${_ball}")
string(SUBSTRING "${_ball}" 0 511 _ball_short)
file(WRITE "${WORK_DIR}/ball_short.raw" "${_ball_short}")
file(WRITE "${WORK_DIR}/ball.nrrd"
  "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 8 8 8\nspacings: 1 1 1.5\nencoding: raw\n\n${_ball}")
file(WRITE "${WORK_DIR}/ball.nhdr"
  "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\nencoding: raw\ndata file: ball.raw\n")
file(WRITE "${WORK_DIR}/ball_short.nrrd"
  "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 8 8 8\nencoding: raw\n\n${_ball_short}")
file(WRITE "${WORK_DIR}/ball_gzip.nrrd"
  "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 8 8 8\nencoding: gzip\n\n${_ball}")
# one bright sample in a dark 6x6x6 volume: the B-spline stays below (90 - 65) (2/3)^3 + 65 = 72.4
string(REPEAT "A" 216 _spike)
string(SUBSTRING "${_spike}" 0 129 _s0)
string(SUBSTRING "${_spike}" 130 86 _s1)
file(WRITE "${WORK_DIR}/spike.raw" "${_s0}Z${_s1}")
file(WRITE "${WORK_DIR}/garbage.inr" "this is not an image\n")
file(WRITE "${WORK_DIR}/garbage.nrrd" "NRRD0004\nthis is not a header\n\n")

set(_skull "${DATA_DIR}/images/skull_2.9.inr")
if(NOT EXISTS "${_skull}")
  message(FATAL_ERROR "test data not found: ${_skull}")
endif()
# the skull's header (which announces 1 MB of samples) followed by 1000 bytes only
file(READ "${_skull}" _skull_header LIMIT 256)
string(REPEAT "0" 1000 _pad)
file(WRITE "${WORK_DIR}/skull_truncated.inr" "${_skull_header}${_pad}")

set(_o "${WORK_DIR}/out.off")
set(_raw_ball "${WORK_DIR}/ball.raw" --dims 8 8 8 --type uint8)

# ---------------------------------------------------------------------------------------------
# Bad inputs (exit code 1)
# ---------------------------------------------------------------------------------------------
expect_error(missing_file 1 "${_o}" "${WORK_DIR}/does_not_exist.inr" 2.9 "${_o}")
expect_error(truncated_inr 1 "${_o}" "${WORK_DIR}/skull_truncated.inr" 2.9 "${_o}")
expect_error(garbage_inr 1 "${_o}" "${WORK_DIR}/garbage.inr" 2.9 "${_o}")
expect_error(garbage_nrrd 1 "${_o}" "${WORK_DIR}/garbage.nrrd" 2.9 "${_o}")
expect_error(truncated_raw 1 "${_o}" "${WORK_DIR}/ball_short.raw" 80 "${_o}" --dims 8 8 8
             --type uint8)
expect_error(raw_wrong_dimensions 1 "${_o}" "${WORK_DIR}/ball.raw" 80 "${_o}" --dims 8 8 9
             --type uint8)
expect_error(raw_wrong_type 1 "${_o}" "${WORK_DIR}/ball.raw" 80 "${_o}" --dims 8 8 8
             --type uint16)
expect_error(truncated_nrrd 1 "${_o}" "${WORK_DIR}/ball_short.nrrd" 80 "${_o}")
expect_error(nrrd_gzip_encoding 1 "${_o}" "${WORK_DIR}/ball_gzip.nrrd" 80 "${_o}")
expect_error(isovalue_above_range 1 "${_o}" ${_raw_ball} 200 "${_o}")
expect_error(isovalue_below_range 1 "${_o}" ${_raw_ball} -3 "${_o}")
expect_error(isovalue_at_minimum 1 "${_o}" ${_raw_ball} 65 "${_o}")
expect_error(no_surface_at_isovalue 1 "${_o}" "${WORK_DIR}/spike.raw" 85 "${_o}" --dims 6 6 6
             --type uint8)
expect_error(output_dir_missing 1 "${WORK_DIR}/no_such_dir/out.off"
             ${_raw_ball} 80 "${WORK_DIR}/no_such_dir/out.off" --quiet)

# ---------------------------------------------------------------------------------------------
# Bad command lines (exit code 2)
# ---------------------------------------------------------------------------------------------
expect_error(rho_zero 2 "${_o}" ${_raw_ball} 80 "${_o}" --rho 0)
expect_error(rho_too_large 2 "${_o}" ${_raw_ball} 80 "${_o}" --rho 3)
expect_error(rho_not_a_number 2 "${_o}" ${_raw_ball} 80 "${_o}" --rho abc)
expect_error(eta_one 2 "${_o}" ${_raw_ball} 80 "${_o}" --eta 1)
expect_error(eta_two 2 "${_o}" ${_raw_ball} 80 "${_o}" --eta 2)
expect_error(min_edge_negative 2 "${_o}" ${_raw_ball} 80 "${_o}" --min-edge -1)
expect_error(max_edge_negative 2 "${_o}" ${_raw_ball} 80 "${_o}" --max-edge -1)
expect_error(max_error_negative 2 "${_o}" ${_raw_ball} 80 "${_o}" --max-error -1)
expect_error(min_edge_above_max_edge 2 "${_o}" ${_raw_ball} 80 "${_o}" --min-edge 2
             --max-edge 1)
expect_error(depth_negative 2 "${_o}" ${_raw_ball} 80 "${_o}" --depth -1)
expect_error(depth_too_large 2 "${_o}" ${_raw_ball} 80 "${_o}" --depth 31)
expect_error(depth_fraction 2 "${_o}" ${_raw_ball} 80 "${_o}" --depth 2.5)
expect_error(unknown_spline 2 "${_o}" ${_raw_ball} 80 "${_o}" --spline linear)
expect_error(unknown_inside 2 "${_o}" ${_raw_ball} 80 "${_o}" --inside left)
expect_error(unknown_type 2 "${_o}" "${WORK_DIR}/ball.raw" 80 "${_o}" --dims 8 8 8 --type int64)
expect_error(dims_without_type 2 "${_o}" "${WORK_DIR}/ball.raw" 80 "${_o}" --dims 8 8 8)
expect_error(type_without_dims 2 "${_o}" "${WORK_DIR}/ball.raw" 80 "${_o}" --type uint8)
expect_error(dims_too_small 2 "${_o}" "${WORK_DIR}/ball.raw" 80 "${_o}" --dims 1 8 64 --type uint8)
expect_error(dims_missing_value 2 "${_o}" "${WORK_DIR}/ball.raw" 80 "${_o}" --type uint8 --dims 8 8)
expect_error(spacing_zero 2 "${_o}" ${_raw_ball} 80 "${_o}" --spacing 1 0 1)
expect_error(isovalue_not_a_number 2 "${_o}" ${_raw_ball} eighty "${_o}")
expect_error(raw_without_dims 2 "${_o}" "${WORK_DIR}/ball.raw" 80 "${_o}")
expect_error(option_without_value 2 "${_o}" ${_raw_ball} 80 "${_o}" --rho)
expect_error(unknown_option 2 "${_o}" ${_raw_ball} 80 "${_o}" --bogus)
expect_error(no_arguments 2 "${_o}")
expect_error(two_arguments 2 "${_o}" "${_skull}" 2.9)
expect_error(unsupported_output_format 2 "${WORK_DIR}/out.xyz" ${_raw_ball} 80
             "${WORK_DIR}/out.xyz")
expect_error(stream_needs_sma 2 "${_o}" ${_raw_ball} 80 "${_o}" --stream)
expect_error(sma_needs_stream 2 "${WORK_DIR}/out.sma" ${_raw_ball} 80 "${WORK_DIR}/out.sma")

# ---------------------------------------------------------------------------------------------
# --help
# ---------------------------------------------------------------------------------------------
run_tool(--help)
math(EXPR _checks "${_checks} + 1")
if(NOT _rc STREQUAL "0")
  fail(help "exit code '${_rc}', expected 0")
elseif(NOT _out MATCHES "^usage: mesh_isosurface VOLUME ISOVALUE OUTPUT")
  fail(help "stdout does not start with the usage:\n${_out}")
else()
  foreach(_opt --spline --rho --eta --dims --type --spacing --inside --depth --min-edge --max-edge
               --max-error --certify-error
               --no-flips --stream --quiet --help)
    if(NOT _out MATCHES "${_opt}")
      fail(help "the usage does not mention ${_opt}")
    endif()
  endforeach()
  message(STATUS "ok [help]")
endif()

# ---------------------------------------------------------------------------------------------
# Good runs
# ---------------------------------------------------------------------------------------------
# the skull (Marching Cubes gives 37844 triangles on this grid): features below the grid
# resolution are not resolved (--min-edge = the smallest spacing)
expect_success(skull "${_o}" FALSE "${_skull}" 2.9 "${_o}" --rho 1.0 --min-edge 3.65)
if(EXISTS "${_o}")
  file(READ "${_o}" _head LIMIT 16)
  if(NOT _head MATCHES "^OFF")
    fail(skull "the output does not start with OFF")
  endif()
  if(_stats MATCHES "^faces=([0-9]+) .* min_angle_deg=([0-9.]+) ")
    set(_faces ${CMAKE_MATCH_1})
    set(_angle ${CMAKE_MATCH_2})
    if(NOT _faces LESS 37844)
      fail(skull "${_faces} triangles, not fewer than Marching Cubes (37844)")
    endif()
    if(_angle LESS 12)
      fail(skull "min angle ${_angle} < 12 degrees")
    endif()
  endif()
  # an existing output is replaced on success and kept on failure
  expect_error(keeps_existing_output_on_error 2 "${WORK_DIR}/unused.off"
               "${_skull}" 2.9 "${_o}" --eta 5)
  if(NOT EXISTS "${_o}")
    fail(keeps_existing_output_on_error "an existing output file was removed by a failed run")
  endif()
endif()
# the ball (a closed surface at 85; at 80 it crosses the faces of the domain)
expect_success(raw_ball "${WORK_DIR}/ball.obj" TRUE ${_raw_ball} 85 "${WORK_DIR}/ball.obj"
               --quiet --spacing 1 1 1.5)
expect_success(raw_ball_catmull_rom "${WORK_DIR}/ball_cr.ply" TRUE ${_raw_ball} 85
               "${WORK_DIR}/ball_cr.ply" --quiet --spline catmull-rom --no-flips --depth 6)
expect_success(nrrd_ball_stream "${WORK_DIR}/ball.sma" TRUE "${WORK_DIR}/ball.nrrd" 85
               "${WORK_DIR}/ball.sma" --quiet --stream --rho 1.0 --eta 1.25)
expect_success(nhdr_ball_inside_below "${WORK_DIR}/ball_nhdr.off" TRUE "${WORK_DIR}/ball.nhdr" 85
               "${WORK_DIR}/ball_nhdr.off" --quiet --inside below --max-edge 2)
expect_success(raw_ball_max_error "${WORK_DIR}/ball_err.off" TRUE ${_raw_ball} 85
               "${WORK_DIR}/ball_err.off" --quiet --rho 2 --max-error 0.5)
# --certify-error: the proved mesh-to-surface bound ends the statistics line; not with --stream
expect_success(raw_ball_certify "${WORK_DIR}/ball_cert.off" TRUE ${_raw_ball} 85
               "${WORK_DIR}/ball_cert.off" --quiet --rho 1.0 --certify-error)
check_certified_statistics(raw_ball_certify "${_stats}")
expect_error(certify_with_stream 2 "${WORK_DIR}/ball_cert.sma" ${_raw_ball} 85
             "${WORK_DIR}/ball_cert.sma" --quiet --stream --certify-error)
expect_success(raw_ball_crossing_the_domain "${WORK_DIR}/ball_open.off" TRUE ${_raw_ball} 80
               "${WORK_DIR}/ball_open.off" --quiet)
if(_stats MATCHES " boundary_loops=([0-9]+) " AND CMAKE_MATCH_1 EQUAL 0)
  fail(raw_ball_crossing_the_domain "no boundary loop: '${_stats}'")
endif()

finish_tool_test()
