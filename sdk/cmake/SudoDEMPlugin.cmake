# sudodem_add_plugin(<name> VERSION x.y.z SOURCES ... [LIBRARIES ...] [DESCRIPTION ...]
#                    [OUTPUT_DIRECTORY dir])
# Builds the module libsudodem_<name>.so and stamps the plugin's name, version and VCS id
# into its manifest (see sudodem/Plugin.hpp).
#
# In the SudoDEM source tree the plugin goes to the staged plugin directory
# (SUDODEM_PLUGIN_OUTPUT_DIRECTORY) and the VCS id is the tree's. Out of tree (after
# find_package(SudoDEM)) it goes to the current build directory, the VCS id is
# `git describe` of the plugin's own source directory ("unknown" outside a git work
# tree), and `cmake --install` puts it into <prefix>/lib/sudodem/plugins.
# A project may set SUDODEM_VCS_ID or SUDODEM_PLUGIN_INSTALL_DIR itself before the call.

if(NOT DEFINED SUDODEM_PLUGIN_INSTALL_DIR AND TARGET SudoDEM::core AND NOT TARGET sudodem_core)
  set(SUDODEM_PLUGIN_INSTALL_DIR lib/sudodem/plugins)
endif()

# git describe of a source directory, or "unknown".
function(_sudodem_vcs_id dir out)
  set(id "unknown")
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
      WORKING_DIRECTORY ${dir}
      OUTPUT_VARIABLE vcs OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
    if(rc EQUAL 0 AND vcs)
      set(id "${vcs}")
    endif()
  endif()
  set(${out} "${id}" PARENT_SCOPE)
endfunction()

function(sudodem_add_plugin name)
  cmake_parse_arguments(ARG "" "VERSION;DESCRIPTION;OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_VERSION)
    message(FATAL_ERROR "sudodem_add_plugin(${name}): VERSION x.y.z is required")
  endif()
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "sudodem_add_plugin(${name}): SOURCES is required")
  endif()
  set(target sudodem_plugin_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  # The SDK headers are C++20; standard C++ as the kernel is built (no GNU extensions).
  set_target_properties(${target} PROPERTIES OUTPUT_NAME sudodem_${name} PREFIX lib
    CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  elseif(DEFINED SUDODEM_PLUGIN_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SUDODEM_PLUGIN_OUTPUT_DIRECTORY})
  elseif(NOT CMAKE_LIBRARY_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  if(DEFINED SUDODEM_VCS_ID)
    set(vcs_id "${SUDODEM_VCS_ID}")
  else()
    _sudodem_vcs_id(${CMAKE_CURRENT_SOURCE_DIR} vcs_id)
  endif()
  target_compile_definitions(${target} PRIVATE
    SUDODEM_PLUGIN_NAME="${name}" SUDODEM_PLUGIN_VERSION="${ARG_VERSION}"
    SUDODEM_PLUGIN_VCS_ID="${vcs_id}")
  if(TARGET SudoDEM::core)
    target_link_libraries(${target} PRIVATE SudoDEM::core ${ARG_LIBRARIES})
  else()
    target_link_libraries(${target} PRIVATE sudodem_core ${ARG_LIBRARIES})
  endif()
  # sudodem/Plugin.hpp uses Boost.DLL (header-only).
  if(TARGET Boost::headers)
    target_link_libraries(${target} PRIVATE Boost::headers)
  endif()
  if(TARGET sudodem_warnings)
    target_link_libraries(${target} PRIVATE sudodem_warnings)
  endif()
  if(DEFINED SUDODEM_PLUGIN_COMPILE_OPTIONS)
    target_compile_options(${target} PRIVATE ${SUDODEM_PLUGIN_COMPILE_OPTIONS})
  endif()
  if(DEFINED SUDODEM_PLUGIN_INSTALL_DIR)
    # Installed next to the kernel library's lib/: find it without LD_LIBRARY_PATH.
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${target} LIBRARY DESTINATION ${SUDODEM_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
