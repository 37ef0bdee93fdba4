# VTK output read back by an independent reader (Debian's python3-meshio): values against
# the state, superellipsoid surfaces against their inside-outside function, a resumed series,
# sudodem-run --vtk and --progress. Skipped (77) where meshio is missing. /usr/bin/python3:
# the Debian interpreter that has python3-meshio (a pyenv one on PATH may not).
set(SUDODEM_VTK_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with meshio for the VTK output test")
add_test(NAME vtk_output_meshio
  COMMAND ${SUDODEM_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_vtk.py --run $<TARGET_FILE:sudodem-run>
    --scene ${CMAKE_CURRENT_SOURCE_DIR}/superellipsoids-on-wall.json --work ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(vtk_output_meshio PROPERTIES LABELS "integration;vtk" TIMEOUT 300 SKIP_RETURN_CODE 77
  ENVIRONMENT "SUDODEM_PLUGIN_PATH=${SUDODEM_STAGED_PLUGIN_DIR}")
