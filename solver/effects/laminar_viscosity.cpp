// Laminar viscous term of paper eq 7 with per-particle viscosity (mu in ParticleSet, filled per phase or
// by a rheology closure such as bingham_sediment), one loop for every phase:
//   "paper":    (du/dt)_i = sum_j 2 m_j (nu_i + nu_j) / (rho_i + rho_j) F_ij u_ij       (eq 7, nu = mu/rho)
//   "harmonic": (du/dt)_i = sum_j m_j 2 mu_ij / (rho_i rho_j) F_ij u_ij, mu_ij = 2 mu_i mu_j/(mu_i + mu_j)
// with F_ij = r_ij . grad_i W_ij / (|r_ij|^2 + 0.01 h^2) and u_ij = u_i - u_j. Both reduce to Morris et al.
// (1997) within one phase; "harmonic" stops a stiff neighbour from braking a thin fluid (METHOD.md B2).
// Wall neighbours act with the fluid particle's own viscosity and the no-slip ghost velocity
// (wall_boundary's fields wall_vx, wall_vz; Adami et al. 2012 eqs 22-23).
#include <algorithm>
#include <limits>

#include "effects/registry.hpp"

namespace sedsph {

namespace {

class LaminarViscosity final : public Effect {
 public:
  LaminarViscosity(bool harmonic, double viscousFactor) : harmonic_(harmonic), viscousFactor_(viscousFactor) {}
  std::string_view name() const override { return "laminar_viscosity"; }
  Stage stage() const override { return Stage::Force; }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    const Neighbours& nb = ctx.nb;
    const double eta2 = constants::kViscousEta2OverH2 * ctx.k.h * ctx.k.h;
    const double wallVolume = ctx.k.wallVolume();
    const std::vector<double>* wvx = ps.extra.find("wall_vx");
    const std::vector<double>* wvz = ps.extra.find("wall_vz");
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (ps.isBoundary(static_cast<std::size_t>(i))) continue;
      const double rhoi = ps.rho[i], mui = ps.mu[i];
      double sx = 0.0, sz = 0.0;
      for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) {
        const std::uint32_t j = nb.j[k];
        const bool wall = ps.isBoundary(j);
        const double rhoj = wall ? rhoi : ps.rho[j];
        const double muj = wall ? mui : ps.mu[j];
        const double mj = wall ? rhoi * wallVolume : ps.m[j];
        double coef;
        if (harmonic_) {
          const double sum = mui + muj;
          coef = sum > 0.0 ? mj * 4.0 * mui * muj / sum / (rhoi * rhoj) : 0.0;
        } else {
          coef = 2.0 * mj * (mui / rhoi + muj / rhoj) / (rhoi + rhoj);
        }
        const double r2 = nb.rx[k] * nb.rx[k] + nb.rz[k] * nb.rz[k];
        const double c = coef * nb.f[k] * r2 / (r2 + eta2);
        const double vxj = wall && wvx ? (*wvx)[j] : ps.vx[j];
        const double vzj = wall && wvz ? (*wvz)[j] : ps.vz[j];
        sx += c * (ps.vx[i] - vxj);
        sz += c * (ps.vz[i] - vzj);
      }
      ps.ax[i] += sx;
      ps.az[i] += sz;
    }
  }

  /// dt <= 0.125 h^2 / nu_max (Morris et al. 1997) over particles that move by the viscous term;
  /// rigid sediment is left out, as SPHERA does (METHOD.md B2).
  std::optional<TimeStepLimit> maxDt(const StepContext& ctx) const override {
    const ParticleSet& ps = ctx.ps;
    double nuMax = 0.0;
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static) reduction(max : nuMax)
    for (std::ptrdiff_t i = 0; i < n; ++i)
      if (!ps.isBoundary(static_cast<std::size_t>(i)) && !ps.rigid[i]) nuMax = std::max(nuMax, ps.mu[i] / ps.rho[i]);
    if (nuMax <= 0.0) return std::nullopt;
    return TimeStepLimit{viscousFactor_ * ctx.k.h * ctx.k.h / nuMax, "viscous"};
  }

 private:
  bool harmonic_;
  double viscousFactor_;
};

}  // namespace

std::unique_ptr<Effect> makeLaminarViscosity(const EffectBuild& b) {
  const bool harmonic = b.params.choice("mean", {"paper", "harmonic"}, "paper") == "harmonic";
  return std::make_unique<LaminarViscosity>(harmonic, b.scene.time.viscousFactor);
}

}  // namespace sedsph
