#include "run/runner_loop.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "engine/watchdog.hpp"
#include "integrate/predictor_corrector.hpp"
#include "run/checkpoint.hpp"
#include "run/checkpoint_parts.hpp"
#include "run/failure_report.hpp"
#include "run/frame_pieces.hpp"
#include "durable_file.hpp"
#include "io/vtu_writer.hpp"
#include "run/run_dir.hpp"
#include "run/run_log.hpp"
#include "run/summary.hpp"
#include "run/thread_choice.hpp"
#include "parallel/comm.hpp"

namespace sedsph {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
/// Output times closer than this fraction of an interval count as reached (round-off of t += dt).
constexpr double kTimeEps = 1e-9;

/// frames/frame_NNNNNN.vtu, or .pvtu for a frame in pieces.
std::string frameName(long k, bool pieces = false) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frames/frame_%06ld.%s", k, pieces ? "pvtu" : "vtu");
  return buf;
}

/// The next output time after t: the next multiple of the interval, an explicit output time, or the end.
double nextOutputAfter(const TimeSpec& ts, double t) {
  const double slack = kTimeEps * ts.outputInterval;
  double next = (std::floor((t + slack) / ts.outputInterval) + 1.0) * ts.outputInterval;
  for (double extra : ts.outputTimes)
    if (extra > t + slack) next = std::min(next, extra);
  return std::min(next, ts.end);
}

std::string checkpointName(long step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "ckpt_%012ld.bin", step);
  return buf;
}

class Runner {
 public:
  Runner(const RunOptions& opt, Simulation& sim, std::string dir)
      : opt_(opt), sim_(sim), dir_(std::move(dir)), watchdog_(sim), pvd_(dir_ + "/particles.pvd"),
        threads_(omp_get_max_threads()), choice_(threads_, opt.threads > 0) {}

  void startFresh() {
    log_.setQuiet(opt_.quiet || !comm_.root());
    startStats(sim_, st_);
    totals_ = particleTotals(sim_);
    onRoot(false, [&] {
      createDirectories(dir_);
      writeRunMarker(dir_);
      createDirectories(dir_ + "/frames");
      createDirectories(dir_ + "/checkpoint");
      writeFileAtomically(dir_ + "/scene.toml", sim_.scene().root.dump());
      log_.open(dir_ + "/log.txt", false);
      describeRun();
    });
    sim_.evaluate(0.0, 0.0);
    writeOutput();
  }

  void resume() {
    // The newest checkpoint that reads whole; a damaged one is skipped with a warning. On several ranks every
    // rank reads it (the whole state, as one rank writes it) and then keeps its slab: any rank count resumes.
    std::string ckpt;
    std::vector<std::string> damaged;
    st_ = readNewestCheckpoint(dir_, sim_, ckpt, damaged);
    st_.nextOutput = nextOutputAfter(sim_.scene().time, st_.time);  // the end time may have changed (--end)
    sim_.distribute(comm_);
    pvd_.entries() = st_.frames;
    log_.setQuiet(opt_.quiet || !comm_.root());
    totals_ = particleTotals(sim_);
    const long parts = checkpointRanks(ckpt);
    onRoot(false, [&] {
      log_.open(dir_ + "/log.txt", true);
      for (const auto& d : damaged) log_.line("warning: skipped " + d);
      log_.line("restart from " + ckpt + (parts > 0 ? " (in the parts of " + std::to_string(parts) + " ranks)" : "") +
                " at t = " + std::to_string(st_.time) + " s, step " + std::to_string(st_.step) +
                (comm_.distributed() ? " on " + std::to_string(comm_.size()) + " MPI ranks" : "") +
                (parts > 0 && parts != comm_.size() ? ": the particles redistributed over the ranks" : ""));
      describeRun();
    });
    evaluated_ = false;
  }

