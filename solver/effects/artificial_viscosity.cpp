// Artificial viscosity of Monaghan (1992), Annu. Rev. Astron. Astrophys. 30:543, eq 4.2, as in DualSPHysics:
//   (du/dt)_i = - sum_j m_j Pi_ij grad_i W_ij,  Pi_ij = -alpha c0 h mu_ij / rho_ij  for u_ij . r_ij < 0 (else 0),
//   mu_ij = u_ij . r_ij / (|r_ij|^2 + 0.01 h^2),  rho_ij = (rho_i + rho_j) / 2.
// A numerical dissipation, not physics: it damps the particle noise that WCSPH with a nearly inviscid
// laminar term lets grow (a still tank develops it after ~1 s) and it is DualSPHysics' default, so the
// performance benchmark uses it. Wall neighbours act with their own (kinematic) velocity.
#include "effects/registry.hpp"

namespace sedsph {

namespace {

class ArtificialViscosity final : public Effect {
 public:
  explicit ArtificialViscosity(double alpha) : alpha_(alpha) {}
  std::string_view name() const override { return "artificial_viscosity"; }
  Stage stage() const override { return Stage::Force; }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    const Neighbours& nb = ctx.nb;
    const double coef = alpha_ * ctx.k.c0 * ctx.k.h;
    const double wallVolume = ctx.k.wallVolume();
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (ps.isBoundary(static_cast<std::size_t>(i)) || ps.rigid[i]) continue;
      double sx = 0.0, sz = 0.0;
      const double rhoi = ps.rho[i];
      for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) {
        const std::uint32_t j = nb.j[k];
        const double vr = (ps.vx[i] - ps.vx[j]) * nb.rx[k] + (ps.vz[i] - ps.vz[j]) * nb.rz[k];
        if (vr >= 0.0) continue;
        // m_j / rho_ij with rho_ij = (rho_i + rho_j)/2; a wall acts as a particle of i's density, volume dr^2.
        const double massOverRho = ps.isBoundary(j) ? wallVolume : 2.0 * ps.m[j] / (rhoi + ps.rho[j]);
        const double c = massOverRho * coef * vr * nb.fv[k];  // -m_j Pi_ij F_ij, fv = F / (r^2 + eta^2)
        sx += c * nb.rx[k];
        sz += c * nb.rz[k];
      }
      ps.ax[i] += sx;
      ps.az[i] += sz;
    }
  }

 private:
  double alpha_;
};

}  // namespace

std::unique_ptr<Effect> makeArtificialViscosity(const EffectBuild& b) {
  return std::make_unique<ArtificialViscosity>(b.params.positive("alpha"));
}

}  // namespace sedsph
