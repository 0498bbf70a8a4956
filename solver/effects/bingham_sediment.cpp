// Bingham rheology of the sediment with the paper's two-part technique (sec 4, eqs 8-11; METHOD.md B2, B4),
// for the particles of the phases listed (`phases = ["sediment"]`), from the current state only:
//   sqrt_II_E  eq 9 from ctx.velocityGradient(): II_E = 0.5 u_x^2 + 0.5 w_z^2 + 0.25 (u_z + w_x)^2. Eq 9 as
//              printed has w_z in the last bracket, a typo: the invariant of its own E has the shear rate.
//   sigma_eff  the effective normal stress between grains (B4). normal_stress = "overburden" (default):
//              sigma'_v, the effective weight of the grains above (buoyant under water, full where dry).
//              "pressure": clamp(p - p_w, 0, sigma'_v) from the SPH pressure, never negative (tension,
//              Chrono PR #767). Measured on the breach: a rigid particle feels no pressure force, so its p
//              stays what it was when the bed was dry; as the reservoir rises p_w grows and p - p_w drops to
//              zero under 0.2 m of water, so the submerged embankment lost all strength ("pressure" mode).
//   tau_y      eq 10, sigma' sin(phi) (yield = "mohr_coulomb"), or a constant (yield = "constant": a Bingham
//              plastic, for the analytic Poiseuille check).
//   switch     sec 4: pseudo-fluid (yielded = 1) if sqrt(II_E) > tau_y / (2 alpha mu0), eq 11 mu = tau_y /
//              (2 sqrt(II_E)) + mu0 < (alpha + 1) mu0 (tau_y = 0: always, mu = mu0, no 0/0); else rigid
//              (ps.rigid): pressure, gravity and artificial viscosity skip it, the shear terms move it (16-17).
// A rigid particle carries the switch value (alpha + 1) mu0 for its neighbours and its own shear force: mu is
// continuous across the switch (no chatter), and water over a rigid bed sees a neighbour 10^4 times more
// viscous, a no-slip-like drag under either mean of laminar_viscosity. No strain rate, zero included, gives
// more, so the pseudo-fluid's viscous step is >= 0.125 h^2 rho / ((alpha + 1) mu0) (B2: 2e-4 s at dr = 5 mm).
// below_yield, what a particle below the switch does:
//   "frozen" (default): it stands still (rigid::kFrozen, velocity 0), as SPHERA's non-yielded granular
//     particles (METHOD.md B2); it yields when the flow over it shears it past the switch.
//   "rigid": the paper's eqs 16-17 read literally: shear terms only (rigid::kShearOnly). Measured on the
//     breach at dr = 0.01 m: such a particle has no weight, so the flow over the bed drags the whole
//     "rigid" body along as a viscous layer (momentum diffuses through 0.1 m of it in L^2 rho/mu = 0.4 s),
//     and the embankment slumped to half its height 2.8 s after overtopping; a flowing plug below the switch
//     is braked instead of carried (tests/effects/bingham_poiseuille_test.cpp).
//   "viscous": all forces with mu = (alpha + 1) mu0 (bi-viscosity, O'Donovan & Tanner 1984).
// Columns of width dr (cells floor(x/dr), as the hydrostatic start), scanned top down through particles at
// most kColumnGapOverDr dr apart, give
//   p_w       pore_pressure = "hydrostatic": rho_w |g| (eta - z), eta the top of the water body (`water_phase`)
//             above, its top particle + dr/2, so that a bed under still water gets sigma' = (rho_s - rho_w) g d
//             exactly. Chosen over the pressure of nearby water particles because it reaches the whole bed,
//             not only its top row; the gap rule stops a splash above a dry bed from loading it. It assumes a
//             saturated bed under water and a dry bed elsewhere (no seepage, B8). "none": p_w = 0 (dry sand).
//   sigma'_v  the weight of the particles above (rho0 g dz) minus p_w; 0 without a chain of particles down to
//             a wall (a falling clump). Without this cap the WCSPH pressure of an impact (390 kPa under 0.8 kPa
//             of overburden, measured in cases/granular_column) made a particle rigid with a huge tau_y, deaf
//             to the pressure that would stop it, and it ran into the floor; a rigid clump hung in the air.
#include <algorithm>
#include <cmath>

#include "effects/registry.hpp"
#include "effects/strain_rate.hpp"

