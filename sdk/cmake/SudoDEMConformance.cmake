# sudodem_add_conformance_tests(<plugin target or .so file> [NAME name] [SAMPLES file.json]
#                               [PLUGIN_PATH dir...] [LABELS label...])
# Adds the ctest conformance_<name>: sudodem-conformance (GoogleTest) on the plugin, for
# every type it registers (doc strings, valid defaults, schema round trip) and every Ig2
# (body-order symmetry, no force without overlap, no energy gained in a closed elastic
# cycle with each law that takes its geometry). SAMPLES gives required or better sample
# parameters per type: {"samples": {"Sphere": {"radius": 0.01}}}. PLUGIN_PATH adds
# directories for the plugins it builds on (the kernel's own plugin directory is always
# searched after them). In the SudoDEM tree the staged sudodem-conformance is used; out of
# tree, the one installed with the SudoDEM package (SudoDEM_CONFORMANCE_EXECUTABLE).

function(sudodem_add_conformance_tests plugin)
  cmake_parse_arguments(ARG "" "NAME;SAMPLES" "PLUGIN_PATH;LABELS" ${ARGN})
  if(TARGET ${plugin})
    set(file $<TARGET_FILE:${plugin}>)
    set(default_name ${plugin})
    string(REGEX REPLACE "^sudodem_plugin_" "" default_name "${default_name}")
  else()
    set(file ${plugin})
    get_filename_component(default_name ${plugin} NAME_WE)
    string(REGEX REPLACE "^libsudodem_" "" default_name "${default_name}")
  endif()
  if(NOT ARG_NAME)
    set(ARG_NAME ${default_name})
  endif()
  if(TARGET sudodem-conformance)
    set(exe $<TARGET_FILE:sudodem-conformance>)
  elseif(SudoDEM_CONFORMANCE_EXECUTABLE)
    set(exe ${SudoDEM_CONFORMANCE_EXECUTABLE})
  else()
    message(FATAL_ERROR "sudodem_add_conformance_tests: no sudodem-conformance (this SudoDEM was built without tests)")
  endif()
  set(args --plugin ${file})
  if(ARG_SAMPLES)
    get_filename_component(samples ${ARG_SAMPLES} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND args --samples ${samples})
  endif()
  foreach(dir IN LISTS ARG_PLUGIN_PATH)
    list(APPEND args --plugin-path ${dir})
  endforeach()
  add_test(NAME conformance_${ARG_NAME} COMMAND ${exe} ${args})
  if(NOT ARG_LABELS)
    set(ARG_LABELS conformance)
  endif()
  # Only the given directories and the kernel's own: nothing from the environment.
  set_tests_properties(conformance_${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 120
    ENVIRONMENT SUDODEM_PLUGIN_PATH=)
endfunction()
