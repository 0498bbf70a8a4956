# The ParaView states (pvstate/*.py) rendered headless on a short run (label pvstate). Drivers run under
# Debian's /usr/bin/python3 (matplotlib reads the PNGs); the states run under pvbatch (or the GUI) on a
# private Xvfb display (scripts/sedsph_study/render.py).
set(PVSTATE_SCRATCH ${SEDSPH_TEST_SCRATCH}/pvstate)
set(PVSTATE_RUN ${PVSTATE_SCRATCH}/d38_short)
set(PVSTATE_SYNTHETIC ${PVSTATE_SCRATCH}/synthetic_embankment)
set(CHECK /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_render.py)

# Fixtures: the 38 mm dam break at dr = 4 mm to t = 0.2 s (about 25 s on one thread), its free surface at
# 0.156 s (a digitised time), and a synthetic embankment run with the rheology arrays.
add_test(NAME pvstate.run COMMAND $<TARGET_FILE:sph-solve>
         ${CMAKE_CURRENT_SOURCE_DIR}/../../cases/dam_break_wet/d38_coarse.toml
         --out ${PVSTATE_RUN} --end 0.2 --overwrite --quiet --threads 1)
set_tests_properties(pvstate.run PROPERTIES FIXTURES_SETUP pvstate_run LABELS pvstate
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
add_test(NAME pvstate.extract COMMAND $<TARGET_FILE:extract-profile> ${PVSTATE_RUN}
         --curve free-surface --times 0.156)
set_tests_properties(pvstate.extract PROPERTIES FIXTURES_REQUIRED pvstate_run FIXTURES_SETUP pvstate_curve
                     LABELS pvstate)
add_test(NAME pvstate.synthetic COMMAND pvpython ${CMAKE_CURRENT_SOURCE_DIR}/make_sediment_run.py
         ${PVSTATE_SYNTHETIC})
set_tests_properties(pvstate.synthetic PROPERTIES FIXTURES_SETUP pvstate_synthetic LABELS pvstate)
add_test(NAME pvstate.synthetic_rigid COMMAND pvpython ${CMAKE_CURRENT_SOURCE_DIR}/make_sediment_run.py
         ${PVSTATE_SCRATCH}/synthetic_rigid --rigid)
set_tests_properties(pvstate.synthetic_rigid PROPERTIES FIXTURES_SETUP pvstate_synthetic_rigid LABELS pvstate)
add_test(NAME pvstate.frames_missing COMMAND pvpython ${CMAKE_CURRENT_SOURCE_DIR}/make_sediment_run.py
         ${PVSTATE_SCRATCH}/frames_missing --pvd-only)
set_tests_properties(pvstate.frames_missing PROPERTIES FIXTURES_SETUP pvstate_frames_missing LABELS pvstate)

# pvstate_test(NAME FIXTURE ARGS...): one check_render.py call.
function(pvstate_test name fixture)
  add_test(NAME pvstate.${name} COMMAND ${CHECK} ${ARGN})
  set_tests_properties(pvstate.${name} PROPERTIES LABELS pvstate TIMEOUT 300)
  if(fixture)
    set_tests_properties(pvstate.${name} PROPERTIES FIXTURES_REQUIRED ${fixture})
  endif()
endfunction()

pvstate_test(phases pvstate_run phases ${PVSTATE_RUN} ${PVSTATE_SCRATCH}/phases.png -- --time 0.156)
pvstate_test(fields pvstate_run fields ${PVSTATE_RUN} ${PVSTATE_SCRATCH}/fields.png -- --time 0.156)
pvstate_test(profiles pvstate_curve profiles ${PVSTATE_RUN} ${PVSTATE_SCRATCH}/profiles.png -- --time 0.156)
pvstate_test(sediment pvstate_synthetic sediment ${PVSTATE_SYNTHETIC} ${PVSTATE_SCRATCH}/sediment.png
             -- --time 0.5 --time-origin overtopping_start)
pvstate_test(sediment_rigid pvstate_synthetic_rigid sediment ${PVSTATE_SCRATCH}/synthetic_rigid
             ${PVSTATE_SCRATCH}/sediment_rigid.png -- --time 0.5)
pvstate_test(gui pvstate_curve profiles ${PVSTATE_RUN} ${PVSTATE_SCRATCH}/gui_profiles.png --gui -- --time 0.156)
# The checks themselves: a view without particles must fail the pixel check; wrong runs must fail loudly.
pvstate_test(blank_is_caught pvstate_run phases ${PVSTATE_RUN} ${PVSTATE_SCRATCH}/blank.png --expect blank
             -- --time 0.156 --bounds 10,12,10,10.4)
pvstate_test(sediment_without_arrays pvstate_run sediment ${PVSTATE_RUN} ${PVSTATE_SCRATCH}/no_sediment.png
             --expect fail --message "lacks the point array")
pvstate_test(no_such_run "" phases ${PVSTATE_SCRATCH}/no_such_run ${PVSTATE_SCRATCH}/none.png
             --expect fail --message "no such run directory")
pvstate_test(not_a_run "" fields ${CMAKE_CURRENT_SOURCE_DIR} ${PVSTATE_SCRATCH}/none.png
             --expect fail --message "no particles.pvd")
pvstate_test(no_frame_data pvstate_frames_missing phases ${PVSTATE_SCRATCH}/frames_missing ${PVSTATE_SCRATCH}/none.png
             --expect fail --message "found no points")
pvstate_test(time_outside_run pvstate_run phases ${PVSTATE_RUN} ${PVSTATE_SCRATCH}/none.png
             --expect fail --message "no frame at t = 5 s" -- --time 5)

# The frames in pieces of a run on 2 MPI ranks ([output] gather_below = 0: a .pvtu per frame and one piece
# per rank) read as the whole frames: the same free surface as the single-rank fixture's, data line for data
# line, and the states render them (labels pvstate and mpi).
if(SEDSPH_HAVE_MPI)
  set(PVSTATE_PIECES ${PVSTATE_SCRATCH}/d38_pieces)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/d38_pieces.toml
       "base = \"${PROJECT_SOURCE_DIR}/cases/dam_break_wet/d38_coarse.toml\"\n[output]\ngather_below = 0\n")
  add_test(NAME pvstate.pieces_run COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np 2 $<TARGET_FILE:sph-solve>
           ${CMAKE_CURRENT_BINARY_DIR}/d38_pieces.toml --out ${PVSTATE_PIECES} --end 0.2 --overwrite --quiet --threads 1)
  # CI runs as root, which OpenMPI refuses unless told.
  set_tests_properties(pvstate.pieces_run PROPERTIES FIXTURES_SETUP pvstate_pieces LABELS "pvstate;mpi"
                       ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  add_test(NAME pvstate.pieces_extract COMMAND $<TARGET_FILE:extract-profile> ${PVSTATE_PIECES}
           --curve free-surface --times 0.156)
  set_tests_properties(pvstate.pieces_extract PROPERTIES FIXTURES_REQUIRED pvstate_pieces
                       FIXTURES_SETUP pvstate_pieces_curve LABELS "pvstate;mpi")
  add_test(NAME pvstate.pieces_same_curve COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/same_curve.py
           ${PVSTATE_PIECES}/extract/free-surface.csv ${PVSTATE_RUN}/extract/free-surface.csv)
  set_tests_properties(pvstate.pieces_same_curve PROPERTIES FIXTURES_REQUIRED "pvstate_pieces_curve;pvstate_curve"
                       LABELS "pvstate;mpi")
  pvstate_test(pieces_phases pvstate_pieces phases ${PVSTATE_PIECES} ${PVSTATE_SCRATCH}/pieces_phases.png -- --time 0.156)
  pvstate_test(pieces_profiles pvstate_pieces_curve profiles ${PVSTATE_PIECES} ${PVSTATE_SCRATCH}/pieces_profiles.png
               -- --time 0.156)
  set_tests_properties(pvstate.pieces_phases pvstate.pieces_profiles PROPERTIES LABELS "pvstate;mpi")
endif()