namespace sedsph {

namespace {

/// The switch factor alpha of paper sec 4 ("alpha = 100"). Dimensionless.
constexpr double kPaperAlpha = 100.0;
/// An air gap between two particles of a column that ends the load from above: the hydrostatic start joins
/// particles closer than 1.5 dr; 2 dr leaves room for disorder. In units of dr.
constexpr double kColumnGapOverDr = 2.0;

struct BinghamPhase {
  bool active = false;
  double mu0 = 0.0;          // Pa s, flow consistency index (paper 7.2.2: 0.6)
  double alpha = kPaperAlpha;
  bool mohrCoulomb = true;
  double sinPhi = 0.0;       // internal friction angle (paper 7.2.2: 37 deg)
  double tauY = 0.0;         // Pa, yield = "constant"
  bool hydrostatic = true;   // pore pressure
  bool overburden = true;    // sigma' from the weight above (default), else from the SPH pressure
};

class BinghamSediment final : public Effect {
 public:
  BinghamSediment(std::vector<BinghamPhase> phases, int water, std::uint8_t belowYield)
      : phases_(std::move(phases)), water_(water), belowYield_(belowYield) {}
  std::string_view name() const override { return "bingham_sediment"; }
  Stage stage() const override { return Stage::Rheology; }

  void declareFields(FieldRegistry& f) override {
    f.add("sqrt_II_E", "1/s");
    f.add("tau_y", "Pa");
    f.add("sigma_eff", "Pa");
    f.add("yielded", "-", FieldType::Flag);
  }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    columns(ps, ctx);
    const VelocityGradient& g = ctx.velocityGradient();
    std::vector<double>& sII = *ps.extra.find("sqrt_II_E");
    std::vector<double>& tau = *ps.extra.find("tau_y");
    std::vector<double>& sigma = *ps.extra.find("sigma_eff");
    std::vector<double>& yielded = *ps.extra.find("yielded");
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (ps.isBoundary(static_cast<std::size_t>(i)) || !phases_[ps.phase[i]].active) continue;
      const BinghamPhase& ph = phases_[ps.phase[i]];
      const double s = std::sqrt(strainRate(g, static_cast<std::size_t>(i)).secondInvariant());
      const double sig = ph.overburden ? cap_[i] : std::clamp(ps.p[i] - pw_[i], 0.0, cap_[i]);
      const double ty = ph.mohrCoulomb ? sig * ph.sinPhi : ph.tauY;
      const bool below = ty > 0.0 && ty >= 2.0 * ph.alpha * ph.mu0 * s;  // then tau_y > 0 and s > 0 above
      sII[i] = s;
      sigma[i] = sig;
      tau[i] = ty;
      yielded[i] = below ? 0.0 : 1.0;
      ps.rigid[i] = below ? belowYield_ : rigid::kFree;
      ps.mu[i] = below ? (ph.alpha + 1.0) * ph.mu0 : ph.mu0 + (ty > 0.0 ? ty / (2.0 * s) : 0.0);
    }
  }

