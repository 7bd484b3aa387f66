# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Command-line test of the `cross_parameterize` example, run by CTest as
#   cmake -DTOOL=<cross_parameterize executable> -DDATA_DIR=<build>/data/meshes
#         -DWORK_DIR=<scratch dir> -P test_cross_parameterize_tool.cmake
#
# Bad command lines and inputs must give a non-zero exit code (2 for a bad command line, 1 for
# bad data or a failed run), exactly one line "cross_parameterize: error: ..." on stderr, and
# leave no output (nor temporary) file behind. A good run exits 0, writes the two meta-mesh
# embeddings (and the morph frames) and ends its stdout with the key=value statistics line.

cmake_minimum_required(VERSION 3.14)

foreach(_var TOOL DATA_DIR WORK_DIR)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "test_cross_parameterize_tool.cmake: -D${_var}=... is required")
  endif()
endforeach()
if(NOT EXISTS "${TOOL}")
  message(FATAL_ERROR "cross_parameterize executable not found: ${TOOL}")
endif()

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
  file(GLOB _old "${WORK_DIR}/out*")
  if(_old)
    file(REMOVE ${_old})
  endif()
  run_tool(${ARGN})
  if(NOT "${_rc}" STREQUAL "${_code}")
    fail("${_case}" "exit code ${_rc}, expected ${_code}; stderr: ${_err}")
  endif()
  string(REGEX MATCHALL "cross_parameterize: error: [^\n]*\n" _lines "${_err}")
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

set(_cow "${DATA_DIR}/cactus.off")
set(_tri "${DATA_DIR}/hand.off")

# bad command lines (exit 2)
expect_error("no arguments" 2)
expect_error("unknown option" 2 "${_cow}" "${_tri}" "${_prefix}" --bogus)
expect_error("bad --extremes" 2 "${_cow}" "${_tri}" "${_prefix}" --extremes 99)
expect_error("bad --frames" 2 "${_cow}" "${_tri}" "${_prefix}" --frames 1)
expect_error("missing value" 2 "${_cow}" "${_tri}" "${_prefix}" --iterations)
# bad data (exit 1)
expect_error("missing mesh" 1 "${WORK_DIR}/none.off" "${_tri}" "${_prefix}")
file(WRITE "${WORK_DIR}/garbage.off" "OFF\n3 1 0\n0 0 0\n1 0 0\n")
expect_error("truncated mesh" 1 "${WORK_DIR}/garbage.off" "${_tri}" "${_prefix}")
file(WRITE "${WORK_DIR}/lm_bad.txt" "0 1\n5 x\n")
expect_error("bad landmark file" 1 "${_cow}" "${_tri}" "${_prefix}" --landmarks "${WORK_DIR}/lm_bad.txt")
file(WRITE "${WORK_DIR}/lm_range.txt" "0 1\n99999999 2\n")
expect_error("landmark out of range" 1 "${_cow}" "${_tri}" "${_prefix}" --landmarks "${WORK_DIR}/lm_range.txt")
file(WRITE "${WORK_DIR}/square.off" "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n")
expect_error("open mesh" 1 "${WORK_DIR}/square.off" "${_tri}" "${_prefix}")

# a good run with morph frames
run_tool("${_cow}" "${_tri}" "${_prefix}" --extremes 6 --frames 3)
if(NOT _rc EQUAL 0)
  fail("good run" "exit code ${_rc}; stderr: ${_err}")
else()
  foreach(_f out_on1.off out_on2.off out_morph_0.off out_morph_1.off out_morph_2.off)
    if(NOT EXISTS "${WORK_DIR}/${_f}")
      fail("good run" "missing output ${_f}")
    endif()
  endforeach()
  if(NOT _out MATCHES "certificate=ok" OR NOT _out MATCHES "stretch_efficiency=0\\.[0-9]+"
     OR NOT _out MATCHES "time_total_s=")
    fail("good run" "statistics line missing or certificate failed: ${_out}")
  endif()
  file(GLOB _tmp "${WORK_DIR}/*.tmp")
  if(_tmp)
    fail("good run" "temporary files left behind: ${_tmp}")
  endif()
endif()

if(_failures GREATER 0)
  message(FATAL_ERROR "test_cross_parameterize_tool: ${_failures} failure(s)")
endif()
message(STATUS "test_cross_parameterize_tool: all checks passed")
