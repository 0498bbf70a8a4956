# The solver: one static library per layer, from the ground up,
#   core       particles, kernel, cell list, neighbours, geometry, constants (nothing above it)
#   parallel   the ranks of a distributed run (MPI when built with it) and the decomposition in slabs
#   io         file formats: scene-file tables (toml++), VTU/PVD, JSON
#   scene      the typed scene model, its reader, the initial state and its size estimate
#   effects    the physics, one effect per file, and the pair pass
#   engine     Simulation (the state and the evaluation of its effects) and the watchdog
#   integrate  the predictor-corrector, the one place that advances time
#   run        the run loop, checkpoints, the run directory, log and summary
# and thin executables over them. Each layer sees only its own headers and those of the layers below it
# (an include root of symbolic links, made here), so an include that runs up the house fails to build.
set(SEDSPH_LAYERS core parallel io scene effects engine integrate run)

function(sedsph_layer layer)
  set(root ${CMAKE_CURRENT_BINARY_DIR}/layers/${layer})
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root})
  foreach(below IN LISTS SEDSPH_LAYERS)
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${below} ${root}/${below} SYMBOLIC)
    if(below STREQUAL layer)
      break()
    endif()
  endforeach()
  add_library(sedsph_${layer} STATIC ${ARGN})
  target_include_directories(sedsph_${layer} PUBLIC ${root})
endfunction()

sedsph_layer(core
  core/cell_list.cpp
  core/field_registry.cpp
  core/geometry.cpp
  core/kernel.cpp
  core/neighbour_list.cpp
  core/neighbours.cpp
  core/particle_set.cpp
  core/velocity_gradient.cpp)
target_link_libraries(sedsph_core PUBLIC OpenMP::OpenMP_CXX)

sedsph_layer(parallel
  parallel/comm.cpp
  parallel/decomposition.cpp
  parallel/decomposition_exchange.cpp
  parallel/particle_records.cpp
  parallel/thread_pinning.cpp)
target_link_libraries(sedsph_parallel PUBLIC sedsph_core)
if(SEDSPH_HAVE_MPI)
  target_compile_definitions(sedsph_parallel PRIVATE SEDSPH_HAVE_MPI)
  target_link_libraries(sedsph_parallel PRIVATE MPI::MPI_CXX)
endif()

sedsph_layer(io
  io/json_writer.cpp
  io/params.cpp
  io/pvd_series.cpp
  io/vtu_writer.cpp)
target_link_libraries(sedsph_io PUBLIC sedsph_parallel sedsph_common
                      PRIVATE tomlplusplus::tomlplusplus VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

sedsph_layer(scene
  scene/initial_state.cpp
  scene/scene_reader.cpp
  scene/size_estimate.cpp)
target_link_libraries(sedsph_scene PUBLIC sedsph_io)

sedsph_layer(effects
  effects/artificial_viscosity.cpp
  effects/bingham_sediment.cpp
  effects/continuity.cpp
  effects/crossing_event.cpp
  effects/density_diffusion.cpp
  effects/free_surface.cpp
  effects/gate.cpp
  effects/gravity.cpp
  effects/inflow.cpp
  effects/laminar_viscosity.cpp
  effects/outflow.cpp
  effects/pair_pass.cpp
  effects/pressure_gradient.cpp
  effects/registry.cpp
  effects/sediment_budget.cpp
  effects/particle_pairing.cpp
  effects/particle_shifting.cpp
  effects/settling.cpp
  effects/sediment_columns.cpp
  effects/sps_turbulence.cpp
  effects/tait_eos.cpp
  effects/wall_boundary.cpp)
target_link_libraries(sedsph_effects PUBLIC sedsph_scene)

sedsph_layer(engine
  engine/simulation.cpp
  engine/watchdog.cpp)
target_link_libraries(sedsph_engine PUBLIC sedsph_effects)

sedsph_layer(integrate
  integrate/predictor_corrector.cpp)
target_link_libraries(sedsph_integrate PUBLIC sedsph_engine)

sedsph_layer(run
  run/checkpoint.cpp
  run/checkpoint_parts.cpp
  run/failure_report.cpp
  run/frame_pieces.cpp
  run/run_dir.cpp
  run/run_log.cpp
  run/run_output.cpp
  run/runner.cpp
  run/stop_request.cpp
  run/run_scene.cpp
  run/summary.cpp
  run/thread_choice.cpp)
target_link_libraries(sedsph_run PUBLIC sedsph_integrate)

# The whole solver, for the executables and the tests.
add_library(sedsph INTERFACE)
target_link_libraries(sedsph INTERFACE sedsph_run)

add_executable(sph-solve app/sph_solve.cpp)
target_link_libraries(sph-solve PRIVATE sedsph CLI11::CLI11)

# The benchmark: particle-steps per second (not a test).
add_executable(sph-bench app/sph_bench.cpp)
target_link_libraries(sph-bench PRIVATE sedsph CLI11::CLI11)
