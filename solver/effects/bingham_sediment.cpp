// Bingham rheology of the sediment with the paper's two-part technique (sec 4, eqs 8-11), for the
// particles of the phases listed (`phases = ["sediment"]`), from the current state only:
//   sqrt_II_E  eq 9 (II_E = 0.5 u_x^2 + 0.5 w_z^2 + 0.25 (u_z + w_x)^2; the printed last term is a typo)
//   sigma_eff  sigma', the effective normal stress between grains: the buoyant weight of the grains above
//              a grain of the bed (normal_stress = "overburden"), or clamp(p - p_w, 0, that) ("pressure")
//   tau_y      eq 10: sigma' sin(phi) (yield = "mohr_coulomb"), or a constant tau_y ("constant")
//   yielded    pseudo-fluid (eq 11, mu = tau_y / (2 sqrt(II_E)) + mu0, at most (alpha + 1) mu0) if the flow
//              shears it past sec 4's switch sqrt(II_E) > tau_y / (2 alpha mu0), or if the weight it carries
//              on its skeleton's slope exceeds the strength there (tan(theta) > sin(phi) for Mohr-Coulomb:
//              a state at rest can fail); below both, `below_yield` decides: "frozen" (at rest, default),
//              "rigid" (eqs 16-17: shear terms only), "viscous" (all forces with (alpha + 1) mu0).
// Parameters in [phases.NAME]: mu0 (Pa s), phi_deg (deg) or tau_y (Pa), alpha (100), normal_stress,
// pore_pressure ("hydrostatic", "none"), water_phase. The derivation, the choices and their measurements:
// docs/method.md, "Sediment".
#include <algorithm>
#include <cmath>

#include "effects/registry.hpp"
#include "effects/sediment_columns.hpp"
#include "effects/strain_rate.hpp"

namespace sedsph {

namespace {

/// The switch factor alpha of paper sec 4 ("alpha = 100"). Dimensionless.
constexpr double kPaperAlpha = 100.0;

struct BinghamPhase {
  bool active = false;
  double mu0 = 0.0;          // Pa s, flow consistency index (paper 7.2.2: 0.6)
  double alpha = kPaperAlpha;
  bool mohrCoulomb = true;
  double sinPhi = 0.0;       // internal friction angle (paper 7.2.2: 37 deg)
  double tauY = 0.0;         // Pa, yield = "constant"
  bool overburden = true;    // sigma' from the weight above (default), else from the SPH pressure
};

class BinghamSediment final : public Effect {
 public:
  BinghamSediment(std::vector<BinghamPhase> phases, SedimentColumns::Config columns, std::uint8_t belowYield)
      : phases_(std::move(phases)), columns_(std::move(columns)), belowYield_(belowYield) {}
  std::string_view name() const override { return "bingham_sediment"; }
  Stage stage() const override { return Stage::Rheology; }

