# A checkpoint of 201 898 spheres with their contacts: written after 2 steps, read back and
# written again byte-identically; the log lines give sizes and times.
#   RUN SCENE WORK
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${RUN} ${SCENE} --iterations 2 --out ${WORK}/out --checkpoint-final ${WORK}/a.sdck
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run failed (${rc}): ${err}")
endif()
message(STATUS "${err}")
execute_process(COMMAND ${RUN} --resume ${WORK}/a.sdck --iterations 0 --out ${WORK}/out --checkpoint-final ${WORK}/b.sdck
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "resume failed (${rc}): ${err}")
endif()
message(STATUS "${err}")
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/a.sdck ${WORK}/b.sdck RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "the checkpoint read and written again differs")
endif()
