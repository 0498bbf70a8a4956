// The bingham_sediment closure on prescribed states (a Simulation built from a scene string, velocities and
// pressures set by hand, one evaluation): regularisation, the switch and eq 11, the analytic Poiseuille
// field, the effective stress with its pore pressure, the slope windows of the grain skeleton, and the scene
// errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "effects/sediment_columns.hpp"
#include "engine/simulation.hpp"
#include "scene/scene_reader.hpp"

namespace sedsph {
namespace {

constexpr double kG = 9.81, kDr = 0.01, kRhoS = 2650.0, kRhoW = 1000.0, kMu0 = 0.6, kAlpha = 100.0;
const double kSinPhi = std::sin(37.0 * 3.14159265358979323846 / 180.0);

/// A 0.2 m x 0.1 m sand bed filling a tank (dr = 0.01), optionally under 0.1 m of water; only the effects
/// the closure needs (no equation of state: the pressures set by a test stay). `sand`: more sand keys.
std::string bed(const std::string& sand, bool water) {
  std::string s = R"(
[resolution]
dr = 0.01
[phases.water]
rho0 = 1000.0
nu = 1e-6
[phases.sand]
rho0 = 2650.0
mu = 0.6
mu0 = 0.6
phi_deg = 37.0
alpha = 100.0
)" + sand + R"(
[fill.sand]
phase = "sand"
box = { min = [0.0, 0.0], max = [0.2, 0.1] }
[wall.tank]
polyline = [[0.0, 0.3], [0.0, 0.0], [0.2, 0.0], [0.2, 0.3]]
[effects.wall_boundary]
[effects.bingham_sediment]
phases = ["sand"]
[time]
end = 1.0
output_interval = 1.0
)";
  if (water) s += "[fill.water]\nphase = \"water\"\nbox = { min = [0.0, 0.1], max = [0.2, 0.2] }\n";
  return s;
}

Simulation make(const std::string& text) { return Simulation(sceneFromParams(Params::parseString(text, "bed.toml"))); }
const std::vector<double>& field(Simulation& s, const char* name) { return *s.particles().extra.find(name); }
bool isSand(const ParticleSet& ps, std::size_t i) { return ps.isFluid(i) && ps.phase[i] == 1; }

TEST(BinghamClosure, ZeroStrainRateIsRigidAndFinite) {
  // sigma' from the SPH pressure, which this test sets by hand (normal_stress = "pressure").
  Simulation sim = make(bed("pore_pressure = \"none\"\nnormal_stress = \"pressure\"", false));
  ParticleSet& ps = sim.particles();
  sim.evaluate(0.0, 0.0);  // at rest, hydrostatic start: sigma' = p = the weight above
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!isSand(ps, i)) continue;
    EXPECT_EQ(field(sim, "sqrt_II_E")[i], 0.0);
    EXPECT_NEAR(field(sim, "sigma_eff")[i], ps.p[i], 1e-9 * ps.p[i]);
    EXPECT_NEAR(field(sim, "tau_y")[i], ps.p[i] * kSinPhi, 1e-9 * ps.p[i]);
    EXPECT_NE(ps.rigid[i], rigid::kFree);
    EXPECT_EQ(field(sim, "yielded")[i], 0.0);
    EXPECT_DOUBLE_EQ(ps.mu[i], (kAlpha + 1.0) * kMu0);  // the switch value, not tau_y / 0
  }
  // No normal stress (p = 0) or tension (p < 0, clamped: Chrono PR #767): tau_y = 0, a Newtonian mu0 at
  // zero strain rate, where eq 11 alone would be 0/0.
  for (double p : {0.0, -500.0}) {
    for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = ps.isFluid(i) ? p : ps.p[i];
    sim.evaluate(0.0, 0.0);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!isSand(ps, i)) continue;
      EXPECT_EQ(field(sim, "sigma_eff")[i], 0.0);
      EXPECT_EQ(field(sim, "tau_y")[i], 0.0);
      EXPECT_EQ(ps.rigid[i], rigid::kFree);
      EXPECT_EQ(ps.mu[i], kMu0);
    }
  }
  // normal_stress = "overburden" (the default) takes sigma' from the weight above, whatever p says: a
  // dry bed at rest stays rigid with sigma' = rho_s g d even where the pressure reads zero or tension.
  {
    Simulation ob = make(bed("pore_pressure = \"none\"", false));
    ParticleSet& q = ob.particles();
    for (std::size_t i = 0; i < q.size(); ++i) q.p[i] = q.isFluid(i) ? -500.0 : q.p[i];
    ob.evaluate(0.0, 0.0);
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (!isSand(q, i)) continue;
      EXPECT_NEAR(field(ob, "sigma_eff")[i], kRhoS * kG * (0.1 - q.z[i]), 1e-9);
      EXPECT_EQ(q.rigid[i], rigid::kFrozen);  // the default below_yield
    }
  }
  // A strain rate at the edge of underflow: finite and within [mu0, (alpha + 1) mu0] both with and
  // without a yield stress.
  for (double p : {0.0, 1e-200, 500.0}) {
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.isFluid(i)) continue;
      ps.p[i] = p;
      ps.vx[i] = 1e-150 * ps.z[i];  // sqrt(II_E) ~ 5e-151 1/s, its square still a normal double
    }
    sim.evaluate(0.0, 0.0);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!isSand(ps, i)) continue;
      EXPECT_TRUE(std::isfinite(ps.mu[i]));
      EXPECT_GE(ps.mu[i], kMu0);
      EXPECT_LE(ps.mu[i], (kAlpha + 1.0) * kMu0);
      EXPECT_GT(field(sim, "sqrt_II_E")[i], 0.0);
      EXPECT_EQ(ps.rigid[i] != rigid::kFree, p > 1.0);  // the 1e-200 Pa stress is below the strain rate's
    }
  }
}