  int run() {
    const TimeSpec& ts = sim_.scene().time;
    Progress progress(st_.time, ts.end, opt_.progressSeconds);
    TimeStepLimit lim{0.0, "-"};
    while (st_.time < ts.end * (1.0 - kTimeEps)) {
      const double target = std::min(st_.nextOutput, ts.end);
      const double tStart = st_.time;
      try {
        const auto stepStart = Clock::now();
        lim = pc_.step(sim_, tStart, target - tStart, st_.step % ts.sortInterval == 0, evaluated_);
        choice_.stepDone(std::chrono::duration<double>(Clock::now() - stepStart).count());
      } catch (const std::runtime_error& e) {  // e.g. the cell list met a non-finite position
        if (comm_.distributed()) abortRanks(tStart, e.what());
        return fail(tStart, lim.dt, e.what());
      }
      evaluated_ = false;
      st_.time = lim.criterion == std::string_view("output") ? target : tStart + lim.dt;
      ++st_.step;
      if (++st_.limiterCounts[std::string(lim.criterion)] == 1 && lim.criterion == std::string_view("fixed_above_stable"))
        log_.line("warning: the fixed [time] dt = " + std::to_string(lim.dt) +
                  " s exceeds the stable limit (CFL, force or viscous) at t = " + std::to_string(tStart) +
                  " s; summary.json counts such steps under dt_limiter_counts.fixed_above_stable");
      sampleStats(sim_, st_);
      if (comm_.any(watchdog_.check(sim_).has_value()))
        return comm_.distributed() ? failDistributed(tStart, lim.dt) : fail(tStart, lim.dt, "");
      if (auto line = progress.update(st_.time, st_.step, lim.dt, lim.criterion); !line.empty()) log_.line(line);
      const bool lastStep = opt_.maxSteps > 0 && ++sessionSteps_ >= opt_.maxSteps;  // --steps: end here
      if (lastStep) endTime_ = st_.time;
      if (lastStep || st_.time >= target * (1.0 - kTimeEps) - kTimeEps * ts.outputInterval) {
        sim_.evaluate(st_.time, 0.0);  // closure fields of the state written; reused by the next step
        evaluated_ = true;
        writeOutput();
      }
      if (lastStep) break;
    }
    reduceStats();
    totals_ = particleTotals(sim_);
    onRoot(false, [&] { writeSummary("complete"); });
    if (const Decomposition* d = sim_.decomposition()) {
      const long migrated = comm_.sum(d->migrated()), ghosts = comm_.sum(static_cast<long>(
          sim_.particles().size() - d->ownedCount()));
      const double exchange = comm_.maximum(d->seconds());
      const long sent = comm_.sum(d->valuesSent());
      char share[160];
      std::snprintf(share, sizeof share, "; the exchanges took at most %.2f s of a rank (%.1f %% of the wall time), "
                    "%.1f MB sent in all to refresh ghosts", exchange, 100.0 * exchange / std::max(wallSeconds(), 1e-9),
                    8e-6 * static_cast<double>(sent));
      log_.line("decomposition: " + std::to_string(comm_.size()) + " ranks; ghosts chosen " +
                std::to_string(d->ghostSelections()) + " times; " + std::to_string(migrated) +
                " particles moved between ranks at the sorts; " + std::to_string(ghosts) + " ghosts at the end" + share);
    }
    reportTimings();
    log_.line("done: " + std::to_string(st_.step) + " steps, " + std::to_string(st_.frames.size()) +
              " frames; open in ParaView: paraview " + dir_ + "/particles.pvd");
    return kExitOk;
  }

  /// An output could not be written: the run stops with exit 4, summary.json says "failed" (if it can
  /// still be written), and everything written before stays as it was: the frames the .pvd lists are
  /// whole and the last checkpoint resumes the run.
  int ioFailure(const IoError& e) {
    std::string message = std::string("I/O failure at t = ") + std::to_string(st_.time) + " s, step " +
                          std::to_string(st_.step) + ": " + e.what() + "; the " + std::to_string(st_.frames.size()) +
                          " frame(s) listed in " + dir_ + "/particles.pvd are complete; once the cause is removed, "
                          "continue with --restart " + dir_;
    const auto record = [&] {
      if (!st_.massStart.empty()) {  // the statistics the summary needs exist
        try {
          writeSummary("failed", message);
        } catch (const IoError& again) {
          message += " (summary.json could not be updated either: " + std::string(again.what()) + ")";
        }
      }
      log_.error("sph-solve: " + message);
    };
    if (!comm_.distributed()) {
      totals_ = particleTotals(sim_);
      record();
    } else {  // the totals of the frame being written (no collective call on a failing path)
      try {
        onRoot(false, record);
      } catch (const IoError&) {  // record() throws none
      }
    }
    return kExitIo;
  }

 private:
  double wallSeconds() const { return st_.wallSeconds + std::chrono::duration<double>(Clock::now() - t0_).count(); }
  // The cost of the whole run, as wall_seconds: the sessions before (from the checkpoint) and this one.
  std::vector<EffectTiming> effectSeconds() const {
    std::vector<EffectTiming> all = sim_.timings();
    for (const auto& before : st_.effectSeconds) {
      auto it = std::find_if(all.begin(), all.end(), [&](const EffectTiming& t) { return t.name == before.name; });
      if (it != all.end())
        it->seconds += before.seconds;
      else
        all.push_back(before);
    }
    return all;
  }
  double neighbourSeconds() const { return st_.neighbourSeconds + sim_.neighbourSeconds(); }
  long neighbourBuilds() const { return st_.neighbourBuilds + sim_.neighbourBuilds(); }

