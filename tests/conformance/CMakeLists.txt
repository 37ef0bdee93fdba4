# The conformance tests (sdk/testing) for every plugin of the tree, as an out-of-tree
# plugin gets them: sudodem_add_conformance_tests(<target> SAMPLES <file>). The samples
# give required parameters and shapes that make a fair test (an oblique superellipsoid
# rather than the defaults).
foreach(p dem-basic collider-sap recorder generators superquadric polysuperellipsoid superellipse2d)
  if(NOT TARGET sudodem_plugin_${p})
    continue()
  endif()
  set(_samples "")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/samples/${p}.json)
    set(_samples SAMPLES samples/${p}.json)
  endif()
  sudodem_add_conformance_tests(sudodem_plugin_${p} ${_samples} LABELS "conformance;unit")
endforeach()

# The tests can fail: a fixture plugin that breaks every rule (never installed).
unset(SUDODEM_PLUGIN_INSTALL_DIR)
sudodem_add_plugin(conformance-broken VERSION 0.0.1 SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/BrokenContactPlugin.cpp
  OUTPUT_DIRECTORY ${SUDODEM_FIXTURE_DIR}/conformance-broken)
add_test(NAME conformance_selftest_broken_plugin
  COMMAND ${CMAKE_COMMAND} -DCONFORMANCE=$<TARGET_FILE:sudodem-conformance>
    -DPLUGIN=$<TARGET_FILE:sudodem_plugin_conformance-broken>
    -DSAMPLES=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/broken-samples.json -P ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/check_broken.cmake)
set_tests_properties(conformance_selftest_broken_plugin PROPERTIES LABELS "conformance;unit" TIMEOUT 60)
