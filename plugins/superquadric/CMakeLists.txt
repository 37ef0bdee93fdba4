# Superellipsoids: shape, material, bounds, contact geometry (common-normal search), law.
set(SUPERQUADRIC_SOURCES
  Bo1_Superquadrics_Aabb.cpp Ig2_Sphere_Superquadrics_SuperquadricsGeom.cpp
  Ig2_Superquadrics_Superquadrics_SuperquadricsGeom.cpp Ig2_Wall_Superquadrics_SuperquadricsGeom.cpp
  Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys.cpp Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw.cpp
  SuperquadricBody.cpp SuperquadricsLaw.cpp
  Superquadrics.cpp)
sudodem_plugin_objects(superquadric SOURCES ${SUPERQUADRIC_SOURCES})
sudodem_add_plugin(superquadric VERSION 1.0.0 SOURCES $<TARGET_OBJECTS:sudodem_superquadric_objects> Plugin.cpp)

if(SUDODEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  # The plugin's objects are linked into the test itself: no module is loaded.
  add_executable(test_superquadric tests/SuperquadricTest.cpp tests/ContactTest.cpp tests/GjkSafetyTest.cpp)
  target_include_directories(test_superquadric PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_superquadric PRIVATE sudodem_superquadric_objects GTest::gtest_main sudodem_core sudodem_warnings)
  gtest_discover_tests(test_superquadric TEST_PREFIX superquadric. PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
