// Bingham plane Poiseuille flow (cases/bingham_poiseuille) against the analytic solution, end to end: the
// case's scene, every effect it lists and the predictor-corrector, in process.
// Why not from rest through sph-solve: there are no periodic boundaries, so the case is a slug sliding
// along a channel, and its free front (which leaves the walls and runs ahead) contaminates the middle of
// the slug after ~0.15 s (measured: +4 % at 0.4 s for the Newtonian start-up), before a start from rest
// has developed (~0.4 s). Starting from the analytic profile instead tests exactly the claim: the analytic
// flow is the steady state of the discrete model. A model error leaves it at the rate of the sheared
// layers' viscous time (H - y0)^2 / nu0 = 0.14 s: measured, a yield stress 20 % low moves the plug 16 %
// within the 0.15 s simulated here.
// The case runs the bi-viscous branch (below_yield = "viscous"). The paper's two-part switch cannot hold
// this flow: a rigid plug feels no body force (eqs 16-17), so the shear of the yielded layers brakes it and
// the rigid region spreads to the walls (measured: the whole channel at rest within 0.15 s); see the
// header of solver/effects/bingham_sediment.cpp.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <string_view>

#include "core/simulation.hpp"
#include "integrate/predictor_corrector.hpp"
#include "io/scene_reader.hpp"
#include "run_case.hpp"

namespace sedsph {
namespace {

/// The case's channel (cases/bingham_poiseuille/scene.toml); y from the centre line.
struct Channel {
  double H = 0.02, G = 1390.0, mu0 = 1.0, tauY = 11.12, alpha = 10.0, dr = 0.002;
  double y0() const { return tauY / G; }                // Bingham plug half-width, m
  double yc() const { return y0() * (1.0 + 1.0 / alpha); }  // edge of the region below the switch, m
  double bingham(double y) const {                      // m/s
    y = std::max(std::abs(y), y0());
    return G / (2.0 * mu0) * ((H * H - y * y) - 2.0 * y0() * (H - y));
  }
  /// Exact with mu = (alpha + 1) mu0 below the switch: the stress is continuous there (both sides
  /// tau_y (1 + 1/alpha)), so that region is Newtonian with that viscosity.
  double biviscous(double y) const {
    y = std::abs(y);
    if (y >= yc()) return bingham(y);
    return bingham(yc()) + G / (2.0 * (alpha + 1.0) * mu0) * (yc() * yc() - y * y);
  }
};

TEST(BinghamPoiseuille, AnalyticFlowIsTheSteadyState) {
  omp_set_num_threads(1);
  const Channel c;
  Simulation sim(readScene(test::source("cases/bingham_poiseuille/scene.toml")));
  ParticleSet& ps = sim.particles();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.isFluid(i)) ps.vx[i] = c.biviscous(ps.z[i] - c.H);
  PredictorCorrector pc;
  const double end = 0.15;  // s, ~1 viscous time of the sheared layers, before the slug's ends reach the middle
  double t = 0.0;
  for (long step = 0; t < end * (1.0 - 1e-12); ++step) {
    const TimeStepLimit lim = pc.step(sim, t, end - t, step % 10 == 0, false);
    t = lim.criterion == std::string_view("output") ? end : t + lim.dt;
  }
  sim.evaluate(t, 0.0);

  // The middle of the slug: 20 particles per row within 0.02 m of its centre, 5 gap widths from its ends.
  double xmin = 1e300, xmax = -1e300;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.isFluid(i)) xmin = std::min(xmin, ps.x[i]), xmax = std::max(xmax, ps.x[i]);
  const double xmid = 0.5 * (xmin + xmax);
  const std::vector<double>& yielded = *ps.extra.find("yielded");
  const double up = c.bingham(0.0);
  double plugEdge = 0.0;  // the outermost row below the switch, m
  for (int row = 0; row < 20; ++row) {
    const double y = -c.H + (row + 0.5) * c.dr;
    double u = 0.0, below = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.isFluid(i) || std::abs(ps.x[i] - xmid) > 0.02 || std::abs(ps.z[i] - c.H - y) > 0.5 * c.dr) continue;
      u += ps.vx[i];
      below += 1.0 - yielded[i];
      EXPECT_EQ(ps.rigid[i], 0);  // the bi-viscous branch keeps every particle fluid
      ++n;
    }
    ASSERT_GT(n, 10) << "row " << y;
    u /= n;
    below /= n;
    // 2 % of the plug velocity: measured 0.5 % (the wall row, where the no-slip ghost velocity is first
    // order) and 0.3 % at the centre; the lattice bias of the SPH gradient and Laplacian is ~1 % (M_zz).
    EXPECT_NEAR(u, c.biviscous(y), 0.02 * up) << "y = " << y;
    // The ideal Bingham plug differs by G yc^2 / (2 (alpha + 1) mu0) = 4.4 % of u_p at alpha = 10.
    EXPECT_NEAR(u, c.bingham(y), 0.02 * up + (c.biviscous(0.0) - c.bingham(0.0))) << "y = " << y;
    // Each row lies wholly on one side of the switch.
    EXPECT_TRUE(below < 0.05 || below > 0.95) << "y = " << y << ", fraction below the switch " << below;
    if (below > 0.5) plugEdge = std::max(plugEdge, std::abs(y));
  }
  // Plug half-width from the rows: the edge lies between the last row below the switch and the next one,
  // so within one spacing of the analytic yc = 8.8 mm (the Bingham y0 = 8.0 mm).
  EXPECT_NEAR(plugEdge + 0.5 * c.dr, c.yc(), c.dr);
  EXPECT_NEAR(plugEdge + 0.5 * c.dr, c.y0(), c.dr);
}

}  // namespace
}  // namespace sedsph
