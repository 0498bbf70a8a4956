// The rheology closures are pure functions of the state (no hysteresis kept between evaluations): a run with
// bingham_sediment and sps_turbulence resumed from its checkpoint, or run on two threads, writes the same
// bytes as the uninterrupted single-thread run, through the impact of cases/jet_on_sediment (t = 0.207 s),
// where the switch flips hundreds of particles.
#include <gtest/gtest.h>

#include "run_case.hpp"

namespace sedsph {
namespace {

TEST(RheologyRestart, ResumedAndTwoThreadRunsGiveIdenticalBytes) {
  const std::string dir = test::scratchDir("rheology_restart");
  const std::string scene = test::variant(dir, "jet.toml", test::source("cases/jet_on_sediment/scene.toml"),
                                          "[time]\nend = 0.24\noutput_interval = 0.04\n");
  ASSERT_EQ(test::solve({scene, "--out", dir + "/one", "--threads", "1", "--quiet"}).exitCode, 0);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/two", "--threads", "2", "--quiet"}).exitCode, 0);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/resumed", "--threads", "1", "--quiet", "--end", "0.12"}).exitCode, 0);
  ASSERT_EQ(test::solve({scene, "--restart", dir + "/resumed", "--threads", "1", "--quiet"}).exitCode, 0);
  const auto one = test::framesOf(dir + "/one");
  ASSERT_EQ(one.size(), 7u);
  for (const char* other : {"/two", "/resumed"}) {
    const auto frames = test::framesOf(dir + other);
    ASSERT_EQ(frames.size(), one.size()) << other;
    for (std::size_t k = 0; k < one.size(); ++k)
      EXPECT_TRUE(test::readText(one[k]) == test::readText(frames[k])) << frames[k] << " differs from " << one[k];
  }
}

}  // namespace
}  // namespace sedsph