TEST(BinghamClosure, SwitchAndEquation11OnASimpleShear) {
  // u = gdot z at rest pressure: sqrt(II_E) = gdot / 2 (eq 9), tau_y = sin(phi) rho g d grows with the
  // depth d, so the switch sqrt(II_E) = tau_y / (2 alpha mu0) falls at d* = alpha mu0 gdot / (sin(phi) rho g).
  Simulation sim = make(bed("pore_pressure = \"none\"\nnormal_stress = \"pressure\"", false));
  ParticleSet& ps = sim.particles();
  const double gdot = 13.0;  // 1/s: d* = 0.05 m, mid-depth
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.isFluid(i)) ps.vx[i] = gdot * ps.z[i];
  sim.evaluate(0.0, 0.0);
  int rigid = 0, yielded = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!isSand(ps, i) || ps.x[i] < 3 * kDr || ps.x[i] > 0.2 - 3 * kDr || ps.z[i] < 3 * kDr || ps.z[i] > 0.1 - 3 * kDr)
      continue;
    const double s = field(sim, "sqrt_II_E")[i], tau = field(sim, "tau_y")[i];
    // 1.5 %: the SPH gradient of a linear field is M_zz = 0.991 of the true one on this lattice.
    EXPECT_NEAR(s, 0.5 * gdot, 0.015 * 0.5 * gdot);
    if (tau >= 2.0 * kAlpha * kMu0 * s) {
      ++rigid;
      EXPECT_NE(ps.rigid[i], rigid::kFree);
      EXPECT_DOUBLE_EQ(ps.mu[i], (kAlpha + 1.0) * kMu0);
    } else {
      ++yielded;
      EXPECT_EQ(ps.rigid[i], rigid::kFree);
      EXPECT_NEAR(ps.mu[i], tau / (2.0 * s) + kMu0, 1e-12 * ps.mu[i]);  // eq 11
      EXPECT_LT(ps.mu[i], (kAlpha + 1.0) * kMu0);                      // bounded at the switch
    }
    const double depth = 0.1 - ps.z[i], dStar = kAlpha * kMu0 * gdot / (kSinPhi * kRhoS * kG);
    if (std::abs(depth - dStar) > kDr) {
      EXPECT_EQ(ps.rigid[i] != rigid::kFree, depth > dStar) << "depth " << depth;
    }
  }
  EXPECT_GT(rigid, 20);
  EXPECT_GT(yielded, 20);
}

