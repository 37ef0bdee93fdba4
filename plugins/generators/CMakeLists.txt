# Body generators for the scene's "bodies": {"generate": "Grid" | "RandomBox", ..., "body": {...}}.
sudodem_plugin_objects(generators SOURCES Grid.cpp RandomBox.cpp LayerInserter.cpp)
sudodem_add_plugin(generators VERSION 1.0.0 SOURCES $<TARGET_OBJECTS:sudodem_generators_objects> Plugin.cpp)

if(SUDODEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  # The plugin's objects are linked into the test itself (compiled once for both): no module
  # is loaded.
  add_executable(test_generators tests/GeneratorsTest.cpp)
  target_include_directories(test_generators PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_generators PRIVATE sudodem_generators_objects GTest::gtest_main sudodem_core
    sudodem_warnings)
  add_test(NAME generators.unit COMMAND test_generators)
  set_tests_properties(generators.unit PROPERTIES LABELS unit)
endif()
