#pragma once
// The run summary (RUN/summary.json, docs/output-format.md): particles per phase, steps, wall time,
// per-effect time, dt limiter counts, min/max rho/rho0, largest speed and mass per phase, events.
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "run/checkpoint.hpp"

namespace sedsph {

/// Starts the per-phase statistics of RunState (mass at the start, rho/rho0 extremes, largest speed).
/// Collective on ranks.
void startStats(const Simulation& sim, RunState& st);
/// Whether phase p has had a particle to sample (its statistics are then numbers, else null).
inline bool phaseSampled(const RunState& st, std::size_t p) { return st.rhoRatioMin[p] <= st.rhoRatioMax[p]; }
/// Folds the current state into the rho/rho0 extremes and the largest speeds (called every step).
void sampleStats(const Simulation& sim, RunState& st);

/// The fluid's mass per phase, kg per m; on several ranks every rank's, summed in the order of one rank's
/// storage (a collective call on each rank's own particles).
std::vector<double> massPerPhase(const Simulation& sim);

/// The particle counts and masses summary.json reports, of every rank (collective, as massPerPhase).
struct ParticleTotals {
  long total = 0;
  long kinds[4] = {0, 0, 0, 0};  // by Kind
  std::vector<long> perPhase;    // fluid particles
  std::vector<double> mass;      // kg per m, fluid
};
ParticleTotals particleTotals(const Simulation& sim);

struct SummaryContext {
  std::string status;  // running | complete | failed
  int threads = 1;  // OpenMP threads of each rank
  int ranks = 1;    // MPI ranks
  double wallSeconds = 0.0;
  double timeEnd = 0.0;
  std::string failure;  // diagnosis when failed, the signal and how to continue when stopped ("stop")
  // The cost over the whole run (every session, as wallSeconds): per effect, neighbour search, builds.
  std::vector<EffectTiming> effectSeconds;
  double neighbourSeconds = 0.0;
  long neighbourBuilds = 0;
  long stepsOnOneThread = 0;  // this session's steps that ran on one of the `threads` (ThreadChoice)
  ParticleTotals totals;      // as of the summary's state (particleTotals)
};

std::string summaryJson(const Simulation& sim, const RunState& st, const SummaryContext& c);

}  // namespace sedsph
