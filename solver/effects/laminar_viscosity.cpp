// Laminar viscous term of paper eq 7: the physics is LaminarViscosityTerm (effects/laminar_viscosity.hpp).
#include "effects/laminar_viscosity.hpp"

#include <algorithm>

#include "effects/registry.hpp"

namespace sedsph {

namespace {

class LaminarViscosity final : public PairTermEffect<LaminarViscosityTerm> {
 public:
  LaminarViscosity(const LaminarViscosityTerm& term, double viscousFactor)
      : PairTermEffect(term), viscousFactor_(viscousFactor) {}
  std::string_view name() const override { return "laminar_viscosity"; }

  /// dt <= 0.125 h^2 / nu_max (Morris et al. 1997) over particles that move by the viscous term;
  /// rigid sediment is left out, as SPHERA does (docs/sources.md#viscosity).
  std::optional<TimeStepLimit> maxDt(const StepContext& ctx) const override {
    const ParticleSet& ps = ctx.ps;
    double nuMax = 0.0;
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static) reduction(max : nuMax)
    for (std::ptrdiff_t i = 0; i < n; ++i)
      if (!ps.isBoundary(static_cast<std::size_t>(i)) && !ps.rigid[i] && !ps.isGhost(static_cast<std::size_t>(i))) nuMax = std::max(nuMax, ps.mu[i] / ps.rho[i]);
    if (nuMax <= 0.0) return std::nullopt;
    return TimeStepLimit{viscousFactor_ * ctx.run.h * ctx.run.h / nuMax, "viscous"};
  }

 private:
  double viscousFactor_;
};

}  // namespace

std::unique_ptr<Effect> makeLaminarViscosity(const EffectBuild& b) {
  LaminarViscosityTerm term;
  term.harmonic = b.params.choice("mean", {"paper", "harmonic"}, "paper") == "harmonic";
  return std::make_unique<LaminarViscosity>(term, b.scene.time.viscousFactor);
}

}  // namespace sedsph
