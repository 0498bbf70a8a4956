#pragma once
// The strain-rate tensor of one particle from the SPH velocity gradient, shared by the rheology
// closures (bingham_sediment, sps_turbulence). 2D, u = vx, w = vz:
//   S = E = [[du/dx, (du/dz + dw/dx)/2], [., dw/dz]]                     (paper eq 9)
//   S:S = S_ij S_ij,   II_E = S:S / 2,   |S| = sqrt(2 S:S) = 2 sqrt(II_E),
// so that a simple shear u = gamma_dot z has |S| = gamma_dot and sqrt(II_E) = gamma_dot / 2.
#include <cstddef>

#include "core/velocity_gradient.hpp"

namespace sedsph {

struct StrainRate {
  double xx = 0.0, zz = 0.0, xz = 0.0;  // 1/s

  double trace() const { return xx + zz; }
  /// S_ij S_ij, 1/s^2.
  double contraction() const { return xx * xx + zz * zz + 2.0 * xz * xz; }
  /// Second invariant of paper eq 9, 1/s^2: 0.5 (du/dx)^2 + 0.5 (dw/dz)^2 + 0.25 (du/dz + dw/dx)^2.
  double secondInvariant() const { return 0.5 * contraction(); }
};

inline StrainRate strainRate(const VelocityGradient& g, std::size_t i) {
  return {g.dudx[i], g.dwdz[i], 0.5 * (g.dudz[i] + g.dwdx[i])};
}

}  // namespace sedsph
