#pragma once
// Density diffusion (delta-SPH), between fluid particles of the same phase only (docs/sources.md#density-diffusion):
//   drho_i/dt += delta h c0 sum_j V_j psi_ij . grad_i W_ij,  psi_ij = 2 (rho_ji - rho^H_ji) r_ji / |r_ij|^2
// variant "molteni":   rho^H = 0 (Molteni & Colagrossi 2009, Comput. Phys. Commun. 180:861);
// variant "fourtakas": rho^H_ji = rho0 (-g . r_ij) / c0^2, the hydrostatic part of rho_j - rho_i, so a still
//   column is not diffused towards uniform density (Fourtakas et al. 2019, Comput. Fluids 190:346). Their
//   rho0 [(1 + rho0 (-g . r_ij) / B)^(1/gamma) - 1] is used to first order: its second-order term is even
//   in r_ij, so it does not cancel between i and j and creates density (measured: a still tank's bottom
//   pressure rose 1.2 % in 1 s); the linear term is odd, and the diffusion then conserves mass exactly.
//   rho0 is the phase's own (docs/sources.md#density-diffusion).
// Across phases the density jumps by design (2.65 for sand), so no diffusion acts there.
#include "effects/pair_term.hpp"

namespace sedsph {

struct DensityDiffusionTerm {
  static constexpr bool kMomentum = false;
  struct Row {
    double sum = 0.0, rhoi = 0.0;
    double hx = 0.0, hz = 0.0;  // rho0 g / c0^2 of i's phase ("fourtakas"; 0 for "molteni"), kg/m^4
    std::uint8_t phase = 0;
  };
  double delta = 0.0;        // dimensionless
  bool hydrostatic = true;   // "fourtakas"
  ParticleSet* ps = nullptr;
  const PhaseTable* phases = nullptr;
  double coef = 0.0;         // delta h c0, m^2/s
  double gx = 0.0, gz = 0.0, invC02 = 0.0;

  void prepare(StepContext& ctx) {
    ps = &ctx.ps;
    phases = &ctx.phases;
    coef = delta * ctx.run.h * ctx.run.c0;
    gx = ctx.run.gx;
    gz = ctx.run.gz;
    invC02 = 1.0 / (ctx.run.c0 * ctx.run.c0);
  }
  Row row(std::size_t i) const {
    const std::uint8_t ph = ps->phase[i];
    const double slope = hydrostatic ? (*phases)[ph].rho0 * invC02 : 0.0;
    return {0.0, ps->rho[i], slope * gx, slope * gz, ph};
  }
  void pair(Row& r, const Pair& q) const {
    const std::uint32_t j = q.j;
    if (ps->phase[j] != r.phase) return;  // walls have kNoPhase, no fluid phase
    // rho^H_ji = rho0 (-g . r_ij) / c0^2 = rho0 |g| (z_i - z_j) / c0^2
    const double drho = ps->rho[j] - r.rhoi + (r.hx * q.rx + r.hz * q.rz);
    // psi_ij . grad_i W_ij = 2 drho (r_ji . r_ij) f / r^2 = -2 drho f
    r.sum += ps->vol[j] * (-2.0) * drho * q.f;
  }
  void finish(std::size_t i, const Row& r) const { ps->drho[i] += coef * r.sum; }
};

}  // namespace sedsph
