# sudodem-conformance: the GoogleTest suite every plugin gets for free (see
# sudodem-conformance.cpp); installed to bin/ with the CMake function
# sudodem_add_conformance_tests() (sdk/cmake/SudoDEMConformance.cmake).
add_executable(sudodem-conformance sudodem-conformance.cpp ConformanceHarness.cpp ContactProbe.cpp)
target_include_directories(sudodem-conformance PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sudodem-conformance PRIVATE sudodem_kernel_internal GTest::gtest sudodem_warnings)
set_target_properties(sudodem-conformance PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS sudodem-conformance RUNTIME DESTINATION bin)
