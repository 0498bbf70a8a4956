// A run stopped by a signal (run/stop_request.hpp): sph-solve finishes its step, writes a checkpoint there
// and exits 5 with summary.json "stopped"; --restart then continues it to the frames of the uninterrupted
// run, byte for byte. The breach at dr = 0.01 m (inflow, outflow's ids, Bingham sediment, SPS), frames
// 0.3 s apart, stopped after its first progress line, a few hundred steps in: between two frames, where
// only the checkpoint of the stop can continue it. The one-evaluation scheme, whose steps start from the
// previous corrector's rates (no checkpoint holds them), runs on to its next frame and stops there.
#include <gtest/gtest.h>

#include <signal.h>

#include <cmath>
#include <filesystem>

#include "exit_codes.hpp"
#include "run_case.hpp"
#include "summary.hpp"

namespace sedsph {
namespace {

namespace fs = std::filesystem;

bool hasProgressLine(const std::string& runDir) {
  const std::string log = runDir + "/log.txt";
  return fs::exists(log) && test::readText(log).find("steps/s") != std::string::npos;
}

double summaryNumber(const std::string& runDir, const std::string& key) {
  return std::stod(test::summaryValue(test::readText(runDir + "/summary.json"), "", key).value_or("nan"));
}

std::string summaryStatus(const std::string& runDir) {
  return test::summaryValue(test::readText(runDir + "/summary.json"), "", "status").value_or("");
}

/// Every frame of `run` equals the same frame of `reference`, byte for byte.
void expectSameFrames(const std::string& reference, const std::string& run) {
  const std::vector<std::string> a = test::framesOf(reference), b = test::framesOf(run);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 3u);
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_TRUE(test::readText(a[k]) == test::readText(b[k])) << "frame " << k << ": " << b[k];
}

/// Runs `scene` to `end` uninterrupted and again stopped by `signal`, then resumed; returns the stopped
/// run's directory (after the resume) and the time it stopped at.
std::pair<std::string, double> stopAndResume(const std::string& name, const std::string& scene, double end, int signal) {
  const std::string dir = test::scratchDir("stop_" + name);
  const std::string whole = dir + "/whole", stopped = dir + "/stopped";
  const std::vector<std::string> common{scene, "--end", std::to_string(end), "--threads", "1", "--quiet"};
  auto args = common;
  args.insert(args.end(), {"--out", whole});
  const test::Result r = test::solve(args);
  EXPECT_EQ(r.exitCode, kExitOk) << r.output;
  args = common;
  args.insert(args.end(), {"--out", stopped, "--progress", "0.3"});
  const test::Result s = test::solveSignalled(args, [&] { return hasProgressLine(stopped); }, signal);
  EXPECT_EQ(s.exitCode, kExitStopped) << s.output;
  EXPECT_EQ(summaryStatus(stopped), "stopped");
  const double t = summaryNumber(stopped, "time");
  const auto step = static_cast<long>(summaryNumber(stopped, "steps"));
  EXPECT_TRUE(fs::exists(stopped + "/checkpoint/ckpt_" + std::string(12 - std::to_string(step).size(), '0') +
                         std::to_string(step) + ".bin")) << "no checkpoint of the step stopped at, " << step;
  EXPECT_NE(test::readText(stopped + "/log.txt").find(signal == SIGINT ? "stopped by SIGINT" : "stopped by SIGTERM"),
            std::string::npos);
  const test::Result resumed = test::solve({scene, "--restart", stopped, "--end", std::to_string(end), "--threads", "1", "--quiet"});
  EXPECT_EQ(resumed.exitCode, kExitOk) << resumed.output;
  EXPECT_EQ(summaryStatus(stopped), "complete");
  expectSameFrames(whole, stopped);
  return {stopped, t};
}

TEST(Stop, ASignalBetweenFramesLeavesACheckpointThatContinuesToTheBytesOfTheWholeRun) {
  const std::string dir = test::scratchDir("stop_scenes");
  const std::string scene = test::variant(dir, "breach.toml", test::source("cases/embankment_breach/dr0.01.toml"),
                                          "[time]\noutput_interval = 0.3\n");
  const auto [run, t] = stopAndResume("paper_scheme", scene, 0.6, SIGTERM);
  EXPECT_GT(t, 1e-6) << "stopped before the first step";
  EXPECT_LT(t, 0.3 - 1e-6) << "stopped at or after the first frame: the test did not stop it between frames";
}

TEST(Stop, TheOneEvaluationSchemeStopsAtItsNextFrame) {
  const std::string dir = test::scratchDir("stop_scenes_one");
  const std::string scene = test::variant(dir, "breach.toml",
                                          test::source("cases/embankment_breach/choice_one_evaluation.toml"),
                                          "[time]\noutput_interval = 0.15\n");
  const auto [run, t] = stopAndResume("one_evaluation", scene, 0.3, SIGINT);
  EXPECT_NEAR(t, 0.15, 1e-9) << "the one-evaluation scheme stops at a frame";
  EXPECT_NE(test::readText(run + "/log.txt").find("stops at its next frame"), std::string::npos);
}

}  // namespace
}  // namespace sedsph
