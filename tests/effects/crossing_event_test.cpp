// The crossing_event effect (effects/crossing_event.cpp) on an 8 x 8 lattice at dr = 0.01 m, each particle
// holding dr^2 = 1e-4 m^2: the event fires when the phase's particles past x above z_min hold min_area, so a
// few particles (the breach bore's splash over the crest) do not make an "overtopping" that the overflow
// makes; without min_area it fires on the first particle, as before.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace sedsph
