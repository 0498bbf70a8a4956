#pragma once
// What a run writes into its directory as it goes (run/runner.cpp drives it): the frames (one file, or a
// piece per rank and a .pvtu), their .pvd collection, the checkpoints (the newest few kept), summary.json
// and the closing lines of the log with the cost of the run. On several ranks rank 0 writes, or every rank
// its piece; an error there is thrown on every rank as IoError, so that all stop together.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "durable_file.hpp"
#include "engine/simulation.hpp"
#include "io/pvd_series.hpp"
#include "io/vtu_writer.hpp"
#include "parallel/comm.hpp"
#include "run/checkpoint.hpp"
#include "run/run_log.hpp"
#include "run/summary.hpp"
#include "run/thread_choice.hpp"

namespace sedsph {

/// Output times closer than this fraction of an output interval count as reached (round-off of t += dt).
inline constexpr double kTimeEps = 1e-9;

/// frames/frame_NNNNNN.vtu, or .pvtu for a frame in pieces.
std::string frameName(long k, bool pieces = false);
/// The next output time after t: the next multiple of the interval, an explicit output time, or the end.
double nextOutputAfter(const TimeSpec& ts, double t);

class RunOutput {
 public:
  /// `st` and `log` belong to the run and outlive this; `threads`: the team's size (at most, unless fixed).
  RunOutput(Simulation& sim, RunState& st, RunLog& log, std::string dir, int threads, bool threadsFixed,
            const ThreadChoice& choice);

  PvdSeries& pvd() { return pvd_; }
  const std::string& dir() const { return dir_; }
  /// With --steps: the time the last step reached, reported as the run's end, s.
  void setEndTime(double t) { endTime_ = t; }

  /// The log's account of the run: scene, resolution, particles per phase and fill, the active effects.
  void describeRun();
  /// Writes a frame of the state last evaluated, after the Output effects (fields only frames show), with
  /// its .pvd entry, the checkpoint and the summary.
  void writeOutput();
  /// A checkpoint of the state as it stands between two frames (a stop asked for), gathered or in parts as
  /// the frames are.
  void writeCheckpointNow();
  /// summary.json with `status` (running | complete | stopped | failed) and, when stopped or failed, why.
  void writeSummary(const std::string& status, const std::string& failure = "");
  /// The end of a complete run: the summary, the decomposition's share, the cost per effect, where to look.
  void finish();
  /// The particle totals of every rank, for the next summary (collective on ranks).
  void updateTotals() { totals_ = particleTotals(sim_); }
  /// Wall time of the whole run so far (the sessions before, from the checkpoint, and this one), s.
  double wallSeconds() const;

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

 private:
  using Clock = std::chrono::steady_clock;
  // The cost of the whole run, as wallSeconds(): the sessions before (from the checkpoint) and this one.
  std::vector<EffectTiming> effectSeconds() const;
  double neighbourSeconds() const { return st_.neighbourSeconds + sim_.neighbourSeconds(); }
  long neighbourBuilds() const { return st_.neighbourBuilds + sim_.neighbourBuilds(); }
  FrameInfo frameInfo() const;
  void writeFrame();
  void writePieces();
  void listFrame(const std::string& name);
  void reduceStats();
  RunState savedState() const;
  void writeCheckpointKeeping();
  void removeOldCheckpoints();
  void reportTimings();
  void reportFlowBounds();

  Simulation& sim_;
  RunState& st_;
  RunLog& log_;
  std::string dir_;
  int threads_;
  bool threadsFixed_;
  const ThreadChoice& choice_;
  PvdSeries pvd_;
  const Comm& comm_ = Comm::world();
  double endTime_ = sim_.scene().time.end;  // s
  Clock::time_point t0_ = Clock::now();
  ParticleSet whole_;      // rank 0 of several: every rank's particles, while a frame or the summary is written
  ParticleTotals totals_;  // of every rank, as of the last frame (or the end, a failure)
  std::vector<std::pair<std::string, double>> frameValues_;  // of the frame being written
};

}  // namespace sedsph
