#include "engine/simulation.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <string_view>

#include "scene/initial_state.hpp"
#include "effects/pair_terms.hpp"
#include "effects/registry.hpp"

namespace sedsph {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// When the neighbour list may be kept: cfl h / c0 bounds every acoustic step. (chooseDt takes |u|max over
/// the fluid only, which a faster wall, the gate, can exceed, so cfl h / (c0 + |u|max) would not.)
NeighbourList::Policy neighbourPolicy(const Scene& s, const RunConstants& run) {
  return {s.time.fixedDt ? *s.time.fixedDt : s.time.cfl * run.h / run.c0, s.time.sortInterval, s.neighboursPerStep,
          run.periodic};
}

/// How many list radii an owned particle's rates reach in one evaluation: the wall values from the fluid
/// (1), the velocity gradient with them (2), the stresses of the neighbours read by the pair terms (3), one
/// more for the density diffusion's gradient. Dimensionless.
constexpr double kHaloRadii = 4.0;
/// The ghosts' margin for motion, in list radii: they are chosen again at a step's start once a particle has
/// moved by a quarter of it (half a radius, 1.5 dr at h = 1.2 dr), so that a step, which moves a particle by
/// less than cfl h, cannot take one beyond half of it. Dimensionless.
constexpr double kMarginRadii = 2.0;

/// The step of every rank's limit, and its criterion (from the rank that set it).
TimeStepLimit globalLimit(const TimeStepLimit& mine) {
  static const std::array<std::string_view, 8> kKnown = {"cfl", "force", "viscous", "sps", "bingham", "settling",
                                                         "shifting", "-"};
  const Comm& comm = Comm::world();
  const double dt = comm.minimum(mine.dt);
  const int from = comm.firstRankWith(mine.dt == dt);
  const std::string name = comm.broadcast(std::string(mine.criterion), from);
  for (std::string_view k : kKnown)
    if (k == name) return {dt, k};
  return {dt, "other rank"};
}

const std::vector<std::string> kCoreFields = {"velocity", "pressure", "density", "phase", "id",
                                              "kind", "mu_eff", "rigid", "mass"};
/// The fields written when the scene's [output] names none: those of this list the scene can write.
const std::vector<std::string> kDefaultFields = {"velocity", "pressure", "density", "phase", "id", "kind",
                                                 "free_surface"};

}  // namespace

