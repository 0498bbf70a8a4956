#pragma once
// One interface for every physical effect. A scene lists its effects by name; only those are built
// and run. Effects keep no per-particle state outside the ParticleSet (they register fields in
// ParticleSet::extra), so sorting and recycling cannot desynchronise them.
// Every effect runs on several MPI ranks too (docs/parallel.md), where ps holds the rank's own particles
// and its ghosts (ps.isGhost), in the order of one rank: a term over a particle's neighbours needs nothing
// more; what an effect adds up over particles, or keeps of them, goes through ctx.ranks() (sums in key
// order, removal across ranks), and a post-step effect that reads its neighbours after the step calls
// ctx.ranks().refreshGhosts first. A new effect gets a scene in tests/mpi that runs it on 2 and 3 ranks.
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/kernel.hpp"
#include "core/velocity_gradient.hpp"
#include "core/neighbours.hpp"
#include "core/particle_set.hpp"
#include "core/phase.hpp"
#include "parallel/ranks.hpp"

namespace sedsph {

/// When an effect runs within one force evaluation, in this order:
/// Kinematics (prescribed motion) -> neighbour search -> Closure (rho -> p, flags) ->
/// Boundary (wall pressure and ghost velocity from the fluid) -> Rheology (mu_eff, rigid flags, eddy
/// viscosity: they need p and the velocity gradient with the walls' no-slip) -> Force (accelerations,
/// density rate). PostStep effects run once after each full step (inflow, outflow, events).
/// Every effect but PostStep ones must be a pure function of the state and t: the integrator may reuse
/// an evaluation (restart equality depends on it). Output effects compute fields that only the frames
/// show and no effect reads (the free-surface flag): they run for the state a frame records
/// (Simulation::evaluateOutput), not in every evaluation. Diagnostic effects never run in a step: they only
/// measure the state of each frame (frameValues).
enum class Stage { Kinematics, Closure, Boundary, Rheology, Force, PostStep, Output, Diagnostic };

/// Everything an effect may read or write during one evaluation.
struct StepContext {
  ParticleSet& ps;
  const Neighbours& nb;
  const Kernel& kernel;
  const PhaseTable& phases;
  const RunConstants& run;
  double t;   // time of the state being evaluated, s
  double dt;  // the step being taken, s (0 before the first step is chosen)
  LazyVelocityGradient* gradient = nullptr;
  const Ranks* ranksOrNull = nullptr;  // on several ranks, the Simulation's

  /// The SPH velocity gradient of this evaluation (computed on first use).
  const VelocityGradient& velocityGradient() { return gradient->get(ps, nb); }
  /// The run's ranks (one rank when none was given).
  const Ranks& ranks() const {
    static const Ranks kOne;
    return ranksOrNull ? *ranksOrNull : kOne;
  }
};

struct TimeStepLimit {
  double dt;                   // s
  std::string_view criterion;  // "cfl", "viscous", "force", ...
};

/// Numbers an effect adds to the run summary: values (e.g. mass entered, kg) and events (named
/// times in s, e.g. "overtopping_start").
struct EffectReport {
  std::vector<std::pair<std::string, double>> values;
  std::vector<std::pair<std::string, double>> events;
};

struct PairTerms;  // effects/pair_terms.hpp

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string_view name() const = 0;
  virtual Stage stage() const = 0;
  /// Registers the per-particle fields the effect owns (called once, before the run).
  virtual void declareFields(FieldRegistry&) {}
  /// Adds what the effect needs to the initial state (e.g. the inflow buffer); once, for a fresh run.
  virtual void start(StepContext&) {}
  virtual void apply(StepContext& ctx) = 0;
  /// In the Force stage, an effect of any stage may add one pair term (effects/pair_terms.hpp): it binds the
  /// term to this evaluation, puts it in its slot and returns true. The pass over the pairs then sums it
  /// with the others; a Force-stage effect that offers a term has no apply() of its own.
  virtual bool offerPairTerm(StepContext&, PairTerms&) { return false; }
  /// This effect gives the wall and dummy particles their pressure and no-slip velocity (a scene with walls
  /// needs one).
  virtual bool treatsWalls() const { return false; }
  /// The largest stable step this effect allows for the current state, if it limits it.
  virtual std::optional<TimeStepLimit> maxDt(const StepContext&) const { return std::nullopt; }
  /// State that must survive a restart (clocks, counters). Binary, written by io/checkpoint.
  virtual void save(std::ostream&) const {}
  virtual void load(std::istream&) {}
  virtual void report(EffectReport&) const {}
  /// Numbers the effect records with every frame (summary.json "frame_values"), from the state of the
  /// frame's evaluation. On several ranks every rank calls it with its own particles (ghosts marked): a sum
  /// goes through the Ranks, so that each rank records the values of one rank.
  virtual void frameValues(const ParticleSet&, const Ranks&, std::vector<std::pair<std::string, double>>&) const {}
};

}  // namespace sedsph
