# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Command-line test of the `remesh` example, run by CTest as
#   cmake -DREMESH=<remesh executable> -DDATA_DIR=<data/meshes> -DWORK_DIR=<scratch dir>
#         -P test_remesh_tool.cmake
#
# Bad inputs and bad parameters must give a non-zero exit code (1 for bad input, 2 for a bad
# command line), exactly one line "remesh: error: ..." on stderr, and leave no output file (nor
# temporary file) behind. `--help` exits 0 with the usage. A good run exits 0, writes the output
# and ends its stdout with the key=value statistics line.

cmake_minimum_required(VERSION 3.14)

foreach(_var REMESH DATA_DIR WORK_DIR)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "test_remesh_tool.cmake: -D${_var}=... is required")
  endif()
endforeach()

set(TOOL_EXE "${REMESH}")
set(TOOL_NAME remesh)
set(_num "[0-9]+[.]?[0-9]*")
set(TOOL_STATS_REGEX "^faces=([0-9]+) vertices=([0-9]+) time_s=${_num} samples=[0-9]+ samples_trimmed=[0-9]+ min_angle_deg=${_num} q_min=${_num} q_median=${_num} error_bound_pct=${_num}( certified_error_bound_pct=${_num})?$")
include("${CMAKE_CURRENT_LIST_DIR}/tool_test_common.cmake")

# ---------------------------------------------------------------------------------------------
# Inputs made on the fly
# ---------------------------------------------------------------------------------------------
# the model of the good runs (-DGOOD_MESH=<file name in DATA_DIR> to try another one)
if(NOT DEFINED GOOD_MESH)
  set(GOOD_MESH mesh_with_border.off)
endif()
set(_good "${DATA_DIR}/${GOOD_MESH}")
if(NOT EXISTS "${_good}")
  message(FATAL_ERROR "test data not found: ${_good}")
endif()

# the first 2000 bytes of a real file: the header announces far more than is there
file(READ "${_good}" _head LIMIT 2000)
file(WRITE "${WORK_DIR}/truncated.off" "${_head}")
# a small file cut in the middle of its faces
file(WRITE "${WORK_DIR}/truncated_faces.off"
  "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n")
file(WRITE "${WORK_DIR}/garbage.off" "this is not a mesh\n")
file(WRITE "${WORK_DIR}/empty.off" "OFF\n0 0 0\n")
# a cube made of quads
file(WRITE "${WORK_DIR}/quads.off"
  "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
  "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")
# a tetrahedron with a NaN coordinate
file(WRITE "${WORK_DIR}/nan.off"
  "OFF\n4 4 0\n0 0 0\n1 0 0\nnan 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n")
# three triangles on the edge (0,1)
file(WRITE "${WORK_DIR}/nonmanifold.off"
  "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n")
# a face using a vertex twice
file(WRITE "${WORK_DIR}/degenerate_face.off"
  "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n")

set(_o "${WORK_DIR}/out.off")

# ---------------------------------------------------------------------------------------------
# Bad inputs (exit code 1)
# ---------------------------------------------------------------------------------------------
expect_error(missing_file 1 "${_o}" "${WORK_DIR}/does_not_exist.off" "${_o}")
expect_error(truncated_off 1 "${_o}" "${WORK_DIR}/truncated.off" "${_o}")
expect_error(truncated_faces 1 "${_o}" "${WORK_DIR}/truncated_faces.off" "${_o}")
expect_error(garbage_off 1 "${_o}" "${WORK_DIR}/garbage.off" "${_o}")
expect_error(empty_mesh 1 "${_o}" "${WORK_DIR}/empty.off" "${_o}")
expect_error(quad_mesh 1 "${_o}" "${WORK_DIR}/quads.off" "${_o}")
expect_error(nan_coordinate 1 "${_o}" "${WORK_DIR}/nan.off" "${_o}")
expect_error(non_manifold 1 "${_o}" "${WORK_DIR}/nonmanifold.off" "${_o}")
expect_error(degenerate_face 1 "${_o}" "${WORK_DIR}/degenerate_face.off" "${_o}")
expect_error(output_dir_missing 1 "${WORK_DIR}/no_such_dir/out.off"
             "${_good}" "${WORK_DIR}/no_such_dir/out.off" --quiet)

