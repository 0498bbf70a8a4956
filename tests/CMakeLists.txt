# GoogleTest through ctest. Labels: unit (fast numerics), io, cases (runs of sph-solve), stability,
# extract, slow (long runs, excluded from CI by setup.sh test unless SEDSPH_SLOW=1).
find_package(GTest REQUIRED)
include(GoogleTest)

set(SEDSPH_TEST_SCRATCH ${CMAKE_BINARY_DIR}/test-scratch)
add_subdirectory(pvstate)   # ParaView states rendered headless (label pvstate)
add_subdirectory(pipeline)  # study -> extraction -> report -> render on a tiny study (label pipeline)
add_library(sedsph_test_support STATIC support/run_case.cpp support/lattice.cpp)
target_include_directories(sedsph_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(sedsph_test_support PUBLIC GTest::gtest sedsph PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_definitions(sedsph_test_support PRIVATE
  SEDSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPH_SOLVE_EXE="$<TARGET_FILE:sph-solve>"
  SEDSPH_TEST_SCRATCH="${SEDSPH_TEST_SCRATCH}")

# sedsph_test(NAME LABEL sources...): one executable per test group, discovered into ctest.
function(sedsph_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sedsph sedsph_test_support GTest::gtest_main
                        VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
  target_compile_definitions(${name} PRIVATE SEDSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} sph-solve)
  # Passive OpenMP waiting: ctest runs two tests at once on two cores, and spinning threads of one
  # test would steal the other's core.
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT OMP_WAIT_POLICY=PASSIVE
                       DISCOVERY_TIMEOUT 60)
endfunction()

sedsph_test(core_tests unit
  core/kernel_test.cpp
  core/bucket_sort_test.cpp
  core/cell_list_test.cpp
  core/neighbour_blocks_test.cpp
  core/neighbour_follow_test.cpp
  core/velocity_gradient_test.cpp
  core/periodic_test.cpp
  core/eos_test.cpp
  core/geometry_test.cpp
  core/initial_state_test.cpp)
# The neighbour list kept over steps gives the bytes of a search per evaluation (two runs of a dam break).
sedsph_test(core_case_tests cases core/neighbour_reuse_test.cpp)
sedsph_test(integrate_tests cases integrate/motion_test.cpp integrate/time_scheme_test.cpp)
# The run's own choice of threads: its logic on a model machine, and a run that switches gives the bytes of one;
# a run stopped by a signal resumes to the bytes of an uninterrupted one.
sedsph_test(run_tests cases run/thread_choice_test.cpp run/stop_test.cpp)
# Where the threads of a team run: a CPU each for a full team, all CPUs for a smaller one.
sedsph_test(parallel_tests unit parallel/thread_pinning_test.cpp)
sedsph_test(io_tests io
  io/vtu_roundtrip_test.cpp
  io/scene_errors_test.cpp
  io/disk_full_test.cpp
  io/overwrite_test.cpp)
sedsph_test(case_tests cases
  cases/hydrostatic_test.cpp
  cases/sediment_layer_test.cpp
  cases/dam_break_test.cpp
  cases/determinism_test.cpp
  cases/restart_test.cpp
  cases/flow_bounds_test.cpp
  cases/watchdog_test.cpp)

# Several MPI ranks give the frames of one (label mpi); without MPI the tests skip, saying so.
add_executable(mpi_tests mpi/ranks_test.cpp)
target_link_libraries(mpi_tests PRIVATE sedsph_test_support GTest::gtest_main VTK::CommonCore VTK::CommonDataModel
                      VTK::IOXML)
if(SEDSPH_HAVE_MPI)
  target_compile_definitions(mpi_tests PRIVATE kMpiBuilt=true MPIEXEC_EXE="${MPIEXEC_EXECUTABLE}"
                             SPH_SOLVE_EXE="$<TARGET_FILE:sph-solve>")
else()
  target_compile_definitions(mpi_tests PRIVATE kMpiBuilt=false MPIEXEC_EXE="mpirun" SPH_SOLVE_EXE="$<TARGET_FILE:sph-solve>")
endif()
add_dependencies(mpi_tests sph-solve)
# A rank that waits forever for another would hang the suite: each test has 10 minutes (it takes 1-2).
gtest_discover_tests(mpi_tests PROPERTIES LABELS mpi ENVIRONMENT OMP_WAIT_POLICY=PASSIVE TIMEOUT 600
                     DISCOVERY_TIMEOUT 60)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/extract/CMakeLists.txt)
  add_subdirectory(extract)
