#include "parallel/thread_pinning.hpp"

#include <omp.h>
#include <pthread.h>
#include <sched.h>

#include <cstdlib>
#include <vector>

namespace sedsph {

namespace {

struct Cpus {
  cpu_set_t all;          // the affinity mask the process started with
  std::vector<int> ids;   // its CPUs, ascending
  bool userBinds = false; // the user binds threads through OpenMP's own variables
};

const Cpus& cpus() {
  static const Cpus c = [] {
    Cpus r;
    CPU_ZERO(&r.all);
    if (sched_getaffinity(0, sizeof r.all, &r.all) == 0) {
      for (int k = 0; k < CPU_SETSIZE; ++k)
        if (CPU_ISSET(k, &r.all)) r.ids.push_back(k);
    }
    r.userBinds = std::getenv("OMP_PROC_BIND") || std::getenv("OMP_PLACES") || std::getenv("GOMP_CPU_AFFINITY");
    return r;
  }();
  return c;
}

void holdOn(const cpu_set_t& set) { pthread_setaffinity_np(pthread_self(), sizeof set, &set); }

}  // namespace

int usableCpus() {
  const auto n = static_cast<int>(cpus().ids.size());
  return n > 0 ? n : 1;
}

void setTeam(int threads) {
  omp_set_num_threads(threads);
  const Cpus& c = cpus();
  if (c.userBinds || c.ids.empty()) return;
  if (threads < usableCpus()) {
    holdOn(c.all);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(c.ids[static_cast<std::size_t>(omp_get_thread_num()) % c.ids.size()], &one);
    holdOn(one);
  }
}

void releaseCpu() {
  const Cpus& c = cpus();
  if (!c.ids.empty()) holdOn(c.all);
}

}  // namespace sedsph
