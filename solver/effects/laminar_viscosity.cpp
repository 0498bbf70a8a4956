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
    const double wallVolume = ctx.k.wallVolume();
    const std::vector<double>* wvx = ps.extra.find("wall_vx");
    const std::vector<double>* wvz = ps.extra.find("wall_vz");
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
    nu_.resize(ps.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) nu_[i] = ps.mu[i] / ps.rho[i];
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (ps.isBoundary(static_cast<std::size_t>(i))) continue;
      const double rhoi = ps.rho[i], mui = ps.mu[i], nui = nu_[i];
      double sx = 0.0, sz = 0.0;
      for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) {
        const std::uint32_t j = nb.j[k];
        const bool wall = ps.isBoundary(j);
        double coef;  // per unit F_ij |r_ij|^2 / (|r_ij|^2 + eta^2)
        if (wall) {   // a wall acts with i's own density and viscosity and volume dr^2
          coef = 2.0 * wallVolume * (harmonic_ ? mui / rhoi : 2.0 * nui) / (harmonic_ ? 1.0 : 2.0);
        } else if (harmonic_) {
          const double muj = ps.mu[j], sum = mui + muj;
          coef = sum > 0.0 ? ps.m[j] * 4.0 * mui * muj / sum / (rhoi * ps.rho[j]) : 0.0;
        } else {
          coef = 2.0 * ps.m[j] * (nui + nu_[j]) / (rhoi + ps.rho[j]);
        }
        const double r2 = nb.rx[k] * nb.rx[k] + nb.rz[k] * nb.rz[k];
        const double c = coef * nb.fv[k] * r2;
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
  std::vector<double> nu_;  // mu / rho per particle, m^2/s (scratch, refilled every call)
};

}  // namespace

std::unique_ptr<Effect> makeLaminarViscosity(const EffectBuild& b) {
  const bool harmonic = b.params.choice("mean", {"paper", "harmonic"}, "paper") == "harmonic";
  return std::make_unique<LaminarViscosity>(harmonic, b.scene.time.viscousFactor);
}

}  // namespace sedsph
