// Sub-particle-scale (SPS) turbulence, paper eqs 4 and 7: the Smagorinsky closure of Dalrymple & Rogers
// (2006), Coast. Eng. 53:141 (docs/sources.md#sps), on the phases listed (`phases = ["water"]`):
//   tau / rho = nu_t (2 S - 2/3 tr(S) I) - 2/3 k_sps I,   nu_t = (C_s Delta)^2 |S|,   k_sps = C_I Delta^2 |S|^2,
// |S| = (2 S:S)^(1/2) from ctx.velocityGradient(), Delta = dr, C_s = `cs` (0.12), C_I = `ci` (0.0066).
// The force is the pair term SpsStressTerm (sps_turbulence.hpp) in the volume form of the pressure term:
//   (du/dt)_i += sum_j V_j (tau_i + tau_j) / rho_i . grad_i W_ij.
// Other phases and walls carry tau = 0 but feel the stress of listed neighbours. Time step:
// dt <= viscous_factor h^2 / nu_t,max. Why this form and these constants: docs/method.md#sps-turbulence.
// Fields: nu_t (m^2/s), k_sps (m^2/s^2).
#include <algorithm>

#include "effects/registry.hpp"
#include "effects/sps_turbulence.hpp"
#include "effects/strain_rate.hpp"

namespace sedsph {

namespace {

/// Smagorinsky constant C_s (Dalrymple & Rogers 2006; docs/sources.md#sps). Dimensionless.
constexpr double kSmagorinsky = 0.12;
/// Isotropic-part constant C_I (Blin et al., via Dalrymple & Rogers 2006; docs/sources.md#sps). Dimensionless.
constexpr double kBlin = 0.0066;

class SpsTurbulence final : public Effect {
 public:
  SpsTurbulence(std::vector<std::uint8_t> active, double cs, double ci, double viscousFactor)
      : active_(std::move(active)), cs_(cs), ci_(ci), viscousFactor_(viscousFactor) {}
  std::string_view name() const override { return "sps_turbulence"; }
  Stage stage() const override { return Stage::Rheology; }

  void declareFields(FieldRegistry& f) override {
    // Written for every water particle, ghosts included, before the pair terms read them.
    f.add("nu_t", "m^2/s", FieldType::Real, FieldUse::Evaluated);
    f.add("k_sps", "m^2/s^2", FieldType::Real, FieldUse::Evaluated);
  }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    const VelocityGradient& g = ctx.velocityGradient();
    std::vector<double>& nut = *ps.extra.find("nu_t");
    std::vector<double>& ksps = *ps.extra.find("k_sps");
    tau_.resize(ps.size());
    const double delta = ctx.run.dr, smag = cs_ * cs_ * delta * delta, blin = ci_ * delta * delta;
    const double wallVolume = ctx.run.wallVolume();
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {  // V_i tau_i and V_i
      const bool wall = ps.isBoundary(static_cast<std::size_t>(i)), on = !wall && active_[ps.phase[i]];
      const StrainRate s = on ? strainRate(g, static_cast<std::size_t>(i)) : StrainRate{};
      const double mag2 = 2.0 * s.contraction(), nu = smag * std::sqrt(mag2), k = blin * mag2;
      const double iso = -2.0 / 3.0 * (nu * s.trace() + k), vol = wall ? wallVolume : ps.m[i] / ps.rho[i];
      const double vrho = wall ? 0.0 : vol * ps.rho[i];  // V tau = V rho (tau / rho); walls carry no stress
      nut[i] = nu;
      ksps[i] = k;
      tau_[i] = {vrho * (2.0 * nu * s.xx + iso), vrho * 2.0 * nu * s.xz, vrho * (2.0 * nu * s.zz + iso), vol};
    }
  }

  /// The stress's momentum term, summed with the other pair terms in the Force stage.
  bool offerPairTerm(StepContext& ctx, PairTerms& terms) override {
    term_.ps = &ctx.ps;
    term_.tau = tau_.data();
    terms.add(&term_);
    return true;
  }

  std::optional<TimeStepLimit> maxDt(const StepContext& ctx) const override {
    const std::vector<double>* nut = ctx.ps.extra.find("nu_t");
    double nuMax = 0.0;  // over the particles this rank steps (not its ghosts)
    if (nut)
      for (std::size_t i = 0; i < nut->size(); ++i)
        if (!ctx.ps.isGhost(i)) nuMax = std::max(nuMax, (*nut)[i]);
    if (!(nuMax > 0.0)) return std::nullopt;
    return TimeStepLimit{viscousFactor_ * ctx.run.h * ctx.run.h / nuMax, "sps"};
  }

 private:
  std::vector<std::uint8_t> active_;  // by phase index
  double cs_, ci_, viscousFactor_;
  std::vector<SpsStress> tau_;  // of one evaluation, for the force term
  SpsStressTerm term_;
};

}  // namespace

std::unique_ptr<Effect> makeSpsTurbulence(const EffectBuild& b) {
  std::vector<std::uint8_t> active = listedPhases(b);
  const double cs = b.params.positive("cs", kSmagorinsky);
  const double ci = b.params.number("ci", kBlin);
  if (!(ci >= 0.0)) b.params.fail("ci", "must be >= 0");
  return std::make_unique<SpsTurbulence>(std::move(active), cs, ci, b.scene.time.viscousFactor);
}

}  // namespace sedsph
