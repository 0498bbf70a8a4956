// Continuity, paper eq 6, in the volume form that stays consistent across a density jump
// (METHOD.md B3): drho_i/dt = rho_i sum_j V_j (u_i - u_j) . grad_i W_ij, V_j = m_j / rho_j.
// (Eq 6 as printed uses m_j, which weights a sediment neighbour 2.65 times a water one, and
// (u_j - u_i), a sign slip: compression must raise the density.) Walls enter with their own velocity.
#include "effects/registry.hpp"

namespace sedsph {

namespace {

class Continuity final : public Effect {
 public:
  std::string_view name() const override { return "continuity"; }
  Stage stage() const override { return Stage::Force; }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    const Neighbours& nb = ctx.nb;
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (ps.isBoundary(static_cast<std::size_t>(i))) continue;
      double sum = 0.0;
      for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) {
        const std::uint32_t j = nb.j[k];
        const double vdotr = (ps.vx[i] - ps.vx[j]) * nb.rx[k] + (ps.vz[i] - ps.vz[j]) * nb.rz[k];
        sum += ps.vol[j] * vdotr * nb.f[k];
      }
      ps.drho[i] += ps.rho[i] * sum;
    }
  }
};

}  // namespace

std::unique_ptr<Effect> makeContinuity(const EffectBuild&) { return std::make_unique<Continuity>(); }

}  // namespace sedsph
