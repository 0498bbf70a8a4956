#pragma once
// The SPH velocity gradient, computed at most once per force evaluation for the closures that need it
// (Bingham strain rate, SPS eddy viscosity):
//   (grad u)_i = sum_j V_j (u_j - u_i) (x) grad_i W_ij,   V_j = m_j / rho_j,
// with wall and dummy neighbours entering with their no-slip ghost velocity (fields wall_vx, wall_vz of
// wall_boundary) so that a fluid particle at a wall sees the shear of the no-slip condition.
// A row at rest among neighbours at rest (the frozen grains inside a bed: u = w = 0 exactly) is not
// summed: each of its terms is c (0 - 0) r = +-0, and a sum of signed zeros begun at +0 is +0, so writing
// +0 gives the bits of the sum.
#include <cstdint>
#include <vector>

#include "core/neighbours.hpp"
#include "core/particle_set.hpp"
#include "core/stopwatch.hpp"

namespace sedsph {

struct VelocityGradient {
  std::vector<double> dudx, dudz, dwdx, dwdz;  // 1/s; u = vx, w = vz
  std::vector<double> u, w;  // m/s, the velocity each particle enters the sums with (walls: ghost)
  std::vector<std::uint8_t> still;  // 1 where u = w = 0 exactly
  void compute(const ParticleSet& ps, const Neighbours& nb);
};

/// Computes on first use after invalidate(); the Simulation invalidates it at every evaluation. It keeps
/// the time of its computations, so that the one effect that asks first is not charged for what the others
/// share (the Simulation's timings give it a line of its own).
class LazyVelocityGradient {
 public:
  void invalidate() { valid_ = false; }
  const VelocityGradient& get(const ParticleSet& ps, const Neighbours& nb) {
    ++reads_;
    if (valid_) return grad_;
    {
      const Stopwatch watch(seconds_);
      grad_.compute(ps, nb);
    }
    valid_ = true;
    return grad_;
  }
  /// Wall time of the computations so far, s.
  double seconds() const { return seconds_; }
  /// Calls of get() so far (computed or not): which effects read the gradient.
  long reads() const { return reads_; }

 private:
  VelocityGradient grad_;
  bool valid_ = false;
  double seconds_ = 0.0;
  long reads_ = 0;
};

}  // namespace sedsph
