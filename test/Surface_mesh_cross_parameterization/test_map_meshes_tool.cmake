# Copyright (c) 2026 The Advancing_front_meshing project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Command-line test of the `map_meshes` example, run by CTest as
#   cmake -DTOOL=<map_meshes executable> -DDATA_DIR=<build>/data/meshes
#         -DWORK_DIR=<scratch dir> -P test_map_meshes_tool.cmake
#
# Bad command lines and inputs must give a non-zero exit code (2 for a bad command line, 1 for
# bad data or a failed run), exactly one line "map_meshes: error: ..." on stderr, and
# leave no output (nor temporary) file behind. A good run exits 0, writes the two meta-mesh
# embeddings (and the morph frames) and ends its stdout with the key=value statistics line.

cmake_minimum_required(VERSION 3.14)

foreach(_var TOOL DATA_DIR WORK_DIR)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "test_map_meshes_tool.cmake: -D${_var}=... is required")
  endif()
endforeach()
if(NOT EXISTS "${TOOL}")
  message(FATAL_ERROR "map_meshes executable not found: ${TOOL}")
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
  # a ";" in a message would split the list of matches
  string(REPLACE ";" "," _err_s "${_err}")
  string(REGEX MATCHALL "map_meshes: error: [^\n]*\n" _lines "${_err_s}")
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

set(_m1 "${DATA_DIR}/cactus.off")
set(_m2 "${DATA_DIR}/hand.off")

# bad command lines (exit 2)
expect_error("no arguments" 2)
expect_error("missing --out" 2 "${_m1}" "${_m2}")
expect_error("one mesh only" 2 "${_m1}" --out "${_prefix}")
expect_error("unknown option" 2 "${_m1}" "${_m2}" --out "${_prefix}" --bogus)
expect_error("bad --extremes" 2 "${_m1}" "${_m2}" --out "${_prefix}" --extremes 99)
expect_error("bad --frames" 2 "${_m1}" "${_m2}" --out "${_prefix}" --frames 1)
expect_error("missing value" 2 "${_m1}" "${_m2}" --out "${_prefix}" --iterations)
# bad data (exit 1), all refused before the long work
expect_error("missing mesh" 1 "${WORK_DIR}/none.off" "${_m2}" --out "${_prefix}")
file(WRITE "${WORK_DIR}/garbage.off" "OFF\n3 1 0\n0 0 0\n1 0 0\n")
expect_error("truncated mesh" 1 "${WORK_DIR}/garbage.off" "${_m2}" --out "${_prefix}")
# three triangles on one edge: not a manifold
file(WRITE "${WORK_DIR}/nonmanifold.off"
     "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n")
expect_error("non-manifold mesh" 1 "${WORK_DIR}/nonmanifold.off" "${_m2}" --out "${_prefix}")
file(WRITE "${WORK_DIR}/quad.off"
     "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
     "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")
expect_error("non-triangle mesh" 1 "${WORK_DIR}/quad.off" "${_m2}" --out "${_prefix}")
file(WRITE "${WORK_DIR}/lm_bad.txt" "0 1\n5 x\n")
expect_error("bad landmark file" 1 "${_m1}" "${_m2}" --out "${_prefix}" --landmarks "${WORK_DIR}/lm_bad.txt")
file(WRITE "${WORK_DIR}/lm_range.txt" "0 1\n99999999 2\n")
expect_error("landmark out of range" 1 "${_m1}" "${_m2}" --out "${_prefix}" --landmarks "${WORK_DIR}/lm_range.txt")
file(WRITE "${WORK_DIR}/lm_repeat.txt" "0 1\n2 3\n0 4\n")
expect_error("repeated landmark" 1 "${_m1}" "${_m2}" --out "${_prefix}" --landmarks "${WORK_DIR}/lm_repeat.txt")
file(WRITE "${WORK_DIR}/square.off" "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n")
expect_error("different boundaries" 1 "${WORK_DIR}/square.off" "${_m2}" --out "${_prefix}")
expect_error("different genus" 1 "${DATA_DIR}/knot1.off" "${_m2}" --out "${_prefix}")
# path constraints (--paths): unknown landmark, malformed lines, --keep-paths alone
file(WRITE "${WORK_DIR}/paths_unknown.txt" "landmarks 0 2\nlandmarks 1 6\n")
expect_error("unknown landmark in --paths" 1 "${_m1}" "${_m2}" --out "${_prefix}" --extremes 6
             --paths "${WORK_DIR}/paths_unknown.txt")
file(WRITE "${WORK_DIR}/paths_bad.txt" "landmarks 0 x\n")
expect_error("malformed --paths line" 1 "${_m1}" "${_m2}" --out "${_prefix}" --extremes 6
             --paths "${WORK_DIR}/paths_bad.txt")
