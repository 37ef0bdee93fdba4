# SPDX-License-Identifier: GPL-3.0-or-later
#
# Precompiled headers (option SUDODEM_PCH, ON by default): parsing Eigen and nlohmann/json took
# ~3.5 s of every translation unit of a Release build (a file including only sudodem/Component.hpp
# cost 3.6 s, the same with the headers precompiled 1.3 s) and gtest another ~1.5 s of every test
# file. Each header set is compiled once per build, in a small host target, and every other target
# reuses it (REUSE_FROM): one .gch per target would cost ~7 s per target, more than it saves for
# the plugins' and fixtures' one-file targets.
#
# Only third-party and standard headers are precompiled, never the SDK's: a missing
# #include "sudodem/..." still fails to compile, editing an SDK header does not rebuild the PCH,
# and the SDK's macros read at include time (SUDODEM_BUILD_KEY, SUDODEM_PLUGIN_ABI_*) stay per
# target.
#
# gcc uses a .gch only when the flags that define macros or change code generation match the ones
# it was built with: -fPIC (libraries) against -fPIE (executables), -Wpedantic, -pthread and
# GTEST_HAS_PTHREAD (gtest). Hence three hosts, and a target gets a PCH only when it links
# sudodem_warnings and the SudoDEM core like the hosts do. A mismatch is never silent: CMake adds
# -Winvalid-pch, an error under SUDODEM_WERROR.
#
# ccache: reusing a PCH needs `sloppiness = pch_defines,time_macros` in ccache.conf (without it
# ccache compiles every file uncached); -fpch-preprocess is added when the launcher is ccache.
# clang-based tools (clang-tidy) cannot read gcc's .gch: configure their build with
# -DSUDODEM_PCH=OFF (docs/building.md).

option(SUDODEM_PCH "Precompile the heavy third-party headers (Eigen, nlohmann/json, gtest)" ON)

set(SUDODEM_PCH_HEADERS <algorithm> <array> <cmath> <cstdint> <functional> <map> <memory> <optional> <string>
  <string_view> <unordered_map> <utility> <variant> <vector> <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp>)
set(SUDODEM_PCH_TEST_HEADERS ${SUDODEM_PCH_HEADERS} <gtest/gtest.h>)

