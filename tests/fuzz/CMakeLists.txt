# Mutation fuzzing of sudodem-run with the shipped scenes (fixed seed, a few hundred cases,
# under a minute): see fuzz_scenes.py.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_test(NAME fuzz_shipped_scenes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_scenes.py --run $<TARGET_FILE:sudodem-run>
    --scenes ${PROJECT_SOURCE_DIR}/scenes --work ${CMAKE_CURRENT_BINARY_DIR}/work --seed 1 --cases 300)
set_tests_properties(fuzz_shipped_scenes PROPERTIES LABELS fuzz TIMEOUT 300
  ENVIRONMENT "SUDODEM_PLUGIN_PATH=${SUDODEM_STAGED_PLUGIN_DIR}")
# The fuzzer must be able to fail: a program that exits 1 without a documented run error.
add_test(NAME fuzz_selftest_exit1
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_scenes.py --run false
    --scenes ${PROJECT_SOURCE_DIR}/scenes --work ${CMAKE_CURRENT_BINARY_DIR}/selftest --cases 3)
set_tests_properties(fuzz_selftest_exit1 PROPERTIES LABELS fuzz WILL_FAIL TRUE TIMEOUT 60)
