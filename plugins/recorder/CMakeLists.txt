# The Recorder engine: text time series (SudoDEM's data files).
sudodem_plugin_objects(recorder SOURCES Recorder.cpp)
sudodem_add_plugin(recorder VERSION 1.0.0 SOURCES $<TARGET_OBJECTS:sudodem_recorder_objects> Plugin.cpp)

if(SUDODEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  # The plugin's objects are linked into the test itself: no module is loaded.
  add_executable(test_recorder tests/RecorderTest.cpp)
  target_include_directories(test_recorder PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_recorder PRIVATE sudodem_recorder_objects GTest::gtest_main sudodem_core sudodem_warnings)
  add_test(NAME recorder.unit COMMAND test_recorder)
  set_tests_properties(recorder.unit PROPERTIES LABELS unit)
endif()