endif()

# The house: the repository stands alone, its contracts hold, every case runs and every study validates.
sedsph_test(house_tests house
  house/standalone_test.cpp
  house/contracts_test.cpp
  house/cases_test.cpp)

# Fuzzed scenes: each refused cleanly or run 20 steps to a complete result; six shards.
sedsph_test(fuzz_tests io fuzz/scene_fuzz_test.cpp)

# The paper's ordering claims on the embankment breach at dr = 0.01 m: an hour of runs, label "slow".
sedsph_test(slow_tests slow slow/breach_ordering_test.cpp)
target_compile_definitions(slow_tests PRIVATE EXTRACT_PROFILE_EXE="$<TARGET_FILE:extract-profile>")
add_dependencies(slow_tests extract-profile)

# The 38 mm dam break against the digitised profiles: a coarse run with the gate from rest (fixture), then
# extract's comparison.
if(TARGET extract_tests)
  set(D38_RUN ${SEDSPH_TEST_SCRATCH}/d38_coarse_run)
  add_test(NAME d38_coarse_run COMMAND sph-solve ${PROJECT_SOURCE_DIR}/cases/dam_break_wet/d38_gate_from_rest_coarse.toml
           --out ${D38_RUN} --overwrite --quiet --threads 1)
  set_tests_properties(d38_coarse_run PROPERTIES FIXTURES_SETUP d38_run LABELS cases
                       ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
  add_test(NAME DamBreakD38.AgainstTheExperiment
           COMMAND extract_tests --gtest_filter=DamBreakD38.FreeSurfaceMatchesTheDigitisedProfiles)
  set_tests_properties(DamBreakD38.AgainstTheExperiment PROPERTIES ENVIRONMENT SEDSPH_D38_RUN=${D38_RUN}
                       FIXTURES_REQUIRED d38_run LABELS "extract;cases")
endif()
# One test per effect on a lattice of particles (support/lattice.hpp), the effect evaluated alone.
sedsph_test(effects_tests unit
  effects/pressure_gradient_test.cpp
  effects/laminar_viscosity_test.cpp
  effects/artificial_viscosity_test.cpp
  effects/continuity_test.cpp
  effects/density_diffusion_test.cpp
  effects/wall_boundary_test.cpp
  effects/tait_eos_test.cpp
  effects/crossing_event_test.cpp
  effects/frozen_rows_test.cpp)
# The fused pair pass against one loop per effect (runs of three scenes).
sedsph_test(effects_case_tests cases effects/pair_pass_test.cpp)
sedsph_test(rheology_unit_tests unit
  effects/bingham_closure_test.cpp
  effects/sps_turbulence_test.cpp
  effects/particle_shifting_test.cpp
  effects/catalogue_test.cpp
  effects/effect_timings_test.cpp)
sedsph_test(rheology_case_tests cases
  effects/bingham_poiseuille_test.cpp
  cases/granular_column_test.cpp
  cases/sand_in_water_test.cpp
  cases/embankment_breach_test.cpp
  cases/rheology_effects_listed_test.cpp
  cases/rheology_restart_test.cpp)
sedsph_test(rheology_stability_tests stability
  stability/sediment_bed_test.cpp
  stability/jet_on_sediment_test.cpp
  stability/reservoir_filling_test.cpp)