TEST(BinghamClosure, AnalyticPoiseuilleFieldGivesThePlugAndTheStress) {
  // The Bingham Poiseuille profile (constant tau_y, half gap H, driving gradient G) prescribed on a box:
  // the closure must find the plug |y| < y0 (1 + 1/alpha) and the stress mu 2 sqrt(II_E) = G |y| outside.
  const double H = 0.04, G = 1000.0, tauY = 16.0, y0 = tauY / G, zc = 0.05, dr = 0.002;
  Simulation sim = make(R"(
[resolution]
dr = 0.002
[phases.mud]
rho0 = 1000.0
mu = 1.0
mu0 = 1.0
yield = "constant"
tau_y = 16.0
pore_pressure = "none"
[fill.mud]
phase = "mud"
box = { min = [0.0, 0.0], max = [0.04, 0.1] }
[effects.bingham_sediment]
phases = ["mud"]
[time]
end = 1.0
output_interval = 1.0
)");
  ParticleSet& ps = sim.particles();
  auto u = [&](double y) {  // continued beyond |y| = H by the same parabola
    y = std::max(std::abs(y), y0);
    return G / 2.0 * ((H * H - y * y) - 2.0 * y0 * (H - y));
  };
  for (std::size_t i = 0; i < ps.size(); ++i) ps.vx[i] = u(ps.z[i] - zc);
  sim.evaluate(0.0, 0.0);
  const double h = 1.2 * dr, edge = y0 * (1.0 + 1.0 / 100.0);
  double stressErr = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double y = std::abs(ps.z[i] - zc);
    if (y > H || ps.x[i] < 3 * dr || ps.x[i] > 0.04 - 3 * dr) continue;
    // The kernel smears the kink of u over its support 2h: the plug edge is resolved to within 2h.
    if (y < edge - 2 * h) {
      EXPECT_NE(ps.rigid[i], rigid::kFree) << "y = " << y;
    }
    if (y > edge + 2 * h) {
      EXPECT_EQ(ps.rigid[i], rigid::kFree) << "y = " << y;
      stressErr = std::max(stressErr, std::abs(ps.mu[i] * 2.0 * field(sim, "sqrt_II_E")[i] - G * y));
    }
  }
  // 2 % of the wall stress G H (measured 0.5 %): the lattice bias of the SPH gradient (0.9 %) on mu0 gdot,
  // which is at most the wall stress.
  EXPECT_LT(stressErr, 0.02 * G * H);
}

