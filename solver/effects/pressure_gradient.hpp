#pragma once
// Pressure term of paper eq 7 across phases. Form (docs/sources.md#interface, as DualSPHysics):
//   (du/dt)_i = - sum_j m_j (p_i + p_j) / (rho_i rho_j) grad_i W_ij = - sum_j V_j (p_i + p_j)/rho_i grad_i W_ij.
// Eq 7 as printed, m_j (p_i/rho_i^2 + p_j/rho_j^2), pushes a water particle beside sediment (rho 2.65x)
// with 3.03/2 of the same-phase force at equal pressure, a spurious interface force; this form gives 1.
// Walls enter with their extrapolated pressure and volume dr^2. Rigid sediment (paper eq 17: u** = 0)
// feels no pressure force.
// Known bias: on a lattice the SPH gradient of a linear field is M_zz = -sum_j V_j z_ij^2 F_ij times the true
// one; M_zz = 0.991 for the cubic spline at h = 1.2 dr, so still water settles with a pressure 0.9 % steeper
// than rho g (tests/cases/hydrostatic_test.cpp measures it). A kernel gradient correction (Bonet & Lok 1999)
// removes it but was measured to make a still tank 10x noisier, so it is not offered. `normalisation =
// "lattice"` divides the term by M_zz of the kernel on the initial lattice (core/kernel.hpp), a constant:
// the gradient of a linear field is then exact where the particles are as regular as the lattice.
#include "effects/pair_term.hpp"

namespace sedsph {

struct PressureTerm {
  static constexpr bool kMomentum = true;
  struct Row {
    double sx = 0.0, sz = 0.0, pi = 0.0;
  };
  ParticleSet* ps = nullptr;
  double scale = 1.0;  // 1 / M_zz with normalisation = "lattice", else 1

  void prepare(StepContext& ctx) { ps = &ctx.ps; }
  Row row(std::size_t i) const { return {0.0, 0.0, ps->p[i]}; }
  void pair(Row& r, const Pair& q) const {
    const double c = ps->vol[q.j] * (r.pi + ps->p[q.j]) * q.f;
    r.sx += c * q.rx;
    r.sz += c * q.rz;
  }
  void finish(std::size_t i, const Row& r) const {
    if (ps->rigid[i]) return;
    ps->ax[i] -= scale * r.sx / ps->rho[i];
    ps->az[i] -= scale * r.sz / ps->rho[i];
  }
};

}  // namespace sedsph
