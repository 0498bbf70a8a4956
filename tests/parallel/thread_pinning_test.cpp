// Where a team's threads run (parallel/thread_pinning.hpp): a team as large as the usable CPUs has each
// thread on a CPU of its own, a smaller team's master is back on all of them, and a team pinned again after
// a smaller one is pinned as before (OpenMP keeps its pool threads between regions). That pinning changes
// no byte of a run is tested with the thread choice (run/thread_choice_test.cpp), which switches through it.
#include <gtest/gtest.h>
#include <omp.h>
#include <pthread.h>
#include <sched.h>

#include <cstdlib>
#include <set>
#include <vector>

#include "parallel/thread_pinning.hpp"

namespace sedsph {
namespace {

/// The CPUs the calling thread may run on.
std::vector<int> cpusOfThisThread() {
  cpu_set_t s;
  CPU_ZERO(&s);
  pthread_getaffinity_np(pthread_self(), sizeof s, &s);
  std::vector<int> ids;
  for (int k = 0; k < CPU_SETSIZE; ++k)
    if (CPU_ISSET(k, &s)) ids.push_back(k);
  return ids;
}

/// For each thread of the current team, the CPUs it may run on.
std::vector<std::vector<int>> cpusOfTeam(int threads) {
  std::vector<std::vector<int>> where(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
  where[static_cast<std::size_t>(omp_get_thread_num())] = cpusOfThisThread();
  return where;
}

void expectOneCpuEach(const std::vector<std::vector<int>>& where) {
  std::set<int> distinct;
  for (const auto& ids : where) {
    ASSERT_EQ(ids.size(), 1u);
    distinct.insert(ids[0]);
  }
  EXPECT_EQ(distinct.size(), where.size());
}

TEST(ThreadPinning, AFullTeamHasACpuEachAndASmallerOneRunsFree) {
  if (std::getenv("OMP_PROC_BIND") || std::getenv("OMP_PLACES") || std::getenv("GOMP_CPU_AFFINITY"))
    GTEST_SKIP() << "the environment binds OpenMP's threads: setTeam leaves affinity alone";
  const int cpus = usableCpus();
  if (cpus < 2) GTEST_SKIP() << "one usable CPU: nothing to pin";
  const std::vector<int> all = cpusOfThisThread();
  ASSERT_EQ(static_cast<int>(all.size()), cpus);

  setTeam(cpus);
  EXPECT_EQ(omp_get_max_threads(), cpus);
  expectOneCpuEach(cpusOfTeam(cpus));

  setTeam(1);
  EXPECT_EQ(omp_get_max_threads(), 1);
  EXPECT_EQ(cpusOfThisThread(), all);
  EXPECT_EQ(usableCpus(), cpus);  // the mask the process started with, not the master's of a moment ago

  setTeam(cpus);
  expectOneCpuEach(cpusOfTeam(cpus));
  releaseCpu();
  EXPECT_EQ(cpusOfThisThread(), all);
  setTeam(1);
}

}  // namespace
}  // namespace sedsph
