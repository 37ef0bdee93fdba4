# SPDX-License-Identifier: GPL-3.0-or-later
# Runs sudodem-run on one malformed scene and checks its diagnostic.
#
#   cmake -DRUN=<sudodem-run> -DSCENE=<case.json> [-DEXPECT=<case.expect>]
#         [-DPLUGIN_DIR=<dir>] [-DBAD_PLUGIN_DIR=<dir>] [-DWORK_DIR=<dir>]
#         [-DEXPECT_EXIT=2] -P check_error.cmake
#
# The .expect file holds, one per line, literal substrings that must ALL appear in the
# program's stderr. Before them, directive lines may change how the program is run:
#
#   args: <arguments>   used instead of the default "--check" (split like a shell would)
#   scene: <path>       scene path to pass instead of SCENE (relative: to the case's folder);
#                       "scene: none" passes no scene at all
#   exit: <n>           expected exit status instead of 2
#   names-scene: no     the message need not name the scene file (by default it must: the
#                       path passed to the program must appear in stderr)
#
# A line "not: <text>" (anywhere) requires that stderr does NOT hold <text>.
#
# In args and scene, @CASE_DIR@, @PLUGIN_DIR@, @BAD_PLUGIN_DIR@ and @WORK_DIR@ are replaced.
# Empty lines and lines starting with '#' are ignored. The program must exit with exactly
# the expected status (2 for bad input): a crash (signal), an uncaught exception (1) or a
# silent success (0) fail the test.

cmake_minimum_required(VERSION 3.25)

foreach(v RUN SCENE)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "check_error.cmake: -D${v}=... is required")
  endif()
endforeach()
if(NOT EXISTS "${RUN}")
  message(FATAL_ERROR "check_error.cmake: the program '${RUN}' does not exist (is sudodem-run built?)")
endif()

get_filename_component(CASE_DIR "${SCENE}" DIRECTORY)
get_filename_component(CASE_NAME "${SCENE}" NAME_WE)
if(NOT DEFINED EXPECT_EXIT OR "${EXPECT_EXIT}" STREQUAL "")
  set(EXPECT_EXIT 2)
endif()
if(NOT DEFINED WORK_DIR OR "${WORK_DIR}" STREQUAL "")
  set(WORK_DIR "${CMAKE_CURRENT_BINARY_DIR}/error-work/${CASE_NAME}")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(substitute var)
  set(s "${${var}}")
  string(REPLACE "@CASE_DIR@" "${CASE_DIR}" s "${s}")
  string(REPLACE "@PLUGIN_DIR@" "${PLUGIN_DIR}" s "${s}")
  string(REPLACE "@BAD_PLUGIN_DIR@" "${BAD_PLUGIN_DIR}" s "${s}")
  string(REPLACE "@WORK_DIR@" "${WORK_DIR}" s "${s}")
  set(${var} "${s}" PARENT_SCOPE)
endfunction()

