#include "run/run_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "run/checkpoint_parts.hpp"
#include "run/frame_pieces.hpp"

namespace sedsph {

namespace fs = std::filesystem;

namespace {
std::string checkpointName(long step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "ckpt_%012ld.bin", step);
  return buf;
}
}  // namespace

std::string frameName(long k, bool pieces) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frames/frame_%06ld.%s", k, pieces ? "pvtu" : "vtu");
  return buf;
}

double nextOutputAfter(const TimeSpec& ts, double t) {
  const double slack = kTimeEps * ts.outputInterval;
  double next = (std::floor((t + slack) / ts.outputInterval) + 1.0) * ts.outputInterval;
  for (double extra : ts.outputTimes)
    if (extra > t + slack) next = std::min(next, extra);
  return std::min(next, ts.end);
}

RunOutput::RunOutput(Simulation& sim, RunState& st, RunLog& log, std::string dir, int threads, bool threadsFixed,
                     const ThreadChoice& choice)
    : sim_(sim), st_(st), log_(log), dir_(std::move(dir)), threads_(threads), threadsFixed_(threadsFixed),
      choice_(choice), pvd_(dir_ + "/particles.pvd") {}

double RunOutput::wallSeconds() const {
  return st_.wallSeconds + std::chrono::duration<double>(Clock::now() - t0_).count();
}

std::vector<EffectTiming> RunOutput::effectSeconds() const {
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

void RunOutput::describeRun() {
  const Scene& s = sim_.scene();
  std::ostringstream os;
  os << "case " << s.caseName << " (" << s.path << "): dr = " << s.dr << " m, h = " << s.h() << " m ("
     << kernelName(s.kernel) << "), c0 = " << sim_.constants().c0 << " m/s, " << totals_.total << " particles, "
     << threads_ << " thread(s)" << (threadsFixed_ ? "" : " at most (one when that is faster, measured)");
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

// On several ranks rank 0 gathers the frame into one file, or (from [output] gather_below particles on)
// every rank writes its piece; the checkpoint the same way.
void RunOutput::writeOutput() {
  sim_.evaluateOutput(st_.time);
  reduceStats();
  frameValues_ = sim_.frameValues();
  updateTotals();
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

void RunOutput::writeCheckpointNow() {
  reduceStats();
  updateTotals();
  if (comm_.distributed() && totals_.total >= sim_.scene().output.gatherBelow) {
    writeCheckpointParts(dir_ + "/checkpoint/" + checkpointName(st_.step), sim_, savedState(), comm_);
    onRoot(false, [&] { removeOldCheckpoints(); });
  } else {
    onRoot(true, [&] { writeCheckpointKeeping(); });
  }
}

FrameInfo RunOutput::frameInfo() const {
  const Scene& s = sim_.scene();
  return {st_.time, s.dr, s.h(), s.caseName, &sim_.phases(), s.output.fields, s.output.float64, s.output.compressionLevel};
}

/// The frame, its .pvd entry, the checkpoint and the summary (on several ranks: rank 0, gathered state).
void RunOutput::writeFrame() {
  const std::string name = frameName(st_.frame);
  writeVtu(dir_ + "/" + name, sim_.particles(), frameInfo());
  listFrame(name);
  writeCheckpointKeeping();  // on several ranks: the whole state, gathered (docs/parallel.md)
  writeSummary("running");
}

/// A frame in pieces: every rank's piece and rank 0's .pvtu, then the checkpoint in parts.
void RunOutput::writePieces() {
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
void RunOutput::listFrame(const std::string& name) {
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

/// The per-step density bounds and largest speeds of every rank (min and max: exact in any order).
void RunOutput::reduceStats() {
  comm_.minimum(st_.rhoRatioMin);
  comm_.maximum(st_.rhoRatioMax);
  comm_.maximum(st_.speedMax);
}

/// The run state a checkpoint holds: with the cost so far.
RunState RunOutput::savedState() const {
  RunState saved = st_;
  saved.wallSeconds = wallSeconds();
  saved.effectSeconds = effectSeconds();
  saved.neighbourSeconds = neighbourSeconds();
  saved.neighbourBuilds = neighbourBuilds();
  return saved;
}

void RunOutput::writeCheckpointKeeping() {
  writeCheckpoint(dir_ + "/checkpoint/" + checkpointName(st_.step), sim_, savedState());
  removeOldCheckpoints();
}

/// Keeps the newest [output] checkpoints_kept checkpoints (a manifest with its parts).
void RunOutput::removeOldCheckpoints() {
  const std::string dir = dir_ + "/checkpoint";
  std::vector<std::string> all;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".bin") all.push_back(e.path().string());
  std::sort(all.begin(), all.end());
  const std::size_t keep = static_cast<std::size_t>(sim_.scene().output.checkpointsKept);
  for (std::size_t k = 0; k + keep < all.size(); ++k) removeCheckpoint(all[k]);
}

void RunOutput::writeSummary(const std::string& status, const std::string& failure) {
  SummaryContext c{status, threads_, comm_.size(), wallSeconds(), endTime_, failure, effectSeconds(),
                   neighbourSeconds(), neighbourBuilds(), choice_.stepsOnOne(), totals_};
  writeFileAtomically(dir_ + "/summary.json", summaryJson(sim_, st_, c));
}

void RunOutput::finish() {
  reduceStats();
  updateTotals();
  onRoot(false, [&] { writeSummary("complete"); });
  if (const Decomposition* d = sim_.decomposition()) {
    const long migrated = comm_.sum(d->migrated()),
               ghosts = comm_.sum(static_cast<long>(sim_.particles().size() - d->ownedCount()));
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
  reportFlowBounds();
  log_.line("done: " + std::to_string(st_.step) + " steps, " + std::to_string(st_.frames.size()) +
            " frames; open in ParaView: paraview " + dir_ + "/particles.pvd");
}

/// The largest speed and density variation each phase reached, against c0 (summary.json has them too).
void RunOutput::reportFlowBounds() {
  const auto& phases = sim_.phases();
  const double c0 = sim_.constants().c0;
  char buf[200];
  for (std::size_t p = 0; p < phases.size(); ++p) {
    if (!phaseSampled(st_, p)) continue;
    std::snprintf(buf, sizeof buf, "%s: largest speed %.3g m/s (Mach %.3f with c0 = %.4g m/s), rho/rho0 %.4f to %.4f",
                  phases[p].name.c_str(), st_.speedMax[p], st_.speedMax[p] / c0, c0, st_.rhoRatioMin[p],
                  st_.rhoRatioMax[p]);
    log_.line(buf);
  }
}

void RunOutput::reportTimings() {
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

}  // namespace sedsph
