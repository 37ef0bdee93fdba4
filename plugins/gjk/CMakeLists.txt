# GJK particles: rounded convex cores (sphere, polyhedron, cone, cylinder, cuboid) and their bounds.
# The polyhedra's hulls come from CGAL (header-only, Debian libcgal-dev).
find_package(CGAL REQUIRED)

set(GJK_SHAPE_SOURCES
  Bo1_GJKParticle_Aabb.cpp ConvexHull.cpp GJKCone.cpp GJKCuboid.cpp GJKCylinder.cpp GJKPolyhedron.cpp
  GJKSphere.cpp VoronoiCell.cpp)
set(GJK_SOURCES ${GJK_SHAPE_SOURCES})
sudodem_add_plugin(gjk VERSION 1.0.0 SOURCES ${GJK_SOURCES} Plugin.cpp LIBRARIES CGAL::CGAL)

if(SUDODEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  # The plugin's sources are compiled into the test itself: no module is loaded.
  add_executable(test_gjk tests/ShapeTest.cpp tests/GjkCgalTest.cpp ${GJK_SOURCES})
  target_include_directories(test_gjk PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_gjk PRIVATE GTest::gtest_main sudodem_core sudodem_warnings CGAL::CGAL)
  target_link_libraries(test_gjk PRIVATE SudoDEM::convex-reference)
  gtest_discover_tests(test_gjk TEST_PREFIX gjk. PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
