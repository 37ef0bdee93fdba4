# Checkpoints: a resumed run is bit-identical to an uninterrupted one (spheres,
# superellipsoids and GJK cuboids, 1 and 2 threads), a checkpoint survives a round trip byte for byte,
# damaged files are refused with exit status 2.
set(CK_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(CK_WORK ${CMAKE_CURRENT_BINARY_DIR})

function(sudodem_resume_test name scene steps at threads)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${scene} -DSTEPS=${steps} -DAT=${at}
            -DTHREADS=${threads} -DWORK=${CK_WORK}/${name} ${ARGN} -P ${CK_DIR}/resume_identical.cmake)
  set_tests_properties(${name} PROPERTIES LABELS checkpoint TIMEOUT 300)
endfunction()

sudodem_resume_test(checkpoint_resume_spheres_pile_1thread ${CK_DIR}/spheres-pile.json 1200 700 1 -DRECORD=pile.dat
  -DMIN_CONTACTS=150)
sudodem_resume_test(checkpoint_resume_spheres_pile_2threads ${CK_DIR}/spheres-pile.json 1200 700 2 -DRECORD=pile.dat
  -DMIN_CONTACTS=150)
sudodem_resume_test(checkpoint_resume_spheres_grid20_2threads ${PROJECT_SOURCE_DIR}/scenes/bench/spheres-grid-20.json
  80 40 2)
# Example 1's 500 superellipsoids with the column compressed so that contacts exist early.
sudodem_resume_test(checkpoint_resume_superellipsoids_1thread ${CK_DIR}/superellipsoids-column.json
  300 100 1 -DRECORD=energy.dat -DMIN_CONTACTS=50)
sudodem_resume_test(checkpoint_resume_superellipsoids_2threads ${CK_DIR}/superellipsoids-column.json
  300 100 2 -DRECORD=energy.dat -DMIN_CONTACTS=50)
# GJK cuboids: shear springs, the warm start's direction and simplex, the hints of pairs apart.
sudodem_resume_test(checkpoint_resume_gjk_cuboids_1thread ${CK_DIR}/gjk-cuboids-column.json 300 100 1
  -DRECORD=energy.dat -DMIN_CONTACTS=15)
sudodem_resume_test(checkpoint_resume_gjk_cuboids_2threads ${CK_DIR}/gjk-cuboids-column.json 300 100 2
  -DRECORD=energy.dat -DMIN_CONTACTS=15)

# A 2D scene (spheres with friction and spin in a box of four walls, gravity along -y):
# the blocked z, X, Y and the 2D orientations survive the checkpoint; the recorder too.
sudodem_resume_test(checkpoint_resume_spheres_2d_1thread ${CK_DIR}/spheres-2d-box.json 3000 2400 1
  -DRECORD=box2d.dat -DMIN_CONTACTS=20)
sudodem_resume_test(checkpoint_resume_spheres_2d_2threads ${CK_DIR}/spheres-2d-box.json 3000 2400 2
  -DRECORD=box2d.dat -DMIN_CONTACTS=20)

# Bodies inserted while the scene runs (LayerInserter): the checkpoint at step 3001 falls
# between the insertions at steps 2500 and 5000; the resumed run must insert the same bodies.
sudodem_resume_test(checkpoint_resume_layer_deposition_1thread ${CK_DIR}/layer-deposition.json
  5600 3000 1 -DRECORD=deposit.dat)
sudodem_resume_test(checkpoint_resume_layer_deposition_2threads ${CK_DIR}/layer-deposition.json
  5600 3000 2 -DRECORD=deposit.dat)

add_test(NAME checkpoint_roundtrip_and_refusals
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${CK_DIR}/spheres-pile.json -DAT=600
          -DWORK=${CK_WORK}/roundtrip -P ${CK_DIR}/roundtrip.cmake)
set_tests_properties(checkpoint_roundtrip_and_refusals PROPERTIES LABELS checkpoint TIMEOUT 300)

# Stages: resumed from the checkpoint a stage's actions wrote (between steps, in the middle
# of the action list) and from periodic ones in the middle of the last stage.
add_test(NAME checkpoint_resume_stages_demo
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/stages-demo.json
          -DCHECKPOINTS=settled.sdck,shake-5001.sdck,shake-7501.sdck -DRECORD=energy.dat
          -DWORK=${CK_WORK}/stages-demo -P ${CK_DIR}/resume_stages.cmake)
set_tests_properties(checkpoint_resume_stages_demo PROPERTIES LABELS checkpoint TIMEOUT 300)

# --resume --iterations extends a finished run bit-identically; --resume into a fresh --out
# carries the outputs over; start.checkpoint is relative to the scene file; damaged files
# are refused from the command line.
add_test(NAME checkpoint_resume_extend_and_paths
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${CK_DIR}/spheres-pile.json
          -DWORK=${CK_WORK}/extend -P ${CK_DIR}/resume_extend.cmake)
set_tests_properties(checkpoint_resume_extend_and_paths PROPERTIES LABELS checkpoint TIMEOUT 300)

# Size and speed of a 201 898-sphere checkpoint (some 10 s; label slow, not in make test).
add_test(NAME checkpoint_large_write_read
  COMMAND ${CMAKE_COMMAND} -DRUN=$<TARGET_FILE:sudodem-run> -DSCENE=${CK_DIR}/spheres-200k.json
          -DWORK=${CK_WORK}/large -P ${CK_DIR}/large.cmake)
set_tests_properties(checkpoint_large_write_read PROPERTIES LABELS "checkpoint;slow" TIMEOUT 900)
