// The SPH velocity gradient (core/velocity_gradient.cpp) against its sum written out, on a bed that is at
// rest except for one corner: the rows it does not sum (at rest among neighbours at rest) must be the
// exact zeros the sum gives, and the rows at the edge of the moving corner, or above a wall whose ghost
// velocity the corner sets, must be summed.
#include <gtest/gtest.h>

#include <cmath>

#include "core/velocity_gradient.hpp"
#include "lattice.hpp"

namespace sedsph::test {
namespace {

/// The velocity gradient's xx, xz, zx, zz of particle i summed pair by pair as its header writes it.
std::array<double, 4> plainSum(const ParticleSet& ps, const Neighbours& nb, const VelocityGradient& g,
                               std::size_t i) {
  std::array<double, 4> s{};
  for (std::uint32_t k = nb.begin[i]; k < nb.end[i]; ++k) {
    const std::uint32_t j = nb.j[k];
    const double rx = nb.rx(ps.x[i], ps.x[j]), rz = ps.z[i] - ps.z[j], c = ps.vol[j] * nb.f[k];
    const double du = g.u[j] - ps.vx[i], dw = g.w[j] - ps.vz[i];
    s[0] += c * du * rx;
    s[1] += c * du * rz;
    s[2] += c * dw * rx;
    s[3] += c * dw * rz;
  }
  return s;
}

TEST(VelocityGradient, RowsAtRestAreTheExactZerosOfTheirSumsAndTheRestAreSummed) {
  Lattice lat({.columns = 24, .rows = 16, .wallRows = 3});
  // A moving corner at the floor (x < 6 dr, z < 5 dr), every other fluid particle at rest exactly.
  const double dr = lat.spec.dr;
  const Field corner = [dr](double x, double z) { return x < 6 * dr && z < 5 * dr ? 1.0 : 0.0; };
  lat.setVelocity([&](double x, double z) { return corner(x, z) * (0.3 + 0.1 * noise(x, z)); },
                  [&](double x, double z) { return corner(x, z) * 0.05 * noise(z, x); });
  const auto walls = lat.make("wall_boundary");
  lat.evaluate(*walls);  // the ghost velocities: non-zero under and beside the corner

  VelocityGradient g;
  g.compute(lat.ps, lat.nb);
  int atRest = 0, summed = 0, besideMotion = 0;
  for (std::size_t i = 0; i < lat.ps.size(); ++i) {
    if (lat.ps.isBoundary(i)) continue;
    const std::array<double, 4> want = plainSum(lat.ps, lat.nb, g, i);
    const std::array<double, 4> got = {g.dudx[i], g.dudz[i], g.dwdx[i], g.dwdz[i]};
    const bool zero = want == std::array<double, 4>{};
    for (int c = 0; c < 4; ++c) {
      if (zero) {
        EXPECT_EQ(got[c], 0.0) << "particle " << i;
        EXPECT_FALSE(std::signbit(got[c])) << "particle " << i << ": the sum of signed zeros is +0";
      } else {
        // The same sum; 1e-13 of the row's scale leaves room for the compiler's contractions only.
        const double scale = std::abs(want[0]) + std::abs(want[1]) + std::abs(want[2]) + std::abs(want[3]);
        EXPECT_NEAR(got[c], want[c], 1e-13 * scale) << "particle " << i << " component " << c;
      }
    }
    zero ? ++atRest : ++summed;
    // At rest itself, but with a moving neighbour or a moving ghost: the rows a wrong shortcut would zero.
    if (lat.ps.vx[i] == 0.0 && lat.ps.vz[i] == 0.0 && !zero) ++besideMotion;
  }
  // The configuration has all three kinds of rows: the bulk at rest, the corner, and its rim at rest.
  EXPECT_GT(atRest, 250);
  EXPECT_GT(summed, 30);
  EXPECT_GT(besideMotion, 20);
}

}  // namespace
}  // namespace sedsph::test
