// Restarts that do not go as planned: a latest checkpoint cut short (a disk that filled, a copy that
// stopped) is skipped for the one before it, with a warning, and the run still ends with the bytes of
// an uninterrupted one; the cost in summary.json (per-effect seconds, neighbour search seconds and
// builds) counts every session of the run, as wall_seconds does.
#include <gtest/gtest.h>

#include <filesystem>

#include "run_case.hpp"
#include "summary.hpp"

namespace sedsph {
namespace {

namespace fs = std::filesystem;

// The hydrostatic tank at dr = 0.02 m: 0.1 s in 10 frames, about 330 steps, a second of wall time.
std::string smallTank(const std::string& dir) {
  return test::variant(dir, "tank.toml", test::source("cases/hydrostatic_tank/scene.toml"),
                       "[resolution]\ndr = 0.02\n[time]\nend = 0.1\noutput_interval = 0.01\n");
}

TEST(Restart, ATruncatedLatestCheckpointFallsBackToTheOneBefore) {
  const std::string dir = test::scratchDir("restart_truncated");
  const std::string scene = smallTank(dir);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/whole", "--threads", "1", "--quiet"}).exitCode, 0);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/cut", "--threads", "1", "--quiet", "--end", "0.05"}).exitCode, 0);
  std::vector<fs::path> ckpts;
  for (const auto& e : fs::directory_iterator(dir + "/cut/checkpoint")) ckpts.push_back(e.path());
  std::sort(ckpts.begin(), ckpts.end());
  ASSERT_EQ(ckpts.size(), 2u);  // checkpoints_kept = 2
  fs::resize_file(ckpts.back(), fs::file_size(ckpts.back()) / 2);
  const auto r = test::solve({scene, "--restart", dir + "/cut", "--threads", "1", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string log = test::readText(dir + "/cut/log.txt");
  EXPECT_NE(log.find("warning: skipped " + ckpts.back().string() + ": damaged checkpoint"), std::string::npos) << log;
  EXPECT_NE(log.find("restart from " + ckpts.front().string()), std::string::npos) << log;
  const auto a = test::framesOf(dir + "/whole"), b = test::framesOf(dir + "/cut");
  ASSERT_EQ(a.size(), 11u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(test::readText(a[k]) == test::readText(b[k])) << b[k];
}

TEST(Restart, NoCompleteCheckpointIsAnError) {
  const std::string dir = test::scratchDir("restart_none");
  const std::string scene = smallTank(dir);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/run", "--threads", "1", "--quiet", "--end", "0.02"}).exitCode, 0);
  for (const auto& e : fs::directory_iterator(dir + "/run/checkpoint")) fs::resize_file(e.path(), 100);
  const auto r = test::solve({scene, "--restart", dir + "/run", "--quiet"});
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_NE(r.output.find("no complete checkpoint to restart from"), std::string::npos) << r.output;
}

// The first part runs 0.09 s of 0.1: the part after the restart alone costs a ninth of it, so a summary
// that counted only the last session would fall below the first part's numbers.
TEST(Restart, SummaryCostCountsEverySession) {
  const std::string dir = test::scratchDir("restart_cost");
  const std::string scene = smallTank(dir);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/whole", "--threads", "1", "--quiet"}).exitCode, 0);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/split", "--threads", "1", "--quiet", "--end", "0.09"}).exitCode, 0);
  const std::string first = test::readText(dir + "/split/summary.json");
  ASSERT_EQ(test::solve({scene, "--restart", dir + "/split", "--threads", "1", "--quiet"}).exitCode, 0);
  const std::string whole = test::readText(dir + "/whole/summary.json"), split = test::readText(dir + "/split/summary.json");
  // The same steps give the same builds, but for the one a resumed run needs (it has no list to keep).
  const double builds = test::summaryNumber(split, "", "neighbour_builds");
  EXPECT_GE(builds, test::summaryNumber(whole, "", "neighbour_builds"));
  EXPECT_LE(builds, test::summaryNumber(whole, "", "neighbour_builds") + 1);
  EXPECT_GE(test::summaryNumber(split, "", "neighbour_search_seconds"), test::summaryNumber(first, "", "neighbour_search_seconds"));
  // The wall time a checkpoint carries is the run's at the moment it was written, so the first part's
  // closing work after it (its summary, log and files) is not in the resumed total: under load that tail
  // (a descheduled core: tens of ms) can exceed the resumed tenth of the run, and the total fall a little
  // below the first part's (seen: 0.133 s against 0.137 s, and 0.364 s against 0.39 s beside a long run). A
  // total of this session alone would hold a ninth of the steps; the neighbour and effect seconds, which
  // only steps add to, are compared in full.
  EXPECT_GE(test::summaryNumber(split, "", "wall_seconds"), 0.5 * test::summaryNumber(first, "", "wall_seconds"));
  for (const char* effect : {"tait_eos", "wall_boundary", "free_surface", "gravity"}) {
    const auto at = [&](const std::string& json) {
      const auto pos = json.find("\"name\": \"" + std::string(effect) + "\"");
      EXPECT_NE(pos, std::string::npos) << effect;
      return std::stod(test::summaryValue(json.substr(pos), "", "seconds").value_or("nan"));
    };
    EXPECT_GE(at(split), at(first)) << effect;
  }
}

// A run directory's scene.toml lists the phases alphabetically ("peo" before "water"); the wet dam break's
// scene file lists water first, and the phases are numbered in the file's order. The same scene, numbered
// otherwise: a restart from it would read every water particle as PEO. It is refused, with the file to use.
TEST(Restart, ASceneThatNumbersThePhasesOtherwiseIsRefused) {
  const std::string dir = test::scratchDir("restart_phase_order");
  const std::string scene = test::variant(dir, "wet.toml", test::source("cases/dam_break_wet/scene.toml"),
                                          "[resolution]\ndr = 0.01\n[time]\nend = 0.02\noutput_interval = 0.01\n");
  ASSERT_EQ(test::solve({scene, "--out", dir + "/run", "--threads", "1", "--quiet"}).exitCode, 0);
  const auto r = test::solve({dir + "/run/scene.toml", "--restart", dir + "/run", "--end", "0.03", "--quiet"});
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("numbers them [peo, water]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the run numbered its phases [water, peo]"), std::string::npos) << r.output;
  EXPECT_EQ(test::solve({scene, "--restart", dir + "/run", "--end", "0.03", "--quiet"}).exitCode, 0);
}

}  // namespace
}  // namespace sedsph