TEST(BinghamClosure, EffectiveStressIsTheBuoyantWeightOfTheGrainsAbove) {
  // Sand under 0.1 m of still water, hydrostatic start: p = rho_w g (eta - z_b) + rho_s g (z_b - z) and
  // p_w = rho_w g (eta - z), so sigma' = (rho_s - rho_w) g (z_b - z) to round-off (docs/sources.md#effective-stress).
  Simulation sim = make(bed("", true));
  ParticleSet& ps = sim.particles();
  sim.evaluate(0.0, 0.0);
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (isSand(ps, i)) {
      EXPECT_NEAR(field(sim, "sigma_eff")[i], (kRhoS - kRhoW) * kG * (0.1 - ps.z[i]), 1e-9);
    }
  // A pressure spike (an impact at the numerical sound speed) does not strengthen the bed beyond the
  // weight above it; nor does water that is not in contact with the bed (a gap of 3 dr).
  const std::size_t probe = [&] {
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (isSand(ps, i) && std::abs(ps.z[i] - 0.045) < 1e-9 && std::abs(ps.x[i] - 0.105) < 1e-9) return i;
    return ps.size();
  }();
  ASSERT_LT(probe, ps.size());
  ps.p[probe] *= 100.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.isFluid(i) && ps.phase[i] == 0) ps.z[i] += 3 * kDr;
  sim.evaluate(0.0, 0.0);
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (isSand(ps, i)) {
      EXPECT_NEAR(field(sim, "sigma_eff")[i], kRhoS * kG * (0.1 - ps.z[i]), 1e-9);
    }
  // A clump with nothing under it (lifted 3 dr off the floor) carries no load: it falls as a fluid.
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.isFluid(i)) ps.z[i] += 3 * kDr;
  sim.evaluate(0.0, 0.0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!isSand(ps, i)) continue;
    EXPECT_EQ(field(sim, "sigma_eff")[i], 0.0);
    EXPECT_EQ(ps.rigid[i], rigid::kFree);
  }
}

/// A dry sand wedge at rest against the left wall of a tank, its surface falling at `slopeDeg` from
/// (0, 0.1) m, with nothing holding its face; dr = 0.005 m.
std::string wedge(double slopeDeg) {
  const double run = 0.1 / std::tan(slopeDeg * 3.14159265358979323846 / 180.0);
  return R"(
[resolution]
dr = 0.005
[phases.sand]
rho0 = 2650.0
mu = 0.6
mu0 = 0.6
phi_deg = 37.0
alpha = 100.0
pore_pressure = "none"
[fill.sand]
phase = "sand"
polygon = [[0.0, 0.0], [)" + std::to_string(run) + R"(, 0.0], [0.0, 0.1]]
[wall.tank]
polyline = [[0.0, 0.3], [0.0, 0.0], [0.5, 0.0], [0.5, 0.3]]
[effects.wall_boundary]
[effects.bingham_sediment]
phases = ["sand"]
[time]
end = 1.0
output_interval = 1.0
)";
}

TEST(BinghamClosure, AStateAtRestFailsWhereItsSlopeExceedsTheCriterion) {
  // At rest there is no strain rate, so the paper's switch alone keeps every grain rigid; the yield criterion
  // on the plane parallel to the surface releases the grains under a slope steeper than
  // atan(sin(phi)) = 31.0 deg and holds those under a gentler one (docs/method.md).
  const double critical = std::atan(kSinPhi) * 180.0 / 3.14159265358979323846;
  for (double slope : {critical - 6.0, critical + 6.0}) {
    Simulation sim = make(wedge(slope));
    sim.evaluate(0.0, 0.0);
    const ParticleSet& ps = sim.particles();
    const double run = 0.1 / std::tan(slope * 3.14159265358979323846 / 180.0);
    int flank = 0, yielded = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.isFluid(i) || ps.x[i] < 0.25 * run || ps.x[i] > 0.75 * run) continue;  // the flank, clear of its ends
      ++flank;
      yielded += field(sim, "yielded")[i] == 1.0;
      EXPECT_EQ(field(sim, "sqrt_II_E")[i], 0.0);
      // Near the surface the window spans the flank alone: the least-squares slope of 9 column heights, each
      // the lattice's staircase within dr of the line, finds the slope within 4 deg (measured 3.2 deg at
      // worst). Deeper, the window of half-width the depth reaches the floor past the toe.
      const double depth = 0.1 - ps.x[i] * 0.1 / run - ps.z[i];
      if (depth < 2 * 0.005) {
        EXPECT_NEAR(field(sim, "bed_slope")[i], slope, 4.0) << "x = " << ps.x[i] << ", z = " << ps.z[i];
      }
      // sigma'_n = sigma'_v cos^2(theta), sigma'_v = rho_s g d (dry), d below the column's top grain + dr/2.
      const double tanTheta = std::tan(field(sim, "bed_slope")[i] * 3.14159265358979323846 / 180.0);
      EXPECT_GT(field(sim, "sigma_eff")[i], 0.0);
      // The column's surface is the top of its top grain's cell, within one cell (dr) of the wedge's line.
      EXPECT_NEAR(field(sim, "sigma_eff")[i], kRhoS * kG * depth / (1.0 + tanTheta * tanTheta), kRhoS * kG * 0.005)
          << "x = " << ps.x[i] << ", z = " << ps.z[i];
    }
    ASSERT_GT(flank, 100);
    if (slope < critical) {
      EXPECT_EQ(yielded, 0) << slope << " deg";
    } else {
      EXPECT_EQ(yielded, flank) << slope << " deg";
    }
  }
}

