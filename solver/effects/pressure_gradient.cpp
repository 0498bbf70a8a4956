// Pressure term of paper eq 7 across phases. Form (METHOD.md B3, as DualSPHysics):
//   (du/dt)_i = - sum_j m_j (p_i + p_j) / (rho_i rho_j) grad_i W_ij = - sum_j V_j (p_i + p_j)/rho_i grad_i W_ij.
// Eq 7 as printed, m_j (p_i/rho_i^2 + p_j/rho_j^2), pushes a water particle beside sediment (rho 2.65x)
// with 3.03/2 of the same-phase force at equal pressure, a spurious interface force; this form gives 1.
// Walls enter with their extrapolated pressure and volume dr^2. Rigid sediment (paper eq 17: u** = 0)
// feels no pressure force.
// Known bias: on a lattice the SPH gradient of a linear field is M_zz = -sum_j V_j z_ij^2 F_ij times the true
// one; M_zz = 0.991 for the cubic spline at h = 1.2 dr, so still water settles with a pressure 0.9 % steeper
// than rho g (tests/cases/hydrostatic_test.cpp measures it). A kernel gradient correction (Bonet & Lok 1999)
// removes it but was measured to make a still tank 10x noisier, so it is not offered.
#include "effects/registry.hpp"

namespace sedsph {

namespace {

class PressureGradient final : public Effect {
 public:
  std::string_view name() const override { return "pressure_gradient"; }
  Stage stage() const override { return Stage::Force; }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    const Neighbours& nb = ctx.nb;
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (ps.isBoundary(static_cast<std::size_t>(i)) || ps.rigid[i]) continue;
      double sx = 0.0, sz = 0.0;
      const double pi = ps.p[i];
      for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) {
        const std::uint32_t j = nb.j[k];
        const double c = ps.vol[j] * (pi + ps.p[j]) * nb.f[k];
        sx += c * nb.rx[k];
        sz += c * nb.rz[k];
      }
      ps.ax[i] -= sx / ps.rho[i];
      ps.az[i] -= sz / ps.rho[i];
    }
  }
};

}  // namespace

std::unique_ptr<Effect> makePressureGradient(const EffectBuild&) { return std::make_unique<PressureGradient>(); }

}  // namespace sedsph
