// What the cost report (the run's "wall time per effect", summary.json's "effects", sph-bench's shares)
// says about the shared work: the velocity gradient, computed by the first effect of an evaluation that
// asks for it and read by the others, is a line of its own that names its readers, and is there only when
// some effect of the scene reads it (code for effects a scene does not list never runs); the pairs' kernel
// values are a part of the neighbour search's time. Structure only: no figure of a timing is asserted
// beyond its sign and its place in a sum (timings are measured in the benchmark, not in tests).
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <string>

#include "engine/simulation.hpp"
#include "scene/scene_reader.hpp"

namespace sedsph {
namespace {

/// Water over a sand bed in a tank (dr = 0.02 m) with the effects given, in their scene order (the sand's
/// rheology keys only where bingham_sediment is among them: a scene refuses keys no effect reads).
Simulation tank(const std::string& effects) {
  const bool bingham = effects.find("bingham_sediment") != std::string::npos;
  const std::string s = std::string(R"(
[resolution]
dr = 0.02
[phases.water]
rho0 = 1000.0
nu = 1e-6
[phases.sand]
rho0 = 2650.0
mu = 0.6
)") + (bingham ? "mu0 = 0.6\nphi_deg = 37.0\npore_pressure = \"none\"\n" : "") + R"(
[fill.sand]
phase = "sand"
box = { min = [0.0, 0.0], max = [0.4, 0.1] }
[fill.water]
phase = "water"
box = { min = [0.0, 0.1], max = [0.4, 0.2] }
[wall.tank]
polyline = [[0.0, 0.4], [0.0, 0.0], [0.4, 0.0], [0.4, 0.4]]
[effects.tait_eos]
[effects.pressure_gradient]
[effects.gravity]
[effects.wall_boundary]
)" + effects + R"(
[time]
end = 1.0
output_interval = 1.0
)";
  return Simulation(sceneFromParams(Params::parseString(s, "tank.toml")));
}

void evaluateTimes(Simulation& sim, int times) {
  for (int k = 0; k < times; ++k) sim.evaluate(0.0, 1e-5);
}

/// The timings after five evaluations of the tank with these effects.
std::vector<EffectTiming> timingsWith(const std::string& effects) {
  Simulation sim = tank(effects);
  evaluateTimes(sim, 5);
  return sim.timings();
}

/// The velocity gradient's lines of `timings`.
std::vector<EffectTiming> gradientLines(const std::vector<EffectTiming>& timings) {
  std::vector<EffectTiming> out;
  std::copy_if(timings.begin(), timings.end(), std::back_inserter(out),
               [](const EffectTiming& t) { return t.name.rfind("velocity gradient", 0) == 0; });
  return out;
}

TEST(EffectTimings, TheVelocityGradientIsALineOfItsOwnNamingEveryReader) {
  const std::vector<EffectTiming> t =
      timingsWith("[effects.sps_turbulence]\nphases = [\"water\"]\n[effects.bingham_sediment]\nphases = [\"sand\"]\n");
  const std::vector<EffectTiming> gradient = gradientLines(t);
  ASSERT_EQ(gradient.size(), 1u);
  EXPECT_EQ(gradient[0].name, "velocity gradient (for sps_turbulence, bingham_sediment)");
  EXPECT_GT(gradient[0].seconds, 0.0);
  // Each reader is charged its own work only, never less than none.
  for (const char* reader : {"sps_turbulence", "bingham_sediment"}) {
    const auto it = std::find_if(t.begin(), t.end(), [&](const EffectTiming& e) { return e.name == reader; });
    ASSERT_NE(it, t.end()) << reader;
    EXPECT_GE(it->seconds, 0.0) << reader;
  }
}

TEST(EffectTimings, NoVelocityGradientLineWhenNoEffectReadsIt) {
  EXPECT_TRUE(gradientLines(timingsWith("[effects.laminar_viscosity]\n[effects.continuity]\n")).empty());
  // With one reader, the line names it alone.
  const std::vector<EffectTiming> one = gradientLines(timingsWith("[effects.sps_turbulence]\nphases = [\"water\"]\n"));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].name, "velocity gradient (for sps_turbulence)");
}

TEST(EffectTimings, TheKernelValuesArePartOfTheNeighbourSearch) {
  Simulation sim = tank("[effects.continuity]\n");
  EXPECT_EQ(sim.kernelSeconds(), 0.0);
  evaluateTimes(sim, 5);
  EXPECT_GT(sim.kernelSeconds(), 0.0);
  EXPECT_LE(sim.kernelSeconds(), sim.neighbourSeconds());
}

}  // namespace
}  // namespace sedsph