// The grain skeleton's slope windows (effects/sediment_columns.hpp) are walked once per column, up to the
// widest window one of its grains asks for, instead of once per grain: each grain's slope must be the one
// the walk from its own column gives, over the column surfaces the skeleton reports. The wedge against the
// tank's left wall, whose wall stands above the sand and ends the windows there, on a floor that carries
// the windows of the deep grains past the toe until their half-width, max(4, ceil(depth / dr)), ends them.
constexpr double kWedgeDr = 0.005;  // m, the wedge's dr
/// The smallest half-width of a window, in columns (sediment_columns.hpp: max(4 dr, depth)).
constexpr long kMinHalf = 4;

enum class End { None, Wall, HalfWidth };

/// The straightforward slope of one grain: walk out from its column on each side, then least squares.
double walkedSlope(const SedimentColumns& sc, std::size_t column, double depth, End ends[2]) {
  const std::vector<double>& surface = sc.surfaces();
  const std::vector<std::uint8_t>& state = sc.states();
  const long nc = static_cast<long>(sc.columnCount());
  const long half = std::max(kMinHalf, static_cast<long>(std::ceil(depth / kWedgeDr)));
  long reach[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    ends[side] = End::HalfWidth;
    for (long offset = 1; offset <= half; ++offset) {
      const long c = static_cast<long>(column) + (side == 0 ? -offset : offset);
      if (c < 0 || c >= nc || state[c] == SedimentColumns::kNoGround ||
          (state[c] == SedimentColumns::kWallTop && surface[c] > surface[column])) {
        ends[side] = End::Wall;
        break;
      }
      reach[side] = offset;
    }
  }
  if (reach[0] + reach[1] == 0) return 0.0;
  double sx = 0.0, sz = 0.0, sxx = 0.0, sxz = 0.0, n = 0.0;
  for (long offset = -reach[0]; offset <= reach[1]; ++offset) {
    const double x = static_cast<double>(offset), z = surface[column + offset];
    sx += x, sz += z, sxx += x * x, sxz += x * z, n += 1.0;
  }
  return std::abs((n * sxz - sx * sz) / (n * sxx - sx * sx)) / kWedgeDr;
}

