// Output is deterministic: a rerun gives identical bytes; so do 1 and 2 threads (every particle's sums run
// in a fixed neighbour order, reductions are max-only); a run stopped and resumed from its checkpoint with
// --restart gives the same bytes as the uninterrupted run.
#include <gtest/gtest.h>

#include "run_case.hpp"

namespace sedsph {
namespace {

std::string coarseWetDamBreak(const std::string& dir, const std::string& scheme = "predictor_corrector") {
  return test::variant(dir, "wet.toml", test::source("cases/dam_break_wet/scene.toml"),
                       "[resolution]\ndr = 0.004\n[time]\nend = 0.06\noutput_interval = 0.01\nsort_interval = 7\n"
                       "scheme = \"" + scheme + "\"\n");
}

void expectSameFrames(const std::string& a, const std::string& b) {
  const auto fa = test::framesOf(a), fb = test::framesOf(b);
  ASSERT_EQ(fa.size(), fb.size());
  ASSERT_GE(fa.size(), 7u);
  for (std::size_t k = 0; k < fa.size(); ++k)
    EXPECT_TRUE(test::readText(fa[k]) == test::readText(fb[k])) << fa[k] << " differs from " << fb[k];
  EXPECT_EQ(test::readText(a + "/particles.pvd"), test::readText(b + "/particles.pvd"));
}

TEST(Determinism, RerunGivesIdenticalBytes) {
  const std::string dir = test::scratchDir("determinism_rerun");
  const std::string scene = coarseWetDamBreak(dir);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/a", "--threads", "1", "--quiet"}).exitCode, 0);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/b", "--threads", "1", "--quiet"}).exitCode, 0);
  expectSameFrames(dir + "/a", dir + "/b");
}

TEST(Determinism, ThreadCountDoesNotChangeTheBytes) {
  const std::string dir = test::scratchDir("determinism_threads");
  const std::string scene = coarseWetDamBreak(dir);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/one", "--threads", "1", "--quiet"}).exitCode, 0);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/two", "--threads", "2", "--quiet"}).exitCode, 0);
  expectSameFrames(dir + "/one", dir + "/two");
}

// The interrupted run stops at t = 0.03 s (a checkpoint is written with every frame), then resumes.
// sort_interval = 7 makes the restart fall between two reorderings of the particles.
TEST(Restart, ResumedRunEqualsTheUninterruptedRun) {
  const std::string dir = test::scratchDir("restart");
  const std::string scene = coarseWetDamBreak(dir);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/whole", "--threads", "1", "--quiet"}).exitCode, 0);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/split", "--threads", "1", "--quiet", "--end", "0.03"}).exitCode, 0);
  const auto r = test::solve({scene, "--restart", dir + "/split", "--threads", "1", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectSameFrames(dir + "/whole", dir + "/split");
}

// One evaluation a step keeps the corrector's rates for the next predictor: they are not in the checkpoint,
// but the uninterrupted run evaluated the state of its frame, as the restarted run does; and the rates
// follow the particles through every reordering.
TEST(Restart, OneEvaluationSchemeResumesAndIgnoresTheThreadCount) {
  const std::string dir = test::scratchDir("restart_one_evaluation");
  const std::string scene = coarseWetDamBreak(dir, "one_evaluation");
  ASSERT_EQ(test::solve({scene, "--out", dir + "/whole", "--threads", "1", "--quiet"}).exitCode, 0);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/two", "--threads", "2", "--quiet"}).exitCode, 0);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/split", "--threads", "1", "--quiet", "--end", "0.03"}).exitCode, 0);
  const auto r = test::solve({scene, "--restart", dir + "/split", "--threads", "1", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectSameFrames(dir + "/whole", dir + "/two");
  expectSameFrames(dir + "/whole", dir + "/split");
  // It is a different scheme: the frames after the first differ from the predictor-corrector's.
  const std::string paper = coarseWetDamBreak(test::scratchDir("restart_one_evaluation_paper"));
  ASSERT_EQ(test::solve({paper, "--out", dir + "/paper", "--threads", "1", "--quiet", "--end", "0.01"}).exitCode, 0);
  EXPECT_FALSE(test::readText(test::framesOf(dir + "/paper").back()) ==
               test::readText(test::framesOf(dir + "/whole")[1]));
}

TEST(Restart, RefusesAChangedScene) {
  const std::string dir = test::scratchDir("restart_changed");
  const std::string scene = coarseWetDamBreak(dir);
  ASSERT_EQ(test::solve({scene, "--out", dir + "/run", "--threads", "1", "--quiet", "--end", "0.02"}).exitCode, 0);
  const std::string changed = test::variant(dir, "changed.toml", scene, "[effects.density_diffusion]\ndelta = 0.2\n");
  const auto r = test::solve({changed, "--restart", dir + "/run", "--quiet"});
  EXPECT_EQ(r.exitCode, 2) << r.output;  // bad input, as documented (it was 4, an I/O failure)
  EXPECT_NE(r.output.find("the scene has changed since this checkpoint"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sedsph
