#include "core/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/initial_state.hpp"
#include "effects/registry.hpp"

namespace sedsph {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

const std::vector<std::string> kCoreFields = {"velocity", "pressure", "density", "phase", "id",
                                              "kind", "free_surface", "mu_eff", "rigid", "mass"};
}  // namespace

Simulation::Simulation(Scene scene)
    : scene_(std::move(scene)),
      ps_(buildParticles(scene_)),
      k_(makeConstants(scene_, ps_)),
      phases_(makePhases(scene_, k_)),
      kernel_(scene_.kernel, k_.h) {
  if (ps_.size() == 0) scene_.root.table("fill").fail("the fills produce no particle at this dr");
  effects_ = buildEffects(scene_, phases_, k_);
  for (const auto& p : scene_.phases) p.params.finish();
  const bool hasWalls = std::any_of(ps_.kind.begin(), ps_.kind.end(), [](Kind k) { return k != Kind::Fluid; });
  const bool hasWallEffect =
      std::any_of(effects_.begin(), effects_.end(), [](const auto& e) { return e->name() == "wall_boundary"; });
  if (hasWalls && !hasWallEffect)
    scene_.root.table("effects").fail("the scene has walls but no [effects.wall_boundary]: walls would exert no "
                                      "pressure and the fluid would pass through them");
  for (auto& e : effects_) e->declareFields(ps_.extra);
  effectSeconds_.assign(effects_.size(), 0.0);
  if (scene_.initialPressure == InitialPressure::Hydrostatic) initialiseHydrostatic(scene_, phases_, ps_);
  StepContext ctx{ps_, nb_, kernel_, phases_, k_, 0.0, 0.0, &gradient_};
  for (auto& e : effects_) e->start(ctx);

  const auto names = outputFieldNames();
  for (const auto& f : scene_.output.fields)
    if (std::find(names.begin(), names.end(), f) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      scene_.root.table("output").fail("fields", "unknown field '" + f + "'; valid with this scene's effects: " + list);
    }
}

std::vector<std::string> Simulation::outputFieldNames() const {
  std::vector<std::string> names = kCoreFields;
  for (const auto& f : ps_.extra.fields()) names.push_back(f.name);
  return names;
}

void Simulation::runStage(Stage stage, StepContext& ctx, bool checkEach, std::string& culprit) {
  for (std::size_t e = 0; e < effects_.size(); ++e) {
    if (effects_[e]->stage() != stage) continue;
    const auto t0 = Clock::now();
    effects_[e]->apply(ctx);
    effectSeconds_[e] += since(t0);
    if (checkEach && culprit.empty() && firstNonFinite(ps_) >= 0) culprit = std::string(effects_[e]->name());
  }
}

std::string Simulation::evaluate(double t, double dt, bool checkEach, Neighbourhood neighbourhood) {
  std::string culprit;
  gradient_.invalidate();
  StepContext ctx{ps_, nb_, kernel_, phases_, k_, t, dt, &gradient_};
  runStage(Stage::Kinematics, ctx, checkEach, culprit);
  const auto t0 = Clock::now();
  if (neighbourhood == Neighbourhood::kMidStep && scene_.neighboursPerStep && nb_.begin.size() == ps_.size())
    NeighbourSearch::refresh(ps_, kernel_, nb_);
  else
    search_.build(ps_, kernel_, nb_, scene_.neighboursPerStep ? neighbourSkin() : 0.0);
  neighbourSeconds_ += since(t0);
  const auto n = static_cast<std::ptrdiff_t>(ps_.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    ps_.ax[i] = ps_.az[i] = ps_.drho[i] = 0.0;
    ps_.vol[i] = ps_.m[i] / ps_.rho[i];
  }
  runStage(Stage::Closure, ctx, checkEach, culprit);
  runStage(Stage::Boundary, ctx, checkEach, culprit);
  runStage(Stage::Rheology, ctx, checkEach, culprit);
  runStage(Stage::Force, ctx, checkEach, culprit);
  return culprit;
}

void Simulation::postStep(double t, double dt) {
  std::string unused;
  StepContext ctx{ps_, nb_, kernel_, phases_, k_, t, dt, &gradient_};
  runStage(Stage::PostStep, ctx, false, unused);
}

TimeStepLimit Simulation::chooseDt(double t) const {
  double v2max = 0.0, a2max = 0.0;
  const auto n = static_cast<std::ptrdiff_t>(ps_.size());
#pragma omp parallel for schedule(static) reduction(max : v2max, a2max)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (ps_.isBoundary(static_cast<std::size_t>(i))) continue;
    v2max = std::max(v2max, ps_.vx[i] * ps_.vx[i] + ps_.vz[i] * ps_.vz[i]);
    a2max = std::max(a2max, ps_.ax[i] * ps_.ax[i] + ps_.az[i] * ps_.az[i]);
  }
  const double h = k_.h;
  TimeStepLimit best{scene_.time.cfl * h / (k_.c0 + std::sqrt(v2max)), "cfl"};
  if (a2max > 0.0) {
    const double force = scene_.time.forceFactor * std::sqrt(h / std::sqrt(a2max));
    if (force < best.dt) best = {force, "force"};
  }
  StepContext ctx{const_cast<ParticleSet&>(ps_), nb_, kernel_, phases_, k_, t, 0.0, nullptr};
  for (const auto& e : effects_)
    if (auto lim = e->maxDt(ctx); lim && lim->dt < best.dt) best = *lim;
  // A fixed step (the paper's 2e-4 s for the dam break) is taken as given; the summary counts the steps
  // where it exceeded the stable limit ("fixed_above_stable") so an unstable choice is visible.
  if (scene_.time.fixedDt) return {*scene_.time.fixedDt, *scene_.time.fixedDt > best.dt ? "fixed_above_stable" : "fixed"};
  return best;
}

double Simulation::neighbourSkin() const {
  /// Slack on the bound, relative, so that round-off in the step cannot lose a pair. Dimensionless.
  constexpr double kSkinMargin = 0.05;
  double v2max = 0.0;
  const auto n = static_cast<std::ptrdiff_t>(ps_.size());
#pragma omp parallel for schedule(static) reduction(max : v2max)
  for (std::ptrdiff_t i = 0; i < n; ++i) v2max = std::max(v2max, ps_.vx[i] * ps_.vx[i] + ps_.vz[i] * ps_.vz[i]);
  const double vmax = std::sqrt(v2max);
  const double dtMax = scene_.time.fixedDt ? *scene_.time.fixedDt : scene_.time.cfl * k_.h / (k_.c0 + vmax);
  return (1.0 + kSkinMargin) * dtMax * vmax + 1e-9 * k_.h;
}

void Simulation::sortByCell() {
  sortCells_.rebuild(ps_.x, ps_.z, kernel_.support());
  const auto sorted = sortCells_.sorted();
  order_.assign(sorted.begin(), sorted.end());
  ps_.permute(order_);
}

std::vector<EffectTiming> Simulation::timings() const {
  std::vector<EffectTiming> out;
  for (std::size_t e = 0; e < effects_.size(); ++e) out.push_back({std::string(effects_[e]->name()), effectSeconds_[e]});
  return out;
}

long firstNonFinite(const ParticleSet& ps) {
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double s = ps.x[i] + ps.z[i] + ps.vx[i] + ps.vz[i] + ps.rho[i] + ps.p[i] + ps.mu[i] + ps.ax[i] + ps.az[i] +
                     ps.drho[i];
    if (!std::isfinite(s)) return static_cast<long>(i);
  }
  return -1;
}

}  // namespace sedsph
