#include "core/velocity_gradient.hpp"

namespace sedsph {

void VelocityGradient::compute(const ParticleSet& ps, const Neighbours& nb) {
  const std::size_t n = ps.size();
  for (auto* v : {&dudx, &dudz, &dwdx, &dwdz, &u, &w}) v->resize(n);
  still.resize(n);
  const std::vector<double>* gvx = ps.extra.find(fields::kWallVx);
  const std::vector<double>* gvz = ps.extra.find(fields::kWallVz);
  const auto sn = static_cast<std::ptrdiff_t>(n);
  // The velocity each particle enters its neighbours' sums with: a wall's no-slip ghost velocity, else its
  // own (the same values the pair loop would select, so the same bits).
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < sn; ++i) {
    const bool wall = ps.isBoundary(static_cast<std::size_t>(i));
    u[i] = wall && gvx ? (*gvx)[i] : ps.vx[i];
    w[i] = wall && gvz ? (*gvz)[i] : ps.vz[i];
    still[i] = u[i] == 0.0 && w[i] == 0.0;
  }
  const double* __restrict x = ps.x.data();
  const double* __restrict z = ps.z.data();
  const double* __restrict vol = ps.vol.data();
  const double* __restrict ue = u.data();
  const double* __restrict we = w.data();
  const double* __restrict f = nb.f.data();
  const std::uint32_t* __restrict js = nb.j.data();
  const std::uint8_t* __restrict st = still.data();
  const auto atRest = [&](std::ptrdiff_t i) {
    if (!st[i]) return false;
    std::uint8_t all = 1;
    for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) all &= st[js[k]];
    return all != 0;
  };
  forEachRow(nb, n, [&](std::size_t i) {
    double xx = 0.0, xz = 0.0, zx = 0.0, zz = 0.0;
    if (!ps.isBoundary(i) && !atRest(static_cast<std::ptrdiff_t>(i))) {
      const double xi = x[i], zi = z[i], ui = ps.vx[i], wi = ps.vz[i];
      const std::uint32_t kEnd = nb.end[i];
      for (std::uint32_t k = nb.begin[i]; k < kEnd; ++k) {
        const std::uint32_t j = js[k];
        const double rx = nb.rx(xi, x[j]), rz = zi - z[j];
        const double c = vol[j] * f[k];  // grad_i W_ij = f r_ij
        const double du = ue[j] - ui, dw = we[j] - wi;
        xx += c * du * rx;
        xz += c * du * rz;
        zx += c * dw * rx;
        zz += c * dw * rz;
      }
    }
    dudx[i] = xx;
    dudz[i] = xz;
    dwdx[i] = zx;
    dwdz[i] = zz;
  });
}

}  // namespace sedsph
