cmake_minimum_required(VERSION 3.25)
project(SudoDEM VERSION 0.1.0 LANGUAGES CXX)

# The plugin ABI (bump the major on any incompatible change of sdk/include) is defined once,
# in sdk/include/sudodem/Abi.hpp; CMake reads it from there (the SOVERSION of the core
# library and the installed package), so the two can never disagree.
foreach(_part MAJOR MINOR)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/sdk/include/sudodem/Abi.hpp _line
       REGEX "^#define[ \t]+SUDODEM_ABI_${_part}[ \t]+[0-9]+")
  if(NOT _line MATCHES "^#define[ \t]+SUDODEM_ABI_${_part}[ \t]+([0-9]+)")
    message(FATAL_ERROR "sdk/include/sudodem/Abi.hpp: no line '#define SUDODEM_ABI_${_part} <n>'")
  endif()
  set(SUDODEM_ABI_${_part} ${CMAKE_MATCH_1})
endforeach()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SUDODEM_WERROR "Treat warnings as errors" OFF)
option(SUDODEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SUDODEM_BUILD_TESTS "Build the test suite" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake ${CMAKE_CURRENT_SOURCE_DIR}/sdk/cmake)
include(SudoDEMWarnings)
include(SudoDEMVersion)

# sqrt and friends need not set errno: lets the compiler use the instruction inline.
add_compile_options(-fno-math-errno)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

# Staged tree: everything runs from build/ without installing.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(SUDODEM_PLUGIN_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/sudodem/plugins)
set(SUDODEM_PLUGIN_INSTALL_DIR lib/sudodem/plugins)

include(SudoDEMPlugin)
include(SudoDEMConformance)

if(SUDODEM_BUILD_TESTS)
  # Before the plugins: their folders register unit tests too.
  enable_testing()
  find_package(GTest REQUIRED)
endif()
add_subdirectory(kernel)
add_subdirectory(plugins)
# The installed SDK: headers, SudoDEM::core and the CMake package (find_package(SudoDEM)).
add_subdirectory(sdk)
if(SUDODEM_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# After every target exists: the shared precompiled headers (cmake/SudoDEMPch.cmake).
include(SudoDEMPch)
sudodem_apply_pch(${CMAKE_CURRENT_SOURCE_DIR})
