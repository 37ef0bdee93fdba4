# Malformed scenes: each tests/errors/<name>.json (with <name>.expect) must make
# sudodem-run exit with status 2 and a message holding every line of <name>.expect.
# See check_error.cmake for the .expect format.

set(ERRORS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(ERRORS_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/check_error.cmake)
set(ERRORS_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)

# A shared library that is not a SudoDEM plugin (no manifest), named like one, in a
# directory of its own: the plugin loader must refuse it with a clear message.
set(ERRORS_BAD_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/bad-plugins)
file(MAKE_DIRECTORY ${ERRORS_BAD_PLUGIN_DIR})
add_library(sudodem_errors_notaplugin SHARED support/notaplugin.cpp)
set_target_properties(sudodem_errors_notaplugin PROPERTIES
  OUTPUT_NAME sudodem_notaplugin
  PREFIX lib
  LIBRARY_OUTPUT_DIRECTORY ${ERRORS_BAD_PLUGIN_DIR})

# The cases: every <name>.json and every <name>.expect (a case whose scene must not
# exist, such as a missing file, has only an .expect naming its scene with 'scene:').
file(GLOB error_scenes CONFIGURE_DEPENDS ${ERRORS_DIR}/*.json)
file(GLOB error_expects CONFIGURE_DEPENDS ${ERRORS_DIR}/*.expect)
set(error_cases "")
foreach(f IN LISTS error_scenes error_expects)
  get_filename_component(name ${f} NAME_WE)
  list(APPEND error_cases ${name})
endforeach()
list(REMOVE_DUPLICATES error_cases)
list(SORT error_cases)

function(sudodem_error_test name scene expect)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND}
      -DRUN=$<TARGET_FILE:sudodem-run>
      -DSCENE=${scene}
      -DEXPECT=${expect}
      -DPLUGIN_DIR=${SUDODEM_STAGED_PLUGIN_DIR}
      -DBAD_PLUGIN_DIR=${ERRORS_BAD_PLUGIN_DIR}
      -DWORK_DIR=${ERRORS_WORK}/${name}
      ${ARGN}
      -P ${ERRORS_SCRIPT})
  set_tests_properties(${name} PROPERTIES LABELS errors TIMEOUT 120)
endfunction()

foreach(name IN LISTS error_cases)
  set(expect ${ERRORS_DIR}/${name}.expect)
  if(NOT EXISTS ${expect})
    message(WARNING "tests/errors/${name}.json has no ${name}.expect: the test error_${name} will fail")
  endif()
  sudodem_error_test(error_${name} ${ERRORS_DIR}/${name}.json ${expect})
endforeach()

# The harness must be able to fail both ways: a good scene passes with status 0 ...
sudodem_error_test(errors_good_scene_ok ${PROJECT_SOURCE_DIR}/scenes/example0-freefall.json "" -DEXPECT_EXIT=0)
# ... and the same good scene, checked as if it were an error case, must fail the check;
# so must a bad case whose expected message is not what the program prints.
sudodem_error_test(errors_selftest_good_scene_is_not_an_error ${PROJECT_SOURCE_DIR}/scenes/example0-freefall.json
  ${ERRORS_DIR}/selftest/good-scene-is-not-an-error.expect)
sudodem_error_test(errors_selftest_wrong_message ${ERRORS_DIR}/misspelt-key-dampng.json
  ${ERRORS_DIR}/selftest/wrong-message.expect)
set_tests_properties(errors_selftest_good_scene_is_not_an_error errors_selftest_wrong_message
  PROPERTIES WILL_FAIL TRUE)

# Hostile inputs written at test time (too large or not regular files: never committed).
set(ERRORS_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_test(NAME errors_generate_inputs
  COMMAND ${CMAKE_COMMAND} -DOUT_DIR=${ERRORS_GENERATED} -P ${ERRORS_DIR}/generate_inputs.cmake)
set_tests_properties(errors_generate_inputs PROPERTIES LABELS errors FIXTURES_SETUP errors_generated)
foreach(name deep-nesting too-large fifo)
  sudodem_error_test(error_generated_${name} ${ERRORS_GENERATED}/${name}.json ${ERRORS_DIR}/generated/${name}.expect)
  set_tests_properties(error_generated_${name} PROPERTIES FIXTURES_REQUIRED errors_generated)
endforeach()
