# An out-of-tree SudoDEM-NG plugin: a Hertz-Mindlin contact law for spheres, built against
# an installed SudoDEM:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<SudoDEM prefix>
#   cmake --build build
#   <SudoDEM prefix>/bin/sudodem-run --plugin-path build scenes/hertz-impact.json
cmake_minimum_required(VERSION 3.25)
project(sudodem-hertz-mindlin VERSION 1.0.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(SudoDEM 0.1 REQUIRED)

# The component classes are header-only; Plugin.cpp registers them.
sudodem_add_plugin(hertz-mindlin VERSION 1.0.0 SOURCES Plugin.cpp)

# The warnings the SudoDEM tree builds its own plugins with.
option(HERTZ_MINDLIN_WARNINGS "Build with the SudoDEM tree's warning flags" ON)
if(HERTZ_MINDLIN_WARNINGS)
  target_compile_options(sudodem_plugin_hertz-mindlin PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
    -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
endif()

# The conformance tests the SDK gives every plugin (ctest in the build directory): schema,
# body-order symmetry, no force without overlap, no energy from a closed elastic cycle.
# Sphere and Wall come from the installed dem-basic plugin.
option(HERTZ_MINDLIN_TESTS "Add the SDK's conformance tests" ON)
if(HERTZ_MINDLIN_TESTS AND SudoDEM_CONFORMANCE_EXECUTABLE)
  enable_testing()
  sudodem_add_conformance_tests(sudodem_plugin_hertz-mindlin SAMPLES tests/conformance-samples.json)
endif()
