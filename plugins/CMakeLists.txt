# One folder = one plugin = one shared library.

# sudodem_plugin_objects(<name> SOURCES ... [LIBRARIES ...]): a plugin's sources (all but
# Plugin.cpp, the registration) compiled once, into target sudodem_<name>_objects, which both
# the plugin library (SOURCES $<TARGET_OBJECTS:sudodem_<name>_objects>) and the plugin's
# unit test (target_link_libraries) use: the tests used to compile every plugin source a
# second time, minutes of CI for the CGAL-heavy ones.
function(sudodem_plugin_objects name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target sudodem_${name}_objects)
  add_library(${target} OBJECT ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON
    CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC sudodem_core ${ARG_LIBRARIES} PRIVATE sudodem_warnings)
  if(TARGET Boost::headers)
    target_link_libraries(${target} PUBLIC Boost::headers)
  endif()
endfunction()

foreach(plugin dem-basic collider-sap recorder generators superquadric triaxial gjk polysuperellipsoid
    superellipse2d output-vtk)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${plugin}/CMakeLists.txt)
    add_subdirectory(${plugin})
    list(APPEND _sudodem_plugin_targets sudodem_plugin_${plugin})
  endif()
endforeach()

# What running a scene needs and nothing more: `make run` builds this target, so that a
# first run on a new machine does not wait for the test suite to compile.
add_custom_target(sudodem-runtime)
add_dependencies(sudodem-runtime sudodem-run ${_sudodem_plugin_targets})
