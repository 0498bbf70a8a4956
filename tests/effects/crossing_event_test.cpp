// The crossing_event effect (effects/crossing_event.cpp) on an 8 x 8 lattice at dr = 0.01 m, each particle
// holding dr^2 = 1e-4 m^2: the event fires when the phase's particles past x above z_min hold min_area, so a
// few particles (the breach bore's splash over the crest) do not make an "overtopping" that the overflow
// makes; without min_area it fires on the first particle, as before. With min_discharge it fires when the
// running mean of the discharge over its band reaches it: after T ln 2 for a steady flow of twice the
// threshold, never for a splash of half the averaging time (its mean peaks at 1 - exp(-1/2) = 0.39 of the
// splash's discharge, below the threshold of half of it).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lattice.hpp"

namespace sedsph {
namespace {

/// Particle area dr^2 at dr = 0.01 m, m^2 per unit width.
constexpr double kParticleArea = 1e-4;

/// Whether the event fired in one evaluation, with the region x >= 0.06 m, z >= 0.07 m: two particles of the
/// lattice (x = 0.065 and 0.075 m in its top row, z = 0.075 m), 2e-4 m^2.
bool fires(const std::string& extra) {
  test::LatticeSpec spec;
  spec.columns = spec.rows = 8;
  test::Lattice l(spec);
  auto event = l.make("crossing_event", "event = \"over\"\nphase = \"water\"\nx = 0.06\nz_min = 0.07\n" + extra);
  l.evaluate(*event);
  EffectReport report;
  event->report(report);
  return !report.events.empty() && report.events.front().first == "over";
}

TEST(CrossingEvent, FiresOnTheFirstParticleWithoutAnArea) { EXPECT_TRUE(fires("")); }

TEST(CrossingEvent, FiresOnlyOnceThePhaseThereHoldsTheArea) {
  EXPECT_TRUE(fires("min_area = " + std::to_string(1.5 * kParticleArea)));   // 2 particles hold 2e-4
  EXPECT_FALSE(fires("min_area = " + std::to_string(2.5 * kParticleArea)));  // 3 would be needed
}

TEST(CrossingEvent, ANegativeOrInfiniteAreaIsBadInput) {
  EXPECT_ANY_THROW(fires("min_area = -1e-3"));
  EXPECT_ANY_THROW(fires("min_area = inf"));
}

/// The event's time when the top row's four particles of the band 0.02 <= x < 0.06 m (z >= 0.07 m) run at
/// 1 m/s for `flowing` s and then stop, stepping 1 ms for 1 s; -1 if it never fires. Their discharge is
/// 4 x 1 m/s x 1e-4 m^2 / 0.04 m = 0.01 m^2/s per unit width.
double dischargeEventTime(double flowing, const std::string& extra = "") {
  test::LatticeSpec spec;
  spec.columns = spec.rows = 8;
  test::Lattice l(spec);
  auto event = l.make("crossing_event", "event = \"over\"\nphase = \"water\"\nx = 0.06\nz_min = 0.07\n"
                                        "discharge_from = 0.02\nmin_discharge = 0.005\n" + extra);
  constexpr double kDt = 1e-3;
  for (int k = 1; k <= 1000; ++k) {
    const double t = k * kDt;
    l.setVelocity([&](double, double) { return t <= flowing + 1e-12 ? 1.0 : 0.0; }, [](double, double) { return 0.0; });
    StepContext ctx{l.ps, l.nb, l.kernel, l.phases, l.run, t, kDt, nullptr};
    event->apply(ctx);
  }
  EffectReport report;
  event->report(report);
  return report.events.empty() ? -1.0 : report.events.front().second;
}

TEST(CrossingEvent, ADischargeFiresWhenItsRunningMeanReachesTheThreshold) {
  // A steady 0.01 m^2/s against 0.005: the mean 0.01 (1 - exp(-t / 0.1 s)) reaches it at 0.1 ln 2 = 0.0693 s.
  EXPECT_NEAR(dischargeEventTime(1.0), 0.1 * std::log(2.0), 1e-3);
  EXPECT_NEAR(dischargeEventTime(1.0, "averaging_time = 0.2\n"), 0.2 * std::log(2.0), 1e-3);
}

TEST(CrossingEvent, ASplashShorterThanTheAveragingTimeDoesNotFire) {
  EXPECT_LT(dischargeEventTime(0.05), 0.0);   // the mean peaks at 0.0039 m^2/s
  EXPECT_GT(dischargeEventTime(0.08), 0.0);   // 0.01 (1 - exp(-0.8)) = 0.0055: it fires at 0.0693 s
}

TEST(CrossingEvent, BadDischargeRulesAreBadInput) {
  EXPECT_ANY_THROW(dischargeEventTime(1.0, "min_area = 1e-3\n"));  // one rule or the other
  EXPECT_ANY_THROW(dischargeEventTime(1.0, "averaging_time = inf\n"));
  EXPECT_ANY_THROW(dischargeEventTime(1.0, "averaging_time = 0\n"));
  test::LatticeSpec spec;
  test::Lattice l(spec);
  EXPECT_ANY_THROW(l.make("crossing_event", "event = \"e\"\nphase = \"water\"\nx = 0.06\nmin_discharge = 0.01\n"));
  EXPECT_ANY_THROW(l.make("crossing_event", "event = \"e\"\nphase = \"water\"\nx = 0.06\nmin_discharge = 0.01\n"
                                            "discharge_from = 0.06\n"));
  EXPECT_ANY_THROW(l.make("crossing_event", "event = \"e\"\nphase = \"water\"\nx = 0.06\nmin_discharge = -1\n"));
}

}  // namespace
}  // namespace sedsph