# ---------------------------------------------------------------------------------------------
# Bad command lines (exit code 2)
# ---------------------------------------------------------------------------------------------
expect_error(rho_zero 2 "${_o}" "${_good}" "${_o}" --rho 0)
expect_error(rho_too_large 2 "${_o}" "${_good}" "${_o}" --rho 3)
expect_error(rho_not_a_number 2 "${_o}" "${_good}" "${_o}" --rho abc)
expect_error(eta_one 2 "${_o}" "${_good}" "${_o}" --eta 1)
expect_error(eta_two 2 "${_o}" "${_good}" "${_o}" --eta 2)
expect_error(min_edge_negative 2 "${_o}" "${_good}" "${_o}" --min-edge -1)
expect_error(max_edge_negative 2 "${_o}" "${_good}" "${_o}" --max-edge -1)
expect_error(max_error_zero 2 "${_o}" "${_good}" "${_o}" --max-error-pct 0)
expect_error(max_error_negative 2 "${_o}" "${_good}" "${_o}" --max-error-pct -0.1)
expect_error(ring_zero 2 "${_o}" "${_good}" "${_o}" --ring 0)
expect_error(ring_fraction 2 "${_o}" "${_good}" "${_o}" --ring 1.5)
expect_error(option_without_value 2 "${_o}" "${_good}" "${_o}" --rho)
expect_error(unknown_option 2 "${_o}" "${_good}" "${_o}" --bogus)
expect_error(no_arguments 2 "${_o}")
expect_error(one_argument 2 "${_o}" "${_good}")
expect_error(unsupported_input_format 2 "${_o}" "${WORK_DIR}/mesh.xyz" "${_o}")
expect_error(unsupported_output_format 2 "${WORK_DIR}/out.xyz" "${_good}" "${WORK_DIR}/out.xyz")
expect_error(stream_needs_sma 2 "${_o}" "${_good}" "${_o}" --stream)
expect_error(sma_needs_stream 2 "${WORK_DIR}/out.sma" "${_good}" "${WORK_DIR}/out.sma")
expect_error(certify_with_stream 2 "${WORK_DIR}/out.sma" "${_good}" "${WORK_DIR}/out.sma" --stream
             --certify-error)

# ---------------------------------------------------------------------------------------------
# --help
# ---------------------------------------------------------------------------------------------
run_tool(--help)
math(EXPR _checks "${_checks} + 1")
if(NOT _rc STREQUAL "0")
  fail(help "exit code '${_rc}', expected 0")
elseif(NOT _out MATCHES "^usage: remesh INPUT OUTPUT")
  fail(help "stdout does not start with the usage:\n${_out}")
else()
  foreach(_opt --rho --eta --no-flips --stream --min-edge --max-edge --max-error-pct --ring --quiet
          --certify-error --help)
    if(NOT _out MATCHES "${_opt}")
      fail(help "the usage does not mention ${_opt}")
    endif()
  endforeach()
  message(STATUS "ok [help]")
endif()

# ---------------------------------------------------------------------------------------------
# Good runs
# ---------------------------------------------------------------------------------------------
expect_success(good_off "${_o}" FALSE "${_good}" "${_o}")
expect_success(good_max_error "${_o}" TRUE "${_good}" "${_o}" --rho 2 --max-error-pct 0.5 --quiet)
# 2.0944, 2pi/3 as the usage rounds it (and the manual's commands use it), is accepted
expect_success(good_rho_rounded_max "${_o}" TRUE "${_good}" "${_o}" --rho 2.0944 --max-error-pct 0.5 --quiet)
if(EXISTS "${_o}")
  file(READ "${_o}" _head LIMIT 16)
  if(NOT _head MATCHES "^OFF")
    fail(good_off "the output does not start with OFF")
  endif()
  # An existing output is replaced on success and kept on failure.
  expect_error(keeps_existing_output_on_error 2 "${WORK_DIR}/unused.off"
               "${_good}" "${_o}" --eta 5)
  if(NOT EXISTS "${_o}")
    fail(keeps_existing_output_on_error "an existing output file was removed by a failed run")
  endif()
endif()
expect_success(good_stream "${WORK_DIR}/out.sma" TRUE
               "${_good}" "${WORK_DIR}/out.sma" --stream --quiet --rho 1.0 --eta 1.25)
expect_success(good_obj_no_flips "${WORK_DIR}/out.obj" TRUE
               "${_good}" "${WORK_DIR}/out.obj" --no-flips --quiet --rho 1.0)
# --certify-error: the certified bound is printed after the a-priori one
expect_success(good_certify "${_o}" TRUE "${_good}" "${_o}" --rho 1.0 --certify-error --quiet)
run_tool("${_good}" "${_o}" --rho 1.0 --certify-error --quiet)
math(EXPR _checks "${_checks} + 1")
if(NOT _out MATCHES "error_bound_pct=[0-9.]+ certified_error_bound_pct=[0-9.]+")
  fail(good_certify "no certified_error_bound_pct= in '${_out}'")
endif()
file(REMOVE "${_o}")

finish_tool_test()
