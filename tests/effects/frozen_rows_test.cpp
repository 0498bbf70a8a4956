// A frozen grain (rigid::kFrozen) stays where it stands whatever its acceleration, so the pair pass sums
// only the density-rate terms of its row (effects/pair_term.hpp). On a lattice of water over sand with
// walls, irregular pressure, density and velocity fields, and about half the particles frozen, each pair
// term gives bit for bit the density rate of every row and the acceleration of every free row that it
// gives with no particle frozen, and leaves the frozen rows' acceleration at zero. A test that would fail
// if the skip dropped a density term, or skipped a row that moves, or a neighbour's contribution.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "lattice.hpp"

namespace sedsph {
namespace {

constexpr double kSandRho0 = 2650.0;  // kg/m^3, quartz (the breach's sediment)

struct Rates {
  std::vector<double> ax, az, drho;
};

Rates evaluate(test::Lattice& l, const std::string& name, const std::string& params) {
  auto effect = l.make(name, params);
  l.evaluate(*effect);
  return {l.ps.ax, l.ps.az, l.ps.drho};
}

TEST(FrozenRows, SumOnlyTheDensityRateAndChangeNoOtherRow) {
  test::LatticeSpec spec;
  spec.columns = 16;
  spec.rows = 16;
  spec.wallRows = 3;
  spec.phases = {test::phase("water", test::kWaterRho0, 1e-6), test::phase("sand", kSandRho0, 1e-3)};
  test::Lattice l(spec);
  for (std::size_t i = 0; i < l.ps.size(); ++i)
    if (l.ps.isFluid(i) && l.ps.z[i] < 0.5 * l.height()) l.ps.phase[i] = 1;  // sand below, water above
  l.setDensity([](double x, double z) { return test::kWaterRho0 * (1.0 + 0.01 * test::noise(x, z)); });
  for (std::size_t i = 0; i < l.ps.size(); ++i)  // each phase about its own density
    if (l.ps.isFluid(i) && l.ps.phase[i] == 1) l.ps.rho[i] *= kSandRho0 / test::kWaterRho0, l.ps.m[i] *= kSandRho0 / test::kWaterRho0;
  l.setPressure([](double x, double z) { return 500.0 * test::noise(z, x); });
  l.setVelocity([](double x, double z) { return 0.3 * test::noise(x + 1.0, z); },
                [](double x, double z) { return 0.3 * test::noise(x, z + 1.0); });
  std::vector<std::uint8_t> frozen(l.ps.size(), 0);
  int nFrozen = 0;
  for (std::size_t i = 0; i < l.ps.size(); ++i)
    if (l.ps.isFluid(i) && test::noise(2.0 * l.ps.x[i], 3.0 * l.ps.z[i]) > 0.0) frozen[i] = 1, ++nFrozen;
  ASSERT_GT(nFrozen, 50);
  ASSERT_LT(nFrozen, 200);  // of 256 fluid particles: both kinds of row, and pairs of every kind

  const std::vector<std::pair<std::string, std::string>> terms = {
      {"pressure_gradient", ""},       {"laminar_viscosity", ""}, {"artificial_viscosity", "alpha = 0.02"},
      {"continuity", ""},              {"density_diffusion", ""}};
  for (const auto& [name, params] : terms) {
    std::fill(l.ps.rigid.begin(), l.ps.rigid.end(), rigid::kFree);
    const Rates all = evaluate(l, name, params);
    for (std::size_t i = 0; i < l.ps.size(); ++i)
      if (frozen[i]) l.ps.rigid[i] = rigid::kFrozen;
    const Rates skip = evaluate(l, name, params);
    int moving = 0, changing = 0;
    for (std::size_t i = 0; i < l.ps.size(); ++i) {
      EXPECT_EQ(skip.drho[i], all.drho[i]) << name << " particle " << i;
      if (frozen[i]) {
        EXPECT_EQ(skip.ax[i], 0.0) << name << " frozen particle " << i;
        EXPECT_EQ(skip.az[i], 0.0) << name << " frozen particle " << i;
      } else {
        EXPECT_EQ(skip.ax[i], all.ax[i]) << name << " particle " << i;
        EXPECT_EQ(skip.az[i], all.az[i]) << name << " particle " << i;
      }
      moving += all.ax[i] != 0.0 || all.az[i] != 0.0;
      changing += all.drho[i] != 0.0;
    }
    // Each term acts on this state, so the comparison compares something.
    const bool momentum = name != "continuity" && name != "density_diffusion";
    EXPECT_GT(momentum ? moving : changing, 100) << name;
  }
}

}  // namespace
}  // namespace sedsph
