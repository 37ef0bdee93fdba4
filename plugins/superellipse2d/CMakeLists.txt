# 2D superellipses and disks: shapes, bounds, planar contacts (the SDK's PlanarContact),
# material, linear law.
set(SUPERELLIPSE2D_SOURCES
  Bo1_Superellipse_Aabb.cpp ExtrudedOutline.cpp Ig2_Sphere_Superellipse_SuperellipseGeom.cpp
  Ig2_Superellipse_Superellipse_SuperellipseGeom.cpp Ig2_Wall_Superellipse_SuperellipseGeom.cpp
  Ip2_SuperellipseMat_SuperellipseMat_SuperellipsePhys.cpp Superellipse.cpp SuperellipseLaw.cpp)
sudodem_plugin_objects(superellipse2d SOURCES ${SUPERELLIPSE2D_SOURCES})
sudodem_add_plugin(superellipse2d VERSION 1.0.0 SOURCES $<TARGET_OBJECTS:sudodem_superellipse2d_objects> Plugin.cpp)

if(SUDODEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  # The plugin's objects are linked into the test itself: no module is loaded.
  add_executable(test_superellipse2d tests/ShapeTest.cpp tests/ContactTest.cpp tests/SurfaceMeshTest.cpp)
  target_include_directories(test_superellipse2d PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_superellipse2d PRIVATE sudodem_superellipse2d_objects GTest::gtest_main sudodem_core
    sudodem_warnings)
  gtest_discover_tests(test_superellipse2d TEST_PREFIX superellipse2d. PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