# Does target `t` (an in-tree target) link `what`, directly or through in-tree targets?
function(_sudodem_pch_links t what out)
  set(seen "")
  set(todo ${t})
  set(found FALSE)
  while(todo)
    list(POP_FRONT todo cur)
    if(cur IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${cur})
    if(NOT TARGET ${cur})
      continue()
    endif()
    get_target_property(aliased ${cur} ALIASED_TARGET)
    if(aliased)
      set(cur ${aliased})
    endif()
    get_target_property(imported ${cur} IMPORTED)
    if(imported)
      continue()
    endif()
    get_target_property(type ${cur} TYPE)
    set(libs "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(direct ${cur} LINK_LIBRARIES)
      if(direct)
        list(APPEND libs ${direct})
      endif()
    endif()
    get_target_property(iface ${cur} INTERFACE_LINK_LIBRARIES)
    if(iface)
      list(APPEND libs ${iface})
    endif()
    foreach(l IN LISTS libs)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" l "${l}")
      if(l IN_LIST what)
        set(found TRUE)
        break()
      endif()
      list(APPEND todo ${l})
    endforeach()
    if(found)
      break()
    endif()
  endwhile()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

function(_sudodem_pch_host name pic)
  set(src ${CMAKE_BINARY_DIR}/sudodem_pch/${name}.cpp)
  file(CONFIGURE OUTPUT ${src} CONTENT "// Generated: the host of a precompiled header (cmake/SudoDEMPch.cmake).\n")
  add_library(${name} OBJECT ${src})
  set_target_properties(${name} PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  if(pic)
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    # What CMake passes to an executable's sources under CMAKE_POSITION_INDEPENDENT_CODE.
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE OFF)
    target_compile_options(${name} PRIVATE ${CMAKE_CXX_COMPILE_OPTIONS_PIE})
  endif()
  # What sudodem_core passes on to its users (linking it would make a cycle: the core uses the PCH).
  target_link_libraries(${name} PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
    sudodem_warnings ${ARGN})
  target_compile_definitions(${name} PRIVATE $<TARGET_PROPERTY:sudodem_core,INTERFACE_COMPILE_DEFINITIONS>)
endfunction()

# Gives every eligible C++ target of the tree under `dir` one of the shared PCHs.
function(sudodem_apply_pch dir)
  if(NOT SUDODEM_PCH)
    return()
  endif()
  if(NOT TARGET sudodem_pch_pic)
    _sudodem_pch_host(sudodem_pch_pic ON)
    target_precompile_headers(sudodem_pch_pic PRIVATE ${SUDODEM_PCH_HEADERS})
    # Not CLI11, though it costs 7 s of each tool's main file: its .gch took 4 s more to load in
    # every file of the tools (sudodem-run.cpp 30.2 -> 25.1 s, ComponentDocs.cpp 8.5 -> 11.3 s).
    _sudodem_pch_host(sudodem_pch_pie OFF)
    target_precompile_headers(sudodem_pch_pie PRIVATE ${SUDODEM_PCH_HEADERS})
    if(TARGET GTest::gtest)
      _sudodem_pch_host(sudodem_pch_test OFF GTest::gtest)
      target_precompile_headers(sudodem_pch_test PRIVATE ${SUDODEM_PCH_TEST_HEADERS})
    endif()
  endif()
  set(extra "")
  if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
    set(extra -fpch-preprocess)
    foreach(h sudodem_pch_pic sudodem_pch_pie sudodem_pch_test)
      if(TARGET ${h})
        target_compile_options(${h} PRIVATE ${extra})
      endif()
    endforeach()
  endif()
  set(dirs ${dir})
  while(dirs)
    list(POP_FRONT dirs d)
    get_property(subdirs DIRECTORY ${d} PROPERTY SUBDIRECTORIES)
    list(APPEND dirs ${subdirs})
    get_property(targets DIRECTORY ${d} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t IN LISTS targets)
      if(t MATCHES "^sudodem_pch_")
        continue()
      endif()
      get_target_property(type ${t} TYPE)
      if(NOT type MATCHES "^(EXECUTABLE|SHARED_LIBRARY|MODULE_LIBRARY|STATIC_LIBRARY|OBJECT_LIBRARY)$")
        continue()
      endif()
      get_target_property(skip ${t} SUDODEM_NO_PCH)
      if(skip)
        continue()
      endif()
      get_target_property(direct ${t} LINK_LIBRARIES)
      if(NOT direct)
        continue()
      endif()
      # The warnings change predefined macros (-Wpedantic): only targets that use them match.
      if(NOT "sudodem_warnings" IN_LIST direct)
        continue()
      endif()
      if(t STREQUAL "sudodem_core")
        set(core TRUE)
      else()
        _sudodem_pch_links(${t} "sudodem_core;SudoDEM::core" core)
      endif()
      if(NOT core)
        continue()
      endif()
      _sudodem_pch_links(${t} "GTest::gtest;GTest::gtest_main;GTest::GTest;GTest::Main" gtest)
      if(type STREQUAL "EXECUTABLE" OR NOT gtest)
        target_compile_options(${t} PRIVATE ${extra})
      endif()
      if(type STREQUAL "EXECUTABLE")
        if(gtest)
          if(TARGET sudodem_pch_test)
            target_precompile_headers(${t} REUSE_FROM sudodem_pch_test)
          endif()
        else()
          target_precompile_headers(${t} REUSE_FROM sudodem_pch_pie)
        endif()
      elseif(NOT gtest)
        target_precompile_headers(${t} REUSE_FROM sudodem_pch_pic)
      endif()
    endforeach()
  endwhile()
endfunction()
