// Dry dam break (cases/dam_break_dry, coarse dr = 0.04 m): the surge front is ordered between the
// experiment of Martin & Moyce (1952) and the inviscid shallow-water bound of Ritter (1892).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "run_case.hpp"

namespace sedsph {
namespace {

// Martin & Moyce (1952), Phil. Trans. R. Soc. A 244:312, Fig. 3, column with n^2 = 2 and a = 2.25 in:
// T = t sqrt(2 g / a) against Z = x_front / a (numbers as digitised in PySPH's db_exp_data.py).
const double kMmT[] = {0.832, 1.219, 1.997, 2.547, 3.345, 4.034};
const double kMmZ[] = {1.217, 1.474, 2.292, 2.995, 4.134, 4.944};

double martinMoyce(double T) {
  for (int k = 0; k + 1 < 6; ++k)
    if (T <= kMmT[k + 1]) return kMmZ[k] + (kMmZ[k + 1] - kMmZ[k]) * (T - kMmT[k]) / (kMmT[k + 1] - kMmT[k]);
  return kMmZ[5];
}

TEST(DamBreak, FrontLiesBetweenExperimentAndRitter) {
  const std::string dir = test::scratchDir("dam_break_dry");
  const std::string scene = test::variant(dir, "coarse.toml", test::source("cases/dam_break_dry/scene.toml"),
                                          "[resolution]\ndr = 0.04\n[time]\nend = 0.6\noutput_interval = 0.05\n");
  const auto r = test::solve({scene, "--out", dir + "/run", "--threads", "1", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const double a = 1.0, g = 9.81;
  int compared = 0;
  for (const auto& path : test::framesOf(dir + "/run")) {
    const test::Frame f = test::readFrame(path);
    const double T = f.time * std::sqrt(2.0 * g / a);
    if (T < 1.0) continue;  // before T = 1 the data start at rest behind a lifting gate
    std::vector<double> x;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.kind[i] == 0) x.push_back(f.x[i]);
    std::sort(x.begin(), x.end());
    const double front = (x[x.size() - 3] + 0.02) / a;  // third particle: ignores a lone droplet; + dr/2
    // Ritter: x_f = a + 2 sqrt(g H) t, i.e. Z = 1 + 2 T for H = 2 a. Experiments and every viscous
    // solution lag it (friction, vertical acceleration); the experiment lags further behind its release.
    EXPECT_LT(front, 1.0 + 2.0 * T) << "t = " << f.time;
    EXPECT_GT(front, martinMoyce(T)) << "t = " << f.time;
    // ...and the lead over the experiment stays moderate: within 20 % (SPH and VOF run 5-15 % ahead).
    EXPECT_LT(front, 1.2 * martinMoyce(T)) << "t = " << f.time;
    ++compared;
  }
  EXPECT_GE(compared, 6);
}

}  // namespace
}  // namespace sedsph

namespace sedsph {
namespace {

// The wet-bed dam break's channel (cases/dam_break_wet, 2.0 m long) is long enough: at t = 0.6 s, the end
// of the run, the front is still clear of the end wall. Coarse dr = 0.008 m: the front moves within a
// spacing of the fine runs' (about 1.25 m at 0.6 s, tests/extract d38 comparison).
TEST(DamBreakWet, FrontStaysClearOfTheChannelEnd) {
  const std::string dir = test::scratchDir("dam_break_wet_front");
  const std::string scene = test::variant(dir, "coarse.toml", test::source("cases/dam_break_wet/scene.toml"),
                                          "[resolution]\ndr = 0.008\n[time]\noutput_interval = 0.1\n");
  const auto r = test::solve({scene, "--out", dir + "/run", "--threads", "1", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const test::Frame last = test::readFrame(test::framesOf(dir + "/run").back());
  EXPECT_NEAR(last.time, 0.6, 1e-9);
  std::vector<double> x;
  for (std::size_t i = 0; i < last.size(); ++i)
    if (last.kind[i] == 0 && last.z[i] > 0.02) x.push_back(last.x[i]);  // above the 15 mm layer: the surge
  ASSERT_FALSE(x.empty());
  const double front = *std::max_element(x.begin(), x.end());
  EXPECT_LT(front, 2.0 - 0.3);  // 0.3 m of still layer left ahead of the surge
  EXPECT_GT(front, 0.39 + 0.5);  // and it did travel (Stoker's bore moves ~1.5 m/s)
}

}  // namespace
}  // namespace sedsph
