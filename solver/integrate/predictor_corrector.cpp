#include "integrate/predictor_corrector.hpp"

namespace sedsph {

void PredictorCorrector::saveStart(const ParticleSet& ps) {
  const std::size_t n = ps.size();
  layout0_ = ps.layout;
  for (auto* v : {&x0_, &z0_, &vx0_, &vz0_, &rho0_}) v->resize(n);
  const auto sn = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < sn; ++i) {
    x0_[i] = ps.x[i];
    z0_[i] = ps.z[i];
    vx0_[i] = ps.vx[i];
    vz0_[i] = ps.vz[i];
    rho0_[i] = ps.rho[i];
  }
}

bool PredictorCorrector::restoreStart(ParticleSet& ps) const {
  if (ps.layout != layout0_) return false;  // inflow or outflow changed the particles after the step
  ps.x = x0_;
  ps.z = z0_;
  ps.vx = vx0_;
  ps.vz = vz0_;
  ps.rho = rho0_;
  return true;
}

TimeStepLimit PredictorCorrector::step(Simulation& sim, double t, double maxDt, bool sort, bool evaluated) {
  ParticleSet& ps = sim.particles();
  const bool oneEvaluation = sim.scene().time.scheme == TimeScheme::OneEvaluation;
  // The rates of the last evaluation are reordered with the particles; on several ranks the ghosts may be
  // chosen again here, at the one point of a step where the storage may change.
  const bool relaid = sim.beginStep(sort);
  if (oneEvaluation) {
    // The latest rates known: the corrector's of the previous step, or the current state's after a frame.
    // Only a fresh start (or a restart, which evaluates as the uninterrupted run did for its frame) has none.
    if (!evaluated && !haveRates_) sim.evaluate(t, 0.0);
  } else if (relaid || !evaluated) {
    // Rates are evaluated after any reordering, so that a restarted run (which loads the unsorted state)
    // sums every neighbour list in the same order as the uninterrupted one.
    sim.evaluate(t, 0.0);
  }
  TimeStepLimit lim = sim.chooseDt(t);
  if (lim.dt >= maxDt) lim = {maxDt, "output"};
  const double dt = lim.dt, half = 0.5 * dt;
  saveStart(ps);
  const auto n = static_cast<std::ptrdiff_t>(ps.size());

#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    ps.x[i] += half * ps.vx[i];
    ps.z[i] += half * ps.vz[i];
    if (ps.isBoundary(static_cast<std::size_t>(i))) continue;
    ps.rho[i] += half * ps.drho[i];
    if (ps.kind[i] == Kind::Buffer) continue;  // inflow buffer: prescribed velocity
    if (ps.rigid[i] == rigid::kFrozen) {       // frozen sediment: at rest where it stands
      ps.x[i] = x0_[i];
      ps.z[i] = z0_[i];
      ps.vx[i] = ps.vz[i] = 0.0;
      continue;
    }
    ps.vx[i] += half * ps.ax[i];
    ps.vz[i] += half * ps.az[i];
  }

  sim.evaluate(t + half, dt);
  haveRates_ = true;

#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (ps.isBoundary(static_cast<std::size_t>(i))) {  // kinematic: velocity set for t + dt/2
      ps.x[i] = x0_[i] + dt * ps.vx[i];
      ps.z[i] = z0_[i] + dt * ps.vz[i];
      continue;
    }
    ps.rho[i] = rho0_[i] + dt * ps.drho[i];
    if (ps.kind[i] == Kind::Buffer) {  // inflow buffer: moves at its prescribed velocity
      ps.x[i] = x0_[i] + dt * ps.vx[i];
      ps.z[i] = z0_[i] + dt * ps.vz[i];
      continue;
    }
    if (ps.rigid[i] == rigid::kFrozen) {  // the flag of the corrector's evaluation decides the step
      ps.x[i] = x0_[i];
      ps.z[i] = z0_[i];
      ps.vx[i] = ps.vz[i] = 0.0;
      continue;
    }
    const double vx1 = vx0_[i] + dt * ps.ax[i], vz1 = vz0_[i] + dt * ps.az[i];
    ps.x[i] = x0_[i] + half * (vx0_[i] + vx1);
    ps.z[i] = z0_[i] + half * (vz0_[i] + vz1);
    ps.vx[i] = vx1;
    ps.vz[i] = vz1;
  }

  if (const Periodicity& period = sim.constants().periodic; period.active()) {
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) ps.x[i] = period.wrap(ps.x[i]);  // through the seam
  }
  sim.postStep(t + dt, dt);
  return lim;
}

}  // namespace sedsph
