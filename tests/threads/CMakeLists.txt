# The same scene gives bit-identical final states with 1 and 2 OpenMP threads.
add_test(NAME threads_spheres_grid_20_identical
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/bench/spheres-grid-20.json
          -DSTEPS=300 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/grid20 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_threads.cmake)
set_tests_properties(threads_spheres_grid_20_identical PROPERTIES LABELS threads)

# Superellipsoids (seed example 1): identical final states with 1 and 2 threads; 1000 steps
# in the normal suite, the whole run to rest under label slow.
add_test(NAME threads_example1_superellipsoids_identical
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/example1-superellipsoids.json
          -DSTEPS=1000 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example1 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_threads.cmake)
set_tests_properties(threads_example1_superellipsoids_identical PROPERTIES LABELS threads)
add_test(NAME threads_example1_superellipsoids_identical_full
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/example1-superellipsoids.json
          -DSTEPS=120000 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example1-full -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_threads.cmake)
set_tests_properties(threads_example1_superellipsoids_identical_full PROPERTIES LABELS "slow;threads" TIMEOUT 7200)

# GJK particles (seed example 3) and the mixed scene: identical final states with 1 and 2
# threads over a short run; the cuboids' whole settling run under label slow.
foreach(name example3-polyhedra example3-cones example3-cylinders example3-cuboids mixed-cuboids-superellipsoids)
  add_test(NAME threads_${name}_identical
    COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/${name}.json
            -DSTEPS=600 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_threads.cmake)
  set_tests_properties(threads_${name}_identical PROPERTIES LABELS threads)
endforeach()
add_test(NAME threads_example3_cuboids_identical_full
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/example3-cuboids.json
          -DSTEPS=100000 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example3-cuboids-full -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_threads.cmake)
set_tests_properties(threads_example3_cuboids_identical_full PROPERTIES LABELS "slow;threads" TIMEOUT 7200)

# Bodies inserted while the scene runs (LayerInserter): three layers of spheres.
add_test(NAME threads_layer_deposition_identical
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/layer-deposition-spheres.json
          -DSTEPS=5600 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layer-deposition -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_threads.cmake)
set_tests_properties(threads_layer_deposition_identical PROPERTIES LABELS threads)

# Poly-superellipsoids deposited in layers (seed example 4): identical with 1 and 2 threads
# over the first two insertions (12 000 steps); the whole run (80 000 steps) under label slow.
add_test(NAME threads_example4_polysuperellipsoids_identical
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/example4-polysuperellipsoids.json
          -DSTEPS=12000 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example4 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_threads.cmake)
set_tests_properties(threads_example4_polysuperellipsoids_identical PROPERTIES LABELS threads)
add_test(NAME threads_example4_polysuperellipsoids_identical_full
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/example4-polysuperellipsoids.json
          -DSTEPS=80000 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example4-full -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_threads.cmake)
set_tests_properties(threads_example4_polysuperellipsoids_identical_full PROPERTIES LABELS "slow;threads" TIMEOUT 7200)

# Superellipses deposited in layers in a 2D scene (seed example 5): identical with 1 and 2
# threads over the first 1500 steps (15 insertions, the first layers landing); the whole run
# (about 17 000 steps) under label slow.
add_test(NAME threads_example5_superellipses_2d_identical
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/example5-superellipses-2d.json
          -DSTEPS=1500 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example5 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_threads.cmake)
set_tests_properties(threads_example5_superellipses_2d_identical PROPERTIES LABELS threads)
add_test(NAME threads_example5_superellipses_2d_identical_full
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/example5-superellipses-2d.json
          -DSTEPS=17100 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example5-full -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_threads.cmake)
set_tests_properties(threads_example5_superellipses_2d_identical_full PROPERTIES LABELS "slow;threads" TIMEOUT 7200)
