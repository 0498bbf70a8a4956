#include "run/runner_loop.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "durable_file.hpp"
#include "engine/watchdog.hpp"
#include "integrate/predictor_corrector.hpp"
#include "parallel/comm.hpp"
#include "run/checkpoint.hpp"
#include "run/checkpoint_parts.hpp"
#include "run/failure_report.hpp"
#include "run/run_dir.hpp"
#include "run/run_log.hpp"
#include "run/run_output.hpp"
#include "run/stop_request.hpp"
#include "run/summary.hpp"
#include "run/thread_choice.hpp"

namespace sedsph {

namespace {

using Clock = std::chrono::steady_clock;

class Runner {
 public:
  Runner(const RunOptions& opt, Simulation& sim, std::string dir)
      : opt_(opt), sim_(sim), dir_(std::move(dir)), watchdog_(sim), choice_(omp_get_max_threads(), opt.threads > 0),
        out_(sim, st_, log_, dir_, choice_.threads(), opt.threads > 0, choice_) {}

  void startFresh() {
    log_.setQuiet(opt_.quiet || !comm_.root());
    startStats(sim_, st_);
    out_.updateTotals();
    out_.onRoot(false, [&] {
      createDirectories(dir_);
      writeRunMarker(dir_);
      createDirectories(dir_ + "/frames");
      createDirectories(dir_ + "/checkpoint");
      writeFileAtomically(dir_ + "/scene.toml", sim_.scene().root.dump());
      log_.open(dir_ + "/log.txt", false);
      out_.describeRun();
    });
    sim_.evaluate(0.0, 0.0);
    out_.writeOutput();
  }

  void resume() {
    // The newest checkpoint that reads whole; a damaged one is skipped with a warning. On several ranks every
    // rank reads it (the whole state, as one rank writes it) and then keeps its slab: any rank count resumes.
    std::string ckpt;
    std::vector<std::string> damaged;
    st_ = readNewestCheckpoint(dir_, sim_, ckpt, damaged);
    st_.nextOutput = nextOutputAfter(sim_.scene().time, st_.time);  // the end time may have changed (--end)
    sim_.distribute(comm_);
    out_.pvd().entries() = st_.frames;
    log_.setQuiet(opt_.quiet || !comm_.root());
    out_.updateTotals();
    const long parts = checkpointRanks(ckpt);
    out_.onRoot(false, [&] {
      log_.open(dir_ + "/log.txt", true);
      for (const auto& d : damaged) log_.line("warning: skipped " + d);
      log_.line("restart from " + ckpt + (parts > 0 ? " (in the parts of " + std::to_string(parts) + " ranks)" : "") +
                " at t = " + std::to_string(st_.time) + " s, step " + std::to_string(st_.step) +
                (comm_.distributed() ? " on " + std::to_string(comm_.size()) + " MPI ranks" : "") +
                (parts > 0 && parts != comm_.size() ? ": the particles redistributed over the ranks" : ""));
      out_.describeRun();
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
      if (lastStep) out_.setEndTime(st_.time);
      const bool frame = lastStep || st_.time >= target * (1.0 - kTimeEps) - kTimeEps * ts.outputInterval;
      if (frame) {
        sim_.evaluate(st_.time, 0.0);  // closure fields of the state written; reused by the next step
        evaluated_ = true;
        out_.writeOutput();
      }
      if (lastStep) break;
      const bool more = st_.time < ts.end * (1.0 - kTimeEps);  // a run at its end completes
      if (comm_.any(stopSignal() != 0) && more && (frame || !carriesRates())) return stop(frame);
    }
    out_.finish();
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
          out_.writeSummary("failed", message);
        } catch (const IoError& again) {
          message += " (summary.json could not be updated either: " + std::string(again.what()) + ")";
        }
      }
      log_.error("sph-solve: " + message);
    };
    if (!comm_.distributed()) {
      out_.updateTotals();
      record();
    } else {  // the totals of the frame being written (no collective call on a failing path)
      try {
        out_.onRoot(false, record);
      } catch (const IoError&) {  // record() throws none
      }
    }
    return kExitIo;
  }

 private:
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
    out_.updateTotals();
    out_.onRoot(false, [&] {  // rank 0 holds the frame list
      std::ostringstream last;
      last << (st_.frames.empty() ? "(none)" : st_.frames.back().file) << " at t = "
           << (st_.frames.empty() ? 0.0 : st_.frames.back().time) << " s";
      text += last.str() + offenders;
      createDirectories(dir_ + "/failure");
      writeFileAtomically(dir_ + "/failure/diagnosis.txt", text + "\n");
      out_.writeSummary("failed", text);
      log_.line("sph-solve: " + text);
    });
    return kExitUnstable;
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
    out_.updateTotals();
    out_.writeSummary("failed", os.str());
    log_.line("sph-solve: " + os.str());
    return kExitUnstable;
  }

  /// The one-evaluation scheme starts a step from the previous corrector's rates, which no checkpoint
  /// holds: a stop asked for waits for the next frame, whose state is evaluated afresh (as a restart does).
  bool carriesRates() {
    if (sim_.scene().time.scheme != TimeScheme::OneEvaluation) return false;
    if (!stopNoted_)
      log_.line("sph-solve: " + std::string(stopSignalName(stopSignal())) + " at t = " + std::to_string(st_.time) +
                " s: the one-evaluation scheme stops at its next frame, t = " + std::to_string(st_.nextOutput) +
                " s (a checkpoint between frames would lose its last rates); a second signal stops it at once, "
                "without a checkpoint after the last frame");
    stopNoted_ = true;
    return true;
  }

  /// A stop asked for by a signal (run/stop_request.hpp): the checkpoint of this step (a frame has just
  /// written its own), the summary "stopped", and how to continue.
  int stop(bool atFrame) {
    if (!atFrame) out_.writeCheckpointNow();
    std::ostringstream end;  // 15 digits give back any end a user typed
    if (opt_.end) end << " --end " << std::setprecision(15) << *opt_.end;
    std::ostringstream os;
    os << "stopped by " << (stopSignal() != 0 ? stopSignalName(stopSignal()) : "a signal to another rank")
       << " at t = " << st_.time << " s, step " << st_.step << ", with a checkpoint there; sph-solve "
       << sim_.scene().path << " --restart " << dir_ << end.str()
       << " continues the run to the bytes of an uninterrupted one";
    out_.updateTotals();
    out_.onRoot(false, [&] { out_.writeSummary("stopped", os.str()); });
    log_.line("sph-solve: " + os.str());
    return kExitStopped;
  }

  const RunOptions& opt_;
  Simulation& sim_;
  std::string dir_;
  Watchdog watchdog_;
  PredictorCorrector pc_;
  RunLog log_;
  RunState st_;
  ThreadChoice choice_;
  RunOutput out_;  // after st_, log_ and choice_, which it refers to
  long sessionSteps_ = 0;
  bool evaluated_ = true;
  bool stopNoted_ = false;  // a stop asked for was logged (the one-evaluation scheme waits for its frame)
  const Comm& comm_ = Comm::world();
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
