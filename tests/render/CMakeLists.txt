# sudodem-render (POV-Ray) and sudodem-plot (matplotlib) on a tiny state made by the first
# test (fixture render_state): pictures of the requested size that are not blank, from a
# checkpoint, a --dump-final file and a VTK step; a colour bar; the superellipsoid exponent
# mapping seen by POV-Ray itself; bad input. Not `unit`: they run POV-Ray and matplotlib
# (Release `make test` only, not the sanitizer build). Skipped (77) without povray or
# matplotlib. /usr/bin/python3: Debian's interpreter, which has python3-matplotlib.
set(SUDODEM_RENDER_PYTHON /usr/bin/python3 CACHE FILEPATH "Python that runs the render/plot tests")
set(_render_args --work ${CMAKE_CURRENT_BINARY_DIR}/work --run $<TARGET_FILE:sudodem-run>
  --render $<TARGET_FILE:sudodem-render> --plot ${CMAKE_BINARY_DIR}/bin/sudodem-plot)
foreach(case setup checkpoint dump vtk legend mapping bad_input plot)
  add_test(NAME render_${case}
    COMMAND ${SUDODEM_RENDER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_render.py ${case} ${_render_args})
  set_tests_properties(render_${case} PROPERTIES LABELS "integration;tools" TIMEOUT 60 SKIP_RETURN_CODE 77
    ENVIRONMENT "SUDODEM_PLUGIN_PATH=${SUDODEM_STAGED_PLUGIN_DIR}")
  if(case STREQUAL "setup")
    set_tests_properties(render_${case} PROPERTIES FIXTURES_SETUP render_state)
  else()
    set_tests_properties(render_${case} PROPERTIES FIXTURES_REQUIRED render_state)
  endif()
endforeach()
