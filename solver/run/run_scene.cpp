// sph-solve's run as a whole: the scene read and checked (all before anything is written), the run directory
// prepared (on several ranks by rank 0, every rank stopping with its exit code), then the loop (runner.cpp).
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "durable_file.hpp"
#include "engine/watchdog.hpp"
#include "parallel/comm.hpp"
#include "run/run_dir.hpp"
#include "run/runner.hpp"
#include "run/runner_loop.hpp"
#include "scene/scene_reader.hpp"
#include "scene/size_estimate.hpp"

namespace sedsph {

namespace fs = std::filesystem;

namespace {

/// The initial particles must lie where the watchdog allows them: a fill outside the walls' domain, or
/// behind a wall, would stop the run at its first step; refused as bad input instead, naming the fill of
/// the first offender. (A density already out of bounds, e.g. from a far too small c0, is left to the
/// watchdog's diagnosis of the run: exit 3.)
void checkInitialState(const Simulation& sim) {
  const auto f = Watchdog(sim).check(sim);
  if (!f || (f->check != "domain" && f->check != "wall")) return;
  const ParticleSet& ps = sim.particles();
  const std::size_t i = f->particles.front();
  const Scene& s = sim.scene();
  std::ostringstream os;
  os << "the initial state fails the watchdog: " << f->count << " fluid particle(s) "
     << (f->check == "domain" ? "outside the walls' bounding box (the domain)" : "behind a wall (in its last layer)")
     << ", e.g. at (" << ps.x[i] << ", " << ps.z[i] << ") m";
  for (auto it = s.fills.rbegin(); it != s.fills.rend(); ++it)  // a later fill replaces an earlier one
    if (it->region.containsStrictly(ps.x[i], ps.z[i], 0.0)) s.root.table("fill").table(it->name).fail(os.str());
  s.root.fail(os.str());
}

std::string defaultOut(const Scene& s) {
  const std::string stem = fs::path(s.path).stem().string();
  return "runs/" + s.caseName + (stem == "scene" ? "" : "_" + stem);
}

}  // namespace

int runScene(const RunOptions& opt) {
  try {
    if (opt.threads < 0) throw SceneError("--threads must be >= 1 (got " + std::to_string(opt.threads) + ")");
    if (opt.threads > 0) omp_set_num_threads(opt.threads);
    Scene scene = readScene(opt.scene);
    if (opt.end) {
      if (!(*opt.end > 0.0) || !std::isfinite(*opt.end)) throw SceneError("--end must be a finite time > 0 s");
      scene.time.end = *opt.end;
    }
    const std::string dir = opt.out.empty() ? defaultOut(scene) : opt.out;
    checkSceneSize(scene, opt.maxParticles);  // before buildParticles allocates
    Simulation sim(std::move(scene));  // all checks of the input happen before anything is written
    checkRunLength(sim.scene(), sim.constants().c0);
    checkInitialState(sim);
    const Comm& comm = Comm::world();
    if (!opt.restart) sim.distribute(comm);  // a restart distributes the state it reads

    if (!comm.distributed()) {
      prepareRunDirectory(dir, opt.restart, opt.overwrite);
    } else {  // rank 0 prepares the directory; every rank stops, with its exit code, if it cannot
      std::string refused, failed;
      if (comm.root()) {
        try {
          prepareRunDirectory(dir, opt.restart, opt.overwrite);
        } catch (const SceneError& e) {
          refused = e.what();
        } catch (const std::exception& e) {
          failed = e.what();
        }
      }
      if (refused = comm.broadcast(refused, 0); !refused.empty()) throw SceneError(refused);
      if (failed = comm.broadcast(failed, 0); !failed.empty()) throw IoError(failed);
    }
    return runPrepared(opt, sim, dir);
  } catch (const SceneError& e) {  // every rank meets the same bad input; rank 0 says it
    if (Comm::world().root()) std::cerr << "sph-solve: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "sph-solve: " << e.what() << '\n';
    return kExitIo;
  }
}

}  // namespace sedsph
