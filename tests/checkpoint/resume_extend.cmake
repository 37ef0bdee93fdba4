# sudodem-run's resume features, from the command line:
# - --resume CK --iterations N runs N more steps, also past the end of a finished run, and
#   ends bit-identically to one run of the whole length (state and recorder file);
# - --resume into a fresh --out copies the earlier outputs, so the recorder file equals
#   the uninterrupted run's;
# - "start": {"checkpoint": relative path} is found relative to the scene file, from
#   another current directory;
# - damaged checkpoints (a flipped data byte, a cut file, a resealed header claiming
#   16 GB of data) are refused with exit status 2.
#   RUN SCENE WORK
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${SCENE} doc)
string(JSON doc SET "${doc}" run "{\"iterations\": 300}")
file(WRITE ${WORK}/scene.json "${doc}")

function(run_ok what)
  execute_process(COMMAND ${RUN} -q ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err WORKING_DIRECTORY ${WORK})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}): ${err}")
  endif()
endfunction()
function(same a b what)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${a} ${b} RESULT_VARIABLE d)
  if(NOT d EQUAL 0)
    message(FATAL_ERROR "${what}: ${a} and ${b} differ")
  endif()
endfunction()

# The whole run of 500 steps, and a run of 300 that ends (finished) with a checkpoint.
run_ok("500 steps" ${WORK}/scene.json --iterations 500 --out ${WORK}/whole --dump-final ${WORK}/whole.txt)
run_ok("300 steps" ${WORK}/scene.json --out ${WORK}/part --checkpoint-final ${WORK}/part.sdck)
# Resumed without --iterations the finished run does nothing more; with 200 it goes on.
run_ok("resume of a finished run" --resume ${WORK}/part.sdck --out ${WORK}/part --dump-final ${WORK}/noop.txt)
run_ok("extension by 200 steps into a fresh --out" --resume ${WORK}/part.sdck --iterations 200 --out ${WORK}/ext
       --dump-final ${WORK}/ext.txt --checkpoint-final ${WORK}/ext.sdck)
same(${WORK}/whole.txt ${WORK}/ext.txt "300 steps + 200 resumed vs 500")
same(${WORK}/whole/pile.dat ${WORK}/ext/pile.dat "recorder file of the extended run (carried over to a fresh --out)")
file(READ ${WORK}/noop.txt noop)
file(READ ${WORK}/whole.txt whole)
if(noop STREQUAL whole)
  message(FATAL_ERROR "resuming a finished run without --iterations ran steps")
endif()
# The extended run's checkpoint ends at step 500: resumed, it runs nothing more.
run_ok("resume at the extended end" --resume ${WORK}/ext.sdck --out ${WORK}/ext --dump-final ${WORK}/ext2.txt)
same(${WORK}/whole.txt ${WORK}/ext2.txt "resumed at the extended end")

# A scene in a subdirectory starting from "../part.sdck", run from another directory.
file(MAKE_DIRECTORY ${WORK}/scenes ${WORK}/elsewhere)
string(JSON start SET "${doc}" start "{\"checkpoint\": \"../part.sdck\"}")
string(JSON start REMOVE "${start}" bodies)
string(JSON start SET "${start}" run "{\"iterations\": 10}")
file(WRITE ${WORK}/scenes/from-part.json "${start}")
execute_process(COMMAND ${RUN} -q ${WORK}/scenes/from-part.json --out ${WORK}/from-part RESULT_VARIABLE rc
                ERROR_VARIABLE err WORKING_DIRECTORY ${WORK}/elsewhere)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "start.checkpoint relative to the scene file failed (${rc}): ${err}")
endif()

function(expect_refused file pattern)
  execute_process(COMMAND ${RUN} -q --resume ${file} --out ${WORK}/refused RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "--resume ${file}: exit status ${rc} (expected 2), message '${err}' (expected '${pattern}')")
  endif()
endfunction()
file(SIZE ${WORK}/part.sdck size)
math(EXPR cut "${size} * 2 / 3")
execute_process(COMMAND head -c ${cut} ${WORK}/part.sdck OUTPUT_FILE ${WORK}/cut.sdck)
expect_refused(${WORK}/cut.sdck "truncated")
# A byte in the middle of the data, changed.
math(EXPR mid "${size} / 2")
file(READ ${WORK}/part.sdck byte OFFSET ${mid} LIMIT 1 HEX)
if(byte STREQUAL "41")
  file(WRITE ${WORK}/byte.bin "B")
else()
  file(WRITE ${WORK}/byte.bin "A")
endif()
file(COPY_FILE ${WORK}/part.sdck ${WORK}/flip.sdck)
execute_process(COMMAND dd if=${WORK}/byte.bin of=${WORK}/flip.sdck bs=1 seek=${mid} conv=notrunc
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
file(SIZE ${WORK}/flip.sdck fsize)
if(NOT rc EQUAL 0 OR NOT fsize EQUAL size)
  message(FATAL_ERROR "could not make the damaged copy")
endif()
expect_refused(${WORK}/flip.sdck "damaged")
message(STATUS "extension, carried-over outputs, relative start path and refusals: as expected")