  void describeRun() {
    const Scene& s = sim_.scene();
    std::ostringstream os;
    os << "case " << s.caseName << " (" << s.path << "): dr = " << s.dr << " m, h = " << s.h() << " m ("
       << kernelName(s.kernel) << "), c0 = " << sim_.constants().c0 << " m/s, " << totals_.total << " particles, "
       << threads_ << " thread(s)" << (opt_.threads > 0 ? "" : " at most (one when that is faster, measured)");
    if (comm_.distributed()) os << " on each of " << comm_.size() << " MPI ranks (slabs along x)";
    log_.line(os.str());
    long boundary = totals_.total;  // every particle but the fluid (walls, dummies, inflow buffer)
    std::string line = "particles:";
    for (std::size_t p = 0; p < totals_.perPhase.size(); ++p) {
      line += " " + sim_.phases()[p].name + " " + std::to_string(totals_.perPhase[p]);
      boundary -= totals_.perPhase[p];
    }
    log_.line(line + ", wall/dummy " + std::to_string(boundary));
    for (const FillReport& f : sim_.fillReports()) {
      std::ostringstream fill;
      fill << "fill " << f.name << ": " << f.particles << " particles";
      if (f.particles > 0)
        fill << ", x " << f.extent.min[0] << " to " << f.extent.max[0] << " m, z " << f.extent.min[1] << " to "
             << f.extent.max[1] << " m";
      log_.line(fill.str());
    }
    std::string active;
    for (const auto& e : sim_.effects()) active += (active.empty() ? "" : ", ") + std::string(e->name());
    log_.line("active effects: " + active);
  }

  /// Writes a frame of the state last evaluated, after the Output effects (fields only frames show). On
  /// several ranks rank 0 gathers it into one file, or (from [output] gather_below particles on) every rank
  /// writes its piece; the checkpoint the same way.
  void writeOutput() {
    sim_.evaluateOutput(st_.time);
    reduceStats();
    frameValues_ = sim_.frameValues();
    totals_ = particleTotals(sim_);
    if (comm_.distributed() && totals_.total >= sim_.scene().output.gatherBelow) {
      writePieces();
    } else {
      onRoot(true, [&] { writeFrame(); });
    }
    if (!comm_.root()) {  // the frame counters the root advanced
      ++st_.frame;
      st_.nextOutput = nextOutputAfter(sim_.scene().time, st_.time);
    }
  }

  FrameInfo frameInfo() const {
    const Scene& s = sim_.scene();
    return {st_.time, s.dr, s.h(), s.caseName, &sim_.phases(), s.output.fields, s.output.float64, s.output.compressionLevel};
  }

  /// The frame, its .pvd entry, the checkpoint and the summary (on several ranks: rank 0, gathered state).
  void writeFrame() {
    const std::string name = frameName(st_.frame);
    writeVtu(dir_ + "/" + name, sim_.particles(), frameInfo());
    listFrame(name);
    writeCheckpointKeeping();  // on several ranks: the whole state, gathered (docs/parallel.md)
    writeSummary("running");
  }

  /// A frame in pieces: every rank's piece and rank 0's .pvtu, then the checkpoint in parts.
  void writePieces() {
    const std::string name = frameName(st_.frame, true);
    writeFramePieces(dir_, name, sim_, frameInfo(), comm_);
    onRoot(false, [&] { listFrame(name); });
    writeCheckpointParts(dir_ + "/checkpoint/" + checkpointName(st_.step), sim_, savedState(), comm_);
    onRoot(false, [&] {
      removeOldCheckpoints();
      writeSummary("running");
    });
  }

  /// The .pvd entry of the frame just written and the frame counters.
  void listFrame(const std::string& name) {
    try {
      pvd_.add(st_.time, name);
    } catch (const IoError&) {  // keep frames/ to what the .pvd lists (a restart writes this frame again)
      pvd_.entries().pop_back();
      std::error_code ignored;
      fs::remove(dir_ + "/" + name, ignored);
      throw;
    }
    st_.frames = pvd_.entries();
    st_.frameValues.push_back(frameValues_);
    ++st_.frame;
    st_.nextOutput = nextOutputAfter(sim_.scene().time, st_.time);
  }

