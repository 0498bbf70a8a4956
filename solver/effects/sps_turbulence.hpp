#pragma once
// The momentum term of the SPS stress (paper eq 7), in the volume form of pressure_gradient:
//   (du/dt)_i += sum_j V_j (tau_i + tau_j) / rho_i . grad_i W_ij
//             = (tau_i . sum_j V_j grad_i W_ij + sum_j (V tau)_j . grad_i W_ij) / rho_i,
// with (V tau) and V per particle from the closure of effects/sps_turbulence.cpp (walls: tau = 0, V = dr^2).
#include <vector>

#include "effects/pair_term.hpp"

namespace sedsph {

/// V tau (Pa m^2) and V = m / rho (walls: dr^2, m^2) of one particle.
struct SpsStress {
  double xx, xz, zz;
  double vol;
};

struct SpsStressTerm {
  static constexpr bool kMomentum = true;
  struct Row {
    double vx = 0.0, vz = 0.0, sx = 0.0, sz = 0.0;
  };
  ParticleSet* ps = nullptr;
  const SpsStress* tau = nullptr;  // per particle, filled by the closure before the Force stage

  Row row(std::size_t) const { return {}; }
  void pair(Row& r, const Pair& q) const {
    const SpsStress& t = tau[q.j];
    const double fx = q.f * q.rx, fz = q.f * q.rz;  // grad_i W_ij
    r.vx += t.vol * fx;
    r.vz += t.vol * fz;
    r.sx += t.xx * fx + t.xz * fz;
    r.sz += t.xz * fx + t.zz * fz;
  }
  void finish(std::size_t i, const Row& r) const {
    const SpsStress& ti = tau[i];  // tau_i = (V tau)_i / V_i
    ps->ax[i] += ((ti.xx * r.vx + ti.xz * r.vz) / ti.vol + r.sx) / ps->rho[i];
    ps->az[i] += ((ti.xz * r.vx + ti.zz * r.vz) / ti.vol + r.sz) / ps->rho[i];
  }
};

}  // namespace sedsph
