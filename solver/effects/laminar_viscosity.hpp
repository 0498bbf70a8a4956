#pragma once
// Laminar viscous term of paper eq 7 with per-particle viscosity (mu in ParticleSet, filled per phase or
// by a rheology closure such as bingham_sediment), one loop for every phase:
//   "paper":    (du/dt)_i = sum_j 2 m_j (nu_i + nu_j) / (rho_i + rho_j) F_ij u_ij       (eq 7, nu = mu/rho)
//   "harmonic": (du/dt)_i = sum_j m_j 2 mu_ij / (rho_i rho_j) F_ij u_ij, mu_ij = 2 mu_i mu_j/(mu_i + mu_j)
// with F_ij = r_ij . grad_i W_ij / (|r_ij|^2 + 0.01 h^2) and u_ij = u_i - u_j. Both reduce to Morris et al.
// (1997) within one phase; "harmonic" stops a stiff neighbour from braking a thin fluid (docs/sources.md#viscosity).
// Wall neighbours act with the fluid particle's own viscosity and the no-slip ghost velocity
// (wall_boundary's fields wall_vx, wall_vz; Adami et al. 2012 eqs 22-23).
#include <vector>

#include "effects/pair_term.hpp"

namespace sedsph {

struct LaminarViscosityTerm {
  static constexpr bool kMomentum = true;
  struct Row {
    double sx = 0.0, sz = 0.0, rhoi = 0.0, mui = 0.0, nui = 0.0, vxi = 0.0, vzi = 0.0;
  };
  bool harmonic = false;  // "harmonic" mean, else "paper"
  ParticleSet* ps = nullptr;
  double wallVolume = 0.0;  // m^2
  const std::vector<double>* wvx = nullptr;  // wall_boundary's ghost velocity, if the scene has it
  const std::vector<double>* wvz = nullptr;
  std::vector<double> nu;  // mu / rho per particle, m^2/s (scratch, refilled by prepare)
  std::vector<double> ue, we;  // m/s, the velocity a neighbour enters with (walls: the ghost's; scratch)

  void prepare(StepContext& ctx) {
    ps = &ctx.ps;
    wallVolume = ctx.run.wallVolume();
    wvx = ps->extra.find(fields::kWallVx);
    wvz = ps->extra.find(fields::kWallVz);
    const auto n = static_cast<std::ptrdiff_t>(ps->size());
    for (auto* v : {&nu, &ue, &we}) v->resize(ps->size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      nu[i] = ps->mu[i] / ps->rho[i];
      const bool wall = ps->isBoundary(static_cast<std::size_t>(i));
      ue[i] = wall && wvx ? (*wvx)[i] : ps->vx[i];
      we[i] = wall && wvz ? (*wvz)[i] : ps->vz[i];
    }
  }
  Row row(std::size_t i) const { return {0.0, 0.0, ps->rho[i], ps->mu[i], nu[i], ps->vx[i], ps->vz[i]}; }
  void pair(Row& r, const Pair& q) const {
    const std::uint32_t j = q.j;
    const bool wall = ps->isBoundary(j);
    double coef;  // per unit F_ij |r_ij|^2 / (|r_ij|^2 + eta^2)
    if (wall) {   // a wall acts with i's own density and viscosity and volume dr^2
      coef = 2.0 * wallVolume * (harmonic ? r.mui / r.rhoi : 2.0 * r.nui) / (harmonic ? 1.0 : 2.0);
    } else if (harmonic) {
      const double muj = ps->mu[j], sum = r.mui + muj;
      coef = sum > 0.0 ? ps->m[j] * 4.0 * r.mui * muj / sum / (r.rhoi * ps->rho[j]) : 0.0;
    } else {
      coef = 2.0 * ps->m[j] * (r.nui + nu[j]) / (r.rhoi + ps->rho[j]);
    }
    const double r2 = q.rx * q.rx + q.rz * q.rz;
    const double c = coef * q.fv * r2;
    r.sx += c * (r.vxi - ue[j]);
    r.sz += c * (r.vzi - we[j]);
  }
  void finish(std::size_t i, const Row& r) const {
    ps->ax[i] += r.sx;
    ps->az[i] += r.sz;
  }
};

}  // namespace sedsph
