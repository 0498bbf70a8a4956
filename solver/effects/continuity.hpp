#pragma once
// Continuity, paper eq 6, in the volume form that stays consistent across a density jump
// (docs/sources.md#interface): drho_i/dt = rho_i sum_j V_j (u_i - u_j) . grad_i W_ij, V_j = m_j / rho_j.
// (Eq 6 as printed uses m_j, which weights a sediment neighbour 2.65 times a water one, and
// (u_j - u_i), a sign slip: compression must raise the density.) Walls enter with their own velocity.
#include "effects/pair_term.hpp"

namespace sedsph {

struct ContinuityTerm {
  static constexpr bool kMomentum = false;
  struct Row {
    double sum = 0.0, vxi = 0.0, vzi = 0.0;
  };
  ParticleSet* ps = nullptr;

  void prepare(StepContext& ctx) { ps = &ctx.ps; }
  Row row(std::size_t i) const { return {0.0, ps->vx[i], ps->vz[i]}; }
  void pair(Row& r, const Pair& q) const {
    const double vdotr = (r.vxi - ps->vx[q.j]) * q.rx + (r.vzi - ps->vz[q.j]) * q.rz;
    r.sum += ps->vol[q.j] * vdotr * q.f;
  }
  void finish(std::size_t i, const Row& r) const { ps->drho[i] += ps->rho[i] * r.sum; }
};

}  // namespace sedsph
