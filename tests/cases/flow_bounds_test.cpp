// The largest speed and Mach number summary.json reports (docs/output-format.md, "summary.json"): a block of
// water in free fall, with gravity as its only effect, is at g t after any time t, exactly in the
// predictor-corrector's arithmetic (a constant acceleration integrates without truncation error), so the
// run's largest speed is g t_end and its Mach number g t_end / c0; a checkpoint carries the bound.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/simulation.hpp"
#include "run/checkpoint.hpp"
#include "run/summary.hpp"
#include "run_case.hpp"
#include "scene/scene_reader.hpp"
#include "summary.hpp"

namespace sedsph {
namespace {

constexpr double kG = 9.81;    // m/s^2, the scene's gravity
constexpr double kEnd = 0.1;   // s, the run's end: the block falls 4.9 cm, at 0.981 m/s at the end

// Water in free fall: no pressure, no viscosity. The floor, 0.45 m below, only bounds the domain: the block
// never comes within reach of it.
const std::string kFreeFall = R"([resolution]
dr = 0.02
kernel = "cubic_spline"
[environment]
gravity = [0.0, -9.81]
[phases.water]
rho0 = 1000.0
nu = 1e-6
[fill.water]
phase = "water"
box = { min = [0.0, 0.5], max = [0.2, 0.6] }
[wall.floor]
polyline = [[0.0, 0.0], [0.2, 0.0]]
[effects.gravity]
[effects.wall_boundary]
[time]
end = 0.1
output_interval = 0.05
[output]
fields = ["velocity"]
)";

TEST(FlowBounds, FreeFallReportsGTimesTAndItsMachNumber) {
  const std::string dir = test::scratchDir("flow_bounds");
  const std::string scene = test::writeFile(dir, "free_fall.toml", kFreeFall);
  const test::Result r = test::solve({scene, "--out", dir + "/run", "--threads", "1"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string json = test::readText(dir + "/run/summary.json");
  const double speed = test::summaryNumber(json, "largest_speed", "m_per_s"), c0 = test::summaryNumber(json, "", "c0");
  // Every step adds dt g to the speed: the sum of some 250 steps is g t_end to a few ulps of each, far
  // below the 10 significant digits summary.json writes (the tolerance: 1e-9 of the value).
  EXPECT_NEAR(speed, kG * kEnd, 1e-9 * kG * kEnd);
  EXPECT_NEAR(test::summaryNumber(json, "largest_speed", "mach"), speed / c0, 1e-9 * speed / c0);
  EXPECT_GT(c0, 0.0);
  // The log says it too, with c0.
  EXPECT_NE(r.output.find("water: largest speed 0.981 m/s (Mach "), std::string::npos) << r.output;
}

// A checkpoint carries the largest speed so far: a resumed run reports the bound of the whole run, not of
// its last session. The block at rest has speed 0, so the value set here can come back only through the file.
TEST(FlowBounds, ACheckpointCarriesTheLargestSpeed) {
  const std::string dir = test::scratchDir("flow_bounds_checkpoint");
  const std::string scene = test::writeFile(dir, "free_fall.toml", kFreeFall);
  Simulation sim(readScene(scene));
  RunState st;
  startStats(sim, st);
  ASSERT_EQ(st.speedMax, std::vector<double>{0.0});
  st.speedMax[0] = 1.25;  // m/s
  writeCheckpoint(dir + "/ckpt.bin", sim, st);
  Simulation resumed(readScene(scene));
  EXPECT_EQ(readCheckpoint(dir + "/ckpt.bin", resumed).speedMax, std::vector<double>{1.25});
}

}  // namespace
}  // namespace sedsph
