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

# The gjk plugin's Ip2 functor is typed on the SDK's LinearContactMat and its cross-family Ig2
# on ConvexShape: with every functor left to the dispatcher, superellipsoid scenes keep the
# superquadric plugin's chains (nearer), two GJK particles get the GJK-GJK functor (nearer than
# the cross-family one), and mixed pairs the cross-family functor and the gjk Ip2.
add_test(NAME dispatch_gjk_plugin_keeps_superquadric_chains
  COMMAND ${CMAKE_COMMAND} -DRUN=${_run} -DEXPECT_RC=0
    "-DEXPECT=Ig2  \\(Superquadrics, Superquadrics\\) -> Ig2_Superquadrics_Superquadrics_SuperquadricsGeom;Ig2  \\(Superquadrics, Wall\\) -> Ig2_Wall_Superquadrics_SuperquadricsGeom;Ig2  \\(Sphere, Superquadrics\\) -> Ig2_Sphere_Superquadrics_SuperquadricsGeom;Ip2  \\(SuperquadricsMat 's', SuperquadricsMat 's'\\) -> Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys;Ip2  \\(SuperquadricsMat 's', SuperquadricsMat 'w'\\) -> Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys;Law  \\(SuperquadricsGeom, SuperquadricsPhys\\) -> SuperquadricsLaw;Law  \\(ScGeom, SuperquadricsPhys\\) -> Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw"
    "-DARGS=--dispatch;${CMAKE_CURRENT_SOURCE_DIR}/superellipsoids-gjk-auto.json"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
add_test(NAME dispatch_gjk_pairs_and_mixed_pairs
  COMMAND ${CMAKE_COMMAND} -DRUN=${_run} -DEXPECT_RC=0
    "-DEXPECT=Ig2  \\(GJKCuboid, GJKCuboid\\) -> Ig2_GJKParticle_GJKParticle_GJKParticleGeom;Ig2  \\(GJKCuboid, GJKSphere\\) -> Ig2_GJKParticle_GJKParticle_GJKParticleGeom;Ig2  \\(GJKCuboid, Superquadrics\\) -> Ig2_GJKParticle_ConvexShape_GJKParticleGeom;Ig2  \\(GJKCuboid, Sphere\\) -> Ig2_GJKParticle_ConvexShape_GJKParticleGeom;Ig2  \\(GJKCuboid, Wall\\) -> Ig2_Wall_GJKParticle_GJKParticleGeom;Ip2  \\(SuperquadricsMat 's', GJKParticleMat 'g'\\) -> Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys;Ip2  \\(GJKParticleMat 'g', GJKParticleMat 'g'\\) -> Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys;Law  \\(GJKParticleGeom, GJKParticlePhys\\) -> GJKParticleLaw"
    "-DARGS=--dispatch;${CMAKE_CURRENT_SOURCE_DIR}/superellipsoids-gjk-auto.json"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
add_test(NAME dispatch_gjk_mixed_scene_runs
  COMMAND ${CMAKE_COMMAND} -DRUN=${_run} -DEXPECT_RC=0 "-DEXPECT=10 steps, 6 particles"
    "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/superellipsoids-gjk-auto.json;--out;${CMAKE_CURRENT_BINARY_DIR}/out-gjk-auto"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
set_tests_properties(dispatch_gjk_plugin_keeps_superquadric_chains dispatch_gjk_pairs_and_mixed_pairs
  dispatch_gjk_mixed_scene_runs PROPERTIES LABELS dispatch TIMEOUT 60 ENVIRONMENT SUDODEM_PLUGIN_PATH=)
