// Only the effects a scene lists are built: a scene without a rheology effect runs neither, and its
// fields do not exist; a scene listing them shows them in the run log's "active effects:" line.
#include <gtest/gtest.h>

#include <regex>

#include "run_case.hpp"

namespace sedsph {
namespace {

std::string activeEffects(const std::string& output) {
  std::smatch m;
  return std::regex_search(output, m, std::regex("active effects: ([^\\n]*)")) ? m[1].str() : "(none printed)";
}

TEST(RheologyEffects, BuiltOnlyWhenListed) {
  const std::string dir = test::scratchDir("rheology_effects_listed");
  const std::string shortRun = "[resolution]\ndr = 0.02\n[time]\nend = 0.002\noutput_interval = 0.002\n";
  const std::string plain = test::variant(dir, "plain.toml", test::source("cases/hydrostatic_tank/sediment_layer.toml"),
                                          shortRun);
  auto r = test::solve({plain, "--out", dir + "/plain", "--threads", "1"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::string active = activeEffects(r.output);
  EXPECT_NE(active.find("tait_eos"), std::string::npos) << active;
  EXPECT_EQ(active.find("bingham_sediment"), std::string::npos) << active;
  EXPECT_EQ(active.find("sps_turbulence"), std::string::npos) << active;
  // Their fields were never registered: asking for one is a bad scene (exit 2), naming the field.
  const std::string asking = test::variant(dir, "asking.toml", plain, "[output]\nfields = [\"velocity\", \"tau_y\"]\n");
  r = test::solve({asking, "--out", dir + "/asking", "--threads", "1"});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("tau_y"), std::string::npos) << r.output;

  const std::string listed = test::variant(
      dir, "listed.toml", plain,
      "[phases.sediment]\nmu0 = 0.6\nphi_deg = 37.0\n[effects.bingham_sediment]\nphases = [\"sediment\"]\n"
      "[effects.sps_turbulence]\nphases = [\"water\"]\n"
      "[output]\nfields = [\"velocity\", \"phase\", \"kind\", \"mu_eff\", \"rigid\", \"sqrt_II_E\", \"tau_y\", "
      "\"sigma_eff\", \"yielded\", \"nu_t\"]\n");
  r = test::solve({listed, "--out", dir + "/listed", "--threads", "1"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  active = activeEffects(r.output);
  // In the catalogue's Rheology position: after the wall boundary, before the forces.
  EXPECT_NE(active.find("wall_boundary, sps_turbulence, bingham_sediment, gravity"), std::string::npos) << active;
  const test::Frame f = test::readFrame(test::framesOf(dir + "/listed").back());
  for (const char* name : {"sqrt_II_E", "tau_y", "sigma_eff", "yielded", "nu_t"}) {
    EXPECT_EQ(f.extra.count(name), 1u) << name;
  }
}

}  // namespace
}  // namespace sedsph
