// A sediment-density layer (2650 kg/m^3) under water at rest stays at rest: bounded velocities, a flat
// interface that does not drift, no mixing.
#include <gtest/gtest.h>

#include <cmath>

#include "run_case.hpp"

namespace sedsph {
namespace {

constexpr double kG = 9.81, kDr = 0.01, kInterface = 0.05, kSurface = 0.2;

TEST(SedimentLayer, StaysAtRestUnderWater) {
  const std::string dir = test::scratchDir("sediment_layer");
  const std::string scene = test::variant(dir, "layer.toml", test::source("cases/hydrostatic_tank/sediment_layer.toml"),
                                          "[resolution]\ndr = 0.01\n[time]\nend = 1.5\noutput_interval = 0.5\n"
                                          "[output]\nprecision = \"float64\"\n");
  const auto r = test::solve({scene, "--out", dir + "/run", "--threads", "1", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto frames = test::framesOf(dir + "/run");
  const test::Frame first = test::readFrame(frames.front()), last = test::readFrame(frames.back());
  ASSERT_EQ(last.phaseNames, (std::vector<std::string>{"water", "sediment"}));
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
  // Interface drift below a quarter spacing (the bound extract's curves are held to).
  EXPECT_NEAR(topOfSediment(last), topOfSediment(first), 0.25 * kDr);

  double vmax = 0.0;
  for (std::size_t i = 0; i < last.size(); ++i) {
    if (last.kind[i] != 0) continue;
    vmax = std::max(vmax, std::hypot(last.vx[i], last.vz[i]));
    // No mixing: every particle within one spacing of its own layer.
    if (last.phase[i] == sediment) {
      EXPECT_LT(last.z[i], kInterface + kDr) << "id " << last.id[i];
    } else {
      EXPECT_GT(last.z[i], kInterface - kDr) << "id " << last.id[i];
    }
  }
  // At rest: 2 % of the free-fall speed sqrt(g H), as for the water-only tank.
  EXPECT_LT(vmax, 0.02 * std::sqrt(kG * kSurface));
}

}  // namespace
}  // namespace sedsph
