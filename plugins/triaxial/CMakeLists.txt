# Triaxial tests: the CompressionEngine servo and the Micromechanics packing measures.
set(TRIAXIAL_SOURCES BoxWalls.cpp ContactStress.cpp CompressionEngine.cpp Micromechanics.cpp)
sudodem_plugin_objects(triaxial SOURCES ${TRIAXIAL_SOURCES})
sudodem_add_plugin(triaxial VERSION 1.0.0 SOURCES $<TARGET_OBJECTS:sudodem_triaxial_objects> Plugin.cpp)

if(SUDODEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  # The plugin's objects are linked into the test itself: no module is loaded.
  add_executable(test_triaxial tests/CompressionEngineTest.cpp tests/MicromechanicsTest.cpp)
  target_include_directories(test_triaxial PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_triaxial PRIVATE sudodem_triaxial_objects GTest::gtest_main sudodem_core sudodem_warnings)
  gtest_discover_tests(test_triaxial TEST_PREFIX triaxial. PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