  /// Runs `write` on rank 0 only, with every rank's particles gathered into the Simulation when `gathered`
  /// (the frame and summary writers then see the state of one rank, in its order); an error there is
  /// thrown as IoError on every rank, so that all stop together. One rank: `write` as it is.
  template <class F>
  void onRoot(bool gathered, F&& write) {
    if (!comm_.distributed()) return write();
    if (gathered) sim_.gatherParticles(whole_);
    std::string error;
    if (comm_.root()) {
      if (gathered) sim_.swapParticles(whole_);
      try {
        write();
      } catch (const std::exception& e) {
        error = std::string(e.what()).empty() ? "output failed on rank 0" : e.what();
      }
      if (gathered) sim_.swapParticles(whole_);
    }
    error = comm_.broadcast(error, 0);
    if (!error.empty()) throw IoError(error);
  }

  /// The per-step density bounds of every rank (min and max: exact in any order).
  void reduceStats() {
    comm_.minimum(st_.rhoRatioMin);
    comm_.maximum(st_.rhoRatioMax);
  }

  /// A step threw on some rank (a non-finite position met by the cell list): the other ranks may be waiting
  /// in an exchange, so the whole job ends here, with the rank and the reason on stderr.
  [[noreturn]] void abortRanks(double tStart, const std::string& what) {
    std::cerr << "sph-solve: rank " << comm_.rank() << " of " << comm_.size() << ": the step from t = " << tStart
              << " s failed: " << what << "; the frames listed in " << dir_ << "/particles.pvd are complete\n";
    comm_.abort(kExitUnstable);
  }

  /// The watchdog stopped a run on several ranks: the lowest rank with offenders writes the diagnosis.
  int failDistributed(double tStart, double dt) {
    const std::optional<WatchdogFailure> f = watchdog_.check(sim_);
    const int writer = comm_.firstRankWith(f.has_value());
    sim_.evaluateOutput(st_.time);  // the offenders' fields (each rank its own)
    std::ostringstream os;
    std::string offenders;
    if (comm_.rank() == writer) {
      os << "unstable at step " << st_.step << ", t = " << st_.time << " s (the step from t = " << tStart
         << " s with dt = " << dt << " s), on rank " << writer << " of " << comm_.size() << ": "
         << Watchdog::describe(sim_, *f);
      try {  // the offenders this rank found and their neighbours (ghosts included), as on one rank
        createDirectories(dir_ + "/failure");
        writeOffenders(dir_ + "/failure/offenders.vtu", sim_, *f, st_.time);
        offenders = "; the offenders and their neighbours are in " + dir_ + "/failure/offenders.vtu";
      } catch (const std::exception& e) {
        offenders = "; the offenders could not be written (" + std::string(e.what()) + ")";
      }
    }
    // The replay of the step's first evaluation on every rank (a collective evaluation), unless a rank's
    // particles changed after the step (inflow, outflow, ghosts chosen again).
    const bool replayed = !comm_.any(!pc_.restoreStart(sim_.particles()));
    std::string culprit;
    if (replayed) {
      try {
        culprit = sim_.evaluate(tStart, dt, true);  // every rank names the same effect
      } catch (const std::runtime_error&) {  // every rank throws together (the ghosts' margin is reduced)
      }
    }
    if (comm_.rank() == writer) {
      os << replaySentence(replayed, culprit, tStart);
      os << "the last good frame is ";
    }
    std::string text = comm_.broadcast(os.str(), writer);
    offenders = comm_.broadcast(offenders, writer);
    totals_ = particleTotals(sim_);
    onRoot(false, [&] {  // rank 0 holds the frame list
      std::ostringstream last;
      last << (st_.frames.empty() ? "(none)" : st_.frames.back().file) << " at t = "
           << (st_.frames.empty() ? 0.0 : st_.frames.back().time) << " s";
      text += last.str() + offenders;
      createDirectories(dir_ + "/failure");
      writeFileAtomically(dir_ + "/failure/diagnosis.txt", text + "\n");
      writeSummary("failed", text);
      log_.line("sph-solve: " + text);
    });
    return kExitUnstable;
  }

  /// The run state a checkpoint holds: with the cost so far.
  RunState savedState() const {
    RunState saved = st_;
    saved.wallSeconds = wallSeconds();
    saved.effectSeconds = effectSeconds();
    saved.neighbourSeconds = neighbourSeconds();
    saved.neighbourBuilds = neighbourBuilds();
    return saved;
  }

  void writeCheckpointKeeping() {
    writeCheckpoint(dir_ + "/checkpoint/" + checkpointName(st_.step), sim_, savedState());
    removeOldCheckpoints();
  }

