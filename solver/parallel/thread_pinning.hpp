#pragma once
// Where the threads of a run may run. A team that uses every CPU the process may run on holds each of its
// threads on a CPU of its own; a smaller team (a run on one thread of two cores) is left to the OS. Beside
// another busy process the OS otherwise moves a team's threads onto one core, where one of them spins at
// every barrier while the other waits for its turn (README, "A machine shared with other work"). Where a
// thread runs changes the wall time only, never a byte of the output.
namespace sedsph {

/// The CPUs the process could run on when it first asked (its affinity mask then), at least 1.
int usableCpus();

/// Makes `threads` OpenMP's team size for the parallel regions that follow. A team of usableCpus()
/// threads or more has thread k held on the k-th usable CPU (modulo their number); a smaller team runs
/// unpinned, its master back on all of them. Affinity is left alone where the user binds threads through
/// OpenMP (OMP_PROC_BIND, OMP_PLACES or GOMP_CPU_AFFINITY set).
void setTeam(int threads);

/// The calling thread back on all usable CPUs: for a process forked to do other work.
void releaseCpu();

}  // namespace sedsph
