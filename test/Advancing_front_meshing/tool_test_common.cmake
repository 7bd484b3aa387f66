# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Shared part of the command-line tests of the example tools (test_<tool>_tool.cmake), included
# after the including script has set
#   TOOL_EXE         the executable under test,
#   TOOL_NAME        its name: the prefix of its error lines ("<name>: error: ...") and of its
#                    temporary files (".<output>.<name>-tmp*"),
#   TOOL_STATS_REGEX the regular expression of its final key=value statistics line; capture
#                    groups 1 and 2 are faces= and vertices=,
#   TOOL_STATS_NONZERO (optional) more capture groups of that expression that must not be 0,
# and WORK_DIR (the scratch directory, emptied here).
#
# Provides: fail(case what), run_tool(args...) (sets _rc, _out, _err), assert_no_leftovers(case
# output), expect_error(case code output args...), expect_success(case output quiet args...)
# (sets _stats, the last stdout line, in the caller), check_certified_statistics(case stats)
# (the end of an isosurface tool's line with --certify-error), finish_tool_test() (prints the
# count and fails the script on any failure). The counters are _checks and _failures.

cmake_minimum_required(VERSION 3.14)

foreach(_var TOOL_EXE TOOL_NAME TOOL_STATS_REGEX WORK_DIR)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "tool_test_common.cmake: ${_var} is not set")
  endif()
endforeach()
if(NOT EXISTS "${TOOL_EXE}")
  message(FATAL_ERROR "${TOOL_NAME} executable not found: ${TOOL_EXE}")
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

set(_failures 0)
set(_checks 0)

macro(fail _case _what)
  message(STATUS "FAIL [${_case}]: ${_what}")
  math(EXPR _failures "${_failures} + 1")
endmacro()

# Runs the tool with the given arguments; sets _rc, _out, _err.
macro(run_tool)
  execute_process(COMMAND "${TOOL_EXE}" ${ARGN}
                  RESULT_VARIABLE _rc
                  OUTPUT_VARIABLE _out
                  ERROR_VARIABLE _err
                  TIMEOUT 300)
endmacro()

function(assert_no_leftovers _case _output)
  if(EXISTS "${_output}")
    fail("${_case}" "output file ${_output} was left behind")
    file(REMOVE "${_output}")
  endif()
  file(GLOB _tmp "${WORK_DIR}/.*${TOOL_NAME}-tmp*")
  if(_tmp)
    fail("${_case}" "temporary files left behind: ${_tmp}")
    file(REMOVE ${_tmp})
  endif()
  set(_failures ${_failures} PARENT_SCOPE)
endfunction()

# expect_error(<case> <expected exit code> <output file> <args...>)
function(expect_error _case _code _output)
  file(REMOVE "${_output}")
  run_tool(${ARGN})
  math(EXPR _checks "${_checks} + 1")
  if(NOT _rc MATCHES "^[0-9]+$")
    fail("${_case}" "did not exit normally: '${_rc}'")
  elseif(_rc EQUAL 0)
    fail("${_case}" "exit code 0, expected ${_code}")
  elseif(NOT _rc EQUAL _code)
    fail("${_case}" "exit code ${_rc}, expected ${_code}; stderr: ${_err}")
  endif()
  string(STRIP "${_err}" _err_stripped)
  if(NOT _err_stripped MATCHES "^${TOOL_NAME}: error: [^\n]+$")
    fail("${_case}" "stderr is not one line '${TOOL_NAME}: error: ...':\n${_err}")
  else()
    message(STATUS "ok [${_case}] exit ${_rc}: ${_err_stripped}")
  endif()
  assert_no_leftovers("${_case}" "${_output}")
  set(_failures ${_failures} PARENT_SCOPE)
  set(_checks ${_checks} PARENT_SCOPE)
endfunction()

