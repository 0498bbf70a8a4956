// Particle shifting against the tensile pairing (optional; the paper's method has none). After every step
// the fluid particles of the phases listed move a little down the gradient of the particle concentration,
// in the form of Sun et al. (2017), CMAME 315:25, eq 29, with the anti-clustering term of Lind et al.
// (2012), JCP 231:1499, after Monaghan (2000):
//   dr_i = -D sum_j V_j [1 + R (W_ij / W(dr))^n] grad_i W_ij,   D = (2h)^2 CFL Ma = 4 h U dt,
// CFL Ma = (c0 dt / h)(U / c0), U the reference velocity (`reference_velocity`, m/s; default c0 / 10, the
// Mach number 0.1 WCSPH is designed for, so that still water is shifted as much as a flowing one),
// R = 0.2, n = 4 (Lind et al. 2012). Walls (volume dr^2) and every fluid phase count in the sum.
// Where the kernel is truncated the gradient points out of the fluid, so (Sun et al. 2017, sec 3.2; Lind
// et al. 2012, sec 2.4):
//   splash      a particle with dr^2 sum_j W_ij < kSplashNumberDensity is not shifted;
//   surface     a particle whose divergence of position -sum_j V_j r_ij . grad W_ij (2 in a full support
//               in 2D) is below kSurfaceDivergence = 1.5 (Lind et al. 2012, sec 2.4), or with such a
//               neighbour, is shifted along the surface only: dr <- (I - n n) dr, n the outward normal,
//               -sum V_j grad W_ij smoothed over the particle's fluid neighbours with the weights W_ij (the
//               raw sum of a particle squeezed against its neighbour points at the neighbour, a tilt that
//               would move a surface particle out of the surface; the pair's two raw normals cancel).
//               (The number density of eq 21 would take the hole beside a pair for a surface: a missing
//               neighbour at dr lowers it by 0.13 below the 0.95 of eq 21, the divergence by 0.27 only,
//               to 1.7);
//   contact     a surface particle with a wall neighbour (where the surface meets a wall) is not shifted:
//               the wall above the surface would push it along the surface, away from the wall;
//   interface   a particle beside another fluid phase (the sand) is not shifted across it: the component
//               along the other phase's colour gradient is removed, so the interface moves with the flow.
// Every shift is capped at kMaxShiftOverDr dr. The density and velocity are carried to the new position to
// first order, phi_i += dr . grad phi_i (Lind et al. 2012, eq 14), grad phi_i = sum V_j (phi_j - phi_i) grad W
// over fluid neighbours (the density over the particle's own phase): masses do not change.
// Rigid or frozen grains, buffer and boundary particles are never shifted. Its own neighbour list, built at
// the positions after the step: the shift is a function of the state alone (restart, thread and rank count
// give the same bytes; per-particle gathers). On several ranks only owned particles are shifted, and the
// ghosts first take their owners' state after the step: those near the slab's edge hold it already (their
// rates are exact within the ghosts' margin), the exchange makes it so for every ghost a shift reads.
// Parameters: `phases` (e.g. ["water"]), `reference_velocity` (m/s).
#include <algorithm>
#include <array>
#include <cmath>

#include "core/constants.hpp"
#include "effects/registry.hpp"

namespace sedsph {

namespace {

/// D = kDiffusionOverH2 h^2 CFL Ma: (2h)^2 (Sun et al. 2017, eq 29). Dimensionless.
constexpr double kDiffusionOverH2 = 4.0;
/// R and n of the anti-clustering term [1 + R (W/W(dr))^n] (Lind et al. 2012, eq 11; Monaghan 2000).
constexpr double kClusterR = 0.2;
constexpr double kClusterN = 4.0;
/// Below this number density dr^2 sum W (about 60 % of a full support) a particle is spray, not shifted.
/// Dimensionless.
constexpr double kSplashNumberDensity = 0.6;
/// Below this divergence of position a particle is at the free surface (Lind et al. 2012, sec 2.4; 2 in a
/// full support in 2D). Dimensionless.
constexpr double kSurfaceDivergence = 1.5;
/// Largest shift of one step, in units of dr (a bound against a particle crossing its neighbours).
/// Dimensionless.
constexpr double kMaxShiftOverDr = 0.1;

class ParticleShifting final : public Effect {
 public:
  ParticleShifting(std::vector<std::uint8_t> active, double velocity) : active_(std::move(active)), u_(velocity) {}
  std::string_view name() const override { return "particle_shifting"; }
  Stage stage() const override { return Stage::PostStep; }

