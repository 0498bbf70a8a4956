// A water block dropped on a Bingham sand bed (cases/jet_on_sediment: a 2 m/s impact, SPS water, the
// two-part sand) stays finite and bounded: no particle through a wall, speeds bounded by the fall, no
// energy created, the viscosity bounded, no collapse of the time step; with the paper's two force
// evaluations a step and with one ([time] scheme = "one_evaluation", at CFL 0.2).
#include <gtest/gtest.h>

#include <cmath>

#include "run_case.hpp"
#include "step_log.hpp"

namespace sedsph {
namespace {

constexpr double kG = 9.81, kDr = 0.005, kH = 1.2 * kDr, kC0 = 30.0, kWidth = 0.3;
constexpr double kFall = 0.21;                    // m, block bottom to bed top
constexpr double kMuSwitch = 101.0 * 0.6;         // (alpha + 1) mu0, Pa s
const double kImpact = std::sqrt(2.0 * kG * kFall);  // 2.03 m/s

void impactStaysBounded(const std::string& scheme, double cfl) {
  const std::string dir = test::scratchDir("jet_on_sediment_" + scheme);
  const std::string scene = test::variant(dir, "jet.toml", test::source("cases/jet_on_sediment/scene.toml"),
                                          "[time]\nscheme = \"" + scheme + "\"\ncfl = " + std::to_string(cfl) + "\n");
  const auto r = test::solve({scene, "--out", dir + "/run", "--threads", "1", "--quiet", "--progress", "0"});
  ASSERT_EQ(r.exitCode, 0) << r.output;  // the watchdog saw no non-finite value, density or wall failure
  const auto paths = test::framesOf(dir + "/run");
  ASSERT_EQ(paths.size(), 11u);
  double energy0 = 0.0, released = 0.0, vmax = 0.0;
  long yieldedMax = 0;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const test::Frame f = test::readFrame(paths[k]);
    SCOPED_TRACE(f.time);
    double energy = 0.0;
    long yielded = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (f.kind[i] != 0) continue;
      // Not past the first wall line, dr/2 behind the wall surface (stricter than the watchdog's 2.5 dr).
      EXPECT_GE(f.x[i], -0.5 * kDr) << "id " << f.id[i];
      EXPECT_LE(f.x[i], kWidth + 0.5 * kDr) << "id " << f.id[i];
      EXPECT_GE(f.z[i], -0.5 * kDr) << "id " << f.id[i];
      const double m = f.extra.at("mass")[i], v2 = f.vx[i] * f.vx[i] + f.vz[i] * f.vz[i];
      energy += m * (0.5 * v2 + kG * f.z[i]);
      if (k == 0 && f.phase[i] == 0) released += m * kG * kFall;
      vmax = std::max(vmax, std::sqrt(v2));
      if (f.phase[i] == 1) {
        yielded += f.extra.at("yielded")[i] > 0.5;
        EXPECT_TRUE(std::isfinite(f.extra.at("mu_eff")[i]));
        EXPECT_LE(f.extra.at("mu_eff")[i], kMuSwitch * (1.0 + 1e-6));
      }
    }
    if (k == 0) energy0 = energy;
    yieldedMax = std::max(yieldedMax, yielded);
    // Kinetic plus potential energy never exceeds the start: viscosity, the switch and the SPS stress only
    // dissipate (measured: it falls by 99 % of the released 12.4 J/m after the impact); 1 % of the released
    // potential energy is left for the acoustic energy of the weakly compressible start.
    EXPECT_LE(energy, energy0 + 0.01 * released);
  }
  // In the frames the splash runs at up to ~1.5 x the impact speed (measured 2.97 m/s against 2.03 m/s):
  // bounded by 2 x.
  EXPECT_LT(vmax, 2.0 * kImpact);
  EXPECT_GT(vmax, 0.9 * kImpact);  // the block did fall
  EXPECT_GT(yieldedMax, 50);       // and the bed yielded under it
  // dt never collapses: acoustic throughout, and the fastest particle of any step (from the smallest
  // step, cfl h / (c0 + |u|max)) below 3 x the impact speed. At the instant of impact the edge jets of a
  // flat block on a flat bed (Wagner's problem: unbounded in incompressible theory, limited by c0 here)
  // reach 2.5 x (measured 5.0 m/s, 0.17 c0, 12 ms after contact, between two frames).
  const test::StepLog steps = test::readStepLog(dir + "/run");
  EXPECT_GE(steps.minDt, 0.99 * cfl * kH / (kC0 + 3.0 * kImpact));
  EXPECT_EQ(steps.limiters.count("viscous"), 0u);
}

TEST(JetOnSediment, ImpactStaysBounded) { impactStaysBounded("predictor_corrector", 0.25); }
// One evaluation a step at CFL 0.2, as cases/embankment_breach/choice_one_evaluation.toml uses it; at 0.25
// a spray particle's fastest step reaches 8.5 m/s (4.1 x the impact) and this test fails.
TEST(JetOnSediment, ImpactStaysBoundedWithOneEvaluationAStep) { impactStaysBounded("one_evaluation", 0.2); }

}  // namespace
}  // namespace sedsph
