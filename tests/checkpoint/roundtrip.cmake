# Write a checkpoint, resume it for zero steps and write it again: the two files must be
# identical byte for byte (the state survives a read and a write unchanged). Then a
# truncated copy and a file that is not a checkpoint must be refused with exit status 2
# and a message naming the file and the problem.
#   RUN SCENE AT WORK
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${SCENE} doc)
string(JSON n LENGTH "${doc}" engines)
string(JSON doc SET "${doc}" engines ${n}
  "{\"type\": \"ActionRunner\", \"iterPeriod\": ${AT}, \"actions\": [{\"type\": \"Checkpoint\", \"file\": \"first.sdck\"}]}")
file(WRITE ${WORK}/scene.json "${doc}")
math(EXPR steps "${AT} + 1")
execute_process(COMMAND ${RUN} -q ${WORK}/scene.json --iterations ${steps} --out ${WORK}/out
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${RUN} -q --resume ${WORK}/out/first.sdck --iterations 0 --out ${WORK}/out
                        --checkpoint-final ${WORK}/second.sdck
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "resume failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/out/first.sdck ${WORK}/second.sdck RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "a checkpoint read and written again differs from the original (${WORK}/out/first.sdck vs second.sdck)")
endif()
file(SIZE ${WORK}/second.sdck size)
message(STATUS "round trip: identical checkpoints (${size} bytes)")

function(expect_refused file pattern)
  execute_process(COMMAND ${RUN} -q --resume ${file} --out ${WORK}/refused RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "--resume ${file}: exit status ${rc}, expected 2: ${err}")
  endif()
  if(NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "--resume ${file}: the message does not match '${pattern}': ${err}")
  endif()
  string(FIND "${err}" "${file}" at)
  if(at LESS 0)
    message(FATAL_ERROR "--resume ${file}: the message does not name the file: ${err}")
  endif()
endfunction()

math(EXPR cut "${size} / 2")
execute_process(COMMAND head -c ${cut} ${WORK}/second.sdck OUTPUT_FILE ${WORK}/truncated.sdck)
expect_refused(${WORK}/truncated.sdck "checkpoint is truncated")
execute_process(COMMAND head -c 20 ${WORK}/second.sdck OUTPUT_FILE ${WORK}/header-only.sdck)
expect_refused(${WORK}/header-only.sdck "truncated")
expect_refused(${WORK}/scene.json "not a SudoDEM-NG checkpoint")
expect_refused(${WORK}/missing.sdck "no such checkpoint file")
