# collider-sap: the sweep-and-prune broad phase (SudoDEM's InsertionSortCollider).
sudodem_plugin_objects(collider-sap SOURCES InsertionSortCollider.cpp CellGrid.cpp)
sudodem_add_plugin(collider-sap VERSION 1.0.0
  SOURCES $<TARGET_OBJECTS:sudodem_collider-sap_objects> Plugin.cpp)

if(SUDODEM_BUILD_TESTS)
  # The top level calls enable_testing() only after add_subdirectory(plugins); without this
  # call here CMake would not write this directory's CTestTestfile.
  enable_testing()
  if(NOT TARGET GTest::gtest_main)
    find_package(GTest REQUIRED)
  endif()
  # The plugin's objects are linked into the test; the MODULE library is not linked.
  add_executable(collider_sap_unit_tests tests/InsertionSortColliderTest.cpp)
  target_include_directories(collider_sap_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(collider_sap_unit_tests PRIVATE sudodem_collider-sap_objects GTest::gtest_main sudodem_core)
  if(TARGET sudodem_warnings)
    target_link_libraries(collider_sap_unit_tests PRIVATE sudodem_warnings)
  endif()
  add_test(NAME collider_sap_unit COMMAND collider_sap_unit_tests)
  set_tests_properties(collider_sap_unit PROPERTIES LABELS unit)
endif()
