"""The study pipeline on the tiny study (ctest label pipeline; /usr/bin/python3). One step per call:

  pipeline_test.py --study FILE --runs-root DIR --build DIR interrupt|resume|rerun|report

interrupt: a fresh background study is stopped (--stop) while a run is half done: the stop must also end
           the solver, remove the pid file and leave the run resumable (checkpoint, not complete).
resume:    the same command in the foreground resumes that run (--restart) and writes the report.
rerun:     the same command again runs no solver and writes a byte-identical report.
report:    the report holds what it should (check_report.py).
"""
import argparse
import glob
import hashlib
import json
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
STUDY = os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts", "study")
WAIT_S = 120
# The stop lands on a run with a few frames done (>= 0.05 s simulated) and at least half of it to go, so
# that the stop (under a second) cannot arrive after it completed: the shortest tiny run takes 4 s.
MIN_PROGRESS_S = 0.05
MAX_DONE_FRACTION = 0.5


def fail(message):
    print("pipeline_test: FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def study(a, *extra):
    cmd = ["/usr/bin/python3", STUDY, a.study, "--runs-root", a.runs_root, "--build", a.build, "--threads", "1"]
    p = subprocess.run(cmd + list(extra), capture_output=True, text=True)
    sys.stdout.write(p.stdout)
    sys.stderr.write(p.stderr)
    return p


def summary(run_dir):
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def processes_in(root):
    """Pids of processes whose command line names the runs root (the study and its solver)."""
    found = []
    for cmdline in glob.glob("/proc/[0-9]*/cmdline"):
        try:
            with open(cmdline, "rb") as f:
                if root.encode() in f.read() and int(cmdline.split("/")[2]) != os.getpid():
                    found.append(int(cmdline.split("/")[2]))
        except OSError:
            pass
    return found


def interrupt(a):
    subprocess.run(["rm", "-rf", a.runs_root], check=True)
    if study(a, "--background").returncode != 0:
        fail("the background start failed")
    deadline, caught = time.time() + WAIT_S, None
    while time.time() < deadline and not caught:
        time.sleep(0.2)
        for run in sorted(glob.glob(os.path.join(a.runs_root, "*", "summary.json"))):
            s = summary(os.path.dirname(run))
            t, end = s.get("time", 0.0), s.get("time_end", 0.0)
            if s.get("status") == "running" and MIN_PROGRESS_S <= t <= MAX_DONE_FRACTION * end:
                caught = os.path.dirname(run)
    if not caught:
        fail("no run was seen half done within %d s" % WAIT_S)
    if study(a, "--stop").returncode != 0:
        fail("--stop failed")
    time.sleep(1.0)
    left = processes_in(a.runs_root)
    if left:
        fail("processes still working in %s after --stop: %s" % (a.runs_root, left))
    if os.path.exists(os.path.join(a.runs_root, "study.pid")):
        fail("the pid file outlived the study")
    s = summary(caught)
    if s.get("status") == "complete" or not glob.glob(os.path.join(caught, "checkpoint", "*.bin")):
        fail("%s is not a resumable interrupted run (status %s)" % (caught, s.get("status")))
    print("pipeline_test: stopped with %s at t = %g s of %g s" % (caught, s.get("time"), s.get("time_end")))


def resume(a):
    p = study(a)
    if p.returncode != 0:
        fail("the study failed (exit %d)" % p.returncode)
    if not re.search(r"^study: \S+ +resume +interrupted at", p.stdout, re.M):
        fail("no run was resumed: expected a 'resume interrupted at' line")
    if not re.search(r"^restart from .*checkpoint", p.stdout + p.stderr, re.M):   # the solver logs to stderr
        fail("sph-solve did not restart from a checkpoint")


def digest(report):
    out = {}
    for path in sorted(glob.glob(os.path.join(report, "**", "*"), recursive=True)):
        if os.path.isfile(path):
            with open(path, "rb") as f:
                out[os.path.relpath(path, report)] = hashlib.sha256(f.read()).hexdigest()
    return out


def rerun(a):
    report = os.path.join(a.runs_root, "report")
    before = digest(report)
    p = study(a)
    if p.returncode != 0:
        fail("the study failed (exit %d)" % p.returncode)
    redone = re.findall(r"^study: (\S+): .*sph-solve", p.stdout, re.M)
    if redone:
        fail("complete runs were run again: %s" % ", ".join(redone))
    after = digest(report)
    changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
    if changed:
        fail("the report changed on a rerun: %s" % ", ".join(changed))
    print("pipeline_test: rerun ran no solver; %d report files identical" % len(after))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--study", required=True)
    p.add_argument("--runs-root", required=True)
    p.add_argument("--build", required=True)
    p.add_argument("step", choices=("interrupt", "resume", "rerun", "report"))
    a = p.parse_args()
    if a.step == "report":
        from check_report import check
        check(a.study, a.runs_root)
    else:
        {"interrupt": interrupt, "resume": resume, "rerun": rerun}[a.step](a)
    print("pipeline_test: %s ok" % a.step)


if __name__ == "__main__":
    main()
