# cmake -DCOMPARE=<sudodem-compare> -DEXPECT_RC=<status> -DEXPECT_OUT=<regex> -DARGS=<a;b;...> -P check_compare.cmake
# cmake -DCOMPARE=<sudodem-compare> -DROUND_TRIP=ON -DWORK=<dir> -DSCENE=<scene> -P check_compare.cmake
# With -DDEEP_REF=<file>, first writes <file>: a JSON array nested 60 000 levels (never committed).
# With -DMAX_MB=<n>, also that the peak memory sudodem-compare reports for itself is below n MB.
#
# Runs sudodem-compare and checks its exit status and that its output matches a regex; the
# round trip writes a reference with --update, compares a run with it (status 0), then a
# run with other damping (status 1).
cmake_minimum_required(VERSION 3.25)
unset(ENV{SUDODEM_PLUGIN_PATH})

function(run_compare expect_rc expect_out)
  execute_process(COMMAND ${COMPARE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "sudodem-compare ${ARGN}\n--- status ${rc} ---\n${out}${err}")
  if(NOT rc EQUAL expect_rc)
    message(FATAL_ERROR "sudodem-compare exited with ${rc}, expected ${expect_rc}")
  endif()
  if(NOT "${out}${err}" MATCHES "${expect_out}")
    message(FATAL_ERROR "the output does not match '${expect_out}'")
  endif()
  if(DEFINED MAX_MB)
    if(NOT "${out}" MATCHES "peak memory: sudodem-compare ([0-9.]+) MB")
      message(FATAL_ERROR "sudodem-compare did not report its peak memory")
    endif()
    set(mb ${CMAKE_MATCH_1})
    if(mb GREATER_EQUAL MAX_MB)
      message(FATAL_ERROR "sudodem-compare used ${mb} MB, the limit is ${MAX_MB} MB")
    endif()
  endif()
endfunction()

if(ROUND_TRIP)
  file(REMOVE_RECURSE ${WORK})
  file(MAKE_DIRECTORY ${WORK})
  set(ref ${WORK}/reference.json)
  run_compare(0 "wrote the regression reference" --update ${ref} --scene ${SCENE} --steps 3000 --observe-every 100)
  file(READ ${ref} doc)
  foreach(key user host date command)
    string(JSON v ERROR_VARIABLE e GET "${doc}" generated ${key})
    if(e OR v STREQUAL "")
      message(FATAL_ERROR "the reference does not record generated.${key}")
    endif()
  endforeach()
  string(JSON sha ERROR_VARIABLE e GET "${doc}" generated plugins 0 sha256)
  if(e OR NOT sha MATCHES "^[0-9a-f]+$")
    message(FATAL_ERROR "the reference does not record the plugins' SHA-256")
  endif()
  string(JSON label GET "${doc}" label)
  if(NOT label MATCHES "not ground truth")
    message(FATAL_ERROR "the reference is not labelled as a regression reference")
  endif()
  run_compare(0 "no difference beyond tolerance" --reference ${ref} --scene ${SCENE})
  # Another damping must be found (the sphere falls through air with damping 0.1).
  run_compare(1 "vel [^\n]*DIFFERENT" --reference ${ref} --scene ${SCENE} --set /engines/3/damping=0.11)
  return()
endif()

if(DEFINED DEEP_REF)
  string(REPEAT "[" 60000 open)
  string(REPEAT "]" 60000 close)
  file(WRITE ${DEEP_REF} "${open}${close}\n")
endif()
run_compare(${EXPECT_RC} "${EXPECT_OUT}" ${ARGS})
