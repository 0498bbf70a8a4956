"""One study process per runs root: its pid file, the background start (nohup + log), --status and --stop.

RUNS_ROOT/study.pid holds the pid of the study working there (written by that process, removed when it
ends); RUNS_ROOT/study.log collects the output of background studies, one after the other.
"""
import os
import signal
import subprocess
import sys
import time

from . import StudyError, runinfo, runs

STARTUP_WAIT_S = 3.0   # a background study that fails on its input does so within this time
STOP_WAIT_S = 30.0


def pid_file(study):
    return os.path.join(study.runs_root, "study.pid")


def log_file(study):
    return os.path.join(study.runs_root, "study.log")


def running_pid(study):
    """The pid of the live study process of this runs root, or None (a stale pid file is ignored)."""
    try:
        with open(pid_file(study)) as f:
            pid = int(f.readline())
        with open("/proc/%d/cmdline" % pid, "rb") as f:
            alive = b"study" in f.read()
    except (OSError, ValueError):
        return None
    return pid if alive and pid != os.getpid() else None


def acquire(study):
    """Claims the runs root for this process; fails when another study works there."""
    other = running_pid(study)
    if other:
        raise StudyError("a study already runs in %s (pid %d, log %s); follow it with --status, stop it with "
                         "--stop" % (study.runs_root, other, log_file(study)))
    os.makedirs(study.runs_root, exist_ok=True)
    tmp = pid_file(study) + ".%d.tmp" % os.getpid()
    with open(tmp, "w") as f:
        f.write("%d\n%s\n" % (os.getpid(), study.file))
    os.replace(tmp, pid_file(study))


def release(study):
    try:
        with open(pid_file(study)) as f:
            mine = int(f.readline()) == os.getpid()
        if mine:
            os.remove(pid_file(study))
    except (OSError, ValueError):
        pass


def start(study, argv):
    """Starts `scripts/study argv` detached (nohup, own session), output appended to study.log."""
    other = running_pid(study)
    if other:
        raise StudyError("a study already runs in %s (pid %d); see --status" % (study.runs_root, other))
    os.makedirs(study.runs_root, exist_ok=True)
    with open(log_file(study), "a") as log:
        log.write("\n=== study %s started in the background %s\n" % (study.file, time.strftime("%Y-%m-%d %H:%M:%S")))
        log.flush()
        child = subprocess.Popen(["nohup", sys.executable, os.path.abspath(sys.argv[0])] + argv,
                                 stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT,
                                 start_new_session=True)
    try:
        code = child.wait(STARTUP_WAIT_S)
    except subprocess.TimeoutExpired:
        code = None
    if code is not None and code != 0:
        raise StudyError("the background study stopped at once (exit %d); see %s" % (code, log_file(study)))
    me = os.path.relpath(sys.argv[0])
    print("study: running in the background, pid %d\n  log:      %s\n  progress: %s %s --status\n"
          "  stop:     %s %s --stop   (run the first command again to resume)"
          % (child.pid, log_file(study), me, study.file, me, study.file))


def stop(study):
    pid = running_pid(study)
    if not pid:
        print("study: no study runs in %s" % study.runs_root)
        return
    os.kill(pid, signal.SIGTERM)
    deadline = time.time() + STOP_WAIT_S
    while time.time() < deadline and os.path.exists("/proc/%d" % pid):
        time.sleep(0.2)
    if os.path.exists("/proc/%d" % pid):
        raise StudyError("study pid %d did not stop within %g s" % (pid, STOP_WAIT_S))
    print("study: stopped pid %d (and its solver); run the study again to resume" % pid)


def last_progress(run):
    """The solver's last progress line ('t = ... | ETA ...') of the run's log.txt."""
    try:
        with open(os.path.join(run.path, "log.txt"), errors="replace") as f:
            lines = [l.strip() for l in f if l.startswith("t = ")]
    except OSError:
        return ""
    return lines[-1] if lines else "no progress line yet"


def status(study):
    """Prints what the study is doing and where each run stands."""
    pid = running_pid(study)
    print("study %s: %s" % (study.name, "running, pid %d" % pid if pid else "not running"))
    print("  runs root: %s" % study.runs_root)
    for run in study.runs:
        try:
            action, why = runs.plan(run)
        except StudyError as e:
            action, why = "error", str(e)
        summary = runinfo.read_summary(run.path) if os.path.isdir(run.path) else None
        active = pid and summary and summary.get("status") == "running"
        word = ("running" if active else "done" if action == runs.COMPLETE else "ERROR" if action == "error"
                else "to do")
        print("  %-16s %-8s %s" % (run.name, word, last_progress(run) if active else why))
    report = os.path.join(study.runs_root, "report", "report.md")
    print("  report: %s" % (report if os.path.exists(report) else "not written yet"))
    if os.path.exists(log_file(study)):
        with open(log_file(study), errors="replace") as f:
            tail = f.readlines()[-5:]
        print("  log %s, last lines:\n%s" % (log_file(study), "".join("    " + l for l in tail)), end="")
