// Kernel gradient correction (Bonet & Lok 1999, Comput. Methods Appl. Mech. Eng. 180:97): the pressure
// gradient uses L_i grad_i W_ij with L_i = M_i^-1, M_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij
// = -sum_j V_j F_ij r_ij (x) r_ij, so that the SPH gradient of a linear field is exact.
// Why: on the paper's lattice (cubic spline, h = 1.2 dr) M_zz = 0.991, so uncorrected SPH balances gravity
// with a pressure gradient 0.9 % too steep and a still tank's bottom pressure comes out 1.3 % high; the
// error does not shrink with dr because it depends on h/dr only. Walls count with volume dr^2.
// Where the support is truncated (free surface, spray) M is far from I and its inverse would amplify
// noise: there (smallest eigenvalue of M below `min_eigenvalue`) L = I. The corrected form is not exactly
// momentum-conserving; that is the price of consistency.
#include <algorithm>
#include <cmath>

#include "effects/registry.hpp"

namespace sedsph {

namespace {

class KernelCorrection final : public Effect {
 public:
  explicit KernelCorrection(double minEigenvalue) : minEigenvalue_(minEigenvalue) {}
  std::string_view name() const override { return "kernel_correction"; }
  Stage stage() const override { return Stage::Closure; }

  void declareFields(FieldRegistry& f) override {
    f.add("L_xx", "1");
    f.add("L_xz", "1");
    f.add("L_zz", "1");
  }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    const Neighbours& nb = ctx.nb;
    auto& lxx = *ps.extra.find("L_xx");
    auto& lxz = *ps.extra.find("L_xz");
    auto& lzz = *ps.extra.find("L_zz");
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      lxx[i] = lzz[i] = 1.0;
      lxz[i] = 0.0;
      if (ps.isBoundary(static_cast<std::size_t>(i))) continue;
      double mxx = 0.0, mxz = 0.0, mzz = 0.0;
      for (std::uint32_t k = nb.begin[i]; k < nb.begin[i + 1]; ++k) {
        const std::uint32_t j = nb.j[k];
        const double c = -ps.m[j] / ps.rho[j] * nb.f[k];
        mxx += c * nb.rx[k] * nb.rx[k];
        mxz += c * nb.rx[k] * nb.rz[k];
        mzz += c * nb.rz[k] * nb.rz[k];
      }
      const double tr = mxx + mzz, det = mxx * mzz - mxz * mxz;
      const double lmin = 0.5 * tr - std::sqrt(std::max(0.25 * tr * tr - det, 0.0));
      if (lmin < minEigenvalue_) continue;
      lxx[i] = mzz / det;
      lxz[i] = -mxz / det;
      lzz[i] = mxx / det;
    }
  }

 private:
  double minEigenvalue_;
};

}  // namespace

std::unique_ptr<Effect> makeKernelCorrection(const EffectBuild& b) {
  const double lmin = b.params.number("min_eigenvalue", 0.8);
  if (!(lmin > 0.0 && lmin <= 1.0)) b.params.fail("min_eigenvalue", "must lie in (0, 1]");
  return std::make_unique<KernelCorrection>(lmin);
}

}  // namespace sedsph
