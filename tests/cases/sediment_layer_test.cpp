// A sediment-density layer (2650 kg/m^3) under water at rest stays at rest: bounded velocities, a flat
// interface that does not drift, no mixing. It does so only for a speed of sound high enough for the
// density ratio of 2.65 (cases/hydrostatic_tank/sediment_layer.toml: at rest for c0 >= 25 m/s), which the
// breach's scene choice of c0 from the measured speed (cases/embankment_breach/choice_c0_measured.toml,
// c0 = 27 m/s) relies on; below it the layer oscillates, which the last test shows.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "run_case.hpp"

namespace sedsph {
namespace {

constexpr double kG = 9.81, kDr = 0.01, kInterface = 0.05, kSurface = 0.2;

struct LayerState {
  double drift = 0.0;  // |mean height of the sediment's top row, last frame - first|, m
  double vmax = 0.0;   // largest fluid speed in the last frame, m/s
  long mixed = 0;      // particles more than one spacing beyond their own layer
};

/// The layer run to 1.5 s; "" keeps the scene's c0 (30 m/s), else the [eos] c0 given.
LayerState runLayer(const std::string& name, const std::string& c0) {
  const std::string dir = test::scratchDir(name);
  const std::string eos = c0.empty() ? "" : "[eos]\nc0 = " + c0 + "\n";
  const std::string scene = test::variant(dir, "layer.toml", test::source("cases/hydrostatic_tank/sediment_layer.toml"),
                                          "[resolution]\ndr = 0.01\n[time]\nend = 1.5\noutput_interval = 0.5\n"
                                          "[output]\nprecision = \"float64\"\n" +
                                              eos);
  const auto r = test::solve({scene, "--out", dir + "/run", "--threads", "1", "--quiet"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  const auto frames = test::framesOf(dir + "/run");
  if (frames.empty()) return {1e9, 1e9, 1 << 20};
  const test::Frame first = test::readFrame(frames.front()), last = test::readFrame(frames.back());
  EXPECT_EQ(last.phaseNames, (std::vector<std::string>{"water", "sediment"}));
  const int sediment = 1;

  auto topOfSediment = [&](const test::Frame& f) {  // mean height of the sediment's top row
    double sum = 0.0;
    long n = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.phase[i] == sediment && f.z[i] > kInterface - kDr) {
        sum += f.z[i];
        ++n;
      }
    return sum / static_cast<double>(n);
  };
  LayerState s;
  s.drift = std::abs(topOfSediment(last) - topOfSediment(first));
  for (std::size_t i = 0; i < last.size(); ++i) {
    if (last.kind[i] != 0) continue;
    s.vmax = std::max(s.vmax, std::hypot(last.vx[i], last.vz[i]));
    const bool out = last.phase[i] == sediment ? last.z[i] >= kInterface + kDr : last.z[i] <= kInterface - kDr;
    s.mixed += out ? 1 : 0;
  }
  return s;
}

// At rest: interface drift below a quarter spacing (the bound extract's curves are held to), no particle
// beyond its layer by a spacing, speeds below 2 % of the free-fall speed sqrt(g H), as for the water tank.
const double kRestSpeed = 0.02 * std::sqrt(kG * kSurface);

TEST(SedimentLayer, StaysAtRestUnderWater) {
  const LayerState s = runLayer("sediment_layer", "");
  EXPECT_LT(s.drift, 0.25 * kDr);
  EXPECT_EQ(s.mixed, 0);
  EXPECT_LT(s.vmax, kRestSpeed);
}

TEST(SedimentLayer, StaysAtRestWithTheBreachChoicesSoundSpeed) {
  const LayerState s = runLayer("sediment_layer_c0_27", "27.0");
  EXPECT_LT(s.drift, 0.25 * kDr);
  EXPECT_EQ(s.mixed, 0);
  EXPECT_LT(s.vmax, kRestSpeed);
}

// The negative control of the two above: at c0 = 20 m/s (10 sqrt(2 g H) of this tank) the layer does not
// stay at rest, so the bound that passes at 27 m/s is one a too soft fluid fails.
TEST(SedimentLayer, OscillatesBelowTheThresholdSoundSpeed) {
  const LayerState s = runLayer("sediment_layer_c0_20", "20.0");
  EXPECT_GT(s.vmax, kRestSpeed);
}

}  // namespace
}  // namespace sedsph
