# cmake -DRUN=<sudodem-run> -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -P check_selftest.cmake
#
# On a copy of docs/components: a changed default, a removed page and a stray page must make
# --component-docs-check fail and name each of them; --component-docs must then restore the
# pages, leaving the hand-written text as it was.
cmake_minimum_required(VERSION 3.25)
unset(ENV{SUDODEM_PLUGIN_PATH})

set(pages ${WORK_DIR}/components)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
file(COPY ${SOURCE_DIR}/docs/components DESTINATION ${WORK_DIR})

set(page ${pages}/NewtonIntegrator.md)
file(READ ${page} original)
set(row "| `damping` | real | `0.2` |")
string(REPLACE "${row}" "| `damping` | real | `0.3` |" changed "${original}")
if(changed STREQUAL original)
  message(FATAL_ERROR "${page} has no row '${row}': update this test to the page's format")
endif()
file(WRITE ${page} "${changed}")
file(REMOVE ${pages}/Sphere.md)
file(WRITE ${pages}/NoSuchType.md "# NoSuchType\n")

execute_process(COMMAND ${RUN} --component-docs-check ${pages} RESULT_VARIABLE rc OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "--component-docs-check exited with ${rc}, not 1:\n${out}${err}")
endif()
foreach(expected
    "NewtonIntegrator.md: the generated block differs from the registry"
    "    -| `damping` | real | `0.3` |"
    "    +| `damping` | real | `0.2` |"
    "Sphere.md: missing"
    "NoSuchType.md: no registered type")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "--component-docs-check did not report '${expected}':\n${out}")
  endif()
endforeach()

file(REMOVE ${pages}/NoSuchType.md)
execute_process(COMMAND ${RUN} --component-docs ${pages} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "--component-docs exited with ${rc}:\n${out}${err}")
endif()
execute_process(COMMAND ${RUN} --component-docs-check ${pages} RESULT_VARIABLE rc OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the pages still disagree after --component-docs:\n${out}${err}")
endif()
file(READ ${page} restored)
if(NOT restored STREQUAL original)
  message(FATAL_ERROR "--component-docs changed more of ${page} than its generated block")
endif()
if(NOT EXISTS ${pages}/Sphere.md)
  message(FATAL_ERROR "--component-docs did not create the missing Sphere.md")
endif()
message(STATUS "--component-docs-check reported the changed default, the missing and the stray page")
