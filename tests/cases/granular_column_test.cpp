// Dry granular column collapse (cases/granular_column, aspect ratio a = H0/L0 = 1): the paper's sand (phi
// 37 deg, mu0 0.6 Pa s) slumps into a heap at rest whose deposit flank is no steeper than phi, with the
// height and runout that Lube, Huppert, Sparks & Freundt (2005, J. Fluid Mech. 541:47) measured for
// a < 1.8: the top of the column stays undisturbed (H = H0) and (L - L0)/L0 = 1.2 a. The same sand
// without yield stress (phi = 0, paper 7.2.2 case 2: a Newtonian fluid) spreads flat (METHOD.md A1: the
// rheology must change the result).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "run_case.hpp"

namespace sedsph {
namespace {

constexpr double kDr = 0.004, kH0 = 0.1, kL0 = 0.1, kBox = 0.4, kPhiDeg = 37.0;
constexpr double kRad = 3.14159265358979323846 / 180.0;

struct Heap {
  double height = 0.0;  // m, highest surface point
  double slopeDeg = 0.0;  // least-squares slope of the surface between 10 % and 50 % of the height
  double front = 0.0;   // m, the farthest particle
  double vmax = 0.0;    // m/s
  long off = 0;         // particles above the initial column (stuck to the lifted gate)
};

/// The upper surface: top particle + dr/2 in bins of 2 dr.
Heap heapOf(const test::Frame& f) {
  Heap h;
  const int bins = static_cast<int>(kBox / (2 * kDr));
  std::vector<double> top(static_cast<std::size_t>(bins), 0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.kind[i] != 0) continue;
    if (f.z[i] > kH0) {
      ++h.off;
      continue;
    }
    const int b = std::clamp(static_cast<int>(f.x[i] / (2 * kDr)), 0, bins - 1);
    top[static_cast<std::size_t>(b)] = std::max(top[static_cast<std::size_t>(b)], f.z[i] + 0.5 * kDr);
    h.front = std::max(h.front, f.x[i]);
    h.vmax = std::max(h.vmax, std::hypot(f.vx[i], f.vz[i]));
  }
  h.height = *std::max_element(top.begin(), top.end());
  double sx = 0, sz = 0, sxx = 0, sxz = 0, n = 0;
  for (int b = 0; b < bins; ++b) {
    const double z = top[static_cast<std::size_t>(b)], x = (b + 0.5) * 2 * kDr;
    if (z < 0.1 * h.height || z > 0.5 * h.height) continue;
    sx += x, sz += z, sxx += x * x, sxz += x * z, n += 1;
  }
  h.slopeDeg = n > 2 ? -std::atan((n * sxz - sx * sz) / (n * sxx - sx * sx)) / kRad : 0.0;
  return h;
}

Heap run(const std::string& name, const std::string& overrides) {
  const std::string dir = test::scratchDir(name);
  const std::string scene =
      test::variant(dir, "column.toml", test::source("cases/granular_column/scene.toml"), overrides);
  const auto r = test::solve({scene, "--out", dir + "/run", "--threads", "1", "--quiet"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  const auto frames = test::framesOf(dir + "/run");
  return frames.empty() ? Heap{} : heapOf(test::readFrame(frames.back()));
}

TEST(GranularColumn, CollapsesToAHeapNoSteeperThanPhi) {
  const Heap sand = run("granular_column", "[time]\nend = 1.5\n");
  // At rest: 1 % of the collapse's peak speed (~1.6 m/s) bounds the grains still sliding (measured 0.011).
  EXPECT_LT(sand.vmax, 0.016);
  EXPECT_LT(sand.off, 5);  // a few grains stay stuck to the lifted gate (measured 0-2)
  // Lube et al. (2005): for a < 1.8 the column's top is left undisturbed. 0.95 H0 allows a grain off the
  // corner (dr/2 = 0.02 H0 per grain). Measured H0.
  EXPECT_GT(sand.height, 0.95 * kH0);
  // Runout (L - L0)/L0 = 1.2 a (their fit, scatter about 15 %) +-25 % for the scatter and the front's
  // resolution (dr = 0.04 L0): measured 1.24.
  const double runout = (sand.front + 0.5 * kDr - kL0) / kL0;
  EXPECT_GT(runout, 1.2 * 0.75);
  EXPECT_LT(runout, 1.2 * 1.25);
  // The deposit's flank, between 10 % and 50 % of the height, where the grains that flowed came to rest
  // (above it stands the scarp of the undisturbed block, steeper in the experiments too): no steeper than
  // phi + 3 deg; the surface is resolved to +-dr/2 per bin of 2 dr and the fit over >= 6 bins has a
  // standard error near 1.5 deg. Measured 34.8 deg.
  EXPECT_LT(sand.slopeDeg, kPhiDeg + 3.0);
  EXPECT_GT(sand.slopeDeg, 5.0);  // a heap, not a puddle

  const Heap newtonian = run("granular_column_phi0", "[phases.sand]\nphi_deg = 0.0\n[time]\nend = 0.6\n");
  EXPECT_GT(newtonian.front, kBox - 2 * kDr);  // reaches the end wall within 0.6 s (measured 0.4 s)
  EXPECT_LT(std::abs(newtonian.slopeDeg), 5.0);                  // flat: measured -2 deg
  EXPECT_GT(sand.slopeDeg, newtonian.slopeDeg + 5.0);
  EXPECT_GT(newtonian.vmax, 0.1);  // and still moving (measured 0.62 m/s) when the sand is at rest
}

}  // namespace
}  // namespace sedsph
