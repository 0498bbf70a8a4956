#pragma once
// A stop asked for from outside the run: Ctrl-C (SIGINT), `kill` or a batch system's notice before its time
// limit (SIGTERM), a closed terminal (SIGHUP). The handler only records the signal; the run finishes its
// step, writes a checkpoint there and ends with kExitStopped (run/runner.cpp), and `--restart DIR` continues
// it to the bytes of the uninterrupted run. A second signal ends the process at once, as the signal would
// have without the handler. A signal the process was started ignoring (under nohup, or a script's
// background job, whose SIGINT the shell ignores) stays ignored.
namespace sedsph {

/// Installs the handlers (sph-solve's main, before the run).
void catchStopSignals();
/// The signal that asked for a stop since catchStopSignals(), or 0.
int stopSignal();
/// "SIGINT", "SIGTERM", "SIGHUP" or "signal N".
const char* stopSignalName(int signal);

}  // namespace sedsph
