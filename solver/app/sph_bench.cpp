// sph-bench: particle-steps per second of a scene (default cases/dam_break_dry), after a warm-up,
// for each thread count asked, with the share of each effect, of the velocity gradient the effects share
// and of the neighbour search (and the part of it that computes the pairs' kernel values).
//   sph-bench [SCENE...] [--steps N] [--warmup N] [--threads 1,2] [--auto] [--load N] [--scaling] [--per-effect]
//             [--from RUN_DIR]
// --scaling also runs each scene at dr/2 and dr/4 (one thread) and prints the cost per particle-step:
// it should stay flat (cost per step growing as N, not faster). --per-effect runs the pair terms in one
// loop each (pair_loops = "per_effect"), so that their shares show one by one; the fused pass (the
// default) reports them as one "pair pass". --auto also runs each scene as sph-solve does without --threads:
// all threads or one, whichever its own timing finds faster (run/thread_choice.hpp). --load N runs every
// measurement twice, clean and beside N busy single-threaded processes that it starts (and stops), and
// prints both and their ratio: what a run keeps of its speed on a machine shared with other work.
// --from RUN_DIR starts every measurement from the newest checkpoint of that run of the scene (as sph-solve
// --restart): the step of a real flow (a breach under way, its list relisted where the flow runs fast)
// rather than of the scene's start at rest.
#include <CLI/CLI.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "engine/simulation.hpp"
#include "parallel/comm.hpp"
#include "parallel/thread_pinning.hpp"
#include "scene/size_estimate.hpp"
#include "integrate/predictor_corrector.hpp"
#include "run/checkpoint.hpp"
#include "run/thread_choice.hpp"
#include "scene/scene_reader.hpp"

namespace {

struct Figures {
  double seconds = 0.0, neighbourSeconds = 0.0, kernelSeconds = 0.0;  // kernelSeconds: of neighbourSeconds
  double pairs = 0.0;  // mean pairs per evaluation
  std::vector<sedsph::EffectTiming> effects;
};

/// Busy single-threaded processes beside the measurement, for as long as the object lives.
class Load {
 public:
  explicit Load(int processes) {
    for (int k = 0; k < processes; ++k) {
      const pid_t pid = fork();
      if (pid == 0) {
        sedsph::releaseCpu();  // the busy process goes where the OS puts it, not on the master's CPU
        volatile unsigned long spin = 0;
        for (;;) spin = spin + 1;
      }
      if (pid > 0) pids_.push_back(pid);
    }
  }
  ~Load() {
    for (pid_t pid : pids_) kill(pid, SIGKILL);
    for (pid_t pid : pids_) waitpid(pid, nullptr, 0);
  }
  Load(const Load&) = delete;
  Load& operator=(const Load&) = delete;

