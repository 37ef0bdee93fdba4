# ParaView acceptance test (label slow: `make test-all`, which installs Debian's paraview and
# xvfb first; `make test` and CI leave it out): example 1's VTK series opened with pvpython's
# PVDReader, 500 bodies with their own superellipsoid shapes and orientations, a screenshot.
# Fails, never skips, without pvpython or Xvfb.
# The driver needs only the standard library; the same interpreter as tests/vtk.
set(SUDODEM_VTK_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with meshio for the VTK output test")
set(SUDODEM_PVPYTHON pvpython CACHE STRING "pvpython of Debian's paraview package (the ParaView acceptance test)")
add_test(NAME paraview_example1
  COMMAND ${SUDODEM_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_check.py --run $<TARGET_FILE:sudodem-run>
    --scene ${PROJECT_SOURCE_DIR}/scenes/example1-superellipsoids.json --work ${CMAKE_CURRENT_BINARY_DIR}/work
    --period 20000 --pvpython ${SUDODEM_PVPYTHON})
set_tests_properties(paraview_example1 PROPERTIES LABELS "slow;vtk" TIMEOUT 3600
  ENVIRONMENT "SUDODEM_PLUGIN_PATH=${SUDODEM_STAGED_PLUGIN_DIR}")