# expect_success(<case> <output file> <quiet: TRUE/FALSE> <args...>); sets _stats (the last
# stdout line, empty when the run failed) in the caller
function(expect_success _case _output _quiet)
  file(REMOVE "${_output}")
  run_tool(${ARGN})
  math(EXPR _checks "${_checks} + 1")
  set(_stats "" PARENT_SCOPE)
  if(NOT _rc STREQUAL "0")
    fail("${_case}" "exit code '${_rc}', expected 0; stderr:\n${_err}")
    set(_failures ${_failures} PARENT_SCOPE)
    set(_checks ${_checks} PARENT_SCOPE)
    return()
  endif()
  if(NOT EXISTS "${_output}")
    fail("${_case}" "no output file ${_output}")
  else()
    file(SIZE "${_output}" _size)
    if(_size EQUAL 0)
      fail("${_case}" "empty output file ${_output}")
    endif()
  endif()
  string(STRIP "${_out}" _out_stripped)
  string(REGEX REPLACE "^.*\n" "" _last "${_out_stripped}")
  if(NOT _last MATCHES "${TOOL_STATS_REGEX}")
    fail("${_case}" "last stdout line is not the statistics line: '${_last}'")
  else()
    set(_zero FALSE)
    foreach(_group 1 2 ${TOOL_STATS_NONZERO})
      if("${CMAKE_MATCH_${_group}}" EQUAL 0)
        set(_zero TRUE)
      endif()
    endforeach()
    if(_zero)
      fail("${_case}" "a count that must be positive is 0: '${_last}'")
    else()
      message(STATUS "ok [${_case}] ${_last}")
    endif()
  endif()
  if(_quiet AND NOT _err STREQUAL "")
    fail("${_case}" "--quiet, but stderr is not empty:\n${_err}")
  endif()
  file(GLOB _tmp "${WORK_DIR}/.*${TOOL_NAME}-tmp*")
  if(_tmp)
    fail("${_case}" "temporary files left behind: ${_tmp}")
  endif()
  set(_stats "${_last}" PARENT_SCOPE)
  set(_failures ${_failures} PARENT_SCOPE)
  set(_checks ${_checks} PARENT_SCOPE)
endfunction()

# With --certify-error the isosurface tools end their line with the proved bound (positive) and
# the triangles the one-sheet certificate proves (at most all of them).
function(check_certified_statistics _case _line)
  if(NOT _line)
    return() # the run failed, already counted
  endif()
  set(_n "[0-9]+[.]?[0-9]*")
  if(NOT _line MATCHES "^faces=([0-9]+) .* error_bound_pct=(${_n}) .* certified_error_bound_pct=(${_n}) proved_faces=([0-9]+) proved_error_bound_pct=(${_n})$")
    fail("${_case}" "no certified_error_bound_pct=, proved_faces=, proved_error_bound_pct= at the end of '${_line}'")
  elseif(NOT CMAKE_MATCH_3 GREATER 0)
    fail("${_case}" "certified bound ${CMAKE_MATCH_3} is not positive")
  elseif(CMAKE_MATCH_4 GREATER CMAKE_MATCH_1)
    fail("${_case}" "more proved triangles (${CMAKE_MATCH_4}) than faces (${CMAKE_MATCH_1})")
  elseif(CMAKE_MATCH_4 GREATER 0 AND NOT CMAKE_MATCH_5 GREATER 0)
    fail("${_case}" "${CMAKE_MATCH_4} proved triangles, but their bound is ${CMAKE_MATCH_5}")
  elseif(CMAKE_MATCH_5 GREATER CMAKE_MATCH_2)
    # the proved triangles' bound is the largest of their a-priori bounds, which error_bound
    # (the largest over all triangles) covers
    fail("${_case}" "proved bound ${CMAKE_MATCH_5}% above the a-priori bound ${CMAKE_MATCH_2}%")
  endif()
  set(_failures ${_failures} PARENT_SCOPE)
endfunction()

macro(finish_tool_test)
  message(STATUS "${_checks} checks, ${_failures} failures")
  if(_failures GREATER 0)
    message(FATAL_ERROR "test_${TOOL_NAME}_tool: ${_failures} failure(s)")
  endif()
endmacro()
