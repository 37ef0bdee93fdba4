# Every scene of scenes/ through both validators: the loader (sudodem-run --check) and the
# JSON Schema of sudodem-run --schema (python3-jsonschema); negative/ holds scenes both
# must refuse.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(SCENES_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/check_scenes.py)
set(SCENES_NEGATIVE ${CMAKE_CURRENT_SOURCE_DIR}/negative)

function(sudodem_scene_schema_test name)
  add_test(NAME ${name}
    COMMAND ${Python3_EXECUTABLE} ${SCENES_SCRIPT} --run $<TARGET_FILE:sudodem-run>
      --work ${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT 600
    ENVIRONMENT "SUDODEM_PLUGIN_PATH=${SUDODEM_STAGED_PLUGIN_DIR}")
endfunction()

sudodem_scene_schema_test(scene_schemas_every_scene --good ${PROJECT_SOURCE_DIR}/scenes --bad ${SCENES_NEGATIVE})
# The check must be able to fail both ways: refused scenes taken as good ones, and a good
# scene taken as one to refuse.
sudodem_scene_schema_test(scene_schemas_selftest_bad_as_good --good ${SCENES_NEGATIVE})
sudodem_scene_schema_test(scene_schemas_selftest_good_as_bad --bad ${PROJECT_SOURCE_DIR}/scenes/example0-freefall.json)
set_tests_properties(scene_schemas_selftest_bad_as_good scene_schemas_selftest_good_as_bad PROPERTIES WILL_FAIL TRUE)
