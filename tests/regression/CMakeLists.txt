# Regression suite: short scenes (<= 10 steps, two or three bodies) for every registered
# component, each compared with its committed reference by sudodem-compare at tight
# tolerance. References are the recorded output of an earlier run, not ground truth; they
# are regenerated only on purpose, with `make regression-update` (the target
# regression-update of this build). Long scenes are checked loosely against physics
# (PhysicalTargetsTest.cpp). check_completeness.cmake fails when a registered component has
# no regression scene or no page in docs/components.
file(GLOB _scenes RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/scenes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.json)
set(_update_commands "")
foreach(_file IN LISTS _scenes)
  get_filename_component(_stem ${_file} NAME_WE)
  set(_scene tests/regression/scenes/${_file})
  set(_ref tests/regression/references/${_stem}.ref.json)
  add_test(NAME regression_${_stem}
    COMMAND sudodem-compare --reference ${_ref} --scene ${_scene}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(regression_${_stem} PROPERTIES LABELS regression TIMEOUT 60
    ENVIRONMENT SUDODEM_PLUGIN_PATH=)
  list(APPEND _update_commands COMMAND $<TARGET_FILE:sudodem-compare> --update ${_ref} --scene ${_scene})
endforeach()

add_custom_target(regression-update
  ${_update_commands}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DEPENDS sudodem-compare sudodem-run ${SUDODEM_ALL_PLUGIN_TARGETS}
  COMMENT "Regenerating the regression references in tests/regression/references (review the diff before committing)"
  VERBATIM)

add_test(NAME regression_completeness
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_completeness.cmake)
set_tests_properties(regression_completeness PROPERTIES LABELS regression TIMEOUT 60)
# The check itself can fail: a fixture plugin registers types with no scene and no page.
add_test(NAME regression_completeness_selftest
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DPLUGIN_DIR=${SUDODEM_FIXTURE_DIR}/good -DEXPECT_MISSING=FixtureShape
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_completeness.cmake)
set_tests_properties(regression_completeness_selftest PROPERTIES LABELS regression TIMEOUT 60)

add_executable(regression_physical_targets PhysicalTargetsTest.cpp)
target_link_libraries(regression_physical_targets PRIVATE sudodem_test_support sudodem_observables GTest::gtest_main
  sudodem_warnings)
if(SUDODEM_ALL_PLUGIN_TARGETS)
  add_dependencies(regression_physical_targets ${SUDODEM_ALL_PLUGIN_TARGETS})
endif()
gtest_discover_tests(regression_physical_targets PROPERTIES LABELS regression DISCOVERY_TIMEOUT 60)
