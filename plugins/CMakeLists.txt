# One folder = one plugin = one shared library.
foreach(plugin dem-basic collider-sap recorder generators superquadric triaxial gjk polysuperellipsoid)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${plugin}/CMakeLists.txt)
    add_subdirectory(${plugin})
    list(APPEND _sudodem_plugin_targets sudodem_plugin_${plugin})
  endif()
endforeach()

# What running a scene needs and nothing more: `make run` builds this target, so that a
# first run on a new machine does not wait for the test suite to compile.
add_custom_target(sudodem-runtime)
add_dependencies(sudodem-runtime sudodem-run ${_sudodem_plugin_targets})
