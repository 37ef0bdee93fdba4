# SPDX-License-Identifier: GPL-3.0-or-later
# Runs SCENE for STEPS steps on one thread with and without --timing and requires identical
# --dump-final files: without --timing the sphere contacts of Law2_ScGeom_FrictPhys_CundallStrack
# take the fused step (Ig2_Sphere_Sphere_ScGeom::fuse), with it each functor runs on its own.
file(REMOVE_RECURSE ${WORK})
foreach(mode plain timed)
  set(extra -q)
  if(mode STREQUAL timed)
    set(extra --timing)
  endif()
  execute_process(COMMAND ${RUN} ${extra} ${SCENE} --iterations ${STEPS} --threads 1 --fixed-threads --out ${WORK}/out-${mode}
                          --dump-final ${WORK}/final-${mode}.txt
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run (${mode}) failed (${rc}): ${err}")
  endif()
endforeach()
file(SIZE ${WORK}/final-plain.txt size)
if(size EQUAL 0)
  message(FATAL_ERROR "empty final state")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/final-plain.txt ${WORK}/final-timed.txt
                RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "final states differ with and without --timing (${WORK}/final-plain.txt vs final-timed.txt)")
endif()
message(STATUS "with and without --timing: identical final states (${size} bytes)")
