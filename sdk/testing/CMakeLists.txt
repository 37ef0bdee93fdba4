# sudodem-conformance: the GoogleTest suite every plugin gets for free (see
# sudodem-conformance.cpp); installed to bin/ with the CMake function
# sudodem_add_conformance_tests() (sdk/cmake/SudoDEMConformance.cmake).
add_executable(sudodem-conformance sudodem-conformance.cpp ConformanceHarness.cpp ContactProbe.cpp)
target_include_directories(sudodem-conformance PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sudodem-conformance PRIVATE sudodem_kernel_internal GTest::gtest sudodem_warnings)
set_target_properties(sudodem-conformance PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS sudodem-conformance RUNTIME DESTINATION bin)

# SudoDEM::convex-reference: reference answers for convex polytopes (distance, penetration,
# mass properties; ConvexReference.hpp) computed with CGAL, for the tests of shape plugins.
# CGAL (header-only, with GMP and MPFR) stays inside this shared library: its header is free
# of CGAL, so neither the kernel nor the tests that link it need CGAL.
find_package(CGAL 5.5 REQUIRED)
add_library(sudodem_convex_reference SHARED ConvexReference.cpp)
add_library(SudoDEM::convex-reference ALIAS sudodem_convex_reference)
set_target_properties(sudodem_convex_reference PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${SUDODEM_ABI_MAJOR} EXPORT_NAME convex-reference INSTALL_RPATH "$ORIGIN")
# One spelling in the tree and installed: #include "sudodem/testing/ConvexReference.hpp"
# (in the tree through a forwarding header in the build directory).
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/include/sudodem/testing/ConvexReference.hpp
  CONTENT "// Generated: forwards to the source tree's header.\n#include \"${CMAKE_CURRENT_SOURCE_DIR}/ConvexReference.hpp\"\n")
target_include_directories(sudodem_convex_reference
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(sudodem_convex_reference PUBLIC sudodem_core PRIVATE CGAL::CGAL sudodem_warnings)
# g++ 12 reports -Wnull-dereference after inlining CGAL's triangulation data structure
# (CGAL/Triangulation_ds_face_base_2.h), where the system-header exemption no longer applies.
# (A source property: it follows the warnings sudodem_warnings adds to the target.)
set_source_files_properties(ConvexReference.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
install(TARGETS sudodem_convex_reference EXPORT SudoDEMTargets LIBRARY DESTINATION lib)
install(FILES ConvexReference.hpp DESTINATION include/sudodem/testing)

# The checker's own tests: closed forms for cubes, tetrahedra, boxes.
include(GoogleTest)
add_executable(test_convex_reference tests/ConvexReferenceTest.cpp)
target_link_libraries(test_convex_reference PRIVATE SudoDEM::convex-reference GTest::gtest_main sudodem_warnings)
gtest_discover_tests(test_convex_reference TEST_PREFIX convex_reference. PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
