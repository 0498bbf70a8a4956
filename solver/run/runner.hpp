#pragma once
// A whole run as sph-solve performs it: read and check the scene, build, step with the watchdog,
// write frames, checkpoints, the .pvd and the summary; or resume from the last checkpoint.
#include <optional>
#include <string>

#include "exit_codes.hpp"

#include "scene/size_estimate.hpp"

namespace sedsph {

struct RunOptions {
  std::string scene;          // scene file (with --restart: optional, default RUN/scene.toml's source)
  std::string out;            // run directory ("" = runs/<case>)
  int threads = 0;            // 0 = OpenMP default
  std::optional<double> end;  // overrides [time] end, s
  bool restart = false;       // resume `out` from its last checkpoint
  bool overwrite = false;     // replace an existing run directory
  bool quiet = false;         // no console lines (the log file still gets them)
  double progressSeconds = 5.0;
  long maxParticles = kDefaultMaxParticles;  // refuse scenes estimated to make more particles
  long maxSteps = 0;  // > 0: end after this many steps, as if --end were the time then reached (smoke tests)
};

/// Exit codes: 0 complete, 2 bad input (scene, options), 3 unstable (watchdog), 4 I/O failure, 5 stopped by
/// a signal (run/stop_request.hpp) at a checkpoint.
int runScene(const RunOptions& options);

}  // namespace sedsph