  void apply(StepContext& ctx) override {
    ParticleSet& ps = ctx.ps;
    const Kernel& kernel = ctx.kernel;
    ctx.ranks().refreshGhosts(ps);
    search_.build(ps, kernel, nb_, 0.0, 0.0, ctx.run.periodic);
    const std::size_t n = ps.size();
    const auto sn = static_cast<std::ptrdiff_t>(n);
    const double dr = ctx.run.dr, area = dr * dr, wRef = kernel.w(dr), selfW = kernel.w(0.0);
    const double diffusion = kDiffusionOverH2 * ctx.run.h * u_ * ctx.dt, cap = kMaxShiftOverDr * dr;
    density_.assign(n, 1.0);
    divergence_.assign(n, 2.0);
    normal_.assign(n, {});
    shift_.assign(n, {});
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < sn; ++i) {  // number density and divergence of position of the fluid
      if (ps.isBoundary(static_cast<std::size_t>(i))) continue;
      double s = selfW, d = 0.0, nx = 0.0, nz = 0.0;
      const double xi = ps.x[i], zi = ps.z[i];
      for (std::uint32_t k = nb_.begin[i]; k < nb_.end[i]; ++k) {
        const std::uint32_t j = nb_.j[k];
        const double rx = nb_.rx(xi, ps.x[j]), rz = zi - ps.z[j];
        const double vf = (ps.isBoundary(j) ? area : ps.m[j] / ps.rho[j]) * nb_.f[k];
        s += nb_.w[k];
        d -= vf * (rx * rx + rz * rz);
        nx -= vf * rx;
        nz -= vf * rz;
      }
      density_[i] = area * s;
      divergence_[i] = d;
      normal_[i] = {nx, nz};
    }
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < sn; ++i) {
      const auto row = static_cast<std::size_t>(i);
      if (!ps.isFluid(row) || ps.isGhost(row) || ps.rigid[row] || !active_[ps.phase[row]] ||
          density_[row] < kSplashNumberDensity)
        continue;
      double cx = 0.0, cz = 0.0, ix = 0.0, iz = 0.0, rx = 0.0, rz = 0.0;
      double nx = selfW * normal_[row][0], nz = selfW * normal_[row][1];  // the smoothed outward normal
      double ux = 0.0, uz = 0.0, wx = 0.0, wz = 0.0;  // grad vx, grad vz (x and z components of each)
      const bool atSurface = divergence_[row] < kSurfaceDivergence;
      bool nearSurface = atSurface, touchesWall = false;
      const double xi = ps.x[row], zi = ps.z[row];
      for (std::uint32_t k = nb_.begin[row]; k < nb_.end[row]; ++k) {
        const std::uint32_t j = nb_.j[k];
        const bool wall = ps.isBoundary(j);
        const double vj = wall ? area : ps.m[j] / ps.rho[j];
        const double gx = nb_.f[k] * nb_.rx(xi, ps.x[j]), gz = nb_.f[k] * (zi - ps.z[j]);  // grad_i W_ij
        const double q = nb_.w[k] / wRef, cluster = 1.0 + kClusterR * std::pow(q, kClusterN);
        cx += vj * cluster * gx;
        cz += vj * cluster * gz;
        touchesWall = touchesWall || wall;
        if (wall) continue;
        nx += nb_.w[k] * normal_[j][0];
        nz += nb_.w[k] * normal_[j][1];
        nearSurface = nearSurface || divergence_[j] < kSurfaceDivergence;
        if (ps.phase[j] != ps.phase[row]) {
          ix += vj * gx;
          iz += vj * gz;
        } else {
          rx += vj * (ps.rho[j] - ps.rho[row]) * gx;
          rz += vj * (ps.rho[j] - ps.rho[row]) * gz;
        }
        ux += vj * (ps.vx[j] - ps.vx[row]) * gx;
        uz += vj * (ps.vx[j] - ps.vx[row]) * gz;
        wx += vj * (ps.vz[j] - ps.vz[row]) * gx;
        wz += vj * (ps.vz[j] - ps.vz[row]) * gz;
      }
      if (atSurface && touchesWall) continue;
      double dx = -diffusion * cx, dz = -diffusion * cz;
      if (nearSurface) project(dx, dz, nx, nz);
      project(dx, dz, ix, iz);
      const double len = std::hypot(dx, dz);
      if (len > cap) {
        dx *= cap / len;
        dz *= cap / len;
      }
      shift_[row] = {dx, dz, dx * rx + dz * rz, dx * ux + dz * uz, dx * wx + dz * wz};
    }
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < sn; ++i) {
      const Shift& s = shift_[i];
      ps.x[i] = ctx.run.periodic.wrap(ps.x[i] + s.dx);
      ps.z[i] += s.dz;
      ps.rho[i] += s.drho;
      ps.vx[i] += s.dvx;
      ps.vz[i] += s.dvz;
    }
  }

 private:
  struct Shift {
    double dx = 0.0, dz = 0.0, drho = 0.0, dvx = 0.0, dvz = 0.0;  // m, m, kg/m^3, m/s, m/s
  };
  /// Removes from (dx, dz) its component along (ax, az), if that direction is defined.
  static void project(double& dx, double& dz, double ax, double az) {
    const double a2 = ax * ax + az * az;
    if (!(a2 > 0.0)) return;
    const double along = (dx * ax + dz * az) / a2;
    dx -= along * ax;
    dz -= along * az;
  }

  std::vector<std::uint8_t> active_;  // by phase index
  double u_;                          // m/s, reference velocity U
  NeighbourSearch search_;
  Neighbours nb_;
  std::vector<double> density_;     // scratch: dr^2 sum W per particle
  std::vector<double> divergence_;  // scratch: -sum V r . grad W per particle
  std::vector<std::array<double, 2>> normal_;  // scratch: -sum V grad W per particle, 1/m
  std::vector<Shift> shift_;     // scratch of one step
};

}  // namespace

std::unique_ptr<Effect> makeParticleShifting(const EffectBuild& b) {
  std::vector<std::uint8_t> active = listedPhases(b);
  const double u = b.params.positive("reference_velocity", b.run.c0 / constants::kSoundSpeedFactor);
  if (!(u < b.run.c0))
    b.params.fail("reference_velocity", "must be below the speed of sound c0 = " + std::to_string(b.run.c0) + " m/s");
  return std::make_unique<ParticleShifting>(std::move(active), u);
}

}  // namespace sedsph
