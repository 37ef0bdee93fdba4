# SPDX-License-Identifier: GPL-3.0-or-later
# sudodem-run --timing: the report has its per-engine, per-functor and memory lines (one and
# two threads); the self-test runs without --timing and must fail. No time is asserted.
foreach(t 1 2)
  add_test(NAME timing_report_lines_${t}thread
    COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/bench/spheres-grid-10.json
            -DSTEPS=20 -DTHREADS=${t} -DARGS=--timing -DWORK=${CMAKE_CURRENT_BINARY_DIR}/out${t}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_timing_output.cmake)
  set_tests_properties(timing_report_lines_${t}thread PROPERTIES LABELS integration TIMEOUT 60)
endforeach()
add_test(NAME timing_report_lines_selftest
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/bench/spheres-grid-10.json
          -DSTEPS=20 -DTHREADS=1 -DARGS=-q -DWORK=${CMAKE_CURRENT_BINARY_DIR}/out-selftest
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_timing_output.cmake)
set_tests_properties(timing_report_lines_selftest PROPERTIES LABELS integration TIMEOUT 60 WILL_FAIL TRUE)
# The fused sphere step (no --timing) and the three functors run one by one (--timing) give
# identical final states: a pour (contacts start, slide, end) and the resting grid.
foreach(scene ${CMAKE_CURRENT_SOURCE_DIR}/pour-512.json ${PROJECT_SOURCE_DIR}/scenes/bench/spheres-grid-10.json)
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME timing_fused_step_identical_${name}
    COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${scene} -DSTEPS=1500
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fused-${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_timed_untimed.cmake)
  set_tests_properties(timing_fused_step_identical_${name} PROPERTIES LABELS integration TIMEOUT 120)
endforeach()
