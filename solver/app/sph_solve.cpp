// sph-solve SCENE [--out DIR] [--threads N] [--end T] [--restart DIR] [--overwrite] [--quiet] [--progress S]
//           [--steps N] [--max-particles N]
// sph-solve --list-effects
#include <CLI/CLI.hpp>

#include <iostream>
#include <string_view>

#include "effects/registry.hpp"
#include "parallel/comm.hpp"
#include "run/runner.hpp"
#include "run/stop_request.hpp"

namespace {

/// The catalogue as a scene's author needs it: each effect, what it does, its [effects.NAME] keys.
void listEffects() {
  std::cout << "Effects a scene lists as [effects.NAME], in the order they run within a stage:\n";
  for (const auto& e : sedsph::effectCatalogue()) {
    std::cout << "\n" << e.name << "\n    " << e.summary << "\n";
    std::string_view rest = e.parameters;
    while (!rest.empty()) {
      const auto cut = rest.find("; ");
      std::cout << "    - " << rest.substr(0, cut) << "\n";
      rest = cut == std::string_view::npos ? std::string_view{} : rest.substr(cut + 2);
    }
  }
  std::cout << "\nEvery effect also takes enabled = false (built and checked, but it does not run).\n";
}

}  // namespace

int main(int argc, char** argv) {
  sedsph::MpiSession mpi(argc, argv);  // mpirun -np N: N ranks (docs/parallel.md)
  if (!mpi.ok()) return sedsph::kExitBadInput;
  sedsph::RunOptions opt;
  CLI::App app{"sedsph: 2D weakly compressible SPH for water-sediment flows. Writes VTU frames, a .pvd "
               "collection, checkpoints and summary.json into the run directory."};
  app.add_option("scene", opt.scene, "scene file (TOML), e.g. cases/dam_break_wet/scene.toml");
  bool list = false;
  app.add_flag("--list-effects", list, "print the effects a scene can list, with their parameters, and exit");
  app.add_option("--out", opt.out, "run directory (default: runs/<case>[_<variant>])");
  app.add_option("--threads", opt.threads, "OpenMP threads, fixed (default: all cores or one, whichever the run measures faster; the "
                 "results are the same bytes)");
  app.add_option("--end", opt.end, "end time, s (overrides [time] end)");
  std::string restartDir;
  app.add_option("--restart", restartDir, "resume the run in DIR from its last complete checkpoint");
  app.add_flag("--overwrite", opt.overwrite, "replace an existing run directory");
  app.add_flag("--quiet", opt.quiet, "no console output (log.txt still written)");
  app.add_option("--progress", opt.progressSeconds, "seconds between progress lines (default 5)");
  app.add_option("--steps", opt.maxSteps,
                 "end after N steps, as if --end were the time then reached: a last frame there, status "
                 "complete (a smoke test of a scene)")->check(CLI::PositiveNumber);
  app.add_option("--max-particles", opt.maxParticles,
                 "refuse a scene estimated to make more particles (default 5000000: a guard against a mistyped "
                 "dr or extent)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : sedsph::kExitBadInput;
  }
  if (list) {
    listEffects();
    return sedsph::kExitOk;
  }
  if (opt.scene.empty()) {
    std::cerr << "sph-solve: a scene file is required (or --list-effects); run with --help for the options\n";
    return sedsph::kExitBadInput;
  }
  if (!restartDir.empty()) {
    if (!opt.out.empty() && opt.out != restartDir) {
      std::cerr << "sph-solve: give the run directory once: --restart DIR (or --out DIR --restart DIR)\n";
      return sedsph::kExitBadInput;
    }
    opt.out = restartDir;
    opt.restart = true;
  }
  sedsph::catchStopSignals();  // Ctrl-C or a batch system's SIGTERM: a checkpoint, then exit 5
  return sedsph::runScene(opt);
}
