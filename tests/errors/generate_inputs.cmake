# SPDX-License-Identifier: GPL-3.0-or-later
# Writes the hostile inputs that are not committed (too large, or not files at all) into
# OUT_DIR, at test time:
#   deep-nesting.json  a scene whose description nests 60000 objects ({"a": {"a": ...}}, 360 kB)
#   too-large.json     a sparse file of 65 MiB (over the 64 MiB scene file limit)
#   fifo.json          a named pipe (reading it would block forever)
#
#   cmake -DOUT_DIR=<dir> -P generate_inputs.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED OUT_DIR)
  message(FATAL_ERROR "generate_inputs.cmake: -DOUT_DIR=... is required")
endif()
file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${OUT_DIR}")

string(REPEAT "{\"a\": " 60000 open)
string(REPEAT "}" 60000 close)
file(WRITE "${OUT_DIR}/deep-nesting.json"
  "{\"sudodem\": 1, \"dt\": 1e-5, \"run\": {\"iterations\": 1},\n \"description\": ${open}1${close}}\n")

execute_process(COMMAND truncate -s 65M "${OUT_DIR}/too-large.json" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "generate_inputs.cmake: truncate failed (${rc})")
endif()
execute_process(COMMAND mkfifo "${OUT_DIR}/fifo.json" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "generate_inputs.cmake: mkfifo failed (${rc})")
endif()