Simulation::Simulation(Scene scene)
    : scene_(std::move(scene)),
      ps_(buildParticles(scene_, &fillReports_)),
      run_(makeConstants(scene_, ps_)),
      phases_(makePhases(scene_, run_)),
      kernel_(scene_.kernel, run_.h),
      list_(kernel_, neighbourPolicy(scene_, run_)) {
  if (ps_.size() == 0) scene_.root.table("fill").fail("the fills produce no particle at this dr");
  if (const Periodicity& pp = scene_.periodic; pp.active()) {
    const double shortest = list_.minimumPeriod();
    if (pp.length < shortest)
      scene_.root.table("domain").fail("periodic_x", "the period " + std::to_string(pp.length) +
                                                         " m is shorter than the neighbour search allows, " +
                                                         std::to_string(shortest) + " m at this dr");
  }
  effects_ = buildEffects(scene_, phases_, run_);
  for (const auto& p : scene_.phases) p.params.finish();
  const bool hasWalls = std::any_of(ps_.kind.begin(), ps_.kind.end(), [](Kind k) { return k != Kind::Fluid; });
  const bool hasWallEffect = std::any_of(effects_.begin(), effects_.end(), [](const auto& e) { return e->treatsWalls(); });
  if (hasWalls && !hasWallEffect)
    scene_.root.table("effects").fail("the scene has walls but no [effects.wall_boundary]: walls would exert no "
                                      "pressure and the fluid would pass through them");
  for (auto& e : effects_) e->declareFields(ps_.extra);
  effectSeconds_.assign(effects_.size(), 0.0);
  readsGradient_.assign(effects_.size(), false);
  fused_.assign(effects_.size(), false);
  termOf_.assign(effects_.size(), -1);
  if (scene_.initialPressure == InitialPressure::Hydrostatic) initialiseHydrostatic(scene_, phases_, ps_);
  StepContext ctx{ps_, list_.pairs(), kernel_, phases_, run_, 0.0, 0.0, &gradient_};
  for (auto& e : effects_) e->start(ctx);
  if (std::none_of(ps_.kind.begin(), ps_.kind.end(), [](Kind k) { return k == Kind::Fluid || k == Kind::Buffer; }))
    scene_.root.table("fill").fail("the fills make no fluid particle at dr = " + std::to_string(scene_.dr) + " m (" +
                                   scene_.root.table("resolution").where("dr") + "): a fill needs lattice points "
                                   "((i + 1/2) dr, (k + 1/2) dr) inside it and outside every wall's band; no effect "
                                   "adds any");

  const auto names = outputFieldNames();
  if (scene_.output.fields.empty())
    for (const auto& f : kDefaultFields)
      if (std::find(names.begin(), names.end(), f) != names.end()) scene_.output.fields.push_back(f);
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

void Simulation::runForces(StepContext& ctx, bool checkEach, std::string& culprit) {
  // The pair terms, offered by effects of any stage (bound to this evaluation's arrays).
  PairTerms terms;
  const auto offers = Clock::now();
  for (std::size_t e = 0; e < effects_.size(); ++e) {
    const unsigned before = terms.mask();
    termOf_[e] = effects_[e]->offerPairTerm(ctx, terms) ? std::countr_zero(terms.mask() & ~before) : -1;
  }
  pairPassSeconds_ += since(offers);
  auto check = [&](std::size_t e) {
    if (checkEach && culprit.empty() && nonFiniteOnAnyRank()) culprit = std::string(effects_[e]->name());
  };
  // Body forces: the Force-stage effects with work of their own, in catalogue order.
  for (std::size_t e = 0; e < effects_.size(); ++e) {
    if (effects_[e]->stage() != Stage::Force || termOf_[e] >= 0) continue;
    const EffectClock clock = startClock();
    effects_[e]->apply(ctx);
    charge(e, clock);
    check(e);
  }
  // Then the pair terms in the list's order: in one pass, or (per_effect, and for the watchdog's diagnosis,
  // which names the first effect to produce a non-finite value) one pass per term.
  const auto t0 = Clock::now();
  if (scene_.fusedPairLoops && !checkEach) {
    sumPairTerms(ps_, list_.pairs(), terms);
    pairPassSeconds_ += since(t0);
    for (std::size_t e = 0; e < effects_.size(); ++e) fused_[e] = fused_[e] || termOf_[e] >= 0;
    return;
  }
  for (int k = 0; k < static_cast<int>(PairTermList::size); ++k)
    for (std::size_t e = 0; e < effects_.size(); ++e) {
      if (termOf_[e] != k) continue;
      const auto t1 = Clock::now();
      sumPairTerms(ps_, list_.pairs(), terms.only(static_cast<std::size_t>(k)));
      effectSeconds_[e] += since(t1);
      check(e);
    }
}

Simulation::EffectClock Simulation::startClock() const {
  return {Clock::now(), gradient_.seconds(), gradient_.reads()};
}

void Simulation::charge(std::size_t e, const EffectClock& clock) {
  // The velocity gradient is computed by the first effect of an evaluation to ask for it and read by the
  // others: its time is its own line (timings()), not the first reader's.
  effectSeconds_[e] += since(clock.start) - (gradient_.seconds() - clock.gradientSeconds);
  if (gradient_.reads() != clock.gradientReads) readsGradient_[e] = true;
}

void Simulation::runStage(Stage stage, StepContext& ctx, bool checkEach, std::string& culprit) {
  if (stage == Stage::Force) return runForces(ctx, checkEach, culprit);
  for (std::size_t e = 0; e < effects_.size(); ++e) {
    if (effects_[e]->stage() != stage) continue;
    const EffectClock clock = startClock();
    effects_[e]->apply(ctx);
    if (decomposition_ && stage == Stage::PostStep) decomposition_->adopt(ps_);  // keys for what it added
    charge(e, clock);
    // The watchdog's diagnosis (checkEach) checks after every effect, so that it can name one.
    if (checkEach && culprit.empty() && nonFiniteOnAnyRank()) culprit = std::string(effects_[e]->name());
  }
}

std::string Simulation::evaluate(double t, double dt, bool checkEach) {
  std::string culprit;
  if (decomposition_) decomposition_->refresh(ps_);  // ghosts take their owners' state
  gradient_.invalidate();
  StepContext ctx{ps_, list_.pairs(), kernel_, phases_, run_, t, dt, &gradient_, &ranks_};
  runStage(Stage::Kinematics, ctx, checkEach, culprit);
  const auto t0 = Clock::now();
  list_.update(ps_);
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

void Simulation::evaluateOutput(double t) {
  std::string unused;
  StepContext ctx{ps_, list_.pairs(), kernel_, phases_, run_, t, 0.0, &gradient_, &ranks_};
  runStage(Stage::Output, ctx, false, unused);
}

void Simulation::postStep(double t, double dt) {
  std::string unused;
  StepContext ctx{ps_, list_.pairs(), kernel_, phases_, run_, t, dt, &gradient_, &ranks_};
  runStage(Stage::PostStep, ctx, false, unused);
  if (decomposition_) decomposition_->settle(ps_);  // the particles added or removed: ghosts chosen again
}

TimeStepLimit Simulation::chooseDt(double t) const {
  double v2max = 0.0, a2max = 0.0;
  const auto n = static_cast<std::ptrdiff_t>(ps_.size());
#pragma omp parallel for schedule(static) reduction(max : v2max, a2max)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (ps_.isBoundary(static_cast<std::size_t>(i)) || ps_.isGhost(static_cast<std::size_t>(i))) continue;
    v2max = std::max(v2max, ps_.vx[i] * ps_.vx[i] + ps_.vz[i] * ps_.vz[i]);
    a2max = std::max(a2max, ps_.ax[i] * ps_.ax[i] + ps_.az[i] * ps_.az[i]);
  }
  const double h = run_.h;
  TimeStepLimit best{scene_.time.cfl * h / (run_.c0 + std::sqrt(v2max)), "cfl"};
  if (a2max > 0.0) {
    const double force = scene_.time.forceFactor * std::sqrt(h / std::sqrt(a2max));
    if (force < best.dt) best = {force, "force"};
  }
  StepContext ctx{const_cast<ParticleSet&>(ps_), list_.pairs(), kernel_, phases_, run_, t, 0.0, nullptr, &ranks_};
  for (const auto& e : effects_)
    if (auto lim = e->maxDt(ctx); lim && lim->dt < best.dt) best = *lim;
  if (decomposition_) best = globalLimit(best);
  // A fixed step (the paper's 2e-4 s for the dam break) is taken as given; the summary counts the steps
  // where it exceeded the stable limit ("fixed_above_stable") so an unstable choice is visible.
  if (scene_.time.fixedDt) return {*scene_.time.fixedDt, *scene_.time.fixedDt > best.dt ? "fixed_above_stable" : "fixed"};
  return best;
}

bool Simulation::beginStep(bool sort) {
  if (sort) sortByCell();
  return sort || (decomposition_ && decomposition_->renew(ps_));
}

void Simulation::sortByCell() {
  if (decomposition_) return decomposition_->sort(ps_);
  // The search's grid, so that a list built right after the sort has its rows ascending already.
  sortCells_.rebuild(ps_.x, ps_.z, list_.gridEdge(), run_.periodic);
  const auto sorted = sortCells_.sorted();
  order_.assign(sorted.begin(), sorted.end());
  ps_.permute(order_);
}

std::vector<std::pair<std::string, double>> Simulation::frameValues() const {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& e : effects_) e->frameValues(ps_, ranks_, out);
  return out;
}