file(WRITE "${WORK_DIR}/paths_bad2.txt" "vertices 0 1 2\n")
expect_error("bad --paths vertices line" 1 "${_m1}" "${_m2}" --out "${_prefix}" --extremes 6
             --paths "${WORK_DIR}/paths_bad2.txt")
expect_error("--keep-paths without --paths" 2 "${_m1}" "${_m2}" --out "${_prefix}" --keep-paths)

# a good run: the default outputs
run_tool("${_m1}" "${_m2}" --out "${_prefix}" --extremes 6)
if(NOT _rc EQUAL 0)
  fail("good run" "exit code ${_rc}; stderr: ${_err}")
else()
  foreach(_f out_meta_on_1.off out_meta_on_2.off out_morph_050.off)
    if(NOT EXISTS "${WORK_DIR}/${_f}")
      fail("good run" "missing output ${_f}")
    endif()
  endforeach()
  # the last stdout line: the key=value statistics the issue names, first and in this order
  if(NOT _out MATCHES "meta_vertices=[0-9]+ meta_faces=[0-9]+ time_s=[0-9.e+-]+ stretch_efficiency=0\\.[0-9]+ dirichlet=[0-9.e+-]+ added_landmarks=[0-9]+"
     OR NOT _out MATCHES "certificate=ok")
    fail("good run" "statistics line missing or certificate failed: ${_out}")
  endif()
  # the two embeddings: same numbers of vertices and faces, the count of the statistics line
  file(STRINGS "${WORK_DIR}/out_meta_on_1.off" _h1 LIMIT_COUNT 2)
  file(STRINGS "${WORK_DIR}/out_meta_on_2.off" _h2 LIMIT_COUNT 2)
  list(GET _h1 1 _c1)
  list(GET _h2 1 _c2)
  string(REGEX MATCH "^[0-9]+ [0-9]+" _c1 "${_c1}")
  string(REGEX MATCH "^[0-9]+ [0-9]+" _c2 "${_c2}")
  string(REGEX MATCH "meta_vertices=([0-9]+) meta_faces=([0-9]+)" _m "${_out}")
  if(NOT _c1 STREQUAL _c2 OR NOT _c1 STREQUAL "${CMAKE_MATCH_1} ${CMAKE_MATCH_2}")
    fail("good run" "embedding sizes '${_c1}' / '${_c2}' differ from the statistics '${_m}'")
  endif()
  file(GLOB _tmp "${WORK_DIR}/*.tmp")
  if(_tmp)
    fail("good run" "temporary files left behind: ${_tmp}")
  endif()
endif()

# morph frames named by 100 t, and a landmark file completed by extremes
file(REMOVE_RECURSE "${WORK_DIR}/out_meta_on_1.off")
file(WRITE "${WORK_DIR}/lm_good.txt" "# cactus -> hand\n0 0\n")
run_tool("${_m1}" "${_m2}" --out "${_prefix}" --extremes 6 --frames 3 --iterations 0
         --landmarks "${WORK_DIR}/lm_good.txt")
if(NOT _rc EQUAL 0)
  fail("frames run" "exit code ${_rc}; stderr: ${_err}")
else()
  foreach(_f out_meta_on_1.off out_morph_000.off out_morph_050.off out_morph_100.off)
    if(NOT EXISTS "${WORK_DIR}/${_f}")
      fail("frames run" "missing output ${_f}")
    endif()
  endforeach()
  if(NOT _out MATCHES "landmarks=7 " OR NOT _out MATCHES "certificate=ok")
    fail("frames run" "expected 7 landmarks and a certificate: ${_out}")
  endif()
endif()

# path constraints kept: two shortest edge paths between extreme landmarks
file(WRITE "${WORK_DIR}/paths_good.txt" "# cactus -> hand\nlandmarks 0 2\nlandmarks 1 3\n")
run_tool("${_m1}" "${_m2}" --out "${_prefix}" --extremes 6 --iterations 1
         --paths "${WORK_DIR}/paths_good.txt" --keep-paths)
if(NOT _rc EQUAL 0)
  fail("paths run" "exit code ${_rc}; stderr: ${_err}")
elseif(NOT _out MATCHES "path_constraints=2 " OR NOT _out MATCHES "certificate=ok")
  fail("paths run" "expected 2 path constraints and a certificate: ${_out}")
endif()

if(_failures GREATER 0)
  message(FATAL_ERROR "test_map_meshes_tool: ${_failures} failure(s)")
endif()
message(STATUS "test_map_meshes_tool: all checks passed")
