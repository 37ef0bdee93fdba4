# The Recorder engine: text time series (SudoDEM's data files).
sudodem_add_plugin(recorder VERSION 1.0.0 SOURCES Recorder.cpp Plugin.cpp)

if(SUDODEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  # The plugin's sources are compiled into the test itself: no module is loaded.
  add_executable(test_recorder tests/RecorderTest.cpp Recorder.cpp)
  target_include_directories(test_recorder PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_recorder PRIVATE GTest::gtest_main sudodem_core sudodem_warnings)
  add_test(NAME recorder.unit COMMAND test_recorder)
  set_tests_properties(recorder.unit PROPERTIES LABELS unit)
endif()
