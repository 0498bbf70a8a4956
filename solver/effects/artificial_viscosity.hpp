#pragma once
// Artificial viscosity of Monaghan (1992), Annu. Rev. Astron. Astrophys. 30:543, eq 4.2, as in DualSPHysics:
//   (du/dt)_i = - sum_j m_j Pi_ij grad_i W_ij,  Pi_ij = -alpha c0 h mu_ij / rho_ij  for u_ij . r_ij < 0 (else 0),
//   mu_ij = u_ij . r_ij / (|r_ij|^2 + 0.01 h^2),  rho_ij = (rho_i + rho_j) / 2.
// A numerical dissipation, not physics: it damps the particle noise that WCSPH with a nearly inviscid
// laminar term lets grow (a still tank develops it after ~1 s) and it is DualSPHysics' default, so the
// performance benchmark uses it. Wall neighbours act with their own (kinematic) velocity.
#include <algorithm>

#include "effects/pair_term.hpp"

namespace sedsph {

struct ArtificialViscosityTerm {
  static constexpr bool kMomentum = true;
  struct Row {
    double sx = 0.0, sz = 0.0, vxi = 0.0, vzi = 0.0, rhoi = 0.0;
  };
  double alpha = 0.0;       // Monaghan's alpha, dimensionless
  ParticleSet* ps = nullptr;
  double coef = 0.0;        // alpha c0 h, m^2/s
  double wallVolume = 0.0;  // m^2

  void prepare(StepContext& ctx) {
    ps = &ctx.ps;
    coef = alpha * ctx.run.c0 * ctx.run.h;
    wallVolume = ctx.run.wallVolume();
  }
  Row row(std::size_t i) const { return {0.0, 0.0, ps->vx[i], ps->vz[i], ps->rho[i]}; }
  void pair(Row& r, const Pair& q) const {
    const std::uint32_t j = q.j;
    // Only approaching pairs (u_ij . r_ij < 0) act: min(., 0) instead of a branch, which the CPU would
    // mispredict for about half the pairs; the sums are the same (a receding pair adds exactly 0).
    const double vr = std::min((r.vxi - ps->vx[j]) * q.rx + (r.vzi - ps->vz[j]) * q.rz, 0.0);
    // m_j / rho_ij with rho_ij = (rho_i + rho_j)/2; a wall acts as a particle of i's density, volume dr^2.
    const bool wall = ps->phase[j] == kNoPhase;  // as isBoundary(j), from an array another term reads too
    const double massOverRho = wall ? wallVolume : 2.0 * ps->m[j] / (r.rhoi + ps->rho[j]);
    const double c = massOverRho * coef * vr * q.fv;  // -m_j Pi_ij F_ij, fv = F / (r^2 + eta^2)
    r.sx += c * q.rx;
    r.sz += c * q.rz;
  }
  void finish(std::size_t i, const Row& r) const {
    if (ps->rigid[i]) return;
    ps->ax[i] += r.sx;
    ps->az[i] += r.sz;
  }
};

}  // namespace sedsph
