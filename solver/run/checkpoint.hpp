#pragma once
// Restart files: everything needed to continue a run and produce the same bytes as an uninterrupted
// one: every particle array (effect fields included), time and counters, the frames written so far and
// each effect's own state (inflow clocks, recycling pools). Binary, little-endian, versioned; written
// to a temporary name and renamed, so a checkpoint on disk is always whole.
#include <map>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "io/pvd_series.hpp"

namespace sedsph {

struct RunState {
  double time = 0.0;         // s
  long step = 0;
  long frame = 0;            // index of the next frame to write
  double nextOutput = 0.0;   // s
  double wallSeconds = 0.0;  // spent before this session
  std::map<std::string, long> limiterCounts;
  std::vector<PvdSeries::Entry> frames;
  /// What the effects recorded with each frame (Effect::frameValues), one list per entry of `frames`.
  std::vector<std::vector<std::pair<std::string, double>>> frameValues;
  // Per-phase statistics over the whole run (summary.json): rho/rho0 extremes, mass at the start, and the
  // largest speed of the phase's fluid particles after any step, m/s (checkpoints before version 7 do not
  // hold it: a run resumed from one counts it from the restart).
  std::vector<double> rhoRatioMin, rhoRatioMax, massStart, speedMax;
  // Cost spent before this session (summary.json adds this session's): wall time per effect, s, the
  // neighbour search's time, s, and its list builds. Zero from checkpoints of version 2.
  std::vector<EffectTiming> effectSeconds;
  double neighbourSeconds = 0.0;
  long neighbourBuilds = 0;
};

void writeCheckpoint(const std::string& path, const Simulation& sim, const RunState& state);
/// The bytes writeCheckpoint writes.
std::string checkpointBytes(const Simulation& sim, const RunState& state);
/// Restores particles and effect states into `sim` (built from the same scene) and returns the run
/// state. A manifest of a checkpoint written in parts by several ranks (run/checkpoint_parts) is read whole. Throws SceneError if it belongs to another scene, std::runtime_error if the file is damaged
/// (then `sim` may hold part of it: read another checkpoint into it, or none).
RunState readCheckpoint(const std::string& path, Simulation& sim);

/// The checkpoints in `dir`, newest first (none: empty).
std::vector<std::string> checkpointsNewestFirst(const std::string& dir);

/// Restores into `sim` the newest checkpoint of the run directory `runDir` that reads whole and sets
/// `path` to it; a damaged one (a disk that filled, a file cut short) is skipped and its error added to
/// `damaged`. Throws SceneError if the run belongs to another scene, std::runtime_error if none reads.
RunState readNewestCheckpoint(const std::string& runDir, Simulation& sim, std::string& path,
                              std::vector<std::string>& damaged);

}  // namespace sedsph
