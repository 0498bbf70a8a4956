#pragma once
// The state of a run and the evaluation of its effects: particles, neighbours, phases, constants and
// the effects the scene lists. The integrator (integrate/predictor_corrector) is the one place that
// advances time; it calls evaluate() for the rates and chooseDt() for the step.
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/neighbours.hpp"
#include "core/scene.hpp"
#include "effects/effect.hpp"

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
  /// which some particle holds a non-finite value (the watchdog's diagnosis), else "".
  /// The neighbour list is built with a skin that covers the whole step (kStepStart), and the
  /// corrector's evaluation only refreshes its geometry (kMidStep): one search per step.
  enum class Neighbourhood { kStepStart, kMidStep };
  std::string evaluate(double t, double dt, bool checkEach = false,
                       Neighbourhood neighbourhood = Neighbourhood::kStepStart);
  /// Runs the post-step effects (inflow, outflow, events) after a completed step.
  void postStep(double t, double dt);
  /// The stable step for the state last evaluated: min over the acoustic CFL limit, the force
  /// limit and every effect's limit (or the scene's fixed dt). The limiter is recorded.
  TimeStepLimit chooseDt(double t) const;
  /// Reorders all particles by cell (memory locality for the neighbour loops).
  void sortByCell();
  /// A bound on how much closer two particles can come within the coming step: dt_max |u|max, with
  /// dt_max the fixed dt or the acoustic limit cfl h / (c0 + |u|max), which every step respects
  /// (the predictor moves particles by dt/2 u^n, so pairs close by at most dt_max |u|max).
  double neighbourSkin() const;

  ParticleSet& particles() { return ps_; }
  const ParticleSet& particles() const { return ps_; }
  const Neighbours& neighbours() const { return nb_; }
  const Scene& scene() const { return scene_; }
  const PhaseTable& phases() const { return phases_; }
  const RunConstants& constants() const { return k_; }
  const Kernel& kernel() const { return kernel_; }
  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  std::vector<EffectTiming> timings() const;
  double neighbourSeconds() const { return neighbourSeconds_; }
  /// Names of the fields that can be written (core fields and the effects' fields).
  std::vector<std::string> outputFieldNames() const;

 private:
  void runStage(Stage stage, StepContext& ctx, bool checkEach, std::string& culprit);

  Scene scene_;
  ParticleSet ps_;
  RunConstants k_;
  PhaseTable phases_;
  Kernel kernel_;
  NeighbourSearch search_;
  Neighbours nb_;
  std::vector<std::unique_ptr<Effect>> effects_;
  std::vector<double> effectSeconds_;
  double neighbourSeconds_ = 0.0;
  LazyVelocityGradient gradient_;
  CellList sortCells_;
  std::vector<std::uint32_t> order_;
};

/// Index of the first particle with a non-finite state or rate, or -1.
long firstNonFinite(const ParticleSet& ps);

}  // namespace sedsph
