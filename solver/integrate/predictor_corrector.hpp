#pragma once
// The one place that advances time: the predictor-corrector of paper eqs 12-15 in Monaghan's (1989)
// midpoint form (docs/sources.md#predictor-corrector), two force evaluations per step:
//   predict  u^{n+1/2} = u^n + dt/2 a^n,   rho^{n+1/2} = rho^n + dt/2 D^n,   r^{n+1/2} = r^n + dt/2 u^n
//   correct  u^{n+1} = u^n + dt a^{n+1/2}, rho^{n+1} = rho^n + dt D^{n+1/2},  r^{n+1} = r^n + dt (u^n + u^{n+1})/2
// The position update is paper eq 13. With [time] scheme = "one_evaluation" the predictor takes the latest
// rates known instead of a^n and D^n: those of the previous step's corrector, a^{n-1/2} (the current state's
// after an output frame); the step stays second order (the predicted state is off by O(dt^2)) at one force
// evaluation instead of two, but amplifies an undamped oscillation more: it takes CFL 0.2 where the
// paper's scheme takes 0.25 (docs/method.md, "Time stepping").
// Rigid sediment (rigid::kShearOnly) takes the same path with only
// its shear acceleration (eqs 16-17), because pressure and gravity skip it; frozen sediment
// (rigid::kFrozen) stays where it is with zero velocity. Wall bodies move kinematically with
// the velocity their motion effect sets; inflow-buffer particles move at their prescribed velocity while
// their density follows the continuity equation (a piston that feels the reservoir it feeds).
#include <vector>

#include "engine/simulation.hpp"

namespace sedsph {

class PredictorCorrector {
 public:
  /// One step from time t, no longer than `maxDt` (the time left to the next output). Particles are
  /// reordered by cell first when `sort` is set. `evaluated` says the rates of the current state are
  /// already known (the runner evaluated them for an output frame). Returns the step and its limiter.
  TimeStepLimit step(Simulation& sim, double t, double maxDt, bool sort, bool evaluated);
  /// Puts back the state at the start of the last step (for the watchdog's diagnosis) and returns true, or
  /// returns false and changes nothing when the step's post-step effects added or removed particles.
  bool restoreStart(ParticleSet& ps) const;

 private:
  void saveStart(const ParticleSet& ps);
  std::vector<double> x0_, z0_, vx0_, vz0_, rho0_;
  std::uint64_t layout0_ = 0;  // ParticleSet::layout of the saved state
  bool haveRates_ = false;     // a corrector has evaluated rates (kept for the next predictor)
};

}  // namespace sedsph
