# sudodem-compare: two builds of the out-of-tree example plugin hertz-mindlin, one as it is
# and one with its stiffness scaled by 1.01, each alone in a folder under
# ${SUDODEM_FIXTURE_DIR}/compare; the same plugin against itself must give no difference,
# the stiffer one must be found. Never installed.
unset(SUDODEM_PLUGIN_INSTALL_DIR)
set(_hm ${PROJECT_SOURCE_DIR}/sdk/examples/hertz-mindlin)
# The example's own sources, whatever they are (its CMakeLists.txt lists the same files).
file(GLOB _hm_sources CONFIGURE_DEPENDS ${_hm}/*.cpp)

set(_compare_targets "")
foreach(_variant same stiffer)
  set(_t compare-hm-${_variant})
  sudodem_add_plugin(${_t} VERSION 1.0.0 SOURCES ${_hm_sources}
    OUTPUT_DIRECTORY ${SUDODEM_FIXTURE_DIR}/compare/${_variant})
  # Both are "hertz-mindlin" to the kernel (manifest and file name), as two builds of one plugin are.
  get_target_property(_defs sudodem_plugin_${_t} COMPILE_DEFINITIONS)
  list(FILTER _defs EXCLUDE REGEX "^SUDODEM_PLUGIN_NAME=")
  list(APPEND _defs SUDODEM_PLUGIN_NAME="hertz-mindlin")
  set_target_properties(sudodem_plugin_${_t} PROPERTIES COMPILE_DEFINITIONS "${_defs}" OUTPUT_NAME sudodem_hertz-mindlin)
  list(APPEND _compare_targets sudodem_plugin_${_t})
endforeach()
target_compile_definitions(sudodem_plugin_compare-hm-stiffer PRIVATE HERTZ_MINDLIN_STIFFNESS_SCALE=1.01)

add_custom_target(sudodem_compare_fixtures ALL DEPENDS ${_compare_targets})

set(_scene ${_hm}/scenes/hertz-impact.json)
set(_compare $<TARGET_FILE:sudodem-compare>)
set(_dirs ${SUDODEM_FIXTURE_DIR}/compare)

# Same plugin twice: exit 0, every field identical.
add_test(NAME compare_same_plugins
  COMMAND ${CMAKE_COMMAND} -DCOMPARE=${_compare} -DEXPECT_RC=0 -DEXPECT_OUT=no\ difference\ beyond\ tolerance
    -DARGS=--a\;${_dirs}/same\;--b\;${_dirs}/same\;--scene\;${_scene}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.cmake)
# 1 % stiffer: exit 1 and the force named as different.
add_test(NAME compare_stiffness_one_percent
  COMMAND ${CMAKE_COMMAND} -DCOMPARE=${_compare} -DEXPECT_RC=1 -DEXPECT_OUT=force\ [^\n]*DIFFERENT
    -DARGS=--a\;${_dirs}/same\;--b\;${_dirs}/stiffer\;--scene\;${_scene}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.cmake)
# The same 1 % found when only the force tolerance is loose: the positions differ too.
add_test(NAME compare_stiffness_loose_force_tolerance
  COMMAND ${CMAKE_COMMAND} -DCOMPARE=${_compare} -DEXPECT_RC=1 -DEXPECT_OUT=pos\ [^\n]*DIFFERENT
    -DARGS=--a\;${_dirs}/same\;--b\;${_dirs}/stiffer\;--scene\;${_scene}\;--tol\;force.rtol=0.05
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.cmake)
# Reference round trip: --update then --reference gives no difference.
add_test(NAME compare_reference_round_trip
  COMMAND ${CMAKE_COMMAND} -DCOMPARE=${_compare} -DROUND_TRIP=ON -DWORK=${CMAKE_CURRENT_BINARY_DIR}/round-trip
    -DSCENE=${PROJECT_SOURCE_DIR}/scenes/example0-freefall.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.cmake)
# Bad input: exit 2 with the file named.
add_test(NAME compare_bad_input
  COMMAND ${CMAKE_COMMAND} -DCOMPARE=${_compare} -DEXPECT_RC=2 -DEXPECT_OUT=no-such-reference.json
    -DARGS=--reference\;no-such-reference.json\;--scene\;${_scene}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.cmake)
# Hostile references: parsed within the scene limits, exit 2 with file and position.
add_test(NAME compare_reference_deep_nesting
  COMMAND ${CMAKE_COMMAND} -DCOMPARE=${_compare} -DEXPECT_RC=2 -DDEEP_REF=${CMAKE_CURRENT_BINARY_DIR}/deep-reference.json
    -DEXPECT_OUT=deep-reference.json:1:201:\ JSON\ nested\ deeper\ than\ 200\ levels
    -DARGS=--reference\;${CMAKE_CURRENT_BINARY_DIR}/deep-reference.json\;--scene\;${_scene}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.cmake)
add_test(NAME compare_reference_is_device
  COMMAND ${CMAKE_COMMAND} -DCOMPARE=${_compare} -DEXPECT_RC=2 -DEXPECT_OUT=/dev/zero:\ the\ reference\ is\ not\ a\ regular\ file
    -DARGS=--reference\;/dev/zero\;--scene\;${_scene}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.cmake)
add_test(NAME compare_update_is_directory
  COMMAND ${CMAKE_COMMAND} -DCOMPARE=${_compare} -DEXPECT_RC=2 -DEXPECT_OUT=the\ reference\ to\ update\ is\ not\ a\ regular\ file
    -DARGS=--update\;${CMAKE_CURRENT_BINARY_DIR}\;--scene\;${_scene}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.cmake)
add_test(NAME compare_bad_tolerance_field
  COMMAND ${CMAKE_COMMAND} -DCOMPARE=${_compare} -DEXPECT_RC=2 -DEXPECT_OUT=did\ you\ mean\ 'force'
    -DARGS=--a\;${_dirs}/same\;--b\;${_dirs}/same\;--scene\;${_scene}\;--tol\;forse.rtol=1
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.cmake)
# Streaming: 343 spheres x 3000 steps compared at every step. Holding the samples would take
# 3000 x 343 x 19 doubles = 156 MB (and several times that as JSON); the parent holds one
# sample of each run, so its peak memory stays far below MAX_MB.
add_test(NAME compare_memory_bounded
  COMMAND ${CMAKE_COMMAND} -DCOMPARE=${_compare} -DEXPECT_RC=0 -DEXPECT_OUT=3000\ samples\ compared -DMAX_MB=40
    -DARGS=--a\;${_dirs}/same\;--b\;${_dirs}/same\;--scene\;${PROJECT_SOURCE_DIR}/scenes/bench/spheres-grid-10.json\;--set\;/variables/N=7\;--set\;/bodies/5/counts=[7,7,7]\;--steps\;3000\;--observe-every\;1
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.cmake)
# A run that dies: exit 1 naming it, the signal and its log, without waiting for the other.
add_test(NAME compare_run_dies
  COMMAND ${CMAKE_COMMAND} -DCOMPARE=${_compare} -DEXPECT_RC=1
    -DEXPECT_OUT=run\ A\ [^\n]*killed\ by\ signal\ 9[^\n]*its\ log:\ [^\n]*sudodem-run.log
    -DARGS=--a\;${_dirs}/stiffer\;--b\;${_dirs}/same\;--scene\;${_scene}\;--run\;${CMAKE_CURRENT_SOURCE_DIR}/dying-run.sh\;--keep\;${CMAKE_CURRENT_BINARY_DIR}/run-dies
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.cmake)
set_tests_properties(compare_run_dies PROPERTIES ENVIRONMENT SUDODEM_TEST_REAL_RUN=$<TARGET_FILE:sudodem-run>)
set_tests_properties(compare_same_plugins compare_stiffness_one_percent compare_stiffness_loose_force_tolerance
  compare_reference_round_trip compare_bad_input compare_bad_tolerance_field compare_memory_bounded compare_run_dies
  PROPERTIES LABELS compare TIMEOUT 120)

add_executable(observable_comparison_tests ObservableComparisonTest.cpp)
target_link_libraries(observable_comparison_tests PRIVATE sudodem_observables GTest::gtest_main sudodem_warnings)
gtest_discover_tests(observable_comparison_tests PROPERTIES LABELS "compare;unit" DISCOVERY_TIMEOUT 60)
