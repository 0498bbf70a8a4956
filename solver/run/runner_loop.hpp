#pragma once
// The loop of a run whose scene is read and checked and whose directory is prepared (run/run_scene.cpp):
// a fresh start or a restart, the steps with the watchdog, the frames, checkpoints and summary.
#include <string>

#include "engine/simulation.hpp"
#include "run/runner.hpp"

namespace sedsph {

/// Runs `sim` into the run directory `dir`; returns the exit code (0, 3 unstable, 4 I/O failure).
int runPrepared(const RunOptions& options, Simulation& sim, const std::string& dir);

}  // namespace sedsph
