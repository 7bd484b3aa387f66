# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Command-line test of the `geometry_image` example, run by CTest as
#   cmake -DTOOL=<geometry_image executable> -DDATA_DIR=<build>/data/meshes
#         -DWORK_DIR=<scratch dir> -P test_geometry_image_tool.cmake
#
# Bad command lines exit with 2, bad data with 1, each with exactly one line
# "geometry_image: error: ..." and no output file left behind. A good run writes the remesh and
# the geometry image (a PFM of the right size) and ends with the key=value statistics line.

cmake_minimum_required(VERSION 3.14)

foreach(_var TOOL DATA_DIR WORK_DIR)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "test_geometry_image_tool.cmake: -D${_var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(_failures 0)
set(_prefix "${WORK_DIR}/out")

macro(fail _case _what)
  message(STATUS "FAIL [${_case}]: ${_what}")
  math(EXPR _failures "${_failures} + 1")
endmacro()

macro(run_tool)
  execute_process(COMMAND "${TOOL}" ${ARGN}
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err TIMEOUT 600)
endmacro()

macro(expect_error _case _code)
  run_tool(${ARGN})
  if(NOT "${_rc}" STREQUAL "${_code}")
    fail("${_case}" "exit code ${_rc}, expected ${_code}; stderr: ${_err}")
  endif()
  # a ";" in a message would split the list of matches
  string(REPLACE ";" "," _err_s "${_err}")
  string(REGEX MATCHALL "geometry_image: error: [^\n]*\n" _lines "${_err_s}")
  list(LENGTH _lines _n)
  if(NOT _n EQUAL 1)
    fail("${_case}" "expected exactly one error line, got: ${_err}")
  endif()
  file(GLOB _left "${WORK_DIR}/out*")
  if(_left)
    fail("${_case}" "files left behind: ${_left}")
    file(REMOVE ${_left})
  endif()
endmacro()

set(_sphere "${DATA_DIR}/sphere966.off")
expect_error("no arguments" 2)
expect_error("missing --out" 2 "${_sphere}")
expect_error("even size" 2 "${_sphere}" --out "${_prefix}" --size 64)
expect_error("size too small" 2 "${_sphere}" --out "${_prefix}" --size 1)
expect_error("missing mesh" 1 "${WORK_DIR}/none.off" --out "${_prefix}")
expect_error("genus 1" 1 "${DATA_DIR}/knot1.off" --out "${_prefix}")
file(WRITE "${WORK_DIR}/five.txt" "0\n1\n2\n3\n4\n")
expect_error("five landmarks" 1 "${_sphere}" --out "${_prefix}" --landmarks "${WORK_DIR}/five.txt")
file(WRITE "${WORK_DIR}/repeat.txt" "0\n1\n2\n3\n4\n0\n")
expect_error("repeated landmark" 1 "${_sphere}" --out "${_prefix}" --landmarks "${WORK_DIR}/repeat.txt")

run_tool("${_sphere}" --out "${_prefix}" --size 17)
if(NOT _rc EQUAL 0)
  fail("good run" "exit code ${_rc}; stderr: ${_err}")
else()
  if(NOT _out MATCHES "size=17 vertices=258 faces=512 " OR NOT _out MATCHES "certificate=ok"
     OR NOT _out MATCHES "one_way_stretch_efficiency=0\\.9[0-9]*")
    fail("good run" "unexpected statistics: ${_out}")
  endif()
  file(SIZE "${WORK_DIR}/out_gim.pfm" _bytes)
  # header "PF\n17 17\n-1.0\n" (14 bytes) + 17 * 17 * 3 floats
  if(NOT _bytes EQUAL 3482)
    fail("good run" "out_gim.pfm has ${_bytes} bytes, expected 3482")
  endif()
  if(NOT EXISTS "${WORK_DIR}/out_gim.off")
    fail("good run" "missing out_gim.off")
  endif()
endif()

if(_failures GREATER 0)
  message(FATAL_ERROR "test_geometry_image_tool: ${_failures} failure(s)")
endif()
message(STATUS "test_geometry_image_tool: all checks passed")
