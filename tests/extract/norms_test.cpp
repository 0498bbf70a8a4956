// Norms on analytic curves equal their hand-computed values; the observed order; the envelope of a
// measured line that overturns.
#include <gtest/gtest.h>

#include <cmath>

#include "envelope.hpp"
#include "extract_error.hpp"
#include "norms.hpp"

namespace sedsph::extract::test {
namespace {

/// Floating-point agreement of sums over a handful of points, m (or dimensionless).
constexpr double kExact = 1e-12;
/// Grid spacing and spacing of the hand computations, m.
constexpr double kDx = 0.25;
constexpr double kDr = 0.5;
constexpr double kHref = 2.0;

/// An envelope sampled from z(x) on x = j dx, j = 0..4 (x = 0, 0.25, ..., 1).
Envelope gridOf(double (*z)(double)) {
  Envelope e;
  e.dx = kDx;
  for (int j = 0; j <= 4; ++j) e.z.push_back(z(j * kDx));
  return e;
}

TEST(Norms, ConstantOffset) {
  const Envelope computed = gridOf([](double) { return 1.01; });
  const Norms n = compareCurves(computed, {{{0.0, 1.0}, {1.0, 1.0}}}, kDr, kHref, "test");
  EXPECT_EQ(n.points, 5u);
  EXPECT_NEAR(n.l1, 0.01, kExact);
  EXPECT_NEAR(n.l2, 0.01, kExact);
  EXPECT_NEAR(n.linf, 0.01, kExact);
  EXPECT_NEAR(n.percent, 100.0 * 0.01 / kHref, kExact);   // 0.5 %
}

TEST(Norms, LinearDifferenceByHand) {
  // dz = x at x = 0, 0.25, 0.5, 0.75, 1: mean |dz| = 2.5 / 5 = 0.5; mean dz^2 = 1.875 / 5 = 0.375.
  const Envelope computed = gridOf([](double x) { return x; });
  const Norms n = compareCurves(computed, {{{0.0, 0.0}, {1.0, 0.0}}}, kDr, kHref, "test");
  EXPECT_NEAR(n.l1, 0.5, kExact);
  EXPECT_NEAR(n.l2, std::sqrt(0.375), kExact);
  EXPECT_NEAR(n.linf, 1.0, kExact);
  EXPECT_NEAR(n.l1 / n.dr, 1.0, kExact);   // in units of dr
  EXPECT_NEAR(n.percent, 25.0, kExact);
}

TEST(Norms, OnlyTheCommonRangeCounts) {
  // The measurement covers x in [0.3, 0.8]: grid points 0.5 and 0.75 only; dz = x - 0.5 there = 0, 0.25.
  const Envelope computed = gridOf([](double x) { return x; });
  const Norms n = compareCurves(computed, {{{0.3, 0.5}, {0.8, 0.5}}}, kDr, kHref, "test");
  EXPECT_EQ(n.points, 2u);
  EXPECT_NEAR(n.x0, 0.5, kExact);
  EXPECT_NEAR(n.x1, 0.75, kExact);
  EXPECT_NEAR(n.l1, 0.125, kExact);
  EXPECT_NEAR(n.linf, 0.25, kExact);
  EXPECT_THROW(compareCurves(computed, {{{2.0, 0.0}, {3.0, 0.0}}}, kDr, kHref, "test"), ExtractError);
}

TEST(Norms, OverturningMeasurementUsesItsEnvelope) {
  // A measured line that folds back: 0 -> 1 at z = 0, back to 0.5 at z = 1, forward to 1 at z = 1.
  // Envelope: 0 on [0, 0.5), 1 on [0.5, 1]. Against a computed z = 0: |dz| = 0, 0, 1, 1, 1.
  const Polyline folded = {{0.0, 0.0}, {1.0, 0.0}, {0.5, 1.0}, {1.0, 1.0}};
  EXPECT_TRUE(isMultiValued(folded));
  const Envelope computed = gridOf([](double) { return 0.0; });
  const Norms n = compareCurves(computed, {folded}, kDr, kHref, "test");
  EXPECT_TRUE(n.referenceOverturns);
  EXPECT_NEAR(n.l1, 3.0 / 5.0, kExact);
  EXPECT_NEAR(n.l2, std::sqrt(3.0 / 5.0), kExact);
}

TEST(Norms, ObservedOrder) {
  // Errors 8 and 2 at dr 0.01 and 0.005: p = log 4 / log 2 = 2. Table 1 of the paper: 8.31 -> 5.76 gives
  // log(8.31 / 5.76) / log 2 = 0.529.
  EXPECT_NEAR(observedOrder(8.0, 2.0, 0.01, 0.005), 2.0, kExact);
  EXPECT_NEAR(observedOrder(8.31, 5.76, 0.01, 0.005), std::log(8.31 / 5.76) / std::log(2.0), kExact);
  EXPECT_TRUE(std::isnan(observedOrder(0.0, 2.0, 0.01, 0.005)));
}

TEST(Envelope, GridOnMultiplesOfDxAndGaps) {
  // Two pieces: x in [0.125, 0.5] at z = 1 and x in [0.75, 1] at z = 2; dx = 0.125 (exact in binary).
  const Envelope e = makeEnvelope({{{0.125, 1.0}, {0.5, 1.0}}, {{0.75, 2.0}, {1.0, 2.0}}}, 0.125);
  EXPECT_EQ(e.firstIndex, 1);
  ASSERT_EQ(e.z.size(), 8u);   // x = 0.125 .. 1
  EXPECT_DOUBLE_EQ(e.x(0), 0.125);
  EXPECT_DOUBLE_EQ(e.z[0], 1.0);
  EXPECT_TRUE(std::isnan(e.z[4]));   // x = 0.625: no curve
  EXPECT_DOUBLE_EQ(e.z[7], 2.0);
}

}  // namespace
}  // namespace sedsph::extract::test
