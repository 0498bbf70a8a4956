// A run that goes unstable stops with a diagnosis (which particles, their phase and neighbours, the step
// and time), exit code 3, status "failed", and the last good frame stays whole and listed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "run_case.hpp"
#include "summary.hpp"

namespace sedsph {
namespace {

// A sound speed of 1 m/s for a 2 m column (the flow reaches ~6 m/s) is far from weakly compressible:
// the density leaves the 30 % window within a few tenths of a second.
TEST(Watchdog, StopsAnUnstableRunWithADiagnosis) {
  const std::string dir = test::scratchDir("watchdog");
  const std::string scene = test::variant(dir, "bad_c0.toml", test::source("cases/dam_break_dry/scene.toml"),
                                          "[resolution]\ndr = 0.05\n[eos]\nc0 = 1.0\n"
                                          "[time]\nend = 2.0\noutput_interval = 0.05\n");
  const auto r = test::solve({scene, "--out", dir + "/run", "--threads", "1"});
  ASSERT_EQ(r.exitCode, 3) << r.output;
  EXPECT_NE(r.output.find("density outside the phase's bound"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("phase water"), std::string::npos);
  EXPECT_NE(r.output.find("neighbours:"), std::string::npos);
  EXPECT_NE(r.output.find("unstable at step"), std::string::npos);
  EXPECT_NE(r.output.find("replaying the step's first evaluation"), std::string::npos);

  const std::string json = test::readText(dir + "/run/summary.json");
  EXPECT_EQ(test::summaryValue(json, "", "status").value_or(""), "failed");
  EXPECT_TRUE(std::filesystem::exists(dir + "/run/failure/diagnosis.txt"));
  const test::Frame offenders = test::readFrame(dir + "/run/failure/offenders.vtu");
  EXPECT_GT(offenders.size(), 0u);

  // Every frame the .pvd lists is whole (readable, with finite data); no temporary file is left.
  const auto frames = test::framesOf(dir + "/run");
  ASSERT_GE(frames.size(), 1u);
  for (const auto& path : frames) {
    const test::Frame f = test::readFrame(path);
    for (std::size_t i = 0; i < f.size(); ++i) ASSERT_TRUE(std::isfinite(f.x[i] + f.z[i] + f.p[i])) << path;
  }
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir + "/run"))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

}  // namespace
}  // namespace sedsph