std::vector<EffectTiming> Simulation::timings() const {
  std::vector<EffectTiming> out;
  std::string pass;
  for (std::size_t e = 0; e < effects_.size(); ++e) {
    if (fused_[e]) pass += (pass.empty() ? "" : ", ") + std::string(effects_[e]->name());
    if (!fused_[e] || effectSeconds_[e] > 0.0) out.push_back({std::string(effects_[e]->name()), effectSeconds_[e]});
  }
  if (!pass.empty()) out.push_back({"pair pass (" + pass + ")", pairPassSeconds_});
  std::string readers;
  for (std::size_t e = 0; e < effects_.size(); ++e)
    if (readsGradient_[e]) readers += (readers.empty() ? "" : ", ") + std::string(effects_[e]->name());
  if (!readers.empty()) out.push_back({"velocity gradient (for " + readers + ")", gradient_.seconds()});
  return out;
}

void Simulation::distribute(const Comm& comm) {
  if (!comm.distributed()) return;
  // Every effect runs on ranks (docs/parallel.md; Effect's contract in effects/effect.hpp).
  // Each owned particle's rates depend on particles up to kHaloRadii list radii away (see above); the
  // ghosts reach that far plus the margin (kMarginRadii).
  const double radius = 2.0 * list_.gridEdge(), margin = kMarginRadii * radius;
  decomposition_ =
      std::make_unique<Decomposition>(comm, list_.gridEdge(), kHaloRadii * radius + margin, margin, run_.periodic);
  decomposition_->distribute(ps_);
  ranks_ = Ranks(decomposition_.get());
}

void Simulation::gatherParticles(ParticleSet& whole) const {
  if (decomposition_) decomposition_->gather(ps_, whole);
}

bool Simulation::nonFiniteOnAnyRank() const {
  const bool here = firstNonFinite(ps_) >= 0;
  return decomposition_ ? decomposition_->comm().any(here) : here;
}

long firstNonFinite(const ParticleSet& ps) {
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.isGhost(i)) continue;  // its owner checks it
    const double s = ps.x[i] + ps.z[i] + ps.vx[i] + ps.vz[i] + ps.rho[i] + ps.p[i] + ps.mu[i] + ps.ax[i] + ps.az[i] +
                     ps.drho[i];
    if (!std::isfinite(s)) return static_cast<long>(i);
  }
  return -1;
}

}  // namespace sedsph