 private:
  /// pw_ (hydrostatic pore pressure) and cap_ (effective overburden) of the listed phases, Pa, from the
  /// columns of width dr scanned top down through contiguous particles (see the header).
  void columns(const ParticleSet& ps, const StepContext& ctx) {
    const std::size_t size = ps.size();
    pw_.assign(size, 0.0);
    cap_.assign(size, 0.0);
    if (size == 0) return;
    column_.resize(size);
    for (std::size_t i = 0; i < size; ++i) column_[i] = static_cast<long>(std::floor(ps.x[i] / ctx.k.dr));
    const long c0 = *std::min_element(column_.begin(), column_.end());
    const auto nc = static_cast<std::size_t>(*std::max_element(column_.begin(), column_.end()) - c0 + 1);
    start_.assign(nc + 1, 0);  // counting sort by column
    for (std::size_t i = 0; i < size; ++i) ++start_[static_cast<std::size_t>(column_[i] - c0) + 1];
    for (std::size_t c = 0; c < nc; ++c) start_[c + 1] += start_[c];
    fill_.assign(start_.begin(), start_.end() - 1);
    order_.resize(size);
    for (std::size_t i = 0; i < size; ++i)
      order_[fill_[static_cast<std::size_t>(column_[i] - c0)]++] = {ps.z[i], ps.id[i], static_cast<std::uint32_t>(i)};
    const auto n = static_cast<std::ptrdiff_t>(nc);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t c = 0; c < n; ++c)
      scanColumn(ps, ctx, order_.data() + start_[static_cast<std::size_t>(c)], order_.data() + start_[c + 1]);
  }

  struct Entry {
    double z;
    std::uint32_t id, i;
  };

  void scanColumn(const ParticleSet& ps, const StepContext& ctx, Entry* first, Entry* last) {
    // Bottom up: particles come in cell order, rows of cells upwards, so a column is nearly sorted already.
    std::sort(first, last, [](const Entry& a, const Entry& b) { return a.z != b.z ? a.z < b.z : a.id > b.id; });
    std::reverse(first, last);
    const double dr = ctx.k.dr, gap = kColumnGapOverDr * dr, g = std::hypot(ctx.k.gx, ctx.k.gz);
    const double rhoWG = water_ < 0 ? 0.0 : ctx.phases[static_cast<std::size_t>(water_)].rho0 * g;
    bool wet = false, joined = false;
    double eta = 0.0, load = 0.0, rho0Above = 0.0;  // m, top of the water above; Pa, weight above; kg/m^3
    for (const Entry* e = first; e != last; ++e) {
      const std::uint32_t i = e->i;
      if (ps.isBoundary(i)) {  // a wall carries what lies above it
        joined = false;
        continue;
      }
      const double rho0 = ctx.phases[ps.phase[i]].rho0, dz = e == first ? 0.0 : e[-1].z - e->z;
      joined = joined && dz <= gap;
      wet = wet && joined;
      load = joined ? load + 0.5 * (rho0Above + rho0) * g * dz : 0.5 * rho0 * g * dr;
      joined = true;
      rho0Above = rho0;
      if (ps.phase[i] == water_ && !wet) eta = e->z + 0.5 * dr;
      wet = wet || ps.phase[i] == water_;
      const BinghamPhase& ph = phases_[ps.phase[i]];
      if (!ph.active) continue;
      if (wet && ph.hydrostatic) pw_[i] = std::max(rhoWG * (eta - e->z), 0.0);
      cap_[i] = std::max(load - pw_[i], 0.0);
    }
    bool supported = false;  // bottom up: a chain of particles down to a wall
    for (const Entry* e = last; e-- != first;) {
      supported = ps.isBoundary(e->i) || (supported && e->z - (e + 1 == last ? e->z : e[1].z) <= gap);
      if (!supported) cap_[e->i] = 0.0;
    }
  }

  std::vector<BinghamPhase> phases_;  // by phase index
  int water_;                         // phase index of the pore water, -1 if no phase is hydrostatic
  std::uint8_t belowYield_;  // the rigid state below the switch (rigid::kFree: bi-viscosity)
  std::vector<double> pw_, cap_;      // Pa, scratch of one evaluation
  std::vector<long> column_;
  std::vector<std::size_t> start_, fill_;
  std::vector<Entry> order_;
};

}  // namespace

std::unique_ptr<Effect> makeBinghamSediment(const EffectBuild& b) {
  const std::vector<std::string> names = b.params.strings("phases");
  if (names.empty()) b.params.fail("phases", "names no phase (" + b.scene.phaseList() + ")");
  std::vector<BinghamPhase> phases(b.scene.phases.size());
  int water = -1;
  for (const auto& name : names) {
    const int k = b.scene.phaseIndex(name);
    if (k < 0) b.params.fail("phases", "no phase '" + name + "'; phases: " + b.scene.phaseList());
    const Params& t = b.scene.phases[static_cast<std::size_t>(k)].params;
    BinghamPhase& ph = phases[static_cast<std::size_t>(k)];
    ph.active = true;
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
    ph.hydrostatic = t.choice("pore_pressure", {"hydrostatic", "none"}, "hydrostatic") == "hydrostatic";
    ph.overburden = t.choice("normal_stress", {"overburden", "pressure"}, "overburden") == "overburden";
    if (!ph.hydrostatic) continue;
    const std::string w = t.string("water_phase", "water");
    const int kw = b.scene.phaseIndex(w);
    if (kw < 0 || std::find(names.begin(), names.end(), w) != names.end())
      t.fail("water_phase", "'" + w + "' is not a phase of this scene outside `phases` (" + b.scene.phaseList() +
                                "); a dry bed takes pore_pressure = \"none\"");
    if (water >= 0 && water != kw) t.fail("water_phase", "must be the same for every hydrostatic phase");
    water = kw;
  }
  const std::string below = b.params.choice("below_yield", {"frozen", "rigid", "viscous"}, "frozen");
  const std::uint8_t state = below == "frozen" ? rigid::kFrozen : below == "rigid" ? rigid::kShearOnly : rigid::kFree;
  return std::make_unique<BinghamSediment>(std::move(phases), water, state);
}

}  // namespace sedsph
