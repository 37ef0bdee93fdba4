# The same scene gives bit-identical final states with 1 and 2 OpenMP threads.
add_test(NAME threads_spheres_grid_20_identical
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/bench/spheres-grid-20.json
          -DSTEPS=300 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/grid20 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_threads.cmake)
set_tests_properties(threads_spheres_grid_20_identical PROPERTIES LABELS threads)