 private:
  std::vector<pid_t> pids_;
};

/// `threads` = 0: the run's own choice between all threads and one (ThreadChoice), as sph-solve's default.
Figures measure(const std::string& scenePath, const std::string& label, int threads, int warmup, int steps,
                const std::string& from) {
  const int most = threads > 0 ? threads : sedsph::usableCpus();
  sedsph::setTeam(most);
  sedsph::Scene scene = sedsph::readScene(scenePath);
  sedsph::checkSceneSize(scene, sedsph::kDefaultMaxParticles);  // as sph-solve: before anything is allocated
  sedsph::Simulation sim(std::move(scene));
  sedsph::PredictorCorrector pc;
  const int sortEvery = sim.scene().time.sortInterval;
  double t = 0.0;
  long step = 0;
  if (!from.empty()) {
    std::string path;
    std::vector<std::string> damaged;
    const sedsph::RunState st = sedsph::readNewestCheckpoint(from, sim, path, damaged);
    t = st.time;
    step = st.step;
  }
  const sedsph::Comm& comm = sedsph::Comm::world();
  sim.distribute(comm);  // under mpirun: each rank its slab (docs/parallel.md)
  const sedsph::Decomposition* slabs = sim.decomposition();
  sedsph::ThreadChoice choice(most, threads > 0);
  auto advance = [&](int n) {
    for (int k = 0; k < n; ++k, ++step) {
      const auto s0 = std::chrono::steady_clock::now();
      t += pc.step(sim, t, 1e30, step % sortEvery == 0, false).dt;
      choice.stepDone(std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count());
    }
  };
  advance(warmup);
  const double tMeasured = t;  // s, the simulated time the measured steps start from
  const long oneBefore = choice.stepsOnOne();
  const auto before = sim.timings();
  const double nbBefore = sim.neighbourSeconds(), kernelBefore = sim.kernelSeconds();
  const long sentBefore = slabs ? slabs->valuesSent() : 0;
  const double exchangeBefore = slabs ? slabs->seconds() : 0.0;
  comm.barrier();
  const auto t0 = std::chrono::steady_clock::now();
  advance(steps);
  comm.barrier();
  Figures f;
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  f.neighbourSeconds = sim.neighbourSeconds() - nbBefore;
  f.kernelSeconds = sim.kernelSeconds() - kernelBefore;
  f.effects = sim.timings();
  // By name: a line first timed during the measured steps (none before) starts from zero.
  for (auto& e : f.effects)
    for (const auto& b : before)
      if (b.name == e.name) e.seconds -= b.seconds;
  f.pairs = static_cast<double>(sim.neighbours().pairs);
  const std::string count = threads > 0 ? std::to_string(threads)
                                         : "auto (" + std::to_string(choice.stepsOnOne() - oneBefore) + " steps on 1)";
  const std::size_t owned = slabs ? slabs->ownedCount() : sim.particles().size();
  const auto particles = static_cast<std::size_t>(comm.sum(static_cast<long>(owned)));
  f.pairs = static_cast<double>(comm.sum(static_cast<long>(f.pairs)));  // ghosts' rows included
  std::printf("%-40s threads %s%s: %zu particles, %d steps from t = %.4g s, %.3f s wall, %.3g particle-steps/s, "
              "%.3g pairs/s\n",
              label.c_str(), count.c_str(), comm.distributed() ? (" x " + std::to_string(comm.size()) + " ranks").c_str() : "",
              particles, steps, tMeasured, f.seconds, static_cast<double>(particles) * steps / f.seconds,
              2.0 * f.pairs * steps / f.seconds);  // two evaluations per step
  if (slabs) {  // per rank: its ghosts, what it sent a step to refresh them, its time in the exchanges
    const std::vector<long> ghosts = comm.allGather(static_cast<long>(sim.particles().size() - owned));
    const std::vector<long> sent = comm.allGather((slabs->valuesSent() - sentBefore) / steps);
    const std::vector<double> share = comm.allGather((slabs->seconds() - exchangeBefore) / f.seconds);
    for (int r = 0; r < comm.size(); ++r) {
      const auto k = static_cast<std::size_t>(r);
      std::printf("    rank %d: %ld ghosts (%.1f %% of its own), %.1f kB sent a step, exchanges and waiting %.1f %% "
                  "of the wall time\n", r, ghosts[k], 100.0 * static_cast<double>(ghosts[k]) /
                  std::max(1.0, static_cast<double>(particles) / comm.size()), 8e-3 * static_cast<double>(sent[k]),
                  100.0 * share[k]);
    }
  }
  if (slabs && !comm.root()) return f;  // rank 0 prints the shares of its own work
  double accounted = f.neighbourSeconds;
  for (const auto& e : f.effects) accounted += e.seconds;
  std::printf("    %-22s %5.1f %%  (of which the pairs' kernel values, W and F, %.1f %%)\n", "neighbour search",
              100.0 * f.neighbourSeconds / f.seconds, 100.0 * f.kernelSeconds / f.seconds);
  for (const auto& e : f.effects) std::printf("    %-22s %5.1f %%\n", e.name.c_str(), 100.0 * e.seconds / f.seconds);
  std::printf("    %-22s %5.1f %%\n", "integrator and rest", 100.0 * (f.seconds - accounted) / f.seconds);
  return f;
}

/// A variant of `scene` with these [resolution] keys (a scene file with `base` in the system's
/// temporary directory).
std::string variant(const std::string& scene, const std::string& resolution, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path file = fs::temp_directory_path() / ("sph_bench_" + name + ".toml");
  std::ofstream(file) << "base = \"" << fs::absolute(scene).string() << "\"\n[resolution]\n" << resolution << "\n";
  return file.string();
}

void scaling(const std::string& scene, int warmup, int steps) {
  const double dr = sedsph::readScene(scene).dr;
  std::printf("scaling of %s (1 thread): cost per particle-step should stay flat as dr halves\n", scene.c_str());
  for (int k = 0; k < 3; ++k) {
    const double d = dr / static_cast<double>(1 << k);
    std::ostringstream spacing;
    spacing << "dr = " << std::setprecision(12) << d;
    const std::string file = variant(scene, spacing.str(), "scaling_" + std::to_string(k));
    sedsph::setTeam(1);
    sedsph::Simulation sim(sedsph::readScene(file));
    const std::size_t n = sim.particles().size();
    sedsph::PredictorCorrector pc;
    double t = 0.0;
    long step = 0;
    auto advance = [&](int m) {
      for (int q = 0; q < m; ++q, ++step) t += pc.step(sim, t, 1e30, step % sim.scene().time.sortInterval == 0, false).dt;
    };
    advance(warmup);
    const auto t0 = std::chrono::steady_clock::now();
    advance(steps);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("    dr = %-8g %8zu particles  %8.3f ms/step  %6.1f ns per particle-step\n", d, n, 1e3 * s / steps,
                1e9 * s / (static_cast<double>(n) * steps));
    std::filesystem::remove(file);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenes{"cases/dam_break_dry/scene.toml", "cases/dam_break_dry/dualsphysics.toml"};
  int steps = 200, warmup = 20;
  std::vector<int> threads{1, 2};
  CLI::App app{"sedsph benchmark: particle-steps per second (not a test; see README, Performance)"};
  app.add_option("scenes", scenes, "scene files (default: the dry dam break, paper and DualSPHysics settings)");
  app.add_option("--steps", steps, "measured steps (default 200)");
  app.add_option("--warmup", warmup, "steps before measuring (default 20)");
  app.add_option("--threads", threads, "thread counts (default 1,2)")->delimiter(',');
  bool scale = false, perEffect = false, automatic = false;
  int load = 0;
  app.add_flag("--auto", automatic, "also run with the thread count the run chooses itself (as sph-solve)");
  app.add_option("--load", load, "also measure beside N busy single-threaded processes; print the ratio")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--scaling", scale, "also run each scene at dr/2 and dr/4: cost per particle-step");
  app.add_flag("--per-effect", perEffect, "one loop per pair term, to show each effect's share");
  std::string from;
  app.add_option("--from", from,
                 "start from the newest checkpoint of this run directory of the scene (as sph-solve --restart): "
                 "the step of the flow under way, not of the scene at rest");
  sedsph::MpiSession mpi(argc, argv);  // mpirun -np N sph-bench --threads 1 SCENE: the step on N ranks
  if (!mpi.ok()) return 2;
  if (!sedsph::Comm::world().root()) std::freopen("/dev/null", "w", stdout);  // rank 0 prints
  CLI11_PARSE(app, argc, argv);
  if (!from.empty() && (scenes.size() != 1 || scale || perEffect)) {
    std::fprintf(stderr, "sph-bench: --from takes one scene, the one its run directory ran (and neither --scaling "
                         "nor --per-effect, which change the scene)\n");
    return 2;
  }
  try {
    if (scale) {
      for (const auto& s : scenes) scaling(s, warmup, steps);
      return 0;
    }
    for (const auto& s : scenes) {
      double one = 0.0;
      const std::string file = perEffect ? variant(s, "pair_loops = \"per_effect\"", "per_effect") : s;
      std::vector<int> counts = threads;
      if (automatic) counts.push_back(0);
      const std::string label = perEffect ? s + " (per effect)" : s;
      for (int t : counts) {
        const Figures f = measure(file, label, t, warmup, steps, from);
        if (t == 1) one = f.seconds;
        if (t > 1 && one > 0.0) std::printf("    speed-up %d threads / 1 thread: %.2f\n", t, one / f.seconds);
        if (load <= 0) continue;
        Load busy(load);
        const Figures loaded = measure(file, label + " (loaded)", t, warmup, steps, from);
        std::printf("    beside %d busy process(es): %.1f %% of the clean throughput\n", load,
                    100.0 * f.seconds / loaded.seconds);
      }
      if (perEffect) std::filesystem::remove(file);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sph-bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
