// The run's own thread count (run/thread_choice.hpp): it keeps the faster of all threads and one, as timed
// over windows of steps, and never changes a fixed count; and changing the count between steps changes no
// byte of the state, which is what makes the choice free (the breach at dr = 0.01 m: inflow, Bingham
// sediment, SPS, every loop over the rows).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "engine/simulation.hpp"
#include "integrate/predictor_corrector.hpp"
#include "parallel/thread_pinning.hpp"
#include "run/thread_choice.hpp"
#include "run_case.hpp"
#include "scene/scene_reader.hpp"

namespace sedsph {
namespace {

/// Runs `steps` steps on a model machine whose step takes `onMost` s on all threads and `onOne` s on one
/// (synthetic timings: no clock in a test); returns the steps that ran on one thread.
long run(ThreadChoice& c, long steps, double onMost, double onOne) {
  const long before = c.stepsOnOne();
  for (long k = 0; k < steps; ++k) c.stepDone(c.threads() == 1 ? onOne : onMost);
  return c.stepsOnOne() - before;
}

TEST(ThreadChoice, KeepsTheFasterCount) {
  ThreadChoice small(2, false);
  EXPECT_EQ(small.threads(), 2);
  // A scene that a second thread slows down: after the first trial, every step on one thread.
  EXPECT_GE(run(small, 10000, 0.012, 0.010), 10000 - 100);
  EXPECT_EQ(small.threads(), 1);
  EXPECT_EQ(omp_get_max_threads(), 1);

  // A large scene: two threads, with a trial of one now and then (at most a window per 15 s of wall time);
  // then a busy process arrives and every step on two threads waits for a descheduled thread: one thread
  // takes over within a few windows.
  ThreadChoice large(2, false);
  EXPECT_LE(run(large, 20000, 0.010, 0.018), 20000 / 50);
  EXPECT_EQ(large.threads(), 2);
  EXPECT_GE(run(large, 20000, 0.100, 0.018), 20000 - 100);
  EXPECT_EQ(large.threads(), 1);
  // ... and leaves: back to two threads at the next trial.
  run(large, 20000, 0.010, 0.018);
  EXPECT_EQ(large.threads(), 2);

  ThreadChoice fixed(2, true);
  EXPECT_EQ(run(fixed, 10000, 0.012, 0.001), 0);
  EXPECT_EQ(fixed.threads(), 2);
}

/// The state after `steps` steps of the breach at dr = 0.01 m, with the thread count of each step given.
ParticleSet stepBreach(int steps, int (*threadsOfStep)(int)) {
  Simulation sim(readScene(test::source("cases/embankment_breach/dr0.01.toml")));
  PredictorCorrector pc;
  double t = 0.0;
  for (int k = 0; k < steps; ++k) {
    setTeam(threadsOfStep(k));  // as the run's choice does: a full team pinned, one thread free
    t += pc.step(sim, t, 1e30, k % sim.scene().time.sortInterval == 0, false).dt;
  }
  return sim.particles();
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(ThreadChoice, ChangingTheCountBetweenStepsChangesNoByte) {
  const int most = omp_get_max_threads();
  const ParticleSet one = stepBreach(120, [](int) { return 1; });
  const ParticleSet mixed = stepBreach(120, [](int k) { return k % 3 == 1 ? 1 : 2; });
  setTeam(most);
  EXPECT_TRUE(sameBytes(one.x, mixed.x));
  EXPECT_TRUE(sameBytes(one.z, mixed.z));
  EXPECT_TRUE(sameBytes(one.vx, mixed.vx));
  EXPECT_TRUE(sameBytes(one.vz, mixed.vz));
  EXPECT_TRUE(sameBytes(one.rho, mixed.rho));
  EXPECT_TRUE(sameBytes(one.mu, mixed.mu));
}

}  // namespace
}  // namespace sedsph