# Read the expectation file.
set(args_text "--check")
set(scene_path "${SCENE}")
set(n_expected 0)
set(names_scene TRUE)
set(n_unexpected 0)
if(DEFINED EXPECT AND NOT "${EXPECT}" STREQUAL "")
  if(NOT EXISTS "${EXPECT}")
    message(FATAL_ERROR "check_error.cmake: the expectation file '${EXPECT}' does not exist; "
                        "every tests/errors/<name>.json needs a <name>.expect")
  endif()
  # Lines are walked by hand, not as a CMake list: messages hold ';' and '[' which
  # list handling would split or join.
  file(READ "${EXPECT}" content)
  string(REPLACE "\r" "" content "${content}")
  set(in_header TRUE)
  while(NOT content STREQUAL "")
    string(FIND "${content}" "\n" nl)
    if(nl EQUAL -1)
      set(line "${content}")
      set(content "")
    else()
      string(SUBSTRING "${content}" 0 ${nl} line)
      math(EXPR next "${nl} + 1")
      string(SUBSTRING "${content}" ${next} -1 content)
    endif()
    if(line STREQUAL "" OR line MATCHES "^#")
      continue()
    endif()
    if(in_header AND line MATCHES "^args:[ \t]*(.*)$")
      set(args_text "${CMAKE_MATCH_1}")
    elseif(in_header AND line MATCHES "^scene:[ \t]*(.*)$")
      set(scene_path "${CMAKE_MATCH_1}")
      if(scene_path STREQUAL "none")
        set(scene_path "")
      else()
        substitute(scene_path)
        if(NOT IS_ABSOLUTE "${scene_path}")
          set(scene_path "${CASE_DIR}/${scene_path}")
        endif()
      endif()
    elseif(in_header AND line MATCHES "^names-scene:[ \t]*no$")
      set(names_scene FALSE)
    elseif(in_header AND line MATCHES "^exit:[ \t]*([0-9]+)$")
      set(EXPECT_EXIT "${CMAKE_MATCH_1}")
    elseif(line MATCHES "^not:[ \t]*(.*)$")
      set(in_header FALSE)
      set(unexpected_${n_unexpected} "${CMAKE_MATCH_1}")
      math(EXPR n_unexpected "${n_unexpected} + 1")
    else()
      set(in_header FALSE)
      set(expected_${n_expected} "${line}")
      math(EXPR n_expected "${n_expected} + 1")
    endif()
  endwhile()
  if(n_expected EQUAL 0 AND EXPECT_EXIT EQUAL 2)
    message(FATAL_ERROR "check_error.cmake: '${EXPECT}' lists no expected substring")
  endif()
endif()

substitute(args_text)
separate_arguments(args UNIX_COMMAND "${args_text}")
set(cmd "${RUN}")
if(NOT scene_path STREQUAL "")
  list(APPEND cmd "${scene_path}")
endif()
list(APPEND cmd ${args})

# Plugins come from the build tree only, whatever the caller's environment says.
if(DEFINED PLUGIN_DIR AND NOT "${PLUGIN_DIR}" STREQUAL "")
  set(ENV{SUDODEM_PLUGIN_PATH} "${PLUGIN_DIR}")
else()
  unset(ENV{SUDODEM_PLUGIN_PATH})
endif()

execute_process(
  COMMAND ${cmd}
  WORKING_DIRECTORY "${WORK_DIR}"
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err
  TIMEOUT 60)

list(JOIN cmd " " cmd_text)
set(report "command: ${cmd_text}\nexit status: ${rc} (expected ${EXPECT_EXIT})\n--- stderr ---\n${err}--- stdout ---\n${out}--------------")

set(problems "")
if(NOT rc MATCHES "^[0-9]+$")
  # A signal or a timeout: execute_process gives a description instead of a number.
  string(APPEND problems "  the program did not exit normally: ${rc}\n")
elseif(NOT rc EQUAL EXPECT_EXIT)
  if(rc EQUAL 1)
    string(APPEND problems "  exit status 1 (an internal error / uncaught exception), not ${EXPECT_EXIT} (bad input)\n")
  else()
    string(APPEND problems "  exit status ${rc}, not ${EXPECT_EXIT}\n")
  endif()
endif()
# Every diagnostic about a scene names its file (as given on the command line).
if(names_scene AND NOT scene_path STREQUAL "" AND EXPECT_EXIT EQUAL 2)
  string(FIND "${err}" "${scene_path}" pos)
  if(pos EQUAL -1)
    string(APPEND problems "  stderr does not name the scene file ${scene_path}\n")
  endif()
endif()
set(i 0)
while(i LESS n_expected)
  string(FIND "${err}" "${expected_${i}}" pos)
  if(pos EQUAL -1)
    string(APPEND problems "  stderr lacks: ${expected_${i}}\n")
  endif()
  math(EXPR i "${i} + 1")
endwhile()
set(i 0)
while(i LESS n_unexpected)
  string(FIND "${err}" "${unexpected_${i}}" pos)
  if(NOT pos EQUAL -1)
    string(APPEND problems "  stderr must not hold: ${unexpected_${i}}\n")
  endif()
  math(EXPR i "${i} + 1")
endwhile()

if(NOT problems STREQUAL "")
  message(FATAL_ERROR "case '${CASE_NAME}' failed:\n${problems}${report}")
endif()
message(STATUS "case '${CASE_NAME}' ok\n${report}")