TEST(BinghamClosure, EachGrainsSlopeIsTheWalkFromItsOwnColumn) {
  // A 1:2 slope (26.6 deg), 0.2 m long, dr = 0.005 m.
  Simulation sim = make(wedge(std::atan(0.5) * 180.0 / 3.14159265358979323846));
  sim.evaluate(0.0, 0.0);  // the neighbour list
  const ParticleSet& ps = sim.particles();
  SedimentColumns::Config config{std::vector<SkeletonPhase>(sim.phases().size()), -1, kWedgeDr, 9.81, {}};
  config.phases[0].active = true;  // sand, the scene's only phase
  SedimentColumns sc(config);
  sc.update(ps, sim.neighbours(), sim.phases());

  int grains = 0, byWall = 0, byHalfWidth = 0, deep = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!sc.supported[i]) continue;
    ++grains;
    const std::size_t column = sc.particleColumns()[i];
    const double depth = std::max(sc.surfaces()[column] - ps.z[i], 0.0);
    End ends[2];
    const double expected = walkedSlope(sc, column, depth, ends);
    // The same sums in the same order but for x, x^2 and the count, integers the skeleton sums in closed
    // form: equal to the last bit, allowing for a contraction into fused multiply-adds compiled otherwise.
    EXPECT_DOUBLE_EQ(sc.tanSlope[i], expected) << "grain " << i << " at x = " << ps.x[i] << ", z = " << ps.z[i];
    byWall += ends[0] == End::Wall;
    byHalfWidth += ends[1] == End::HalfWidth;
    deep += depth > 2.0 * kMinHalf * kWedgeDr;
  }
  // Every kind of window is met: ended by the tank's wall on the left, by its half-width on the right (the
  // floor past the toe), and wider than the smallest for the deep grains.
  ASSERT_GT(grains, 300);
  EXPECT_GT(byWall, 20);
  EXPECT_GT(byHalfWidth, 20);
  EXPECT_GT(deep, 20);
}

TEST(BinghamClosure, TheSupportedGrainsDoNotDependOnTheStripsTheChainIsSweptIn) {
  // A chain of single grains standing diagonally on each other from the floor, 20 to the right and 12
  // back to the left (each on the one below it at 45 deg, 1.41 dr apart: in contact, inside the cone),
  // so that it crosses the edges between strips of columns, up to 8 times; and a grain with nothing under
  // it. Each strip is swept on its own first: a grain whose chain comes from another strip is found by the
  // last sweep only.
  std::string scene = R"(
[resolution]
dr = 0.01
[phases.sand]
rho0 = 2650.0
mu = 0.6
[wall.tank]
polyline = [[0.0, 0.4], [0.0, 0.0], [0.4, 0.0], [0.4, 0.4]]
[fill.floating]
phase = "sand"
box = { min = [0.35, 0.15], max = [0.36, 0.16] }
[effects.wall_boundary]
[time]
end = 1.0
output_interval = 1.0
)";
  constexpr int kUp = 20, kBack = 12;
  for (int k = 0; k < kUp + kBack; ++k) {
    const int column = k < kUp ? 5 + k : 5 + 2 * (kUp - 1) - k;  // in dr from the left wall
    scene += "[fill.g" + std::to_string(k) + "]\nphase = \"sand\"\nbox = { min = [" + std::to_string(0.01 * column) +
             ", " + std::to_string(0.01 * k) + "], max = [" + std::to_string(0.01 * (column + 1)) + ", " +
             std::to_string(0.01 * (k + 1)) + "] }\n";
  }
  Simulation sim = make(scene);
  sim.evaluate(0.0, 0.0);  // the neighbour list
  const ParticleSet& ps = sim.particles();
  const auto supportedWith = [&](int strips) {
    SedimentColumns::Config config{std::vector<SkeletonPhase>(sim.phases().size()), -1, kDr, kG, {}};
    config.phases[0].active = true;
    config.strips = strips;
    SedimentColumns sc(config);
    sc.update(ps, sim.neighbours(), sim.phases());
    return sc.supported;
  };
  const std::vector<std::uint8_t> serial = supportedWith(1);
  int grains = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!ps.isFluid(i)) continue;
    ++grains;
    EXPECT_EQ(serial[i], ps.x[i] > 0.34 ? 0 : 1) << "grain at x = " << ps.x[i] << ", z = " << ps.z[i];
  }
  ASSERT_EQ(grains, kUp + kBack + 1);
  for (int strips : {2, 3, 5, 8}) EXPECT_EQ(supportedWith(strips), serial) << strips << " strips";
}

