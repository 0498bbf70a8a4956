// One neighbour search per step (with a skin, pairs refreshed for the corrector) gives the results of the
// straightforward search before every force evaluation, to round-off: over 0.15 s of a dam break (about
// 800 steps of the coarse wet case, the gate lifting) particle positions agree to 1e-6 dr.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "run_case.hpp"

namespace sedsph {
namespace {

TEST(NeighbourReuse, EqualsASearchPerEvaluationToRoundOff) {
  const std::string dir = test::scratchDir("neighbour_reuse");
  const std::string base = test::source("cases/dam_break_wet/scene.toml");
  const std::string common = "[time]\nend = 0.15\noutput_interval = 0.05\n[output]\nprecision = \"float64\"\n";
  const std::string perStep =
      test::variant(dir, "per_step.toml", base, "[resolution]\ndr = 0.004\nneighbour_search = \"per_step\"\n" + common);
  const std::string perEval = test::variant(dir, "per_eval.toml", base,
                                            "[resolution]\ndr = 0.004\nneighbour_search = \"per_evaluation\"\n" + common);
  ASSERT_EQ(test::solve({perStep, "--out", dir + "/a", "--threads", "1", "--quiet"}).exitCode, 0);
  ASSERT_EQ(test::solve({perEval, "--out", dir + "/b", "--threads", "1", "--quiet"}).exitCode, 0);
  const auto fa = test::framesOf(dir + "/a"), fb = test::framesOf(dir + "/b");
  ASSERT_EQ(fa.size(), fb.size());
  const double dr = 0.004;
  double worst = 0.0;
  for (std::size_t k = 0; k < fa.size(); ++k) {
    const test::Frame a = test::readFrame(fa[k]), b = test::readFrame(fb[k]);
    ASSERT_EQ(a.id, b.id);
    for (std::size_t i = 0; i < a.size(); ++i)
      worst = std::max(worst, std::hypot(a.x[i] - b.x[i], a.z[i] - b.z[i]));
  }
  EXPECT_LT(worst, 1e-6 * dr);
  // ...and they are not bitwise equal (the sums run in another order), so the test compares two paths.
  EXPECT_NE(test::readText(fa.back()), test::readText(fb.back()));
}

}  // namespace
}  // namespace sedsph
