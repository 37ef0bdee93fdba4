# The SDK as a third party sees it: install the project into a temporary prefix, build the
# out-of-tree example plugin sdk/examples/hertz-mindlin against the installed package,
# run its scene with the installed sudodem-run and check the physics against Hertz's
# closed form; then check that the installed kernel refuses the same plugin built for
# another plugin ABI major. Everything lives under <build>/tests/sdk_consumer/work.
set(_example ${PROJECT_SOURCE_DIR}/sdk/examples/hertz-mindlin)
if(NOT EXISTS ${_example}/CMakeLists.txt)
  return()
endif()
add_test(NAME sdk_consumer_hertz_mindlin
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DEXAMPLE_DIR=${_example}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sdk_consumer.cmake)
set_tests_properties(sdk_consumer_hertz_mindlin PROPERTIES LABELS sdk TIMEOUT 900)