TEST(BinghamClosure, AGrainWithWaterUnderItIsOffTheBed) {
  // One grain in the middle of still water, and one on the floor: the first carries no effective stress
  // (it is not on a chain of grains down to a wall) and is a pseudo-fluid; the second rests on the bed.
  Simulation sim = make(R"(
[resolution]
dr = 0.01
[phases.water]
rho0 = 1000.0
nu = 1e-6
[phases.sand]
rho0 = 2650.0
mu = 0.6
mu0 = 0.6
phi_deg = 37.0
[fill.water]
phase = "water"
box = { min = [0.0, 0.0], max = [0.2, 0.2] }
[fill.floating]
phase = "sand"
box = { min = [0.1, 0.1], max = [0.11, 0.11] }
[fill.resting]
phase = "sand"
box = { min = [0.05, 0.0], max = [0.06, 0.01] }
[wall.tank]
polyline = [[0.0, 0.3], [0.0, 0.0], [0.2, 0.0], [0.2, 0.3]]
[effects.wall_boundary]
[effects.bingham_sediment]
phases = ["sand"]
[time]
end = 1.0
output_interval = 1.0
)");
  sim.evaluate(0.0, 0.0);
  const ParticleSet& ps = sim.particles();
  int grains = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!isSand(ps, i)) continue;
    ++grains;
    if (ps.z[i] > 0.05) {  // in the water
      EXPECT_EQ(field(sim, "sigma_eff")[i], 0.0);
      EXPECT_EQ(field(sim, "tau_y")[i], 0.0);
      EXPECT_EQ(ps.rigid[i], rigid::kFree);
      EXPECT_DOUBLE_EQ(ps.mu[i], kMu0);
    } else {  // on the floor, under 0.195 m of water: sigma' = (rho_s - rho_w) g dr / 2
      EXPECT_NEAR(field(sim, "sigma_eff")[i], (kRhoS - kRhoW) * kG * 0.005, 1e-9);
      EXPECT_EQ(ps.rigid[i], rigid::kFrozen);
    }
  }
  EXPECT_EQ(grains, 2);
  std::vector<std::pair<std::string, double>> values = sim.frameValues();
  ASSERT_EQ(values.size(), 1u);
  EXPECT_EQ(values[0].first, "detached_grains");
  EXPECT_EQ(values[0].second, 1.0);
}

TEST(BinghamClosure, BadParametersNameFileLineAndKey) {
  const std::string good = bed("", false);
  auto error = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    try {
      make(text);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto expectHas = [](const std::string& message, std::initializer_list<const char*> parts) {
    EXPECT_EQ(message.rfind("bed.toml:", 0), 0u) << message;  // file:line:column first
    for (const char* part : parts) EXPECT_NE(message.find(part), std::string::npos) << message << "\n  lacks: " << part;
  };
  // Hydrostatic pore pressure (the default) needs a water phase; the message says how to do without.
  expectHas(error("[phases.water]\nrho0 = 1000.0\nnu = 1e-6\n", ""), {"water_phase", "pore_pressure = \"none\""});
  expectHas(error("phases = [\"sand\"]", "phases = [\"sandd\"]"), {"phases", "sandd", "water, sand"});
  expectHas(error("phi_deg = 37.0", "phi_deg = 95.0"), {"phi_deg", "[0, 90)"});
  expectHas(error("phi_deg = 37.0", "phi = 37.0"), {"phi_deg"});
  expectHas(error("alpha = 100.0", "alpha = 100.0\nyield = \"coulomb\""), {"yield", "mohr_coulomb", "constant"});
  expectHas(error("alpha = 100.0", "alpha = -1.0"), {"alpha"});
  expectHas(error("mu0 = 0.6", "mu0 = -0.6"), {"mu0"});
  expectHas(error("phi_deg = 37.0", "phi_deg = -1.0"), {"phi_deg", "[0, 90)"});
  expectHas(error("phases = [\"sand\"]", "phases = [\"sand\"]\nbelow_yield = \"stiff\""),
            {"below_yield", "frozen", "rigid", "viscous"});
}

}  // namespace
}  // namespace sedsph
