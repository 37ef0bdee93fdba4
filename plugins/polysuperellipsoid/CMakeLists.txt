# Poly-superellipsoids: shape (closed-form support map, full inertia tensor), bounds,
# material, wall contacts, linear law.
set(POLYSUPERELLIPSOID_SOURCES
  Bo1_PolySuperellipsoid_Aabb.cpp Ig2_Wall_PolySuperellipsoid_PolySuperellipsoidGeom.cpp
  Ip2_PolySuperellipsoidMat_PolySuperellipsoidMat_PolySuperellipsoidPhys.cpp PolySuperellipsoid.cpp
  PolySuperellipsoidLaw.cpp)
# Particle contacts (common-normal search of the SDK).
list(APPEND POLYSUPERELLIPSOID_SOURCES Ig2_ConvexShape_ConvexShape_PolySuperellipsoidGeom.cpp
  Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom.cpp Ig2_Sphere_PolySuperellipsoid_PolySuperellipsoidGeom.cpp)
sudodem_plugin_objects(polysuperellipsoid SOURCES ${POLYSUPERELLIPSOID_SOURCES})
sudodem_add_plugin(polysuperellipsoid VERSION 1.0.0 SOURCES $<TARGET_OBJECTS:sudodem_polysuperellipsoid_objects> Plugin.cpp)

if(SUDODEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  # The plugin's objects are linked into the test itself: no module is loaded.
  add_executable(test_polysuperellipsoid tests/ShapeTest.cpp tests/ContactTest.cpp)
  target_sources(test_polysuperellipsoid PRIVATE tests/PairContactTest.cpp)
  target_include_directories(test_polysuperellipsoid PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_polysuperellipsoid PRIVATE sudodem_polysuperellipsoid_objects GTest::gtest_main sudodem_core sudodem_warnings)
  gtest_discover_tests(test_polysuperellipsoid TEST_PREFIX polysuperellipsoid. PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
