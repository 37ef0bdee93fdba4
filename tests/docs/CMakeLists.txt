# docs/components: every registered type has a page whose generated block (kind, plugin,
# dispatch, doc, parameter table) matches the registry; `make docs-update` regenerates them.
add_test(NAME docs_components_check
  COMMAND sudodem-run --component-docs-check ${PROJECT_SOURCE_DIR}/docs/components)
set_tests_properties(docs_components_check PROPERTIES TIMEOUT 60 ENVIRONMENT SUDODEM_PLUGIN_PATH=)
# The check can fail: a changed default, a removed page and a stray page are reported, and
# regenerating restores the blocks without touching the hand-written text.
add_test(NAME docs_components_check_selftest
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/selftest -P ${CMAKE_CURRENT_SOURCE_DIR}/check_selftest.cmake)
set_tests_properties(docs_components_check_selftest PROPERTIES TIMEOUT 60 ENVIRONMENT SUDODEM_PLUGIN_PATH=)
if(SUDODEM_ALL_PLUGIN_TARGETS)
  # ctest builds nothing: this makes a plain build produce every plugin the checks load.
  add_custom_target(docs_test_deps ALL)
  add_dependencies(docs_test_deps sudodem-run ${SUDODEM_ALL_PLUGIN_TARGETS})
endif()
