// The two time schemes converge at second order to the same solution of the semi-discrete SPH equations:
// the dry dam break at dr = 0.05 m (800 water particles, a wall, pressure, viscosity, gravity, density
// diffusion), run to 0.05 s with fixed steps, is compared with a run of the paper's predictor-corrector at a
// step 8 times smaller. Halving the step must divide the error by about 4 (second order; first order
// would give 2), for both "predictor_corrector" and "one_evaluation"; and for the same number of force
// evaluations (one_evaluation at half the step) one_evaluation must be the more accurate.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "engine/simulation.hpp"
#include "integrate/predictor_corrector.hpp"
#include "scene/scene_reader.hpp"
#include "run_case.hpp"

namespace sedsph {
namespace {

/// Simulated time, s: the column has begun to fall and its foot to run out, the flow is smooth.
constexpr double kEnd = 0.05;
/// The largest step compared, s: below the acoustic limit cfl h / c0 = 0.25 * 0.06 / 62.6 = 2.4e-4 s.
constexpr double kCoarseDt = 2.0e-4;

/// Position of every water particle at kEnd, by id.
std::map<std::uint32_t, std::pair<double, double>> runWith(const std::string& scheme, double dt) {
  const std::string dir = test::scratchDir("time_scheme");
  char extra[160];
  std::snprintf(extra, sizeof extra, "[resolution]\ndr = 0.05\n[time]\nend = %g\ndt = %.17g\nscheme = \"%s\"\n", kEnd,
                dt, scheme.c_str());
  Simulation sim(readScene(test::variant(dir, scheme + ".toml", test::source("cases/dam_break_dry/scene.toml"), extra)));
  PredictorCorrector pc;
  double t = 0.0;
  long step = 0;
  while (t < kEnd * (1.0 - 1e-12)) {
    const TimeStepLimit lim = pc.step(sim, t, kEnd - t, step++ % 10 == 0, false);
    t = lim.criterion == std::string_view("output") ? kEnd : t + lim.dt;
  }
  const ParticleSet& ps = sim.particles();
  std::map<std::uint32_t, std::pair<double, double>> out;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.isFluid(i)) out[ps.id[i]] = {ps.x[i], ps.z[i]};
  return out;
}

/// Root-mean-square distance between the particles of two runs, m.
double rmsDistance(const std::map<std::uint32_t, std::pair<double, double>>& a,
                   const std::map<std::uint32_t, std::pair<double, double>>& b) {
  double sum = 0.0;
  for (const auto& [id, p] : a) {
    const auto& q = b.at(id);
    sum += (p.first - q.first) * (p.first - q.first) + (p.second - q.second) * (p.second - q.second);
  }
  return std::sqrt(sum / static_cast<double>(a.size()));
}

TEST(TimeScheme, BothSchemesConvergeAtSecondOrder) {
  const auto reference = runWith("predictor_corrector", kCoarseDt / 8.0);
  ASSERT_GE(reference.size(), 700u);
  std::map<std::string, std::pair<double, double>> errors;  // scheme -> rms error at dt, dt / 2
  for (const std::string scheme : {"predictor_corrector", "one_evaluation"}) {
    const double e1 = rmsDistance(runWith(scheme, kCoarseDt), reference);
    const double e2 = rmsDistance(runWith(scheme, kCoarseDt / 2.0), reference);
    errors[scheme] = {e1, e2};
    std::cout << scheme << ": rms error " << e1 << " m at dt = " << kCoarseDt << " s, " << e2 << " m at dt / 2"
              << std::endl;
    // Second order with a reference of error (1/8)^2 of e1's: e1 / e2 = (1 - 1/64) / (1/4 - 1/64) = 4.2.
    EXPECT_GT(e1 / e2, 3.0) << scheme;
    EXPECT_LT(e1 / e2, 5.5) << scheme;
    EXPECT_LT(e1, 1e-3 * 0.05) << scheme;  // far below dr: the comparison is of the smooth flow
  }
  // Measured: 1.72e-6 m against 2.66e-6 m.
  EXPECT_LT(errors["one_evaluation"].second, errors["predictor_corrector"].first);
}

}  // namespace
}  // namespace sedsph
