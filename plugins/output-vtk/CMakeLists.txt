# The VTKRecorder engine: VTK XML (.vtu/.pvd) output for ParaView, written by our own small
# writer (zlib for the compression, no VTK library).
find_package(ZLIB REQUIRED)
sudodem_plugin_objects(output-vtk SOURCES VTKRecorder.cpp VtuFile.cpp LIBRARIES ZLIB::ZLIB)
sudodem_add_plugin(output-vtk VERSION 1.0.0 SOURCES $<TARGET_OBJECTS:sudodem_output-vtk_objects> Plugin.cpp
  LIBRARIES ZLIB::ZLIB)

if(SUDODEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  # The tessellation of the SDK on the superquadric plugin's shape (compiled in, as the gjk
  # plugin's tests do) and on shapes defined in the test; the writer on a hand-made scene.
  add_executable(test_output_vtk tests/SurfaceMeshTest.cpp tests/VTKRecorderTest.cpp
    ${PROJECT_SOURCE_DIR}/plugins/superquadric/Superquadrics.cpp)
  target_include_directories(test_output_vtk PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/plugins/superquadric)
  target_link_libraries(test_output_vtk PRIVATE sudodem_output-vtk_objects GTest::gtest_main sudodem_core
    sudodem_warnings)
  gtest_discover_tests(test_output_vtk TEST_PREFIX output-vtk. PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
