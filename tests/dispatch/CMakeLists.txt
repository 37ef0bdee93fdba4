# Automatic functor choice with a third-party plugin on the path: the SDK's example
# hertz-mindlin (built for tests/compare into ${SUDODEM_FIXTURE_DIR}/compare/same) registers
# a second Ig2 for (Sphere, Sphere) and (Wall, Sphere). Only complete chains (Ig2 ->
# geometry -> law for the physics the materials produce) may compete, so a FrictMat scene
# keeps dem-basic's chain and a HertzMindlinMat scene gets the plugin's.
set(_run $<TARGET_FILE:sudodem-run>)
set(_hm ${SUDODEM_FIXTURE_DIR}/compare/same)

add_test(NAME dispatch_third_party_plugin_keeps_frictmat_scenes
  COMMAND ${CMAKE_COMMAND} -DRUN=${_run} -DEXPECT_RC=0
    "-DEXPECT=Ig2  \\(Sphere, Sphere\\) -> Ig2_Sphere_Sphere_ScGeom;Law  \\(ScGeom, FrictPhys\\) -> Law2_ScGeom_FrictPhys_CundallStrack"
    "-DARGS=--dispatch;--plugin-path;${_hm};${CMAKE_CURRENT_SOURCE_DIR}/spheres-frictmat-auto.json"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
add_test(NAME dispatch_third_party_plugin_example0_runs
  COMMAND ${CMAKE_COMMAND} -DRUN=${_run} -DEXPECT_RC=0 "-DEXPECT=OK"
    "-DARGS=--check;--plugin-path;${_hm};${PROJECT_SOURCE_DIR}/scenes/example0-freefall.json"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
add_test(NAME dispatch_third_party_chain_picked_for_its_material
  COMMAND ${CMAKE_COMMAND} -DRUN=${_run} -DEXPECT_RC=0
    "-DEXPECT=Ig2  \\(Sphere, Sphere\\) -> Ig2_Sphere_Sphere_HertzGeom;Ip2  \\(HertzMindlinMat 'solid', HertzMindlinMat 'solid'\\) -> Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys;Law  \\(HertzGeom, HertzMindlinPhys\\) -> Law2_HertzGeom_HertzMindlinPhys"
    "-DARGS=--dispatch;--plugin-path;${_hm};${CMAKE_CURRENT_SOURCE_DIR}/spheres-hertz-auto.json"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
set_tests_properties(dispatch_third_party_plugin_keeps_frictmat_scenes dispatch_third_party_plugin_example0_runs
  dispatch_third_party_chain_picked_for_its_material PROPERTIES LABELS dispatch TIMEOUT 60)
