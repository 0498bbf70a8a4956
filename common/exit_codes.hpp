#pragma once
// The exit codes of every sedsph executable (sph-solve, sph-bench, extract-profile, extract-report), one
// definition. scripts/sedsph_study/runs.py reads them back as EXIT_MEANING; tests/house/contracts_test.cpp
// checks the two agree. The README's table "Exit codes" explains them to users.

namespace sedsph {

inline constexpr int kExitOk = 0;        // complete
inline constexpr int kExitBadInput = 2;  // bad scene, option or input file; nothing written
inline constexpr int kExitUnstable = 3;  // the watchdog stopped the run (diagnosis in DIR/failure/)
inline constexpr int kExitIo = 4;        // a file could not be read or written (path and OS error printed)
inline constexpr int kExitStopped = 5;   // sph-solve stopped by a signal, at a checkpoint that continues it

}  // namespace sedsph