  /// Keeps the newest [output] checkpoints_kept checkpoints (a manifest with its parts).
  void removeOldCheckpoints() {
    const std::string dir = dir_ + "/checkpoint";
    std::vector<std::string> all;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".bin") all.push_back(e.path().string());
    std::sort(all.begin(), all.end());
    const std::size_t keep = static_cast<std::size_t>(sim_.scene().output.checkpointsKept);
    for (std::size_t k = 0; k + keep < all.size(); ++k) removeCheckpoint(all[k]);
  }

  void writeSummary(const std::string& status, const std::string& failure = "") {
    SummaryContext c{status, threads_, comm_.size(), wallSeconds(), endTime_, failure, effectSeconds(),
                     neighbourSeconds(), neighbourBuilds(), choice_.stepsOnOne(), totals_};
    writeFileAtomically(dir_ + "/summary.json", summaryJson(sim_, st_, c));
  }

  void reportTimings() {
    const std::vector<EffectTiming> timings = effectSeconds();
    double total = neighbourSeconds();
    for (const auto& t : timings) total += t.seconds;
    char buf[160];
    log_.line("wall time per effect:");
    for (const auto& t : timings) {
      std::snprintf(buf, sizeof buf, "  %-20s %9.2f s  %5.1f %%", t.name.c_str(), t.seconds,
                    total > 0 ? 100.0 * t.seconds / total : 0.0);
      log_.line(buf);
    }
    std::snprintf(buf, sizeof buf, "  %-20s %9.2f s  %5.1f %%", "neighbour search", neighbourSeconds(),
                  total > 0 ? 100.0 * neighbourSeconds() / total : 0.0);
    log_.line(buf);
    std::snprintf(buf, sizeof buf, "  total wall time %.2f s", wallSeconds());
    log_.line(buf);
  }

  int fail(double tStart, double dt, const std::string& exception) {
    ParticleSet& ps = sim_.particles();
    std::optional<WatchdogFailure> f = watchdog_.check(sim_);
    if (!f) {
      f = WatchdogFailure{"non-finite", {}, 0};
      for (std::size_t i = 0; i < ps.size() && f->particles.size() < Watchdog::kMaxOffenders; ++i)
        if (!std::isfinite(ps.x[i] + ps.z[i] + ps.vx[i] + ps.vz[i] + ps.rho[i])) f->particles.push_back(i);
      f->count = f->particles.size();
    }
    std::ostringstream os;
    os << "unstable at step " << st_.step << ", t = " << st_.time << " s (the step from t = " << tStart
       << " s with dt = " << dt << " s): " << Watchdog::describe(sim_, *f);
    if (!exception.empty()) os << "  (" << exception << ")\n";
    createDirectories(dir_ + "/failure");
    sim_.evaluateOutput(st_.time);
    writeOffenders(dir_ + "/failure/offenders.vtu", sim_, *f, st_.time);
    const bool replayed = pc_.restoreStart(ps);
    const std::string culprit = replayed ? sim_.evaluate(tStart, dt, true) : "";
    os << replaySentence(replayed, culprit, tStart);
    os << "the last good frame is " << (st_.frames.empty() ? "(none)" : st_.frames.back().file) << " at t = "
       << (st_.frames.empty() ? 0.0 : st_.frames.back().time) << " s; the offenders and their neighbours are in "
       << dir_ << "/failure/offenders.vtu";
    writeFileAtomically(dir_ + "/failure/diagnosis.txt", os.str() + "\n");
    totals_ = particleTotals(sim_);
    writeSummary("failed", os.str());
    log_.line("sph-solve: " + os.str());
    return kExitUnstable;
  }

  const RunOptions& opt_;
  Simulation& sim_;
  std::string dir_;
  Watchdog watchdog_;
  PvdSeries pvd_;
  PredictorCorrector pc_;
  RunLog log_;
  RunState st_;
  int threads_;
  ThreadChoice choice_;
  double endTime_ = sim_.scene().time.end;  // s; with --steps the time the last step reached
  long sessionSteps_ = 0;
  bool evaluated_ = true;
  Clock::time_point t0_ = Clock::now();
  const Comm& comm_ = Comm::world();
  ParticleSet whole_;  // rank 0 of several: every rank's particles, while a frame or the summary is written
  ParticleTotals totals_;  // of every rank, as of the last frame (or the end, a failure)
  std::vector<std::pair<std::string, double>> frameValues_;  // of the frame being written
};

}  // namespace

int runPrepared(const RunOptions& opt, Simulation& sim, const std::string& dir) {
  Runner runner(opt, sim, dir);
  try {
    if (opt.restart)
      runner.resume();
    else
      runner.startFresh();
    return runner.run();
  } catch (const IoError& e) {
    return runner.ioFailure(e);
  }
}

}  // namespace sedsph
