#pragma once
// The state of a run and the evaluation of its effects: particles, neighbours, phases, constants and
// the effects the scene lists. The integrator (integrate/predictor_corrector) is the one place that
// advances time; it calls evaluate() for the rates and chooseDt() for the step.
#include <array>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scene/initial_state.hpp"
#include "core/neighbour_list.hpp"
#include "scene/scene.hpp"
#include "effects/effect.hpp"
#include "parallel/decomposition.hpp"

namespace sedsph {

struct EffectTiming {
  std::string name;
  double seconds = 0.0;
};

class Simulation {
 public:
  /// Builds the initial state and the scene's effects. Throws SceneError on bad input.
  explicit Simulation(Scene scene);

  /// Rates (ax, az, drho) for the current positions at time t: kinematics, neighbour search,
  /// closures, boundary, forces. With `checkEach`, returns the name of the first effect after
  /// which some particle (of any rank) holds a non-finite value (the watchdog's diagnosis), else "".
  /// The neighbour list of an earlier evaluation is kept where its skin still covers the motion (see
  /// NeighbourList); the results do not depend on when it was built (see Neighbours).
  std::string evaluate(double t, double dt, bool checkEach = false);
  /// Runs the Output effects (fields only the frames show) for the state last evaluated: before a frame.
  void evaluateOutput(double t);
  /// Runs the post-step effects (inflow, outflow, events) after a completed step.
  void postStep(double t, double dt);
  /// The stable step for the state last evaluated: min over the acoustic CFL limit, the force
  /// limit and every effect's limit (or the scene's fixed dt). The limiter is recorded.
  TimeStepLimit chooseDt(double t) const;
  /// Reorders all particles by cell (memory locality for the neighbour loops); on several ranks, the same
  /// order across the ranks, with particles migrating to the rank that owns their cell column.
  void sortByCell();
  /// The start of a step: the cell sort when `sort`; on several ranks otherwise the ghosts chosen again if
  /// the particles have moved far enough. Returns whether the storage changed (the rates must be evaluated).
  bool beginStep(bool sort);
  /// Splits the run over the ranks of `comm` (docs/parallel.md): from here each rank steps its slab, with
  /// ghosts around it. Throws SceneError when the scene needs what is not distributed yet. One rank: no-op.
  void distribute(const Comm& comm);
  const Decomposition* decomposition() const { return decomposition_.get(); }
  /// On several ranks: rank 0 receives every rank's particles in the order of one rank (see Decomposition).
  void gatherParticles(ParticleSet& whole) const;
  /// Exchanges the particles with `other` (rank 0 shows the gathered state to the frame and summary writers).
  void swapParticles(ParticleSet& other) { std::swap(ps_, other); }

  ParticleSet& particles() { return ps_; }
  const ParticleSet& particles() const { return ps_; }
  const Neighbours& neighbours() const { return list_.pairs(); }
  const Scene& scene() const { return scene_; }
  const PhaseTable& phases() const { return phases_; }
  const RunConstants& constants() const { return run_; }
  const Kernel& kernel() const { return kernel_; }
  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  /// Each fill's particle count and extent as the initial state placed them.
  const std::vector<FillReport>& fillReports() const { return fillReports_; }
  /// Wall time per effect; the effects summed in the fused pass share one entry, "pair pass (names)", and
  /// the velocity gradient that effects read has one of its own, "velocity gradient (for names)".
  std::vector<EffectTiming> timings() const;
  double neighbourSeconds() const { return neighbourSeconds_; }
  /// Of neighbourSeconds(): the pairs' kernel values (W, F) computed for each evaluation, s.
  double kernelSeconds() const { return list_.kernelSeconds(); }
  long neighbourBuilds() const { return list_.builds(); }  // list builds so far (the others were refreshes)
  /// What the effects record with a frame of the state last evaluated (Effect::frameValues). On several
  /// ranks a collective call, on every rank's own particles (not on a gathered state).
  std::vector<std::pair<std::string, double>> frameValues() const;
  /// What the effects see of the ranks (one rank: the single-rank operations).
  const Ranks& ranks() const { return ranks_; }
  /// Names of the fields that can be written (core fields and the effects' fields).
  std::vector<std::string> outputFieldNames() const;

 private:
  void runStage(Stage stage, StepContext& ctx, bool checkEach, std::string& culprit);
  /// The clocks before an effect's apply(), for charge().
  struct EffectClock {
    std::chrono::steady_clock::time_point start;
    double gradientSeconds;
    long gradientReads;
  };
  EffectClock startClock() const;
  /// Adds the wall time since `clock` to effect e's, but for the velocity gradient it computed meanwhile.
  void charge(std::size_t e, const EffectClock& clock);
  /// Whether some particle of some rank holds a non-finite state or rate (collective on several ranks:
  /// every rank names the same effect).
  bool nonFiniteOnAnyRank() const;
  /// The Force stage: body forces, then the pair terms that any effect offers, fused or one by one.
  void runForces(StepContext& ctx, bool checkEach, std::string& culprit);

  Scene scene_;
  std::vector<FillReport> fillReports_;
  ParticleSet ps_;
  RunConstants run_;
  PhaseTable phases_;
  Kernel kernel_;
  NeighbourList list_;
  std::vector<std::unique_ptr<Effect>> effects_;
  std::vector<double> effectSeconds_;
  std::vector<bool> fused_;  // effects whose pair term the fused pass has summed
  std::vector<bool> readsGradient_;  // effects that have read the velocity gradient
  std::vector<int> termOf_;  // per effect: the index in PairTermList of the term it offers, or -1
  double pairPassSeconds_ = 0.0;
  double neighbourSeconds_ = 0.0;
  LazyVelocityGradient gradient_;
  CellList sortCells_;
  std::vector<std::uint32_t> order_;
  std::unique_ptr<Decomposition> decomposition_;  // several ranks only
  Ranks ranks_;                                   // what the effects see of them
};

/// Index of the first particle (not a ghost) with a non-finite state or rate, or -1.
long firstNonFinite(const ParticleSet& ps);

}  // namespace sedsph
