// Density diffusion (delta-SPH), between fluid particles of the same phase only (METHOD.md B5):
//   drho_i/dt += delta h c0 sum_j V_j psi_ij . grad_i W_ij,  psi_ij = 2 (rho_ji - rho^H_ji) r_ji / |r_ij|^2
// variant "molteni":   rho^H = 0 (Molteni & Colagrossi 2009, Comput. Phys. Commun. 180:861);
// variant "fourtakas": rho^H_ji = rho0 (-g . r_ij) / c0^2, the hydrostatic part of rho_j - rho_i, so a still
//   column is not diffused towards uniform density (Fourtakas et al. 2019, Comput. Fluids 190:346). Their
//   rho0 [(1 + rho0 (-g . r_ij) / B)^(1/gamma) - 1] is used to first order: its second-order term is even
//   in r_ij, so it does not cancel between i and j and creates density (measured: a still tank's bottom
//   pressure rose 1.2 % in 1 s); the linear term is odd, and the diffusion then conserves mass exactly.
//   rho0 is the phase's own (METHOD.md B5 rule 2).
// Across phases the density jumps by design (2.65 for sand), so no diffusion acts there.
#include "effects/registry.hpp"

namespace sedsph {

namespace {

class DensityDiffusion final : public Effect {
 public:
  DensityDiffusion(double delta, bool hydrostatic) : delta_(delta), hydrostatic_(hydrostatic) {}
  std::string_view name() const override { return "density_diffusion"; }
  Stage stage() const override { return Stage::Force; }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    const Neighbours& nb = ctx.nb;
    const double coef = delta_ * ctx.k.h * ctx.k.c0;
    const double gx = ctx.k.gx, gz = ctx.k.gz, invC02 = 1.0 / (ctx.k.c0 * ctx.k.c0);
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (ps.isBoundary(static_cast<std::size_t>(i))) continue;
      const Phase& ph = ctx.phases[ps.phase[i]];
      const double rhoi = ps.rho[i];
      double sum = 0.0;
      for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) {
        const std::uint32_t j = nb.j[k];
        if (ps.isBoundary(j) || ps.phase[j] != ps.phase[i]) continue;
        double drho = ps.rho[j] - rhoi;
        if (hydrostatic_) drho -= ph.rho0 * invC02 * -(gx * nb.rx[k] + gz * nb.rz[k]);  // -g.r_ij = |g|(z_i - z_j)
        // psi_ij . grad_i W_ij = 2 drho (r_ji . r_ij) f / r^2 = -2 drho f
        sum += ps.vol[j] * (-2.0) * drho * nb.f[k];
      }
      ps.drho[i] += coef * sum;
    }
  }

 private:
  double delta_;
  bool hydrostatic_;
};

}  // namespace

std::unique_ptr<Effect> makeDensityDiffusion(const EffectBuild& b) {
  const double delta = b.params.positive("delta", constants::kDensityDiffusionDelta);
  const bool hydrostatic = b.params.choice("variant", {"fourtakas", "molteni"}, "fourtakas") == "fourtakas";
  return std::make_unique<DensityDiffusion>(delta, hydrostatic);
}

}  // namespace sedsph
