# The kernel's unit tests: one executable from every source file of this folder, with fake
# component types registered straight into a Kernel and fixture plugins for the loader.
add_subdirectory(fixtures)

file(GLOB SUDODEM_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(unit_tests ${SUDODEM_UNIT_TEST_SOURCES})
target_link_libraries(unit_tests PRIVATE sudodem_test_support GTest::gtest_main ZLIB::ZLIB sudodem_warnings)
add_dependencies(unit_tests ${SUDODEM_FIXTURE_TARGETS})
gtest_discover_tests(unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