  void declareFields(FieldRegistry& f) override {
    // Every evaluation writes them for every grain, ghosts included; only the frames read them.
    f.add("sqrt_II_E", "1/s", FieldType::Real, FieldUse::Evaluated);
    f.add("tau_y", "Pa", FieldType::Real, FieldUse::Evaluated);
    f.add("sigma_eff", "Pa", FieldType::Real, FieldUse::Evaluated);
    f.add("bed_slope", "deg", FieldType::Real, FieldUse::Evaluated);
    f.add("yielded", "-", FieldType::Flag, FieldUse::Evaluated);
  }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    columns_.update(ps, ctx.nb, ctx.phases, ctx.ranks());
    const VelocityGradient& g = ctx.velocityGradient();
    std::vector<double>& sII = *ps.extra.find("sqrt_II_E");
    std::vector<double>& tau = *ps.extra.find("tau_y");
    std::vector<double>& sigma = *ps.extra.find("sigma_eff");
    std::vector<double>& slope = *ps.extra.find("bed_slope");
    std::vector<double>& yielded = *ps.extra.find("yielded");
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (ps.isBoundary(static_cast<std::size_t>(i)) || !phases_[ps.phase[i]].active) continue;
      const BinghamPhase& ph = phases_[ps.phase[i]];
      const double s = std::sqrt(strainRate(g, static_cast<std::size_t>(i)).secondInvariant());
      // The weight carried on the plane parallel to the skeleton's surface: normal stress sigma'_v cos^2,
      // shear sigma'_v sin cos (docs/method.md); the slope fails where the shear exceeds the strength.
      const double t = columns_.tanSlope[i], cos2 = 1.0 / (1.0 + t * t), normal = columns_.sigmaV[i] * cos2;
      const double sig = ph.overburden ? normal : std::clamp(ps.p[i] - columns_.pw[i], 0.0, normal);
      const double ty = ph.mohrCoulomb ? sig * ph.sinPhi : ph.tauY;
      const bool slides = ph.mohrCoulomb ? t > ph.sinPhi : normal * t > ph.tauY;
      const bool underSwitch = ty > 0.0 && ty >= 2.0 * ph.alpha * ph.mu0 * s;  // not sheared past the switch
      const bool below = underSwitch && !slides;
      sII[i] = s;
      sigma[i] = sig;
      tau[i] = ty;
      slope[i] = std::atan(t) * 180.0 / constants::kPi;
      yielded[i] = below ? 0.0 : 1.0;
      ps.rigid[i] = below ? belowYield_ : rigid::kFree;
      // Eq 11 is at least (alpha + 1) mu0 under the switch: a grain there carries that value.
      ps.mu[i] = underSwitch ? (ph.alpha + 1.0) * ph.mu0 : ph.mu0 + (ty > 0.0 ? ty / (2.0 * s) : 0.0);
    }
    long detached = 0;
#pragma omp parallel for schedule(static) reduction(+ : detached)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (ps.isFluid(k) && !ps.isGhost(k) && phases_[ps.phase[k]].active && !columns_.supported[k]) ++detached;
    }
    const Decomposition* d = ctx.ranks().decomposition();
    detached_ = d ? d->comm().sum(detached) : detached;
  }

  /// Grains of the listed phases off the bed (not resting on a chain of grains down to a wall), as of the
  /// last evaluation.
  void frameValues(const ParticleSet&, const Ranks&, std::vector<std::pair<std::string, double>>& out) const override {
    out.emplace_back("detached_grains", static_cast<double>(detached_));
  }

 private:
  std::vector<BinghamPhase> phases_;  // by phase index
  SedimentColumns columns_;
  std::uint8_t belowYield_;  // the rigid state below the switch (rigid::kFree: bi-viscosity)
  long detached_ = 0;        // of every rank, as of the last evaluation
};

}  // namespace

std::unique_ptr<Effect> makeBinghamSediment(const EffectBuild& b) {
  const std::vector<std::uint8_t> listed = listedPhases(b);
  std::vector<BinghamPhase> phases(b.scene.phases.size());
  SedimentColumns::Config columns{std::vector<SkeletonPhase>(b.scene.phases.size()), -1, b.run.dr,
                                  std::hypot(b.run.gx, b.run.gz), b.run.periodic};
  int& water = columns.water;
  for (std::size_t phase = 0; phase < listed.size(); ++phase) {
    if (!listed[phase]) continue;
    const Params& t = b.scene.phases[phase].params;
    BinghamPhase& ph = phases[phase];
    ph.active = true;
    columns.phases[phase].active = true;
    ph.mu0 = t.positive("mu0");
    ph.alpha = t.positive("alpha", kPaperAlpha);
    ph.mohrCoulomb = t.choice("yield", {"mohr_coulomb", "constant"}, "mohr_coulomb") == "mohr_coulomb";
    if (ph.mohrCoulomb) {
      const double phi = t.number("phi_deg");
      if (!(phi >= 0.0 && phi < 90.0)) t.fail("phi_deg", "must lie in [0, 90) degrees");
      ph.sinPhi = std::sin(phi * constants::kPi / 180.0);
    } else {
      ph.tauY = t.number("tau_y");
      if (!(ph.tauY >= 0.0)) t.fail("tau_y", "must be >= 0 (Pa)");
    }
    const bool hydrostatic = t.choice("pore_pressure", {"hydrostatic", "none"}, "hydrostatic") == "hydrostatic";
    columns.phases[phase].hydrostatic = hydrostatic;
    ph.overburden = t.choice("normal_stress", {"overburden", "pressure"}, "overburden") == "overburden";
    if (!hydrostatic) continue;
    const std::string w = t.string("water_phase", "water");
    const int waterIndex = b.scene.phaseIndex(w);
    if (waterIndex < 0 || listed[static_cast<std::size_t>(waterIndex)])
      t.fail("water_phase", "'" + w + "' is not a phase of this scene outside `phases` (" + b.scene.phaseList() +
                                "); a dry bed takes pore_pressure = \"none\"");
    if (water >= 0 && water != waterIndex) t.fail("water_phase", "must be the same for every hydrostatic phase");
    water = waterIndex;
  }
  const std::string below = b.params.choice("below_yield", {"frozen", "rigid", "viscous"}, "frozen");
  const std::uint8_t state = below == "frozen" ? rigid::kFrozen : below == "rigid" ? rigid::kShearOnly : rigid::kFree;
  return std::make_unique<BinghamSediment>(std::move(phases), std::move(columns), state);
}

}  // namespace sedsph
